"""Detector: a method's options kept across frames, changed by name, all or nothing."""
import numpy as np
import pytest

import brink


def test_detector_frames_equal_single_calls(frames):
    detector = brink.Detector(rho=0.03, method="he", threads=2)
    for name in ["dam_break_2d", "vortex_2d", "dam_break_2d"]:
        points = frames[name][1]
        np.testing.assert_array_equal(detector.detect(points), brink.detect(points, 0.03, method="he"))


def test_find_boundary_result_matches_detect(frames):
    _, points, rho = frames["bunny_3d"]
    result = brink.Detector(rho).find_boundary(points)
    again = brink.find_boundary(points, rho)
    np.testing.assert_array_equal(result.is_boundary, brink.detect(points, rho))
    np.testing.assert_array_equal(result.viewpoints, again.viewpoints)
    assert result.method == "hpr"
    assert result.particle_count == len(points)
    assert result.boundary_count == result.is_boundary.sum()
    assert result.viewpoints.shape == (result.viewpoint_count, 3)
    assert result.viewpoint_kinds.dtype == np.uint8
    assert (result.viewpoint_kinds == 1).sum() == result.cavity_viewpoint_count
    assert (result.viewpoint_kinds == 0).sum() == result.viewpoint_count - result.cavity_viewpoint_count > 0
    assert list(result.stages) == ["grid", "viewpoints", "visibility"]
    assert 0 < sum(result.stages.values()) <= result.seconds


def test_viewpoints_can_be_left_out(frames):
    _, points, rho = frames["dam_break_2d"]
    kept = brink.find_boundary(points, rho)
    dropped = brink.find_boundary(points, rho, keep_viewpoints=False)
    assert dropped.viewpoints.shape == (0, 3)
    assert dropped.viewpoint_count == kept.viewpoint_count == len(kept.viewpoints)
    np.testing.assert_array_equal(kept.viewpoints[:, 2], 0)  # 2D data: z = 0
    np.testing.assert_array_equal(dropped.is_boundary, kept.is_boundary)


def test_parameters_reflect_changes_and_bad_changes_change_nothing():
    detector = brink.Detector(rho=0.5, gamma=1.25)
    assert detector.method == "hpr"
    assert detector.parameters["gamma"] == 1.25
    assert detector.parameters["rho"] == 0.5
    assert isinstance(detector.parameters["threads"], int)
    detector.set_parameters(gamma=1.4, flip="spherical")
    assert detector.parameters["gamma"] == 1.4 and detector.parameters["flip"] == "spherical"
    with pytest.raises(ValueError):
        detector.set_parameters(gamma=1.5, no_such_parameter=1)
    assert detector.parameters["gamma"] == 1.4
    assert "gamma=1.4" in repr(detector)


def test_kernel_methods_follow_the_paper_convention():
    # The comparison convention: Müller's support h = 2 rho, the other kernels' smoothing length h = rho.
    assert brink.Detector(0.1, method="muller").parameters["h"] == pytest.approx(0.2)
    assert brink.Detector(0.1, method="marrone").parameters["h"] == pytest.approx(0.1)


def test_bad_options_fail_in_the_constructor_or_at_the_first_frame():
    with pytest.raises(ValueError):
        brink.Detector(0.1, method="nope")
    detector = brink.Detector(-1.0)
    with pytest.raises(ValueError, match="rho"):  # points off any plane: planar ones are refused first
        detector.detect(np.random.default_rng(0).random((10, 3)))
