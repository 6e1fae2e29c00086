"""Vertex normals and interpolated attributes on meshes: the values against a brute-force SPH sum
(scipy's KD-tree), and every writer's arrays read back by VTK (vtkXMLPolyDataReader,
vtkUnstructuredGridReader), meshio and Open3D with their values and types; the CLI's --normals,
--interpolate-attributes and the .pvd of a .vtp series."""
import os
import subprocess

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")  # Open3D's OpenMP busy-waits on a shared machine

import meshio
import numpy as np
import pytest
import vtk
from scipy.spatial import cKDTree
from vtk.util.numpy_support import vtk_to_numpy

import brink

RHO = 1.5  # the ball's spacing is 1


def sampled_ball(r=6.0, seed=3):
    """Fibonacci points on the sphere of radius r (spacing 1) and a jittered unit lattice inside."""
    n = int(round(4 * np.pi * r * r))
    i = np.arange(n) + 0.5
    z = 1 - 2 * i / n
    q = np.sqrt(1 - z * z)
    a = np.pi * (3 - np.sqrt(5)) * np.arange(n)
    shell = r * np.column_stack([q * np.cos(a), q * np.sin(a), z])
    m = int(np.ceil(r))
    g = np.mgrid[-m:m + 1, -m:m + 1, -m:m + 1].reshape(3, -1).T.astype(float)
    g += np.random.default_rng(seed).uniform(-0.25, 0.25, g.shape)
    inside = g[np.linalg.norm(g, axis=1) < r - 0.5]
    flags = np.r_[np.ones(len(shell), bool), np.zeros(len(inside), bool)]
    return np.vstack([shell, inside]), flags


@pytest.fixture(scope="module")
def surface():
    points, flags = sampled_ball()
    rng = np.random.default_rng(5)
    n = len(points)
    attributes = {
        "velocity": rng.uniform(-1, 1, (n, 3)).astype(np.float32),
        "pressure": rng.uniform(0, 1000, n),
        "id": np.arange(n, dtype=np.int32),
        "stress": rng.uniform(-1, 1, (n, 6)),
    }
    mesh = brink.reconstruct_surface(points, RHO, is_boundary=flags, vertex_normals=True,
                                     interpolate_attributes=attributes, threads=2)
    return points, attributes, mesh


def shepard(points, values, vertices, h):
    """The Shepard-normalised cubic-spline sum, brute force over the KD-tree's neighbours within 2h."""
    tree = cKDTree(points)
    out = np.zeros((len(vertices),) + values.shape[1:])
    for v, near in enumerate(tree.query_ball_point(vertices, 2 * h)):
        q = np.linalg.norm(points[near] - vertices[v], axis=1) / h
        w = np.where(q < 1, 1 - 1.5 * q ** 2 + 0.75 * q ** 3, 0.25 * np.clip(2 - q, 0, None) ** 3)
        out[v] = np.tensordot(w, values[near], axes=1) / w.sum()
    return out


def test_attributes_match_a_brute_force_sum(surface):
    points, attributes, mesh = surface
    assert set(mesh.attributes) == set(attributes)
    assert mesh.attributes["velocity"].dtype == np.float32 and mesh.attributes["velocity"].shape == (len(mesh.vertices), 3)
    assert mesh.attributes["pressure"].dtype == np.float64 and mesh.attributes["pressure"].shape == (len(mesh.vertices),)
    assert mesh.attributes["stress"].shape == (len(mesh.vertices), 6)
    for name, values in attributes.items():
        expected = shepard(points, values.astype(float), mesh.vertices, RHO)
        tolerance = 1e-6 if values.dtype == np.float32 else 1e-9
        scale = max(1.0, np.abs(values).max())
        np.testing.assert_allclose(mesh.attributes[name], expected, atol=tolerance * scale, err_msg=name)
    # The same through the free function.
    again = brink.interpolate_attributes(mesh, points, {"pressure": attributes["pressure"]}, RHO)
    np.testing.assert_array_equal(again["pressure"], mesh.attributes["pressure"])


def test_normals_are_unit_outward_and_agree_with_the_triangles(surface):
    _, _, mesh = surface
    n, v, t = mesh.normals, mesh.vertices, mesh.triangles.astype(np.int64)
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1, atol=1e-12)
    faces = np.cross(v[t[:, 1]] - v[t[:, 0]], v[t[:, 2]] - v[t[:, 0]])
    around = np.zeros_like(v)
    for k in range(3):
        np.add.at(around, t[:, k], faces)
    assert ((around * n).sum(axis=1) > 0).all()
    radial = v / np.linalg.norm(v, axis=1)[:, None]
    angles = np.degrees(np.arccos(np.clip((radial * n).sum(axis=1), -1, 1)))
    assert angles.mean() < 1.2 and angles.max() < 5


def vtk_arrays(reader, path):
    reader.SetFileName(str(path))
    if hasattr(reader, "ReadAllScalarsOn"):
        reader.ReadAllScalarsOn()
        reader.ReadAllVectorsOn()
        reader.ReadAllFieldsOn()
    reader.Update()
    data = reader.GetOutput()
    point_data = data.GetPointData()
    arrays = {point_data.GetArrayName(i): point_data.GetArray(i) for i in range(point_data.GetNumberOfArrays())}
    return data, point_data, arrays


def check_vtk(path, mesh, reader, types):
    data, point_data, arrays = vtk_arrays(reader, path)
    assert data.GetNumberOfPoints() == len(mesh.vertices) and data.GetNumberOfCells() == len(mesh.triangles)
    # .vtp: the active normals; legacy .vtk: the active vectors (meshio refuses a NORMALS section).
    normals = point_data.GetNormals() if path.suffix == ".vtp" else point_data.GetVectors()
    assert normals is not None and normals.GetName() == "Normals"
    np.testing.assert_array_equal(vtk_to_numpy(normals), mesh.normals)
    for name, values in mesh.attributes.items():
        array = arrays[name]
        assert array.GetDataTypeAsString() == types[values.dtype], name
        np.testing.assert_array_equal(vtk_to_numpy(array).reshape(values.shape), values, err_msg=name)
    return sorted(arrays)


def test_writers_read_back(surface, tmp_path):
    _, _, mesh = surface
    matrix = {}
    vtp, legacy, ply, obj = (tmp_path / f"s.{e}" for e in ("vtp", "vtk", "ply", "obj"))
    for path in (vtp, legacy, ply):
        brink.write_mesh(path, mesh)
    types = {np.dtype(np.float32): "float", np.dtype(np.float64): "double"}
    matrix["vtk vtp"] = check_vtk(vtp, mesh, vtk.vtkXMLPolyDataReader(), types)
    matrix["vtk legacy"] = check_vtk(legacy, mesh, vtk.vtkUnstructuredGridReader(), types)

    # meshio reads no .vtp (of VTK's XML kinds only .vtu); the legacy .vtk is a grid of triangles it reads.
    for path in (ply, legacy):
        m = meshio.read(path)
        np.testing.assert_array_equal(m.points, mesh.vertices)
        np.testing.assert_array_equal(m.cells_dict["triangle"], mesh.triangles)
        data = dict(m.point_data)
        if path.suffix == ".ply":  # one property per component: a_0 ... a_k-1 (and nx ny nz)
            np.testing.assert_array_equal(np.column_stack([data.pop(c) for c in ("nx", "ny", "nz")]), mesh.normals)
            for name, values in mesh.attributes.items():
                if values.ndim == 1:
                    got = data.pop(name)
                else:
                    got = np.column_stack([data.pop(f"{name}_{k}") for k in range(values.shape[1])])
                assert got.dtype == values.dtype, name
                np.testing.assert_array_equal(got, values, err_msg=name)
        else:
            np.testing.assert_array_equal(data.pop("Normals"), mesh.normals)
            for name, values in mesh.attributes.items():
                got = data.pop(name)
                # legacy .vtk is big-endian: meshio keeps the file's byte order
                assert got.dtype.newbyteorder("=") == values.dtype, (path.suffix, name)
                np.testing.assert_array_equal(got.reshape(values.shape), values, err_msg=name)
        assert not data, data  # nothing else
        matrix[f"meshio {path.suffix}"] = sorted(m.point_data)

    import open3d as o3d
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    brink.write_mesh(obj, mesh, attributes={})  # OBJ holds the normals only
    for path in (ply, obj):
        m = o3d.io.read_triangle_mesh(str(path))
        assert m.has_vertex_normals()
        # Open3D's OBJ reader numbers the vertices in the order the faces first name them: compare
        # corner by corner.
        theirs, ours = np.asarray(m.triangles), mesh.triangles
        assert theirs.shape == ours.shape
        # Its OBJ parser (tinyobjloader) reads float32; its PLY reader doubles exactly.
        tolerance = 1e-6 if path.suffix == ".obj" else 0.0
        np.testing.assert_allclose(np.asarray(m.vertices)[theirs], mesh.vertices[ours], rtol=tolerance, atol=0)
        np.testing.assert_allclose(np.asarray(m.vertex_normals)[theirs], mesh.normals[ours], rtol=0,
                                   atol=tolerance)
        matrix[f"open3d {path.suffix}"] = ["normals"]
    print("\nwhich reader read which arrays:")
    for reader, arrays in matrix.items():
        print(f"  {reader}: {', '.join(arrays)}")


def test_formats_without_room_refuse_attributes(surface, tmp_path):
    _, _, mesh = surface
    for ext in ("obj", "stl"):
        with pytest.raises(brink.InputError, match="cannot hold vertex attributes"):
            brink.write_mesh(tmp_path / f"s.{ext}", mesh)
        assert not (tmp_path / f"s.{ext}").exists()
    brink.write_mesh(tmp_path / "plain.stl", mesh.vertices, mesh.triangles)  # geometry alone is fine
    with pytest.raises(brink.InputError, match="one row per vertex"):
        brink.write_mesh(tmp_path / "bad.vtp", mesh.vertices, mesh.triangles, normals=mesh.normals[:-1])


def test_cli_normals_attributes_and_series(cli, tmp_path):
    points, flags = sampled_ball(5.0)
    rng = np.random.default_rng(1)
    velocity = rng.uniform(-1, 1, (len(points), 3))
    for f in range(2):
        brink.write(tmp_path / f"frame_{f}.vtu", points + f, attributes={"velocity": velocity}, time=0.5 * f)
    out = tmp_path / "meshes"
    run = subprocess.run([cli, "reconstruct", str(tmp_path / "frame_0.vtu"), str(tmp_path / "frame_1.vtu"),
                          "--output-dir", str(out), "--output-format", "vtp", "--rho", str(RHO), "--normals",
                          "--interpolate-attributes", "velocity", "--threads", "2"],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert brink.read_collection(out / "frame.pvd") == [(0.0, str(out / "frame_0.vtp")),
                                                       (0.5, str(out / "frame_1.vtp"))]
    direct = brink.reconstruct_surface(points, RHO, vertex_normals=True,
                                       interpolate_attributes={"velocity": velocity}, threads=2)
    _, point_data, arrays = vtk_arrays(vtk.vtkXMLPolyDataReader(), out / "frame_0.vtp")
    np.testing.assert_array_equal(vtk_to_numpy(point_data.GetNormals()), direct.normals)
    np.testing.assert_array_equal(vtk_to_numpy(arrays["velocity"]), direct.attributes["velocity"])

    for ext, message in (("stl", "--interpolate-attributes: STL"), ("obj", "--interpolate-attributes: OBJ")):
        bad = subprocess.run([cli, "reconstruct", str(tmp_path / "frame_0.vtu"), "-o", str(tmp_path / f"s.{ext}"),
                              "--rho", str(RHO), "--interpolate-attributes", "velocity"],
                             capture_output=True, text=True)
        assert bad.returncode == 1 and message in bad.stderr, bad.stderr
    missing = subprocess.run([cli, "reconstruct", str(tmp_path / "frame_0.vtu"), "-o", str(tmp_path / "s.vtp"),
                              "--rho", str(RHO), "--interpolate-attributes", "pressure"],
                             capture_output=True, text=True)
    assert missing.returncode == 1 and "no particle attribute 'pressure'" in missing.stderr
    assert "velocity" in missing.stderr and not (tmp_path / "s.vtp").exists()


def test_smoothing_keeps_the_volume(surface):
    points, _, mesh = surface
    _, flags = sampled_ball()
    smoothed = brink.reconstruct_surface(points, RHO, is_boundary=flags, vertex_normals=True, smooth=10, threads=2)
    np.testing.assert_array_equal(smoothed.triangles, mesh.triangles)  # only the vertices move
    assert not np.array_equal(smoothed.vertices, mesh.vertices)
    before, after = brink.inspect_mesh(mesh)["volume"], brink.inspect_mesh(smoothed)["volume"]
    assert abs(after - before) < 1e-12 * before
    assert abs(smoothed.stats["smoothed_volume_change"]) < 1e-12
    assert smoothed.stats["taubin_volume_change"] != 0 and smoothed.stats["smoothing_largest_move"] > 0
    np.testing.assert_allclose(np.linalg.norm(smoothed.normals, axis=1), 1, atol=1e-12)
    with pytest.raises(brink.InputError, match="smooth must be in"):
        brink.reconstruct_surface(points, RHO, is_boundary=flags, smooth=-1)
