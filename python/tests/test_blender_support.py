"""brink.blender_support, what the Blender add-on runs (blender/brink_blender), without Blender: the frame
-> file rules, the settings' parsing, and the arrays against brink.reconstruct_surface itself. The add-on
in Blender is checked by blender/tests/addon_checks.py (ctest blender_addon)."""
import os
import threading

import numpy as np
import pytest

import brink
from brink import blender_support as support
RHO = 0.3


def ball_points():
    """A jittered lattice ball of radius 1, spacing 0.2 (rho 1.5 spacings)."""
    axis = np.arange(-1.0, 1.01, 0.2)
    points = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), axis=-1).reshape(-1, 3)
    points = points[np.linalg.norm(points, axis=1) <= 1.0]
    return points + np.random.default_rng(5).uniform(-0.02, 0.02, points.shape)


@pytest.fixture
def run(tmp_path):
    """Three frames of a ball, of 1, 1.1 and 1.2 times its size, with a scalar and a vector attribute."""
    points = ball_points()
    paths = []
    for k, scale in enumerate((1.0, 1.1, 1.2)):
        path = tmp_path / f"fluid_{100 * k:04d}.ply"
        brink.write(path, points * scale, attributes={"speed": points[:, 0] * scale, "velocity": points * scale})
        paths.append(str(path))
    return tmp_path, paths


def test_a_file_names_its_sequence_by_its_last_digits(run):
    folder, paths = run
    files = support.sequence_files(paths[1])
    assert files == [(0, paths[0]), (100, paths[1]), (200, paths[2])]
    assert support.sequence_files(folder / "fluid_{}.ply") == files


@pytest.mark.parametrize("extension", [".hdf5", ".h5", ".bgeo.gz", ".raw3f"])
def test_digits_in_the_extension_are_no_frame_number(tmp_path, extension):
    names = [f"dam_break_3d_{k:05d}{extension}" for k in (0, 100, 200)]
    for name in names:
        (tmp_path / name).write_bytes(b"")  # listed only
    files = support.sequence_files(tmp_path / names[1])
    assert files == [(k, str(tmp_path / name)) for k, name in zip((0, 100, 200), names)]
    (tmp_path / f"still{extension}").write_bytes(b"")
    assert support.sequence_files(tmp_path / f"still{extension}") == [(0, str(tmp_path / f"still{extension}"))]


def test_a_name_without_digits_is_a_still_frame(run, tmp_path):
    points = ball_points()
    still = tmp_path / "still.ply"
    brink.write(still, points)
    files = support.sequence_files(still)
    assert files == [(0, str(still))]
    assert support.file_for_frame(files, 1) == str(still) == support.file_for_frame(files, 250)


def test_braces_in_a_folder_or_name_are_literal(tmp_path):
    folder = tmp_path / "run {a}"
    folder.mkdir()
    for k in (3, 7):
        brink.write(folder / f"x{{b}}_{k}.ply", ball_points())
    files = support.sequence_files(folder / "x{b}_7.ply")
    assert [number for number, _ in files] == [3, 7]


def test_two_files_of_one_number_are_refused(run):
    folder, paths = run
    brink.write(folder / "fluid_100.ply", ball_points())
    with pytest.raises(brink.InputError, match=r"fluid_0100\.ply and fluid_100\.ply are both frame 100"):
        support.sequence_files(paths[0])


def test_a_collection_plays_its_files_in_order(run):
    folder, paths = run
    brink.write_collection(folder / "run.pvd", [(0.0, paths[2]), (0.5, paths[0])])
    files = support.sequence_files(folder / "run.pvd")
    assert files == [(0, paths[2]), (1, paths[0])]
    os.rename(folder / "run.pvd", folder / "run.xml")  # told by its content, not its name
    assert support.sequence_files(folder / "run.xml") == files


def test_a_missing_file_is_named(tmp_path):
    with pytest.raises(brink.InputError, match="no such particle file"):
        support.sequence_files(tmp_path / "gone_0001.ply")


def test_frames_by_index_and_by_number(run):
    _, paths = run
    files = support.sequence_files(paths[0])
    assert [support.file_for_frame(files, f) for f in (0, 1, 2, 3, 4)] == [None, *paths, None]
    assert support.file_for_frame(files, 10, first_frame=9) == paths[1]
    assert support.file_for_frame(files, 100, mode="number") == paths[1]
    assert support.file_for_frame(files, 101, mode="number") is None
    assert support.file_for_frame(files, 2, mode="number", offset=198) == paths[2]
    with pytest.raises(brink.InputError, match="frame mode"):
        support.file_for_frame(files, 1, mode="time")


@pytest.mark.parametrize("text, value", [("auto", "auto"), (" Auto ", "auto"), ("0.25", 0.25), ("1e-3", 1e-3)])
def test_rho_takes_auto_or_a_positive_number(text, value):
    assert support.parse_rho(text) == value


@pytest.mark.parametrize("text", ["", "0", "-1", "0,3", "nan", "inf", "abc"])
def test_rho_refuses_the_rest_with_the_text(text):
    with pytest.raises(brink.InputError, match="rho: expected a number"):
        support.parse_rho(text)


def test_attribute_names():
    assert support.attribute_names(" speed, velocity  speed,,") == ["speed", "velocity"]
    assert support.attribute_names("") == []


def test_options_are_brinks_defaults_unless_set():
    defaults = {row["name"]: row["default"] for row in brink.reconstruct_parameters()}
    options = support.surface_options({})
    assert options["cell_size"] == float(defaults["cell_size"].split()[0])
    assert options["smooth"] == 0 and not options["refine_rims"] and not options["particle_pull"]
    assert options["vertex_normals"] and "decimate" not in options
    assert support.surface_options({"decimate": 0.01})["decimate"] == 0.01


def test_the_arrays_are_brinks_surface_in_single_precision(run):
    _, paths = run
    points = brink.read(paths[0]).points
    options = support.surface_options({"threads": 2})
    mesh = brink.reconstruct_surface(points, RHO, interpolate_attributes={
        "speed": points[:, 0], "velocity": points}, **options)
    got, rho, source = support.reconstruct_file(paths[0], RHO, options, ["speed", "velocity"])
    assert (rho, source) == (RHO, "given")
    arrays = support.blender_arrays(got)
    np.testing.assert_array_equal(arrays["vertices"], mesh.vertices.astype(np.float32).reshape(-1))
    np.testing.assert_array_equal(arrays["loops"], mesh.triangles.reshape(-1))
    np.testing.assert_array_equal(arrays["loop_starts"], 3 * np.arange(len(mesh.triangles)))
    np.testing.assert_array_equal(arrays["normals"], mesh.normals.astype(np.float32).reshape(-1))
    kind, key, values = arrays["attributes"]["speed"]
    assert (kind, key) == ("FLOAT", "value")
    np.testing.assert_array_equal(values, mesh.attributes["speed"].astype(np.float32))
    kind, key, values = arrays["attributes"]["velocity"]
    assert (kind, key) == ("FLOAT_VECTOR", "vector")
    np.testing.assert_array_equal(values, mesh.attributes["velocity"].astype(np.float32).reshape(-1))
    assert all(a.dtype == np.float32 for a in (arrays["vertices"], arrays["normals"]))
    assert arrays["loops"].dtype == arrays["loop_starts"].dtype == np.int32


def test_auto_is_the_clis_rho(run, tmp_path):
    _, paths = run
    frame = brink.read(paths[0])
    mesh, rho, source = support.reconstruct_file(paths[0], "auto", support.surface_options({}))
    assert (rho, source) == (frame.rho, frame.rho_source) and source.startswith("estimated")
    expected = brink.reconstruct_surface(frame.points, frame.rho, **support.surface_options({}))
    np.testing.assert_array_equal(mesh.vertices, expected.vertices)
    with_h = tmp_path / "with_h.ply"  # a smoothing length in the file wins, as in brink reconstruct
    brink.write(with_h, frame.points, attributes={"h": np.full(len(frame.points), 0.31)})
    _, rho, source = support.reconstruct_file(str(with_h), "auto", support.surface_options({}))
    assert rho == pytest.approx(0.31) and "'h'" in source


def test_components_other_than_one_or_three_are_split(run):
    _, paths = run
    mesh, _, _ = support.reconstruct_file(paths[0], RHO, support.surface_options({}), ["speed"])
    mesh.attributes["pair"] = np.stack([mesh.attributes["speed"], -mesh.attributes["speed"]], axis=1)
    attributes = support.blender_arrays(mesh)["attributes"]
    assert attributes["pair[0]"][0] == "FLOAT"
    np.testing.assert_array_equal(attributes["pair[1]"][2], -attributes["speed"][2])


def test_refusals_name_the_file(run, tmp_path):
    _, paths = run
    options = support.surface_options({})
    with pytest.raises(brink.InputError, match=r"fluid_0000\.ply: no particle attribute pressure \(the file has: "
                                               r"speed, velocity\)"):
        support.reconstruct_file(paths[0], RHO, options, ["pressure"])
    flat = tmp_path / "flat.xyz"
    flat.write_text("".join(f"{x} {y}\n" for x in range(10) for y in range(10)))
    with pytest.raises(brink.InputError, match=r"flat\.xyz: 2-D particles give curves"):
        support.reconstruct_file(str(flat), 1.5, options)
    bad = tmp_path / "bad.xyz"
    bad.write_text("1 2 3\n4 five 6\n")
    with pytest.raises(brink.InputError, match=r"bad\.xyz"):
        support.reconstruct_file(str(bad), 1.5, options)


def test_the_cache_keeps_surfaces_until_the_file_changes(run):
    _, paths = run
    cache = support.SurfaceCache(size=2)
    options = support.surface_options({})
    first, _ = cache.surface(paths[0], RHO, options)
    assert cache.surface(paths[0], RHO, options)[0] is first
    assert cache.surface(paths[0], RHO, {**options, "smooth": 2})[0] is not first  # other settings
    points = brink.read(paths[0]).points
    brink.write(paths[0], points * 0.9)
    os.utime(paths[0], ns=(1, 1))  # another modification time, whatever the clock's resolution
    again, _ = cache.surface(paths[0], RHO, options)
    assert again is not first and len(again["vertices"]) != len(first["vertices"])
    cache.surface(paths[1], RHO, options)
    cache.surface(paths[2], RHO, options)
    assert len(cache._entries) == 2


def test_a_prefetch_is_the_surface_computed_once(run, monkeypatch):
    _, paths = run
    options = support.surface_options({})
    expected, _ = support.SurfaceCache().surface(paths[1], RHO, options, ["speed"])
    calls = []
    real = support.reconstruct_file
    monkeypatch.setattr(support, "reconstruct_file", lambda *a: (calls.append(a[0]), real(*a))[1])
    cache = support.SurfaceCache()
    assert cache.prefetch(paths[1], RHO, options, ["speed"])
    got, stats = cache.surface(paths[1], RHO, options, ["speed"])  # waits for the prefetch
    assert calls == [paths[1]] and stats["rho"] == RHO
    for name in ("vertices", "loops", "normals"):
        np.testing.assert_array_equal(got[name], expected[name])
    np.testing.assert_array_equal(got["attributes"]["speed"][2], expected["attributes"]["speed"][2])
    assert not cache.prefetch(paths[1], RHO, options, ["speed"])  # cached: nothing to do
    cache.surface(paths[1], RHO, options, ["speed"])
    assert calls == [paths[1]]


def test_one_prefetch_at_a_time_and_a_failed_one_raises_at_its_frame(run, monkeypatch, tmp_path):
    _, paths = run
    options = support.surface_options({})
    release = threading.Event()
    real = support.reconstruct_file

    def slow(*args):
        release.wait(10)
        return real(*args)

    monkeypatch.setattr(support, "reconstruct_file", slow)
    cache = support.SurfaceCache()
    assert cache.prefetch(paths[0], RHO, options)
    assert not cache.prefetch(paths[2], RHO, options)  # the first is under way
    release.set()
    cache.wait()
    assert cache.surface(paths[0], RHO, options)[0] is cache.surface(paths[0], RHO, options)[0]
    bad = tmp_path / "bad_0001.xyz"
    bad.write_text("1 2 3\n4 five 6\n")
    assert cache.prefetch(str(bad), RHO, options)
    cache.wait()
    with pytest.raises(brink.InputError, match=r"bad_0001\.xyz"):
        cache.surface(str(bad), RHO, options)
    assert not cache.prefetch(str(tmp_path / "gone.xyz"), RHO, options)  # no file: nothing started
