"""The ParaView plugin checked inside pvbatch against the CLI's own files (scripts/paraview/run_tests.sh
runs it: `make paraview-test`). Usage: pvbatch plugin_checks.py PLUGIN REFERENCES_DIR WORK_DIR

REFERENCES_DIR holds what the CLI wrote (run_tests.sh makes them): bunny.vtu (brink detect),
bunny_surface.vtp (brink reconstruct --normals), zalesak.vtp (2-D curves) and frames/ (brink detect on
the 4-frame run.pvd). Every check raises AssertionError with what differed; the exit code says.
"""
import os
import sys

import numpy as np
from paraview import simple
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader

plugin, references, work = sys.argv[1:4]
simple.LoadPlugin(plugin, ns=globals())
import brink  # noqa: E402  (the plugin found it)

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUNNY_RHO = 0.30269443325815193
ZALESAK_RHO = 0.01706175593


def read(path):
    reader = (vtkXMLPolyDataReader if path.endswith(".vtp") else vtkXMLUnstructuredGridReader)()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def output(proxy, time=None):
    """The filter's own output object (pvbatch runs in one process), updated at `time`."""
    proxy.UpdatePipeline() if time is None else proxy.UpdatePipeline(time)
    return proxy.GetClientSideObject().GetOutputDataObject(0)


def time_steps(proxy):
    """The TIME_STEPS the filter's output port announces downstream."""
    proxy.UpdatePipelineInformation()
    info = proxy.GetClientSideObject().GetOutputInformation(0)
    key = vtkStreamingDemandDrivenPipeline.TIME_STEPS()
    return [info.Get(key, i) for i in range(info.Length(key))] if info.Has(key) else []


def same(got, want, what):
    got, want = vtk_to_numpy(got), vtk_to_numpy(want)
    assert got.dtype == want.dtype, f"{what}: {got.dtype} != {want.dtype}"
    assert got.shape == want.shape and got.tobytes() == want.tobytes(), f"{what}: values differ"


def check_bunny_boundary():
    points, _ = brink.read(os.path.join(SOURCE, "data", "bunny_volume_14k.ply"))
    path = os.path.join(work, "bunny_points.vtu")
    brink.write(path, points)  # the positions only: no 'boundary' for the filter to pass through
    source = simple.XMLUnstructuredGridReader(FileName=[path])
    assert "boundary" not in source.PointData.keys()
    flagged = BoundaryParticles(Input=source, rho=repr(BUNNY_RHO))
    got = output(flagged)
    want = read(os.path.join(references, "bunny.vtu"))
    same(got.GetPointData().GetArray("boundary"), want.GetPointData().GetArray("boundary"), "boundary")
    assert got.GetClassName() == "vtkUnstructuredGrid" and got.GetPointData().GetScalars().GetName() == "boundary"
    flags = vtk_to_numpy(got.GetPointData().GetArray("boundary")) == 1
    print(f"bunny: boundary equals brink detect's bytes ({flags.sum()} of {len(flags)})")

    flagged.normals = 1
    normals = vtk_to_numpy(output(flagged).GetPointData().GetNormals())
    np.testing.assert_array_equal(normals, brink.boundary_normals(points, flags, BUNNY_RHO))
    assert np.all(normals[~flags] == 0) and np.allclose(np.linalg.norm(normals[flags], axis=1), 1)
    flagged.normals = 0

    # rho auto: the estimate from the sampling, reported as field data 'rho'.
    flagged.rho = "auto"
    auto = output(flagged)
    assert vtk_to_numpy(auto.GetFieldData().GetArray("rho"))[0] == brink.estimate_rho(points)
    np.testing.assert_array_equal(vtk_to_numpy(auto.GetPointData().GetArray("boundary")) == 1,
                                  brink.detect(points, "auto"))

    # Every method brink has, through the enumeration, equals brink.detect's flags.
    flagged.rho = repr(BUNNY_RHO)
    for index, method in enumerate(brink.methods()):
        flagged.method = method
        got = vtk_to_numpy(output(flagged).GetPointData().GetArray("boundary")) == 1
        np.testing.assert_array_equal(got, brink.detect(points, BUNNY_RHO, method=method), method)
    flagged.method = "hpr"
    flagged.parameters = "flip=spherical, gamma=1.2"
    got = vtk_to_numpy(output(flagged).GetPointData().GetArray("boundary")) == 1
    np.testing.assert_array_equal(got, brink.detect(points, BUNNY_RHO, flip="spherical", gamma=1.2))
    assert not np.array_equal(got, flags)
    print(f"bunny: normals, rho auto, methods {', '.join(brink.methods())} and parameters as brink's")

    # A bad value: one message (run_tests.sh looks for it), an empty output, no crash.
    flagged.parameters = ""
    flagged.rho = "0,3"
    assert output(flagged).GetNumberOfPoints() == 0
    simple.Delete(flagged)
    return source


def check_bunny_surface(source):
    surface = SurfacefromParticles(Input=source, rho=repr(BUNNY_RHO), vertex_normals=1)
    got = output(surface)
    want = read(os.path.join(references, "bunny_surface.vtp"))
    same(got.GetPoints().GetData(), want.GetPoints().GetData(), "surface vertices")
    same(got.GetPolys().GetConnectivityArray(), want.GetPolys().GetConnectivityArray(), "surface triangles")
    same(got.GetPolys().GetOffsetsArray(), want.GetPolys().GetOffsetsArray(), "surface offsets")
    same(got.GetPointData().GetNormals(), want.GetPointData().GetNormals(), "surface normals")
    print(f"bunny: surface equals brink reconstruct's vertex for vertex ({got.GetNumberOfPoints()} vertices, "
          f"{got.GetNumberOfCells()} triangles, normals too)")
    # recheck_triangles reaches brink.reconstruct_surface (0: the sliver removal never starts again).
    surface.recheck_triangles = 0
    points, _ = brink.read(os.path.join(SOURCE, "data", "bunny_volume_14k.ply"))
    want = brink.reconstruct_surface(points, BUNNY_RHO, recheck_triangles=0)
    assert vtk_to_numpy(output(surface).GetPoints().GetData()).tobytes() == want.vertices.tobytes()
    simple.Delete(surface)


def check_zalesak_curves():
    disk, _ = brink.read(os.path.join(SOURCE, "data", "zalesak_turn1.xyz"))
    path = os.path.join(work, "zalesak.vtu")
    brink.write(path, disk)  # 2-D points: written at z = 0, as ParaView sees 2-D data
    source = simple.XMLUnstructuredGridReader(FileName=[path])
    curves = SurfacefromParticles(Input=source, rho=repr(ZALESAK_RHO))
    got = output(curves)
    want = read(os.path.join(references, "zalesak.vtp"))
    assert got.GetNumberOfLines() == want.GetNumberOfLines() > 0 and got.GetNumberOfPolys() == 0
    same(got.GetPoints().GetData(), want.GetPoints().GetData(), "curve points")
    same(got.GetLines().GetConnectivityArray(), want.GetLines().GetConnectivityArray(), "curve lines")
    same(got.GetCellData().GetArray("area"), want.GetCellData().GetArray("area"), "curve areas")
    print(f"zalesak: {got.GetNumberOfLines()} closed polyline(s) equal to brink reconstruct's")
    simple.Delete(curves)
    simple.Delete(source)


def check_time_series():
    series = simple.PVDReader(FileName=os.path.join(work, "run.pvd"))
    times = list(series.TimestepValues)
    flagged = BoundaryParticles(Input=series, rho=repr(BUNNY_RHO))
    surface = SurfacefromParticles(Input=series, rho=repr(BUNNY_RHO))
    assert len(times) == 4 and time_steps(flagged) == times, (times, time_steps(flagged))
    assert time_steps(surface) == times, time_steps(surface)
    counts = []
    for k, t in enumerate(times):
        got = output(flagged, t)
        assert got.GetInformation().Get(vtkDataObject.DATA_TIME_STEP()) == t
        want = read(os.path.join(references, "frames", f"run_{k:04d}.vtu"))
        same(got.GetPointData().GetArray("boundary"), want.GetPointData().GetArray("boundary"), f"step {k}")
        counts.append(int(vtk_to_numpy(got.GetPointData().GetArray("boundary")).sum()))
    assert len(set(counts)) == len(counts), counts  # the frames differ, so each step was its own
    # The surface follows the step too: step 2's mesh is brink.reconstruct_surface of frame 2.
    mesh = output(surface, times[2])
    frame, _ = brink.read(os.path.join(work, "run_0002.vtu"))
    want = brink.reconstruct_surface(frame, BUNNY_RHO)
    assert vtk_to_numpy(mesh.GetPoints().GetData()).tobytes() == want.vertices.tobytes()
    print(f"run.pvd: {len(times)} time steps {times}, boundary per step equals brink detect's ({counts}), "
          f"the surface at step 2 frame 2's")


check_bunny_surface(check_bunny_boundary())
check_zalesak_curves()
check_time_series()
print("plugin checks: all passed")
