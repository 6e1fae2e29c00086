"""The CLI's guards hold in Python, in the CLI's words: planar 3-D input refused, an implausible boundary
fraction warned about, a bad rho refused with brink's own message. Each is checked against the CLI run
on the same particles."""
import warnings

import numpy as np
import pytest

import brink
from conftest import cli_flags, run_cli

CLI_REMEDY = "; use --dim 2"


def planar_file(frames, tmp_path, axis):
    """The bunny with coordinate `axis` set to one value for all, as a 3-column text file."""
    _, points, rho = frames["bunny_3d"]
    flat = points.copy()
    flat[:, axis] = 0.25
    path = tmp_path / f"planar_{axis}.xyz"
    np.savetxt(path, flat, fmt="%.17g")
    return path, brink.read(path).points, rho


def cli_error(cli, *args):
    code, _, err = run_cli(cli, *args)
    assert code != 0, err
    return err.strip().removeprefix("brink: error: ")


def core(message):
    """The library's refusal without the caller's remedy."""
    return message.split("; ")[0]


PLANAR_CALLS = {
    "detect": lambda p, rho: brink.detect(p, rho),
    "find_boundary": lambda p, rho: brink.find_boundary(p, rho),
    "Detector.detect": lambda p, rho: brink.Detector(rho).detect(p),
    "Detector.find_boundary": lambda p, rho: brink.Detector(rho).find_boundary(p),
    "Detector auto": lambda p, rho: brink.Detector("auto").detect(p),
    "exact_boundary": lambda p, rho: brink.exact_boundary(p, rho),
    "compare": lambda p, rho: brink.compare(p, rho, methods="hpr"),
    "reconstruct_surface": lambda p, rho: brink.reconstruct_surface(p, rho),
    "reconstruct_surface flags": lambda p, rho: brink.reconstruct_surface(
        p, rho, is_boundary=np.ones(len(p), bool), normals=np.ones_like(p)),
    "colorfield_surface": lambda p, rho: brink.colorfield_surface(p, rho),
}


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_planar_3d_points_are_refused_with_the_clis_message(cli, frames, tmp_path, axis):
    path, points, rho = planar_file(frames, tmp_path, axis)
    out = tmp_path / "o.txt"
    expected = cli_error(cli, "detect", path, "--rho", repr(rho), "-o", out)
    assert expected.startswith(f"{path}: planar: every particle has {'xyz'[axis]} = 0.25")
    assert expected.endswith(CLI_REMEDY)
    expected = core(expected.removeprefix(f"{path}: "))
    # Every command that reads refuses it alike.
    for command in (["eval"], ["compare"], ["reconstruct", "-o", tmp_path / "s.ply"]):
        assert core(cli_error(cli, command[0], path, "--rho", repr(rho), *command[1:]).removeprefix(
            f"{path}: ")) == expected, command
    for name, call in PLANAR_CALLS.items():
        with pytest.raises(brink.InputError) as refused:
            call(points, rho)
        assert core(str(refused.value)) == expected, name
        assert "(N, 2)" in str(refused.value), name  # the way out in Python's terms


def test_the_planar_remedy_gives_the_clis_dim_2_flags(cli, frames, tmp_path):
    path, _, rho = planar_file(frames, tmp_path, 2)
    flags = brink.detect(brink.read(path, dim=2).points, rho)
    np.testing.assert_array_equal(flags, cli_flags(cli, tmp_path, path, rho, "--dim", "2"))


def test_one_particle_off_the_plane_is_run_by_both(cli, frames, tmp_path):
    _, points, rho = frames["bunny_3d"]
    almost = points.copy()
    almost[1:, 2] = 0.25
    path = tmp_path / "almost.xyz"
    np.savetxt(path, almost, fmt="%.17g")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", brink.BoundaryFractionWarning)  # every particle boundary
        np.testing.assert_array_equal(brink.detect(almost, rho), cli_flags(cli, tmp_path, path, rho))


def cli_warning(cli, path, *args):
    """The CLI's boundary fraction warning for one file, its cause text after the file's name."""
    code, _, err = run_cli(cli, *args)
    assert code == 0, err
    lines = [line for line in err.splitlines() if line.startswith("brink: warning: ")]
    assert len(lines) == 1, err
    return lines[0].removeprefix(f"brink: warning: {path}: ")


def cli_detect_warning(cli, tmp_path, path, rho, *options):
    """The CLI detect's warning and flags."""
    out = tmp_path / "w.txt"
    text = cli_warning(cli, path, "detect", path, "-o", out, "--rho", repr(rho), "-q", *options)
    return text, np.loadtxt(out, dtype=np.uint8) == 1


def python_warning(call):
    """The one BoundaryFractionWarning `call` gives, in the CLI's spelling, and its result."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = call()
    fraction = [w for w in caught if issubclass(w.category, brink.BoundaryFractionWarning)]
    assert len(fraction) == 1, [str(w.message) for w in caught]
    assert fraction[0].filename == __file__  # attributed to the caller, not to brink's own code
    assert "rho='auto'" in str(fraction[0].message)
    return str(fraction[0].message).replace("rho='auto'", "--rho auto"), result


# rho / 20: nearly every particle boundary ("below the particle spacing"); rho x 1e4 with Müller's
# kernel: none ("far above").
WRONG_RHOS = [("too_small", 1 / 20, "hpr"), ("too_large", 1e4, "muller")]


@pytest.mark.parametrize("case, scale, method", WRONG_RHOS)
def test_an_implausible_fraction_warns_as_the_cli_does(cli, frames, tmp_path, case, scale, method):
    path, points, rho = frames["bunny_3d"]
    rho *= scale
    expected, cli_flags_ = cli_detect_warning(cli, tmp_path, path, rho, "--method", method)
    assert ("below the particle spacing" if case == "too_small" else "far above") in expected
    calls = {
        "detect": lambda: brink.detect(points, rho, method),
        "find_boundary": lambda: brink.find_boundary(points, rho, method).is_boundary,
        "Detector.detect": lambda: brink.Detector(rho, method).detect(points),
        "Detector.find_boundary": lambda: brink.Detector(rho, method).find_boundary(points).is_boundary,
    }
    for name, call in calls.items():
        text, flags = python_warning(call)
        assert text == expected, name
        np.testing.assert_array_equal(flags, cli_flags_, err_msg=name)


def test_exact_boundary_warns_as_detect_method_exact_does(cli, frames, tmp_path):
    path, points, rho = frames["bunny_3d"]
    rho /= 20
    expected, cli_flags_ = cli_detect_warning(cli, tmp_path, path, rho, "--method", "exact")
    text, flags = python_warning(lambda: brink.exact_boundary(points, rho))
    assert text == expected
    np.testing.assert_array_equal(flags, cli_flags_)


# rho halved or less: 98.5% boundary, and yet a surface (the 2-D curves through the centres).
RECONSTRUCTIONS = [
    ("bunny_3d", 0.5, brink.reconstruct_surface, []),
    ("dam_break_2d", 0.4, lambda p, rho: brink.reconstruct_curves(p, rho, offset=0), ["--offset", "0"]),
]


@pytest.mark.parametrize("name, scale, reconstruct, options", RECONSTRUCTIONS)
def test_a_reconstruction_warns_as_brink_reconstruct_does(cli, frames, tmp_path, name, scale, reconstruct,
                                                          options):
    path, points, rho = frames[name]
    rho *= scale
    out = tmp_path / ("s.ply" if points.shape[1] == 3 else "c.vtk")
    expected = cli_warning(cli, path, "reconstruct", path, "--rho", repr(rho), "-o", out, "-q", *options)
    text, _ = python_warning(lambda: reconstruct(points, rho))
    assert text == expected


def test_a_plausible_fraction_does_not_warn(cli, frames, tmp_path):
    path, points, rho = frames["bunny_3d"]
    code, _, err = run_cli(cli, "detect", path, "-o", tmp_path / "o.txt", "--rho", repr(rho), "-q")
    assert code == 0 and "warning" not in err, err
    with warnings.catch_warnings():
        warnings.simplefilter("error", brink.BoundaryFractionWarning)
        brink.detect(points, rho)
        brink.Detector(rho).detect(points)
    assert issubclass(brink.BoundaryFractionWarning, UserWarning)


TAKES_RHO = {
    "detect": lambda p, rho: brink.detect(p, rho),
    "find_boundary": lambda p, rho: brink.find_boundary(p, rho),
    "Detector": lambda p, rho: brink.Detector(rho),
    "exact_boundary": lambda p, rho: brink.exact_boundary(p, rho),
    "compare": lambda p, rho: brink.compare(p, rho),
    "boundary_normals": lambda p, rho: brink.boundary_normals(p, np.ones(len(p), bool), rho),
    "reconstruct_surface": lambda p, rho: brink.reconstruct_surface(p, rho),
    "colorfield_surface": lambda p, rho: brink.colorfield_surface(p, rho),
    "reconstruct_curves": lambda p, rho: brink.reconstruct_curves(p[:, :2], rho),
    "detect_share": lambda p, rho: brink.detect_share(p, len(p), p.min(axis=0), rho),
    "ghost_layer": lambda p, rho: brink.ghost_layer(rho),
}


@pytest.mark.parametrize("name", TAKES_RHO)
@pytest.mark.parametrize("rho, error", [(None, TypeError), ([0.1], TypeError), (True, TypeError),
                                        ("fast", brink.InputError), ("0.1", brink.InputError)])
def test_a_bad_rho_gets_brinks_own_message(frames, name, rho, error):
    points = frames["bunny_3d"][1]
    with pytest.raises(error) as refused:
        TAKES_RHO[name](points, rho)
    message = str(refused.value)
    assert message.startswith("rho: expected a number (the sampling radius, > 0) or 'auto', got "), message
    assert "incompatible function arguments" not in message


def test_the_cli_refuses_a_rho_that_is_neither_a_number_nor_auto(cli, frames, tmp_path):
    path = frames["bunny_3d"][0]
    message = cli_error(cli, "detect", path, "--rho", "fast", "-o", tmp_path / "o.txt")
    assert "--rho" in message and "fast" in message


@pytest.mark.parametrize("name", ["detect_share", "ghost_layer"])
def test_auto_is_refused_where_no_one_estimate_fits(frames, name):
    with pytest.raises(brink.InputError, match=r"^rho='auto' cannot be used by " + name):
        TAKES_RHO[name](frames["bunny_3d"][1], "auto")
