#!/usr/bin/python3
"""The surfaces and normals brink writes, read back by VTK's own readers and by meshio.

    /usr/bin/python3 tests/surface/read_back_test.py BRINK_BINARY

Writes a ball's surface as PLY, VTK, OBJ and STL with `brink reconstruct`, and the particles with
normals with `brink detect --normals` (PLY and VTK); every reader must see the same closed mesh
(each edge on two triangles) and unit normals at the boundary particles. brink's mesh .vtk is an
UNSTRUCTURED_GRID of triangles, the one legacy data set meshio, VTK and ParaView all read.
"""

import os
import subprocess
import sys
import tempfile

import meshio
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def ball(path):
    rng = np.random.default_rng(5)
    g = np.arange(-4, 5, dtype=float)
    p = np.stack(np.meshgrid(g, g, g), axis=-1).reshape(-1, 3)
    p = p[np.linalg.norm(p, axis=1) <= 4.0]
    p += rng.uniform(-0.2, 0.2, p.shape)
    np.savetxt(path, p, fmt="%.17g")
    return len(p)


def vtk_mesh(path):
    reader = {".ply": vtk.vtkPLYReader, ".vtk": vtk.vtkUnstructuredGridReader, ".obj": vtk.vtkOBJReader,
              ".stl": vtk.vtkSTLReader}[os.path.splitext(path)[1]]()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    points = vtk_to_numpy(data.GetPoints().GetData()).astype(float)
    if path.endswith(".vtk"):
        assert (vtk_to_numpy(data.GetCellTypesArray()) == vtk.VTK_TRIANGLE).all(), path
        cells = vtk_to_numpy(data.GetCells().GetData()).reshape(-1, 4)
    else:
        cells = vtk_to_numpy(data.GetPolys().GetData()).reshape(-1, 4)
    assert (cells[:, 0] == 3).all(), path
    return points, cells[:, 1:]


def edges_twice(triangles):
    e = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    _, counts = np.unique(e, axis=0, return_counts=True)
    return (counts == 2).all()


def check_meshes(brink, tmp):
    src = os.path.join(tmp, "ball.xyz")
    ball(src)
    meshes = {}
    for ext in ("ply", "vtk", "obj", "stl"):
        out = os.path.join(tmp, "ball." + ext)
        subprocess.run([brink, "reconstruct", src, "-o", out, "--rho", "1.5", "-q"], check=True)
        meshes[ext] = vtk_mesh(out)
        if ext != "stl":  # STL has no shared vertices: every reader welds them its own way
            assert edges_twice(meshes[ext][1]), ext + ": not closed as VTK reads it"
        m = meshio.read(out)
        tri = m.cells_dict["triangle"]
        assert len(tri) == len(meshes[ext][1]), (ext, len(tri), len(meshes[ext][1]))
        if ext != "stl":
            assert np.array_equal(tri, meshes[ext][1]), ext
            # VTK's PLY and OBJ readers keep float32 points: meshio's doubles rounded to float32.
            assert np.array_equal(m.points.astype(np.float32), meshes[ext][0].astype(np.float32)), ext
    ref_points, ref_tri = meshes["ply"]
    for ext in ("vtk", "obj"):
        assert np.array_equal(meshes[ext][1], ref_tri), ext
        assert np.array_equal(meshes[ext][0].astype(np.float32), ref_points.astype(np.float32)), ext
    # STL keeps float32 corners: compare the corner positions triangle by triangle.
    stl_points, stl_tri = meshes["stl"]
    assert len(stl_tri) == len(ref_tri)
    assert np.abs(stl_points[stl_tri] - ref_points[ref_tri]).max() < 1e-5
    r = np.linalg.norm(ref_points, axis=1)
    assert 3.2 < r.mean() < 4.2, r.mean()  # the outer lattice shell lies between 3 and 4 from the centre
    print("meshes: %d triangles read alike by VTK and meshio (ply, vtk, obj, stl)"
          % len(ref_tri))


def vtk_particles(path):
    """Points and point arrays of a particle file, by VTK's reader for the format."""
    if path.endswith(".vtk"):
        reader = vtk.vtkUnstructuredGridReader()  # brink writes particles as vertex cells of a grid
        reader.ReadAllScalarsOn()
        reader.ReadAllVectorsOn()
    else:
        reader = vtk.vtkPLYReader()
    reader.SetFileName(path)
    reader.Update()
    poly = reader.GetOutput()
    data = poly.GetPointData()
    arrays = {data.GetArrayName(i): vtk_to_numpy(data.GetArray(i)) for i in range(data.GetNumberOfArrays())}
    return vtk_to_numpy(poly.GetPoints().GetData()).astype(float), arrays


def check_normals(brink, tmp):
    src = os.path.join(tmp, "ball.xyz")
    for ext in ("ply", "vtk"):
        out = os.path.join(tmp, "particles." + ext)
        subprocess.run([brink, "detect", src, "-o", out, "--rho", "1.5", "--normals", "-q"], check=True)
        points, arrays = vtk_particles(out)
        if ext == "ply":
            # VTK's PLY reader takes nx ny nz as its float32 Normals and skips other properties; meshio
            # gives every property.
            m = meshio.read(out)
            n = np.stack([np.asarray(m.point_data[k], float).ravel() for k in ("nx", "ny", "nz")], axis=1)
            assert np.allclose(np.asarray(arrays["Normals"], float), n, rtol=0, atol=1e-6), "VTK and meshio differ"
            flags = np.asarray(m.point_data["boundary"]).ravel()
        else:
            n = np.asarray(arrays["Normals"], float)  # one 3-component array (VECTORS)
            flags = np.asarray(arrays["boundary"]).ravel()
        length = np.linalg.norm(n, axis=1)
        assert flags.sum() > 0
        assert np.allclose(length[flags == 1], 1.0), ext
        assert (length[flags == 0] == 0).all(), ext
        assert ((n * points).sum(axis=1)[flags == 1] > 0).all(), ext + ": a normal points inward"
    print("normals: read back from ply (VTK's Normals, meshio's nx ny nz) and vtk (VTK's Normals), unit and outward "
          "at %d boundary particles" % int(flags.sum()))


def main():
    brink = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        check_meshes(brink, tmp)
        check_normals(brink, tmp)


if __name__ == "__main__":
    main()
