"""VTK XML (.vtu .vtp), .pvd collections and legacy VTK against the tools users have: files written by
VTK's own writers (every data mode, compressor, byte order and header type) and by meshio are read by
brink array by array; brink's outputs are read back by VTK's readers and meshio."""
import pickle
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import brink
from conftest import run_cli

vtk = pytest.importorskip("vtkmodules.vtkIOXML")
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkUnstructuredGrid  # noqa: E402

N = 257  # not a multiple of anything a block size is
VTK_TYPES = {"int8": "Int8", "uint8": "UInt8", "int16": "Int16", "uint16": "UInt16", "int32": "Int32",
             "uint32": "UInt32", "int64": "Int64", "uint64": "UInt64", "float32": "Float32", "float64": "Float64"}
TYPES = ["int8", "uint8", "int16", "uint16", "int32", "uint32", "int64", "uint64", "float32", "float64"]


@pytest.fixture(scope="module")
def particles():
    rng = np.random.default_rng(7)
    points = rng.normal(size=(N, 3))
    arrays = {}
    for t in TYPES:
        info = np.iinfo(t) if t.startswith(("int", "uint")) else None
        values = (rng.integers(info.min, info.max, size=N, dtype=t, endpoint=True) if info
                  else rng.normal(size=N).astype(t))
        arrays[f"a_{t}"] = values
    arrays["velocity"] = rng.normal(size=(N, 3)).astype(np.float32)
    arrays["stress"] = rng.normal(size=(N, 6))
    return points, arrays


def vtk_dataset(kind, points, arrays, time=None):
    data = vtkUnstructuredGrid() if kind == "vtu" else vtkPolyData()
    p = vtkPoints()
    p.SetData(numpy_to_vtk(points, deep=True))
    data.SetPoints(p)
    for name, values in arrays.items():
        array = numpy_to_vtk(values, deep=True)
        array.SetName(name)
        data.GetPointData().AddArray(array)
    if time is not None:
        t = vtkDoubleArray()
        t.SetName("TimeValue")
        t.InsertNextValue(time)
        data.GetFieldData().AddArray(t)
    return data


# (data mode, zlib, big endian, UInt64 headers, base64 appended)
MODES = {
    "ascii": ("ascii", False, False, False, False),
    "binary": ("binary", False, False, False, False),
    "binary_zlib": ("binary", True, False, False, False),
    "binary_zlib_big_u64": ("binary", True, True, True, False),
    "appended_raw": ("appended", False, False, False, False),
    "appended_raw_zlib": ("appended", True, False, False, False),
    "appended_raw_big": ("appended", False, True, False, False),
    "appended_raw_zlib_big_u64": ("appended", True, True, True, False),
    "appended_base64": ("appended", False, False, False, True),
    "appended_base64_zlib_u64": ("appended", True, False, True, True),
    "binary_big_u64": ("binary", False, True, True, False),
}


def write_with_vtk(path, kind, mode, points, arrays, time=None):
    data_mode, zlib, big, u64, base64 = MODES[mode]
    writer = vtk.vtkXMLUnstructuredGridWriter() if kind == "vtu" else vtk.vtkXMLPolyDataWriter()
    writer.SetInputData(vtk_dataset(kind, points, arrays, time))
    writer.SetFileName(str(path))
    {"ascii": writer.SetDataModeToAscii, "binary": writer.SetDataModeToBinary,
     "appended": writer.SetDataModeToAppended}[data_mode]()
    writer.SetEncodeAppendedData(base64)
    if zlib:
        writer.SetCompressorTypeToZLib()
        writer.SetBlockSize(1024)  # several blocks per array, the last one partial
    else:
        writer.SetCompressorTypeToNone()
    if big:
        writer.SetByteOrderToBigEndian()
    if u64:
        writer.SetHeaderTypeToUInt64()
    assert writer.Write() == 1


def assert_same(got_points, got, points, arrays):
    np.testing.assert_array_equal(got_points, points)
    assert list(got) == list(arrays)
    for name, values in arrays.items():
        assert got[name].dtype == values.dtype, name
        np.testing.assert_array_equal(got[name], values, err_msg=name)


@pytest.mark.parametrize("kind", ["vtu", "vtp"])
@pytest.mark.parametrize("mode", list(MODES))
def test_brink_reads_what_vtk_writes(tmp_path, particles, kind, mode):
    points, arrays = particles
    path = tmp_path / f"p.{kind}"
    write_with_vtk(path, kind, mode, points, arrays)
    got_points, got = brink.read(path)
    assert_same(got_points, got, points, arrays)


def test_brink_reads_a_pvtu_as_its_pieces_joined(tmp_path, particles):
    """Three pieces written by VTK under an index that VTK's own parallel reader opens: brink.read gives
    what that reader gives, every array in its type."""
    points, arrays = particles
    cuts = [0, 100, 101, N]  # one piece of a single particle
    root = ET.Element("VTKFile", type="PUnstructuredGrid", version="1.0", byte_order="LittleEndian")
    grid = ET.SubElement(root, "PUnstructuredGrid", GhostLevel="0")
    ET.SubElement(ET.SubElement(grid, "PPoints"), "PDataArray", type="Float64", NumberOfComponents="3")
    point_data = ET.SubElement(grid, "PPointData")
    for name, values in arrays.items():
        ET.SubElement(point_data, "PDataArray", Name=name, type=VTK_TYPES[values.dtype.name],
                      NumberOfComponents=str(values.shape[1] if values.ndim > 1 else 1))
    for k, (a, b) in enumerate(zip(cuts, cuts[1:])):
        write_with_vtk(tmp_path / f"piece_{k}.vtu", "vtu", "appended_raw", points[a:b],
                       {name: values[a:b] for name, values in arrays.items()})
        ET.SubElement(grid, "Piece", Source=f"piece_{k}.vtu")
    ET.ElementTree(root).write(tmp_path / "all.pvtu")
    reader = vtk.vtkXMLPUnstructuredGridReader()
    reader.SetFileName(str(tmp_path / "all.pvtu"))
    reader.Update()
    grid = reader.GetOutput()
    expected = {name: vtk_to_numpy(grid.GetPointData().GetArray(name)) for name in arrays}
    got_points, got = brink.read(tmp_path / "all.pvtu")
    assert_same(got_points, got, vtk_to_numpy(grid.GetPoints().GetData()), expected)
    assert_same(got_points, got, points, arrays)


def test_brink_reads_what_meshio_writes(tmp_path, particles):
    meshio = pytest.importorskip("meshio")
    points, arrays = particles
    cells = [("vertex", np.arange(N).reshape(-1, 1))]
    for name, options in [("binary_zlib.vtu", {}), ("ascii.vtu", {"binary": False}),
                          ("binary_plain.vtu", {"compression": None}),
                          ("legacy51.vtk", {}), ("legacy42.vtk", {"file_format": "vtk42"}),
                          ("legacy_ascii.vtk", {"binary": False})]:
        path = tmp_path / name
        kept = arrays
        meshio.write(path, meshio.Mesh(points, cells, point_data=kept), **options)
        got_points, got = brink.read(path)
        # meshio's ascii writers print floats with 11 to 16 digits: equal to that precision only.
        same = (lambda a, b, **k: np.testing.assert_allclose(a, b, rtol=1e-6, **k)) if "ascii" in name \
            else np.testing.assert_array_equal
        same(got_points, points)
        for key, values in kept.items():
            assert key in got, (name, key)
            same(got[key].reshape(values.shape), values, err_msg=f"{name} {key}")


def read_with_vtk(path):
    from vtkmodules import vtkIOLegacy
    suffix = path.suffix
    reader = {".vtu": vtk.vtkXMLUnstructuredGridReader, ".vtp": vtk.vtkXMLPolyDataReader,
              ".vtk": vtkIOLegacy.vtkUnstructuredGridReader}[suffix]()
    reader.SetFileName(str(path))
    if suffix == ".vtk":
        for read_all in (reader.ReadAllScalarsOn, reader.ReadAllVectorsOn, reader.ReadAllFieldsOn):
            read_all()
    reader.Update()
    data = reader.GetOutput()
    pd = data.GetPointData()
    arrays = {pd.GetArrayName(i): vtk_to_numpy(pd.GetArray(i)) for i in range(pd.GetNumberOfArrays())}
    time = data.GetFieldData().GetArray("TimeValue")
    return data, arrays, (None if time is None else time.GetValue(0))


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("name,compress", [("out.vtu", False), ("out.vtu", True), ("out.vtp", False),
                                           ("out.vtp", True), ("out.vtk", False)])
def test_vtk_and_meshio_read_what_brink_writes(tmp_path, particles, dim, name, compress):
    points, arrays = particles
    points = points[:, :dim]
    flags = (np.arange(N) % 3 == 0)
    path = tmp_path / name
    brink.write(path, points, labels={"boundary": flags}, attributes=arrays, compress=compress, time=0.125)
    expected = dict(arrays, boundary=flags.astype(np.uint8))
    as3d = np.column_stack([points, np.zeros(N)]) if dim == 2 else points

    data, got, time = read_with_vtk(path)
    np.testing.assert_array_equal(vtk_to_numpy(data.GetPoints().GetData()), as3d)
    assert data.GetNumberOfCells() == N  # one vertex per point: ParaView draws them
    assert all(data.GetCellType(i) == 1 for i in range(0, N, 37))  # VTK_VERTEX
    assert time == 0.125
    assert sorted(got) == sorted(expected)
    for key, values in expected.items():
        if path.suffix == ".vtk" and values.dtype.itemsize == 8 and values.dtype.kind in "iu":
            # legacy "long"/"unsigned_long": VTK's own 64-bit types on LP64
            assert got[key].dtype.itemsize == 8 and got[key].dtype.kind == values.dtype.kind, key
        else:
            assert got[key].dtype == values.dtype, (name, key)
        np.testing.assert_array_equal(got[key], values, err_msg=key)

    if path.suffix in (".vtu", ".vtk"):
        meshio = pytest.importorskip("meshio")
        mesh = meshio.read(path)
        np.testing.assert_array_equal(mesh.points, as3d)
        assert mesh.cells[0].type == "vertex" and len(mesh.cells[0].data) == N
        for key, values in expected.items():
            np.testing.assert_array_equal(mesh.point_data[key].reshape(values.shape), values, err_msg=key)

    back_points, back = brink.read(path, dim=dim)
    np.testing.assert_array_equal(back_points, points)
    for key, values in expected.items():
        np.testing.assert_array_equal(back[key], values)


def test_collection_round_trip(tmp_path):
    for i in range(3):
        brink.write(tmp_path / f"f{i}.vtu", np.eye(3) * i, time=0.5 * i)
    brink.write_collection(tmp_path / "run.pvd", [(0.5 * i, tmp_path / f"f{i}.vtu") for i in range(3)])
    entries = [(t, f) for t, f in brink.read_collection(tmp_path / "run.pvd")]
    assert [t for t, _ in entries] == [0.0, 0.5, 1.0]
    assert [f for _, f in entries] == [str(tmp_path / f"f{i}.vtu") for i in range(3)]
    # Written relative to the collection's folder, as ParaView expects.
    sets = ET.parse(tmp_path / "run.pvd").getroot().findall("./Collection/DataSet")
    assert [d.get("file") for d in sets] == ["f0.vtu", "f1.vtu", "f2.vtu"]


def pysph_frame(path, points, t):
    if not brink.features()["hdf5"]:
        pytest.skip("this brink was built without hdf5 (BRINK_WITH_HDF5=OFF)")
    h5py = pytest.importorskip("h5py")
    with h5py.File(path, "w") as f:
        f.create_group("solver_data").attrs["t"] = t
        arrays = f.create_group("particles/fluid/arrays")
        for axis, column in zip("xyz", points.T):
            arrays[axis] = column


def test_read_gives_the_frames_time(tmp_path, particles):
    points, arrays = particles
    # VTK's own writer puts the time in FieldData TimeValue; a file without one has no time.
    write_with_vtk(tmp_path / "timed.vtu", "vtu", "appended_raw", points, arrays, time=0.1)
    write_with_vtk(tmp_path / "untimed.vtp", "vtp", "binary", points, arrays)
    frame = brink.read(tmp_path / "timed.vtu")
    assert frame.time == 0.1
    got_points, got = frame  # still the (points, attributes) pair
    assert_same(got_points, got, points, arrays)
    assert frame.points is got_points and frame.attributes is got
    assert brink.read(tmp_path / "untimed.vtp").time is None
    # A PySPH frame: the attribute t of /solver_data; none without that group.
    pysph_frame(tmp_path / "dam.hdf5", points, 0.375)
    assert brink.read(tmp_path / "dam.hdf5").time == 0.375
    import h5py
    with h5py.File(tmp_path / "bare.hdf5", "w") as f:
        for axis, column in zip("xyz", points.T):
            f[f"particles/fluid/arrays/{axis}"] = column
    assert brink.read(tmp_path / "bare.hdf5").time is None
    # brink's own writers store it again (TimeValue in .vtk, .vtu, .vtp); the time survives a pickle.
    for ext in ["vtk", "vtu", "vtp"]:
        brink.write(tmp_path / f"again.{ext}", points, time=-2.5e-7)
        assert brink.read(tmp_path / f"again.{ext}").time == -2.5e-7, ext
    assert pickle.loads(pickle.dumps(frame)).time == 0.1


def pvd_entries(path):
    root = ET.parse(path).getroot()
    assert root.get("type") == "Collection"
    return [(float(d.get("timestep")), path.parent / d.get("file")) for d in root.findall("./Collection/DataSet")]


def test_output_dir_writes_a_pvd_with_the_frames_times(cli, tmp_path):
    rng = np.random.default_rng(3)
    times = [0.0, 0.0125, 0.05]
    frames = []
    for i, t in enumerate(times):
        frames.append(tmp_path / f"dam_{i:04d}.hdf5")
        pysph_frame(frames[-1], rng.random((400, 3)), t)
    code, out, err = run_cli(cli, "detect", *frames, "--output-dir", tmp_path / "out", "--output-format", "vtu",
                             "--rho", "0.1", "-q")
    assert code == 0, err
    entries = pvd_entries(tmp_path / "out" / "dam.pvd")
    assert [t for t, _ in entries] == times
    for (t, file), frame in zip(entries, frames):
        assert file.name == frame.stem + ".vtu"
        data, arrays, time = read_with_vtk(file)
        assert time == t and data.GetNumberOfPoints() == 400 and "boundary" in arrays

    # The collection as input: the same frames, the same times, flags equal to the first run's.
    code, _, err = run_cli(cli, "detect", tmp_path / "out" / "dam.pvd", "--output-dir", tmp_path / "again",
                           "--rho", "0.1", "-q")
    assert code == 0, err
    again = pvd_entries(tmp_path / "again" / "dam.pvd")
    assert [t for t, _ in again] == times
    for (_, a), (_, b) in zip(entries, again):
        np.testing.assert_array_equal(brink.read(a)[1]["boundary"], brink.read(b)[1]["boundary"])

    # --times wins; without any time the frame index, with a note.
    code, _, err = run_cli(cli, "detect", *frames, "--output-dir", tmp_path / "given", "--output-format", "vtp",
                           "--rho", "0.1", "-q", "--times", "1,2,3")
    assert code == 0, err
    assert [t for t, _ in pvd_entries(tmp_path / "given" / "dam.pvd")] == [1.0, 2.0, 3.0]
    plain = []
    for i in range(2):
        plain.append(tmp_path / f"plain_{i}.xyz")
        np.savetxt(plain[-1], rng.random((300, 3)))
    code, _, err = run_cli(cli, "detect", *plain, "--output-dir", tmp_path / "plain", "--output-format", "vtu",
                           "--rho", "0.1", "-q")
    assert code == 0 and "numbers the frames 0 to 1" in err, err
    assert [t for t, _ in pvd_entries(tmp_path / "plain" / "plain.pvd")] == [0.0, 1.0]
    code, _, err = run_cli(cli, "detect", *plain, "--output-dir", tmp_path / "bad", "--rho", "0.1", "--times", "1")
    assert code == 1 and "1 times for 2 frames" in err


def hostile(tmp_path, particles):
    """name -> bytes of broken .vtu files made from a good one of each encoding."""
    points, arrays = particles
    write_with_vtk(tmp_path / "raw.vtu", "vtu", "appended_raw", points, arrays)
    write_with_vtk(tmp_path / "zlib.vtu", "vtu", "appended_raw_zlib", points, arrays)
    write_with_vtk(tmp_path / "b64.vtu", "vtu", "binary", points, arrays)
    raw, zlib, b64 = ((tmp_path / n).read_bytes() for n in ("raw.vtu", "zlib.vtu", "b64.vtu"))
    start = zlib.index(b"_", zlib.index(b"<AppendedData")) + 1
    blocks = start + 8 * 4  # past the first array's header of 1 block (UInt32: 4 words)
    bad_zlib = zlib[:blocks + 2] + bytes(b ^ 0x5A for b in zlib[blocks + 2:blocks + 40]) + zlib[blocks + 40:]
    return {
        "truncated_raw": (raw[:len(raw) // 2], "truncated"),
        "truncated_xml": (raw[:200], "XML error"),
        "malformed_xml": (b64.replace(b"</PointData>", b"</PointDta>", 1), "XML error"),
        "bad_base64": (b64[:b64.index(b'Name="a_int8"')] + b64[b64.index(b'Name="a_int8"'):].replace(b"A", b"*", 1),
                       "bad base64 character '*'"),
        "bad_zlib": (bad_zlib, "zlib block"),
        "size_mismatch": (raw.replace(b'NumberOfPoints="257"', b'NumberOfPoints="258"', 1), "header says"),
        "doctype": (b'<?xml version="1.0"?><!DOCTYPE x [<!ENTITY a "b">]>' + raw[raw.index(b"<VTKFile"):],
                    "DOCTYPE"),
    }


def test_broken_files_exit_1_naming_file_and_place(cli, tmp_path, particles):
    for name, (content, message) in hostile(tmp_path, particles).items():
        path = tmp_path / f"{name}.vtu"
        path.write_bytes(content)
        out = tmp_path / f"{name}_out.vtu"
        code, _, err = run_cli(cli, "detect", path, "-o", out, "--rho", "0.1")
        assert code == 1, (name, err)
        assert str(path) in err and message in err, (name, err)
        assert "line" in err or "byte" in err, (name, err)
        assert not out.exists(), name
        with pytest.raises(brink.InputError):
            brink.read(path)


def test_a_2d_vtu_reads_back_as_2d_and_gives_curves(cli, tmp_path, frames):
    """brink marks its 2D .vtu/.vtp (FieldData brink_dimension = 2), as its 2D .ply's header comment:
    read back without --dim they are 2D, so reconstruct draws curves; an unmarked file stays 3D."""
    source, points, rho = frames["dam_break_2d"]
    for ext in ("vtu", "vtp"):
        code, _, err = run_cli(cli, "detect", source, "-o", tmp_path / f"d.{ext}", "--rho", repr(rho), "-q")
        assert code == 0, err
        back, attributes = brink.read(tmp_path / f"d.{ext}")
        np.testing.assert_array_equal(back, points)
        np.testing.assert_array_equal(attributes["boundary"], brink.detect(points, rho).astype(np.uint8))
        code, out, err = run_cli(cli, "reconstruct", tmp_path / f"d.{ext}", "-o", tmp_path / f"c_{ext}.svg",
                                 "--rho", repr(rho))
        assert code == 0 and "curve" in out, err
    # VTK sees the mark as field data and the points at z = 0; without it the same points are 3D.
    data, _, _ = read_with_vtk(tmp_path / "d.vtu")
    assert data.GetFieldData().GetArray("brink_dimension").GetValue(0) == 2
    brink.write(tmp_path / "solid.vtu", np.column_stack([points, np.zeros(len(points))]))
    assert brink.read(tmp_path / "solid.vtu").points.shape == (len(points), 3)
