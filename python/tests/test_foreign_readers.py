"""Files brink.write makes are read by other tools the same: VTK's own legacy reader (ParaView's) and
Open3D's PLY reader."""
import numpy as np
import pytest

import brink


@pytest.fixture
def particles():
    rng = np.random.default_rng(21)
    n = 64
    return rng.random((n, 3)), {"id": np.arange(n, dtype=np.int16), "velocity": rng.random((n, 3)).astype(np.float32),
                                "pressure": rng.random(n)}, rng.random(n) < 0.5


def test_vtk_reads_points_and_every_array_in_its_type(particles, tmp_path):
    legacy = pytest.importorskip("vtkmodules.vtkIOLegacy")
    from vtkmodules.util.numpy_support import vtk_to_numpy
    points, attributes, flags = particles
    brink.write(tmp_path / "p.vtk", points, labels={"boundary": flags}, attributes=attributes)
    reader = legacy.vtkUnstructuredGridReader()
    reader.SetFileName(str(tmp_path / "p.vtk"))
    for read_all in (reader.ReadAllScalarsOn, reader.ReadAllVectorsOn, reader.ReadAllFieldsOn):
        read_all()
    reader.Update()
    data = reader.GetOutput()
    np.testing.assert_array_equal(vtk_to_numpy(data.GetPoints().GetData()), points)
    assert data.GetNumberOfCells() == len(points)  # one VERTEX cell each
    arrays = data.GetPointData()
    got = {arrays.GetArrayName(i): vtk_to_numpy(arrays.GetArray(i)) for i in range(arrays.GetNumberOfArrays())}
    assert sorted(got) == sorted([*attributes, "boundary"])
    for name, values in attributes.items():
        assert got[name].dtype == values.dtype, name
        np.testing.assert_array_equal(got[name], values)
    np.testing.assert_array_equal(got["boundary"], flags)


def test_open3d_reads_the_points(particles, tmp_path):
    o3d = pytest.importorskip("open3d")
    points, attributes, flags = particles
    brink.write(tmp_path / "p.ply", points, labels={"boundary": flags}, attributes=attributes)
    np.testing.assert_array_equal(np.asarray(o3d.io.read_point_cloud(str(tmp_path / "p.ply")).points), points)


# Every attribute type a PLY can hold, as brink writes it. meshio 1.x's binary PLY reader lacks 16-bit
# signed integers under any name (int16, short): that one type it cannot read.
PLY_TYPES = ["int8", "uint8", "uint16", "int32", "uint32", "float32", "float64"]


def test_meshio_reads_every_ply_attribute_in_its_type_and_sign(tmp_path):
    meshio = pytest.importorskip("meshio")
    n = 40
    points = np.random.default_rng(5).random((n, 3))
    # Values past the signed range of each unsigned type (215 as uint8) catch a reader that reads it signed.
    attributes = {t: (np.arange(n) * (np.iinfo(t).max // n if np.dtype(t).kind in "iu" else 0.37)
                      - (n if np.dtype(t).kind == "i" else 0)).astype(t) for t in PLY_TYPES}
    attributes["grey"] = np.full(n, 215, np.uint8)
    flags = np.arange(n) % 3 == 0
    brink.write(tmp_path / "p.ply", points, labels={"boundary": flags}, attributes=attributes)
    mesh = meshio.read(tmp_path / "p.ply")
    np.testing.assert_array_equal(mesh.points, points)
    for name, values in attributes.items():
        got = mesh.point_data[name]
        assert got.dtype == values.dtype, name
        np.testing.assert_array_equal(got, values, err_msg=name)
    np.testing.assert_array_equal(mesh.point_data["boundary"], flags.astype(np.uint8))
    # What the file says: the sized names, which VTK's and Open3D's PLY readers take too.
    header = (tmp_path / "p.ply").read_bytes().split(b"end_header")[0].decode()
    assert "property uint8 grey" in header and "property uint8 boundary" in header
