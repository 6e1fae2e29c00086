"""estimate_rho against SciPy's k-d tree, --rho auto's value, and text columns chosen by name."""
import re

import numpy as np
import pytest
from scipy.spatial import cKDTree

import brink
from conftest import SOURCE_DIR, run_cli


def scipy_estimate(points):
    """2 x the median distance to the (2 dim)-th nearest other particle, by SciPy."""
    k = 2 * points.shape[1]
    distances, _ = cKDTree(points).query(points, k=k + 1)
    return 2 * np.sort(distances[:, k])[len(points) // 2]  # brink's median: the element at n / 2


def test_estimate_rho_equals_scipys_k_nearest_median(frames):
    for name, (path, points, _) in frames.items():
        assert brink.estimate_rho(points) == pytest.approx(scipy_estimate(points), rel=1e-12), name


def test_estimate_rho_is_what_the_cli_prints(cli, frames, tmp_path):
    path, points, _ = frames["dam_break_2d"]
    code, _, err = run_cli(cli, "detect", path, "-o", tmp_path / "o.txt", "--rho", "auto")
    assert code == 0, err
    printed = float(re.search(r"--rho auto: rho = (\S+),", err).group(1))
    assert printed == pytest.approx(brink.estimate_rho(points), rel=1e-5)  # printed with 6 digits


def test_estimate_rho_refuses_too_few_points():
    with pytest.raises(brink.InputError, match="estimate_rho"):
        brink.estimate_rho(np.zeros((3, 3)))


def test_text_columns_by_name_and_number():
    path = SOURCE_DIR / "tests/io/data/dualsphysics_partvtk.csv"
    points, attributes = brink.read(path)
    rows = np.loadtxt(path, delimiter=";", skiprows=4, usecols=range(9))
    np.testing.assert_array_equal(points, rows[:, :3])
    np.testing.assert_array_equal(attributes["Rhop"], rows[:, 7])
    swapped, _ = brink.read(path, columns=["Pos.z [m]", "Pos.x"])
    np.testing.assert_array_equal(swapped, rows[:, [2, 0]])
    numbered, _ = brink.read(path, columns=[2, 3])
    np.testing.assert_array_equal(numbered, rows[:, [1, 2]])
    # The message names the keyword as Python spells it, not the CLI's --columns.
    with pytest.raises(brink.InputError, match="`columns`: no column named 'Q'"):
        brink.read(path, columns=["Q", "Pos.x"])
