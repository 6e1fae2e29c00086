"""rho="auto" and brink.read(...).rho against the CLI's --rho auto: the same value (the file's smoothing
length h, 2 x a particle radius, else the estimate from the sampling), the same words for where it came
from, the same flags, meshes and curves."""
import re

import numpy as np
import pytest

import brink
from conftest import DATA, run_cli, requires

AUTO_LINE = re.compile(r"^brink: (.+): --rho auto: rho = (\S+), (.+)$", re.M)


def cli_auto(cli, tmp_path, path, *options):
    """--rho auto's printed (rho, source) for `path` and the CLI's flags there."""
    out = tmp_path / "auto.txt"
    code, _, err = run_cli(cli, "detect", path, "-o", out, "--rho", "auto", "-q", *options)
    assert code == 0, err
    (name, rho, source), = AUTO_LINE.findall(err)
    assert name == str(path)
    return rho, source, np.loadtxt(out, dtype=np.uint8) == 1


def cli_compare_rho(cli, path):
    """The rho `brink compare --rho auto` runs at, printed in full (shortest round trip)."""
    code, out, err = run_cli(cli, "compare", path, "--rho", "auto", "--methods", "hpr")
    assert code == 0, err
    return float(re.search(r" particles, rho (\S+), against", out).group(1))


@pytest.mark.parametrize("name", ["dam_break_2d", "vortex_2d", "bunny_3d"])
def test_auto_is_the_clis_estimate_from_the_sampling(cli, frames, tmp_path, name):
    path, points, _ = frames[name]
    printed, source, flags = cli_auto(cli, tmp_path, path)
    frame = brink.read(path)  # no smoothing length in these files
    assert frame.rho == brink.estimate_rho(points) == cli_compare_rho(cli, path)
    assert f"{frame.rho:.6g}" == printed and frame.rho_source == source
    np.testing.assert_array_equal(brink.detect(points, "auto"), flags)
    np.testing.assert_array_equal(brink.find_boundary(points, "auto").is_boundary, flags)
    np.testing.assert_array_equal(brink.detect(frame.points, frame.rho), flags)


def test_exact_boundary_auto_is_the_clis(cli, frames, tmp_path):
    path, points, _ = frames["dam_break_2d"]
    _, _, flags = cli_auto(cli, tmp_path, path, "--method", "exact")
    np.testing.assert_array_equal(brink.exact_boundary(points, "auto"), flags)


def pysph_hdf5(path, points, h):
    h5py = pytest.importorskip("h5py")
    with h5py.File(path, "w") as f:
        for axis, values in zip("xyz", points.T):
            f[f"particles/fluid/arrays/{axis}"] = values
        f["particles/fluid/arrays/h"] = h


def savez(path, points, h):
    np.savez(path, **dict(zip("xyz", points.T)), h=h)


def ply_with_radius(path, points, radius):
    brink.write(path, points, attributes={"radius": radius})


# A file carrying its own length: PySPH's h (HDF5, .npz) or a particle radius (any format).
CARRIERS = [pytest.param("frame.hdf5", pysph_hdf5, "the file's smoothing length 'h' (median)",
                         marks=requires("hdf5")),
            pytest.param("frame.npz", savez, "the file's smoothing length 'h' (median)", marks=requires("npz")),
            ("frame.ply", ply_with_radius, "2 x the file's particle radius 'radius' (median)")]


@pytest.mark.parametrize("file, write, source", CARRIERS)
def test_a_files_own_length_is_frame_rho_as_for_the_cli(cli, frames, tmp_path, file, write, source):
    _, points, rho = frames["bunny_3d"]
    lengths = rho * (1 + 0.2 * np.random.default_rng(4).random(len(points)))  # a median to take
    path = tmp_path / file
    write(path, points, lengths)
    printed, cli_source, flags = cli_auto(cli, tmp_path, path)
    frame = brink.read(path)
    assert frame.rho_source == cli_source == source
    assert frame.rho == cli_compare_rho(cli, path) and f"{frame.rho:.6g}" == printed
    assert frame.rho != brink.estimate_rho(frame.points)  # the file's, not the sampling's
    np.testing.assert_array_equal(brink.detect(frame.points, frame.rho), flags)


@requires("npz")
def test_a_pysph_dump_carries_h(cli, tmp_path):
    path = DATA.parent / "tests/io/data/pysph_dump.npz"
    printed, source, _ = cli_auto(cli, tmp_path, path)
    frame = brink.read(path)
    assert frame.rho_source == source and f"{frame.rho:.6g}" == printed
    assert "smoothing length 'h'" in source


def test_frame_rho_survives_pickling(tmp_path):
    import pickle
    path = tmp_path / "frame.ply"  # a radius (any build reads PLY), so rho is 2 x radius
    points = np.random.default_rng(5).random((100, 3))
    ply_with_radius(path, points, np.full(100, 0.0625))
    frame = pickle.loads(pickle.dumps(brink.read(path)))
    assert (frame.rho, frame.rho_source) == (0.125, "2 x the file's particle radius 'radius' (median)")
    assert brink.Frame(points, {}).rho == brink.estimate_rho(points)  # built by hand: the sampling's


def test_a_detector_estimates_each_frame_as_a_cli_batch_does(cli, frames, tmp_path):
    _, points, _ = frames["bunny_3d"]
    inputs = []
    for scale in (1.0, 2.5):  # two frames, two spacings
        inputs.append(tmp_path / f"frame_{len(inputs)}.xyz")
        np.savetxt(inputs[-1], points * scale, fmt="%.17g")
    out = tmp_path / "out"
    code, _, err = run_cli(cli, "detect", *inputs, "--output-dir", out, "--rho", "auto", "-q")
    assert code == 0, err
    printed = {name: rho for name, rho, _ in AUTO_LINE.findall(err)}
    detector = brink.Detector("auto", method="muller")  # Müller: h follows each frame's rho
    assert detector.rho_auto and detector.parameters["h"] is None  # no frame yet
    hpr = brink.Detector("auto")
    for path in inputs:
        frame = brink.read(path)
        code, _, err = run_cli(cli, "detect", path, "-o", tmp_path / "m.txt", "--rho", "auto", "-q",
                               "--method", "muller")
        assert code == 0, err
        np.testing.assert_array_equal(detector.detect(frame.points),
                                      np.loadtxt(tmp_path / "m.txt", dtype=np.uint8) == 1)
        assert detector.parameters["h"] == 2 * frame.rho
        flags = hpr.find_boundary(frame.points).is_boundary
        np.testing.assert_array_equal(flags, np.loadtxt(out / (path.stem + ".txt"), dtype=np.uint8) == 1)
        assert f"{hpr.parameters['rho']:.6g}" == printed[str(path)]


def test_given_parameters_hold_on_every_frame_of_an_auto_detector(frames):
    _, points, _ = frames["bunny_3d"]
    detector = brink.Detector("auto", method="muller", h=0.5)
    detector.detect(points)
    assert detector.parameters["h"] == 0.5  # the user's h, not 2 x the estimate
    detector.set_parameters(gradient_threshold=0.3)
    detector.detect(points * 2)
    assert detector.parameters["h"] == 0.5 and detector.parameters["gradient_threshold"] == 0.3
    np.testing.assert_array_equal(detector.detect(points),
                                  brink.detect(points, 1.0, "muller", h=0.5, gradient_threshold=0.3))


def ball(tmp_path):
    """The jittered lattice ball of test_surface, written for the CLI."""
    grid = np.stack(np.meshgrid(*[np.arange(-7.0, 8.0)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
    points = grid[np.linalg.norm(grid, axis=1) <= 7] + np.random.default_rng(2).uniform(-0.1, 0.1, (1, 3))
    path = tmp_path / "ball.ply"
    brink.write(path, points)
    return path, points


def test_reconstructions_with_auto_equal_the_clis(cli, tmp_path):
    path, points = ball(tmp_path)
    code, _, err = run_cli(cli, "reconstruct", path, "-o", tmp_path / "cli.obj", "--rho", "auto", "-q")
    assert code == 0, err
    brink.write_mesh(tmp_path / "py.obj", brink.reconstruct_surface(points, "auto"))
    assert (tmp_path / "py.obj").read_bytes() == (tmp_path / "cli.obj").read_bytes()

    code, _, err = run_cli(cli, "reconstruct", path, "-o", tmp_path / "cli_c.obj", "--rho", "auto", "-q",
                           "--surface", "colorfield")
    assert code == 0, err
    brink.write_mesh(tmp_path / "py_c.obj", brink.colorfield_surface(points, "auto"))
    assert (tmp_path / "py_c.obj").read_bytes() == (tmp_path / "cli_c.obj").read_bytes()

    zalesak = DATA / "zalesak_turn1.xyz"
    code, _, err = run_cli(cli, "reconstruct", zalesak, "-o", tmp_path / "cli.vtk", "--rho", "auto", "-q")
    assert code == 0, err
    brink.write_curves(tmp_path / "py.vtk", brink.reconstruct_curves(brink.read(zalesak).points, "auto"))
    assert (tmp_path / "py.vtk").read_bytes() == (tmp_path / "cli.vtk").read_bytes()


def test_compare_and_normals_take_auto(frames):
    _, points, _ = frames["dam_break_2d"]
    rho = brink.estimate_rho(points)
    assert [s.as_dict()["tp"] for s in brink.compare(points, "auto", methods=["hpr", "he"])] == \
        [s.as_dict()["tp"] for s in brink.compare(points, rho, methods=["hpr", "he"])]
    flags = brink.detect(points, rho)
    np.testing.assert_array_equal(brink.boundary_normals(points, flags, "auto"),
                                  brink.boundary_normals(points, flags, rho))
