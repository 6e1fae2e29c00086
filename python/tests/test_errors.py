"""brink's errors reach Python as ValueError (InputError) or RuntimeError (InternalError and the rest),
with the library's message unchanged: the same words the CLI prints."""
import numpy as np
import pytest

import brink
from conftest import run_cli


def cli_error(cli, tmp_path, *args):
    code, _, err = run_cli(cli, "detect", *args, "-o", tmp_path / "out.txt", "-q")
    assert code == 1
    prefix = "brink: error: "
    assert err.startswith(prefix)
    return err[len(prefix):].rstrip("\n")


@pytest.mark.parametrize("args,options", [
    (["--rho", "-1"], dict(rho=-1.0)),
    (["--rho", "0.3", "--gamma", "0.5"], dict(rho=0.3, gamma=0.5)),
    (["--rho", "0.3", "--method", "exact", "--param", "exact.tie_tolerance=2"],
     dict(rho=0.3, method="exact", tie_tolerance=2.0)),
])
def test_input_errors_are_value_errors_with_the_cli_message(args, options, frames, cli, tmp_path):
    path, points, _ = frames["bunny_3d"]
    message = cli_error(cli, tmp_path, path, *args)
    with pytest.raises(ValueError) as raised:
        brink.detect(points, **options)
    assert isinstance(raised.value, brink.InputError)
    assert message == "%s: %s" % (path, raised.value)  # the CLI names the file first


def test_gamma_message_is_the_documented_one():
    with pytest.raises(brink.InputError) as raised:
        brink.detect(np.random.default_rng(0).random((100, 3)), 0.1, gamma=0.5)
    assert str(raised.value) == "hpr: gamma must be a finite number > 1 (got 0.5)"


def test_nan_coordinate_names_the_particle():
    points = np.random.default_rng(0).random((100, 2))
    points[37, 1] = np.nan
    for method in ["hpr", "exact", "marrone"]:
        with pytest.raises(ValueError, match="37"):
            brink.detect(points, 0.1, method=method)


def test_unknown_names_list_the_valid_ones():
    points = np.random.default_rng(0).random((100, 3))
    with pytest.raises(ValueError, match="gamma") as raised:
        brink.detect(points, 0.1, gama=1.2)  # the message lists HPR's names, gamma among them
    assert "gama" in str(raised.value)
    with pytest.raises(ValueError, match="hpr") as raised:
        brink.detect(points, 0.1, method="hrp")
    assert "hrp" in str(raised.value)
    with pytest.raises(ValueError):
        brink.detect(points, 0.1, flip="parabolic")
    with pytest.raises(ValueError):
        brink.detect(points, 0.1, threads=1.5)  # an integer parameter


def test_parameter_of_an_unsupported_type_is_a_type_error():
    with pytest.raises(TypeError, match="parameter 'gamma'"):
        brink.detect(np.zeros((10, 3)), 0.1, gamma=[1.3])


def test_numpy_scalars_are_accepted_as_parameters():
    points = np.random.default_rng(3).random((2000, 3))
    np.testing.assert_array_equal(brink.detect(points, np.float64(0.1), gamma=np.float64(1.2), threads=np.int64(1),
                                               cavity_viewpoints=np.bool_(False)),
                                  brink.detect(points, 0.1, gamma=1.2, threads=1, cavity_viewpoints=False))


@pytest.mark.parametrize("kind,python_type", [("input", ValueError), ("internal", RuntimeError),
                                              ("other", RuntimeError)])
def test_translation_keeps_the_message(kind, python_type):
    message = "stage: something went wrong (got 3)"
    with pytest.raises(python_type) as raised:
        brink._brink._throw(kind, message)
    assert str(raised.value) == message
    assert isinstance(raised.value, brink.InputError) == (kind == "input")
    assert isinstance(raised.value, brink.InternalError) == (kind == "internal")


def test_missing_file_is_a_value_error_naming_it(tmp_path):
    missing = tmp_path / "nowhere.ply"
    with pytest.raises(ValueError, match="nowhere.ply"):
        brink.read(missing)
