"""The formats SPH tools exchange, through the module: PySPH's own .npz dumps, numpy's raw float32
triples, BGEO checked by a reader of the published layout written here, and 2-D PLY/.xyz outputs
read by meshio, VTK and Open3D."""
import gzip
import struct

import numpy as np
import pytest

import brink

from conftest import requires


def read_bgeo_by_the_layout(data):
    """partio's classic BGEO, big-endian: header, point attribute definitions, x y z w + values per
    point, no primitives or detail attributes (as brink writes), end marker 00 ff."""
    assert data[:5] == b"BgeoV"
    version, points, prims, point_groups, prim_groups, point_attributes, vertex, prim_attributes, detail = \
        struct.unpack(">9i", data[5:41])
    assert (version, prims, point_groups, prim_groups, vertex, prim_attributes, detail) == (5, 0, 0, 0, 0, 0, 0)
    at, definitions = 41, []
    for _ in range(point_attributes):
        (length,) = struct.unpack(">H", data[at:at + 2])
        name = data[at + 2:at + 2 + length].decode()
        size, kind = struct.unpack(">Hi", data[at + 2 + length:at + 8 + length])
        at += 8 + length + 4 * size  # the defaults
        definitions.append((name, size, kind))
    width = 4 + sum(size for _, size, _ in definitions)
    records = np.frombuffer(data, dtype=">u4", count=points * width, offset=at).reshape(points, width)
    assert data[at + 4 * points * width:] == b"\x00\xff"
    positions = records[:, :4].copy().view(">f4")
    values, column = {}, 4
    for name, size, kind in definitions:
        raw = records[:, column:column + size].copy()
        values[name] = (kind, raw.view(">i4") if kind == 1 else raw.view(">f4"))
        column += size
    return positions, values


@requires("npz")
def test_pysph_dumps_read_as_pysph_loads_them(tmp_path):
    pytest.importorskip("pysph")
    from pysph.base.utils import get_particle_array
    from pysph.solver.utils import dump, load
    rng = np.random.default_rng(3)
    n = 200
    fluid = get_particle_array(name="fluid", x=rng.random(n), y=rng.random(n), z=rng.random(n),
                               rho=1000 + rng.random(n), h=np.full(n, 0.02))
    fluid.add_property("gradv", stride=9)
    fluid.gradv[:] = rng.random(9 * n)
    fluid.add_output_arrays(["gradv"])
    wall = get_particle_array(name="wall", x=rng.random(10), y=rng.random(10))
    for compress in (False, True):
        path = tmp_path / f"dump_{int(compress)}.npz"
        dump(str(path), [fluid, wall], dict(t=0.375, dt=1e-5, count=3), compress=compress)
        loaded = load(str(path))
        assert loaded["solver_data"]["t"] == 0.375
        expected = loaded["arrays"]["fluid"]
        points, attributes = brink.read(path)
        np.testing.assert_array_equal(points, np.column_stack([expected.x, expected.y, expected.z]))
        for name in expected.output_property_arrays:
            if name in "xyz":
                continue
            values = expected.get(name)
            stride = expected.stride.get(name, 1)
            np.testing.assert_array_equal(attributes[name], values.reshape(n, stride) if stride > 1 else values)
            assert attributes[name].dtype == values.dtype, name
        points, _ = brink.read(path, array="wall")  # z = 0 throughout: 2-D
        np.testing.assert_array_equal(points, np.column_stack([wall.x, wall.y]))
        with pytest.raises(brink.InputError, match="no such particle array"):
            brink.read(path, array="solid")


def test_numpy_tofile_float32_triples(tmp_path):
    points = np.random.default_rng(4).random((1000, 3)).astype("<f4")
    points.tofile(tmp_path / "p.raw3f")
    back, attributes = brink.read(tmp_path / "p.raw3f")
    np.testing.assert_array_equal(back, points.astype(np.float64))
    assert attributes == {}
    points.tofile(tmp_path / "splashsurf.xyz")  # splashsurf's name for it: text unless told otherwise
    back, _ = brink.read(tmp_path / "splashsurf.xyz", format="raw3f")
    np.testing.assert_array_equal(back, points.astype(np.float64))
    (tmp_path / "odd.raw3f").write_bytes(points.tobytes()[:-2])
    with pytest.raises(brink.InputError, match="odd.raw3f: byte 11988: 11998 bytes are not a whole number"):
        brink.read(tmp_path / "odd.raw3f")


@pytest.mark.parametrize("name", ["p.bgeo", "p.bgeo.gz"])
def test_bgeo_output_follows_the_published_layout(tmp_path, name):
    rng = np.random.default_rng(5)
    n = 50
    points = rng.random((n, 2)) * 10
    flags = rng.random(n) < 0.3
    attributes = {"velocity": rng.random((n, 3)).astype(np.float32), "id": np.arange(n, dtype=np.int64),
                  "rho": rng.random(n)}
    brink.write(tmp_path / name, points, labels={"boundary": flags}, attributes=attributes)
    data = (tmp_path / name).read_bytes()
    if name.endswith(".gz"):
        assert data[:2] == b"\x1f\x8b"
        data = gzip.decompress(data)
    positions, values = read_bgeo_by_the_layout(data)
    np.testing.assert_array_equal(positions[:, :2], points.astype(np.float32))
    np.testing.assert_array_equal(positions[:, 2:], [[0, 1]] * n)  # 2-D: z = 0, w = 1
    assert [(k, v[0]) for k, v in values.items()] == [("velocity", 0), ("id", 1), ("rho", 0), ("boundary", 1)]
    np.testing.assert_array_equal(values["velocity"][1], attributes["velocity"])
    np.testing.assert_array_equal(values["id"][1][:, 0], attributes["id"])
    np.testing.assert_array_equal(values["rho"][1][:, 0], attributes["rho"].astype(np.float32))
    np.testing.assert_array_equal(values["boundary"][1][:, 0], flags)
    back, read_attributes = brink.read(tmp_path / name)
    np.testing.assert_array_equal(back, points.astype(np.float32))
    np.testing.assert_array_equal(read_attributes["boundary"], flags)


def test_2d_ply_opens_in_meshio_vtk_and_open3d(tmp_path):
    points = np.random.default_rng(6).random((40, 2))
    flags = np.arange(40) % 3 == 0
    brink.write(tmp_path / "flat.ply", points, labels={"boundary": flags}, label_colours=True)
    expected = np.column_stack([points, np.zeros(40)])
    meshio = pytest.importorskip("meshio")
    mesh = meshio.read(tmp_path / "flat.ply")
    np.testing.assert_array_equal(mesh.points, expected)
    np.testing.assert_array_equal(mesh.point_data["boundary"], flags)
    ply = pytest.importorskip("vtkmodules.vtkIOPLY")
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = ply.vtkPLYReader()
    reader.SetFileName(str(tmp_path / "flat.ply"))
    reader.Update()
    output = reader.GetOutput()
    np.testing.assert_array_equal(vtk_to_numpy(output.GetPoints().GetData()), expected.astype(np.float32))
    # The label survives VTK's PLY reader (and so ParaView) only as the colours.
    colours = vtk_to_numpy(output.GetPointData().GetArray("RGB"))
    np.testing.assert_array_equal(colours[:, 0] == 215, flags)
    o3d = pytest.importorskip("open3d")
    cloud = o3d.io.read_point_cloud(str(tmp_path / "flat.ply"))
    np.testing.assert_array_equal(np.asarray(cloud.points), expected)
    np.testing.assert_array_equal(np.asarray(cloud.colors)[:, 0] == 215 / 255, flags)
    back, attributes = brink.read(tmp_path / "flat.ply")  # brink's own 2-D file: 2-D again
    np.testing.assert_array_equal(back, points)


def test_2d_xyz_opens_in_open3d_with_z_zero(tmp_path):
    o3d = pytest.importorskip("open3d")
    points = np.random.default_rng(7).random((30, 2))
    brink.write(tmp_path / "flat.xyz", points, labels={"boundary": np.ones(30, bool)})
    cloud = o3d.io.read_point_cloud(str(tmp_path / "flat.xyz"))
    np.testing.assert_array_equal(np.asarray(cloud.points), np.column_stack([points, np.zeros(30)]))
