"""brink.paraview_support, what the ParaView plugin runs, checked with python3-vtk9 (no ParaView): its
arrays and meshes against the CLI's files read by VTK, its help texts against brink's own tables. The
plugin itself, in ParaView's pvbatch, is `make paraview-test` (paraview/tests/)."""
import numpy as np
import pytest

import brink
from brink import paraview_support as support
from conftest import FRAMES, run_cli

vtk = pytest.importorskip("vtkmodules.vtkCommonDataModel")
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonCore import vtkPoints  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader  # noqa: E402


def _grid(points, arrays=None):
    """A vtkUnstructuredGrid of the points (no cells needed), as a ParaView reader would hand it over."""
    grid = vtk.vtkUnstructuredGrid()
    p = vtkPoints()
    p.SetData(numpy_to_vtk(np.ascontiguousarray(points), deep=True))
    grid.SetPoints(p)
    for name, values in (arrays or {}).items():
        a = numpy_to_vtk(np.ascontiguousarray(values), deep=True)
        a.SetName(name)
        grid.GetPointData().AddArray(a)
    return grid


def _read(reader_type, path):
    reader = reader_type()
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput()


def test_help_texts_are_brinks_own():
    # Each parameter of each method, with brink.parameters' description, and each method's summary.
    text = support.parameters_help()
    for method in brink.methods():
        assert brink.method_summary(method) in support.method_help()
        for p in brink.parameters(method):
            if p["name"] not in ("rho", "threads"):
                assert f"{p['name']}" in text and p["description"] in text, (method, p["name"])
    # Args sections, joined onto one line.
    attributes = support.argument_help("reconstruct", "interpolate_attributes")
    assert attributes.startswith("3D: dict name ->") and "\n" not in attributes
    assert " ".join(brink.reconstruct.__doc__.split()).count(attributes) == 1
    with pytest.raises(KeyError):
        support.argument_help("reconstruct_surface", "no_such_argument")
    # reconstruct's options: the library's table, with its default and the CLI's flag.
    for row in brink.reconstruct_parameters():
        text = support.option_help(row["name"])
        assert row["help"] in text and row["flag"] in text, row["name"]
    with pytest.raises(KeyError):
        support.option_help("no_such_option")


def test_parse_parameters_types():
    assert support.parse_parameters("gamma=1.2, flip=spherical; cavity_viewpoints=false\nthreads=2") == {
        "gamma": 1.2, "flip": "spherical", "cavity_viewpoints": False, "threads": 2}
    assert support.parse_parameters("") == {}
    with pytest.raises(brink.InputError, match="NAME=VALUE"):
        support.parse_parameters("gamma")


def test_boundary_equals_cli_bytes(cli, tmp_path):
    path, rho = FRAMES["bunny_3d"]
    out = tmp_path / "bunny.vtu"
    code, _, err = run_cli(cli, "detect", path, "-o", out, "--rho", repr(rho), "-q")
    assert code == 0, err
    expected = vtk_to_numpy(_read(vtkXMLUnstructuredGridReader, out).GetPointData().GetArray("boundary"))
    points, _ = brink.read(path)
    grid = _grid(points)
    flags, normals, used, _ = support.boundary(support.point_coordinates(grid), {}, rho=repr(rho))
    assert used == rho and normals is None
    assert flags.dtype == expected.dtype == np.uint8 and flags.tobytes() == expected.tobytes()
    assert 0 < flags.sum() < len(flags)
    # Written onto the dataset with the CLI's name and type, as the active scalars.
    support.add_boundary_arrays(grid, flags, None)
    array = grid.GetPointData().GetScalars()
    assert array.GetName() == "boundary" and array.GetDataTypeAsString() == "unsigned char"


def test_boundary_options_reach_brink():
    path, rho = FRAMES["bunny_3d"]
    points, _ = brink.read(path)
    flags, normals, _, _ = support.boundary(points, {}, method="exact", rho=str(rho), normals=True)
    np.testing.assert_array_equal(flags == 1, brink.exact_boundary(points, rho))
    np.testing.assert_array_equal(normals, brink.boundary_normals(points, flags == 1, rho))
    spherical, _, _, _ = support.boundary(points, {}, rho=str(rho), parameters="flip=spherical, gamma=1.2")
    np.testing.assert_array_equal(spherical == 1, brink.detect(points, rho, flip="spherical", gamma=1.2))
    assert not np.array_equal(spherical, flags)
    with pytest.raises(brink.InputError, match="gama"):
        support.boundary(points, {}, rho=str(rho), parameters="gama=1.2")


def test_planar_points_run_2d_with_the_constant_coordinate_back():
    path, rho = FRAMES["dam_break_2d"]
    disk, _ = brink.read(path)
    for axis in (2, 0):  # z = 0 (ParaView's 2-D data), or x constant (DualSPHysics' x-z runs)
        points = np.insert(disk, axis, 0.25, axis=1)
        flags, normals, _, _ = support.boundary(points, {}, rho=str(rho), normals=True)
        expected = brink.detect(disk, rho)
        np.testing.assert_array_equal(flags == 1, expected)
        assert np.all(normals[:, axis] == 0)
        np.testing.assert_array_equal(np.delete(normals, axis, axis=1), brink.boundary_normals(disk, expected, rho))
    with pytest.raises(brink.InputError, match="planar"):  # dim 3 forced: brink's own refusal
        support.boundary(np.insert(disk, 2, 0.0, axis=1), {}, rho=str(rho), dim="3")
    bunny, _ = brink.read(FRAMES["bunny_3d"][0])
    with pytest.raises(brink.InputError, match="none can be dropped"):
        support.boundary(bunny, {}, rho="0.3", dim="2")


def test_rho_auto_takes_h_then_radius_then_the_sampling():
    points, _ = brink.read(FRAMES["bunny_3d"][0])
    h = np.full(len(points), 0.31)
    h[:10] = 5.0  # the median, not the mean
    assert support.choose_rho("auto", points, {"H": h})[0] == 0.31
    assert support.choose_rho("auto", points, {"radius": np.full(len(points), 0.15)})[0] == 0.3
    assert support.choose_rho("auto", points, {"radius": -h})[0] == brink.estimate_rho(points)
    assert support.choose_rho("auto", points, {})[0] == brink.estimate_rho(points)
    with pytest.raises(brink.InputError, match="rho: expected a number"):
        support.choose_rho("0,3", points, {})


def test_rho_auto_agrees_with_brink_read(tmp_path):
    # A file with an h attribute: brink.read(path).rho is the library's choose_rho.
    points, _ = brink.read(FRAMES["bunny_3d"][0])
    h = np.linspace(0.2, 0.4, len(points))
    path = tmp_path / "with_h.vtu"
    brink.write(str(path), points, attributes={"h": h})
    frame = brink.read(str(path))
    assert support.choose_rho("auto", frame[0], frame[1])[0] == pytest.approx(frame.rho, rel=0, abs=0)


def test_surface_equals_cli_vertex_for_vertex(cli, tmp_path):
    path, rho = FRAMES["bunny_3d"]
    out = tmp_path / "surface.vtp"
    code, _, err = run_cli(cli, "reconstruct", path, "-o", out, "--rho", repr(rho), "--normals")
    assert code == 0, err
    expected = _read(vtkXMLPolyDataReader, out)
    points, _ = brink.read(path)
    mesh, axis, _, _, _ = support.surface(points, {}, rho=repr(rho), vertex_normals=True)
    assert axis == -1
    polydata = vtk.vtkPolyData()
    support.mesh_polydata(mesh, polydata)
    for got, want in ((polydata.GetPoints().GetData(), expected.GetPoints().GetData()),
                      (polydata.GetPolys().GetConnectivityArray(), expected.GetPolys().GetConnectivityArray()),
                      (polydata.GetPolys().GetOffsetsArray(), expected.GetPolys().GetOffsetsArray()),
                      (polydata.GetPointData().GetNormals(), expected.GetPointData().GetNormals())):
        assert np.array_equal(vtk_to_numpy(got), vtk_to_numpy(want))
    assert polydata.GetNumberOfCells() == expected.GetNumberOfCells() > 0


def test_curves_equal_cli(cli, tmp_path):
    path = FRAMES["dam_break_2d"][0]
    rho = FRAMES["dam_break_2d"][1]
    out = tmp_path / "curves.vtp"
    code, _, err = run_cli(cli, "reconstruct", path, "-o", out, "--rho", repr(rho))
    assert code == 0, err
    expected = _read(vtkXMLPolyDataReader, out)
    disk, _ = brink.read(path)
    curves, axis, value, _, _ = support.surface(np.insert(disk, 2, 0.0, axis=1), {}, rho=repr(rho))
    assert (axis, value) == (2, 0.0)
    polydata = vtk.vtkPolyData()
    support.curves_polydata(curves, axis, value, polydata)
    assert polydata.GetNumberOfLines() == expected.GetNumberOfLines() > 0
    for got, want in ((polydata.GetPoints().GetData(), expected.GetPoints().GetData()),
                      (polydata.GetLines().GetConnectivityArray(), expected.GetLines().GetConnectivityArray()),
                      (polydata.GetLines().GetOffsetsArray(), expected.GetLines().GetOffsetsArray()),
                      (polydata.GetCellData().GetArray("area"), expected.GetCellData().GetArray("area")),
                      (polydata.GetCellData().GetArray("hole"), expected.GetCellData().GetArray("hole"))):
        assert np.array_equal(vtk_to_numpy(got), vtk_to_numpy(want))


def test_interpolated_attributes_and_missing_names():
    path, rho = FRAMES["bunny_3d"]
    points, _ = brink.read(path)
    arrays = {"x": points[:, 0].copy()}
    mesh, _, _, _, _ = support.surface(points, arrays, rho=str(rho), interpolate="x")
    np.testing.assert_array_equal(mesh.attributes["x"],
                                  brink.interpolate_attributes(mesh, points, arrays, rho)["x"])
    with pytest.raises(brink.InputError, match="no point array 'velocity'"):
        support.surface(points, arrays, rho=str(rho), interpolate="x, velocity")


def test_point_arrays_keep_numbers_and_skip_bit_arrays():
    from vtkmodules.vtkCommonCore import vtkBitArray
    points = np.random.default_rng(3).random((50, 3))
    grid = _grid(points, {"h": np.full(50, 0.2, dtype=np.float32), "v": points.astype(np.float32)})
    bits = vtkBitArray()
    bits.SetName("mask")
    bits.SetNumberOfValues(50)
    grid.GetPointData().AddArray(bits)
    arrays = support.point_arrays(grid)
    assert sorted(arrays) == ["h", "v"] and arrays["v"].shape == (50, 3) and arrays["h"].dtype == np.float32
    assert support.choose_rho("auto", support.point_coordinates(grid), arrays)[0] == np.float32(0.2)


def _surface_with(points, **option):
    """The plugin's surface at rho 1.5 with `option` and without it, the first checked to be the library's
    mesh with that option to the bit."""
    mesh, _, _, _, _ = support.surface(points, {}, rho="1.5", **option)
    plain, _, _, _, _ = support.surface(points, {}, rho="1.5")
    direct = brink.reconstruct_surface(points, 1.5, **option)
    np.testing.assert_array_equal(mesh.triangles, direct.triangles)
    np.testing.assert_array_equal(mesh.vertices, direct.vertices)
    return mesh, plain


def test_decimate_reaches_the_surface():
    # A small lattice ball, so the decimation (about 2 ms a collapse) stays short.
    g = np.mgrid[-4:5, -4:5, -4:5].reshape(3, -1).T.astype(float)
    mesh, whole = _surface_with(g[np.linalg.norm(g, axis=1) <= 4.0], decimate=0.2)
    assert len(mesh.triangles) < len(whole.triangles)


def test_particle_vertices_reach_the_surface():
    # A lattice cube: its edges are creases the grid chamfers, so some boundary particles get inserted.
    g = np.mgrid[0:8, 0:8, 0:8].reshape(3, -1).T.astype(float)
    mesh, plain = _surface_with(g, particle_vertices=0.05)
    assert len(mesh.vertices) > len(plain.vertices)


def test_particle_pull_reaches_the_surface():
    # The lattice cube's chamfered edges: the pull moves vertices onto the boundary particles, no more.
    g = np.mgrid[0:8, 0:8, 0:8].reshape(3, -1).T.astype(float)
    mesh, plain = _surface_with(g, particle_pull=True)
    np.testing.assert_array_equal(mesh.triangles, plain.triangles)
    assert not np.array_equal(mesh.vertices, plain.vertices)


def test_refine_rims_reaches_the_surface():
    # A thin lattice slab's rims: the refinement splits triangles there, as the library's does.
    g = np.mgrid[0:10, 0:10, 0:3].reshape(3, -1).T.astype(float)
    mesh, plain = _surface_with(g, refine_rims=True)
    assert len(mesh.triangles) > len(plain.triangles)


def test_recheck_triangles_reaches_the_surface_and_its_default_is_left_out():
    g = np.mgrid[0:8, 0:8, 0:8].reshape(3, -1).T.astype(float)
    mesh, _, _, _, _ = support.surface(g, {}, rho="1.5", recheck_triangles=0)
    direct = brink.reconstruct_surface(g, 1.5, recheck_triangles=0)
    np.testing.assert_array_equal(mesh.triangles, direct.triangles)
    np.testing.assert_array_equal(mesh.vertices, direct.vertices)
    assert support.RECHECK_TRIANGLES == 2_000_000  # brink reconstruct's stated default
    # A value other than the default reaches the library, which refuses it off the band surfaces
    # (before it would look for Open3D); the default is left out, so that colorfield runs.
    with pytest.raises(ValueError, match="recheck_triangles"):
        support.surface(g, {}, rho="1.5", surface="poisson", recheck_triangles=10)
    colorfield, _, _, _, _ = support.surface(g, {}, rho="1.5", surface="colorfield")
    assert colorfield.triangles.shape[0] > 0
