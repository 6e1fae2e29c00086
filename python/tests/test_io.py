"""read() and write(): numpy arrays in their own dtypes, round trips bit for bit, the CLI's files."""
import numpy as np
import pytest

import brink
from conftest import requires, run_cli


def test_read_gives_float64_points_of_the_file_dimension(frames):
    for name, (path, points, _) in frames.items():
        assert points.dtype == np.float64 and points.flags.c_contiguous
        assert points.shape[1] == (3 if name.endswith("3d") else 2)
        assert points.flags.writeable


def test_read_text_columns_match_numpy(frames):
    path, points, _ = frames["dam_break_2d"]
    np.testing.assert_array_equal(points, np.loadtxt(path))


def test_forced_dimension_keeps_z_as_an_attribute(frames):
    path, points, _ = frames["bunny_3d"]
    with pytest.raises(brink.InputError, match="would drop z"):
        brink.read(path, dim=2)  # the bunny's z varies: dropping it must be asked for
    flat, attributes = brink.read(path, dim=2, drop_z=True)
    np.testing.assert_array_equal(flat, points[:, :2])
    np.testing.assert_array_equal(attributes["z"], points[:, 2])


@pytest.fixture
def particles():
    rng = np.random.default_rng(3)
    n = 257
    points = rng.random((n, 3))
    attributes = {
        "id": np.arange(n, dtype=np.int16) - 100,
        "velocity": rng.random((n, 3)).astype(np.float32),
        "tag": (np.arange(n, dtype=np.uint32) * 7919),
        "pressure": rng.random(n),
        "big_endian": np.arange(n, dtype=">i4"),
    }
    return points, attributes


@pytest.mark.parametrize("suffix", [".ply", ".vtk"])
def test_attributes_round_trip_in_their_types(particles, tmp_path, suffix):
    points, attributes = particles
    flags = np.random.default_rng(4).random(len(points)) < 0.5
    path = tmp_path / ("p" + suffix)
    brink.write(path, points, labels={"boundary": flags}, attributes=attributes)
    back, read_attributes = brink.read(path)
    np.testing.assert_array_equal(back, points)
    assert list(read_attributes) == [*attributes, "boundary"]
    for name, values in attributes.items():
        got = read_attributes[name]
        assert got.dtype == values.dtype.newbyteorder("=") and got.shape == values.shape, name
        np.testing.assert_array_equal(got, values)
    assert read_attributes["boundary"].dtype == np.uint8
    np.testing.assert_array_equal(read_attributes["boundary"], flags)


def test_reading_back_a_file_brink_wrote_keeps_everything(frames, tmp_path):
    path, points, rho = frames["bunny_3d"]
    flags = brink.detect(points, rho)
    brink.write(tmp_path / "a.ply", points, labels={"boundary": flags})
    points_a, attributes_a = brink.read(tmp_path / "a.ply")
    brink.write(tmp_path / "b.vtk", points_a, attributes=attributes_a)
    points_b, attributes_b = brink.read(tmp_path / "b.vtk")
    np.testing.assert_array_equal(points_b, points)
    np.testing.assert_array_equal(attributes_b["boundary"], flags)


def test_text_output_is_the_clis_file_byte_for_byte(frames, cli, tmp_path):
    path, points, rho = frames["vortex_2d"]
    assert run_cli(cli, "detect", path, "-o", tmp_path / "cli.txt", "--rho", repr(rho), "-q")[0] == 0
    brink.write(tmp_path / "py.txt", points, labels={"boundary": brink.detect(points, rho)})
    assert (tmp_path / "py.txt").read_bytes() == (tmp_path / "cli.txt").read_bytes()


def test_keep_writes_only_the_flagged_particles(particles, tmp_path):
    points, attributes = particles
    keep = np.arange(len(points)) % 3 == 0
    brink.write(tmp_path / "k.ply", points, attributes=attributes, keep=keep)
    back, read_attributes = brink.read(tmp_path / "k.ply")
    np.testing.assert_array_equal(back, points[keep])
    np.testing.assert_array_equal(read_attributes["velocity"], attributes["velocity"][keep])


def test_xyz_round_trips_points_exactly(tmp_path):
    points = np.random.default_rng(9).random((100, 2)) * 1e-7
    brink.write(tmp_path / "p.xyz", points, labels={"boundary": np.ones(100, bool)})
    # 2-D positions are written "x y 0 label", so x y z readers never take the label for z; read
    # back as 2-D, the 0 column and the label are attributes (text columns have no names).
    back, attributes = brink.read(tmp_path / "p.xyz", dim=2)
    np.testing.assert_array_equal(back, points)
    np.testing.assert_array_equal(attributes["column_3"], 0)
    np.testing.assert_array_equal(attributes["column_4"], 1)


def test_write_errors(particles, tmp_path):
    points, _ = particles
    n = len(points)
    with pytest.raises(ValueError, match="unknown type 'float16'"):  # the library's check
        brink.write(tmp_path / "a.ply", points, attributes={"h": np.zeros(n, np.float16)})
    with pytest.raises(ValueError, match="attribute 'h' must be an"):
        brink.write(tmp_path / "a.ply", points, attributes={"h": np.zeros(n - 1)})
    with pytest.raises(ValueError, match="label 'b'"):
        brink.write(tmp_path / "a.ply", points, labels={"b": np.full(n, 300)})
    with pytest.raises(ValueError, match="does not exist"):
        brink.write(tmp_path / "missing" / "a.ply", points)
    with pytest.raises(ValueError):
        brink.write(tmp_path / "a.txt", points)  # text holds labels only: it needs one
    assert sorted(p.name for p in tmp_path.iterdir()) == []  # no partial or temporary file left


@requires("hdf5")
def test_pysph_hdf5_array_is_read_by_name(tmp_path):
    h5py = pytest.importorskip("h5py")
    n = 50
    rng = np.random.default_rng(8)
    columns = {"x": rng.random(n), "y": rng.random(n), "z": np.zeros(n), "h": np.full(n, 0.039),
               "tag": np.arange(n, dtype=np.int32)}
    with h5py.File(tmp_path / "frame.hdf5", "w") as f:
        for array, offset in [("fluid", 0.0), ("boundary", 10.0)]:
            for name, values in columns.items():
                f[f"particles/{array}/arrays/{name}"] = values + (offset if name == "x" else 0)
    points, attributes = brink.read(tmp_path / "frame.hdf5")  # "fluid" by default; z all 0: 2D
    np.testing.assert_array_equal(points, np.column_stack((columns["x"], columns["y"])))
    np.testing.assert_array_equal(attributes["h"], columns["h"])
    assert attributes["tag"].dtype == np.int32
    walls, _ = brink.read(tmp_path / "frame.hdf5", array="boundary")
    np.testing.assert_array_equal(walls[:, 0], columns["x"] + 10)
    with pytest.raises(ValueError, match="solid"):
        brink.read(tmp_path / "frame.hdf5", array="solid")


def test_frames_lists_every_numbered_file_in_number_order(tmp_path):
    for name in ("fluid_0.hdf5", "fluid_100.hdf5", "fluid_0200.hdf5", "fluid_x.hdf5", "other_5.hdf5"):
        (tmp_path / name).write_bytes(b"")
    pattern = tmp_path / "fluid_{}.hdf5"
    assert brink.frames(pattern) == [(0, str(tmp_path / "fluid_0.hdf5")), (100, str(tmp_path / "fluid_100.hdf5")),
                                     (200, str(tmp_path / "fluid_0200.hdf5"))]
    assert [n for n, _ in brink.frames(pattern, first=1)] == [100, 200]
    assert [n for n, _ in brink.frames(pattern, last=100)] == [0, 100]
    assert [n for n, _ in brink.frames(tmp_path / "fluid_{:04}.hdf5")] == [200]
    with pytest.raises(brink.InputError, match="no file in .* matches fluid_{}.hdf5 with a frame number in 300.."):
        brink.frames(pattern, first=300)
    with pytest.raises(brink.InputError, match="no frame placeholder"):
        brink.frames(tmp_path / "fluid.hdf5")
