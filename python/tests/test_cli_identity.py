"""The module's flags equal the CLI's and those of the C++ library called directly, bit for bit."""
import numpy as np
import pytest

import brink
from conftest import cli_flags

CASES = [("dam_break_2d", "hpr"), ("bunny_3d", "hpr"), ("dam_break_2d", "exact"), ("bunny_3d", "exact"),
         ("vortex_2d", "hpr")]


@pytest.mark.parametrize("name,method", CASES)
def test_detect_equals_cli_and_library(name, method, frames, cli, reference, tmp_path):
    path, points, rho = frames[name]
    flags = brink.detect(points, rho, method=method, threads=2)
    expected = cli_flags(cli, tmp_path, path, rho, "--method", method, "--threads", 2)
    assert flags.dtype == np.bool_ and flags.shape == (len(points),)
    assert 0 < flags.sum() < len(points)  # a real frame: some boundary, some interior
    np.testing.assert_array_equal(flags, expected)
    np.testing.assert_array_equal(flags, reference(path, rho, method, threads=2))


@pytest.mark.parametrize("name", ["dam_break_2d", "bunny_3d"])
def test_exact_boundary_equals_registry_exact(name, frames):
    _, points, rho = frames[name]
    np.testing.assert_array_equal(brink.exact_boundary(points, rho), brink.detect(points, rho, method="exact"))


def test_hpr_options_by_name_equal_cli_flags(frames, cli, tmp_path):
    path, points, rho = frames["bunny_3d"]
    flags = brink.detect(points, rho, gamma=1.2, flip="spherical", spherical_radius=20, cavity_viewpoints=False)
    expected = cli_flags(cli, tmp_path, path, rho, "--gamma", 1.2, "--flip", "spherical", "--spherical-radius",
                         20, "--no-cavities")
    np.testing.assert_array_equal(flags, expected)
    assert not np.array_equal(flags, brink.detect(points, rho))  # the options did change something


def test_kernel_method_parameter_equals_cli(frames, cli, tmp_path):
    path, points, rho = frames["dam_break_2d"]
    flags = brink.detect(points, rho, method="muller", gradient_threshold=0.5)
    expected = cli_flags(cli, tmp_path, path, rho, "--method", "muller", "--param", "muller.gradient_threshold=0.5")
    np.testing.assert_array_equal(flags, expected)
    assert not np.array_equal(flags, brink.detect(points, rho, method="muller"))


def test_detector_over_frames_equals_cli(frames, cli, tmp_path):
    # One Detector for frames of different sizes and dimensions: reused buffers must not leak between them.
    detector = brink.Detector(rho=1.0, threads=2)
    for name in ["bunny_3d", "dam_break_2d", "vortex_2d", "bunny_3d"]:
        path, points, rho = frames[name]
        detector.set_parameters(rho=rho)
        np.testing.assert_array_equal(detector.detect(points), cli_flags(cli, tmp_path, path, rho))
