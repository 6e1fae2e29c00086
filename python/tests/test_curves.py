"""2D curves: equal to `brink reconstruct`'s files byte for byte, closed and oriented, thread-count
invariance, errors."""
import numpy as np
import pytest

import brink
from conftest import DATA, run_cli

ZALESAK = DATA / "zalesak_turn1.xyz"
ZALESAK_RHO = 0.017061755926470475


@pytest.mark.parametrize("extension", ["vtk", "vtp", "svg"])
@pytest.mark.parametrize("field,offset", [("apss", None), ("imls", 0.0)])
def test_curves_equal_the_clis_file(cli, tmp_path, extension, field, offset):
    args = ["reconstruct", ZALESAK, "-o", tmp_path / ("cli." + extension), "--rho", repr(ZALESAK_RHO), "-q",
            "--curve-field", field]
    if offset is not None:
        args += ["--offset", repr(offset)]
    code, _, err = run_cli(cli, *args)
    assert code == 0, err
    points = brink.read(ZALESAK)[0]
    flags = brink.detect(points, ZALESAK_RHO)
    curves = brink.reconstruct_curves(points, ZALESAK_RHO, is_boundary=flags, field=field, offset=offset)
    brink.write_curves(tmp_path / ("py." + extension), curves, points, flags)
    assert (tmp_path / ("py." + extension)).read_bytes() == (tmp_path / ("cli." + extension)).read_bytes()


def test_curves_are_closed_oriented_loops(frames):
    _, points, rho = frames["vortex_2d"]
    curves = brink.reconstruct_curves(points, rho)
    assert len(curves) == len(curves.curves) == len(curves.areas) == len(curves.holes) >= 1
    for loop, area, hole in zip(curves.curves, curves.areas, curves.holes):
        assert loop.shape[1] == 2 and loop.dtype == np.float64
        x, y = loop[:, 0], loop[:, 1]
        shoelace = 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)  # independent of the library
        assert shoelace == pytest.approx(area, rel=1e-9)
        assert hole == (area < 0)
    assert curves.area == pytest.approx(curves.areas.sum(), rel=1e-12)
    # Every particle lies inside the union (even-odd over all loops, by matplotlib's point-in-polygon).
    from matplotlib.path import Path
    inside = np.zeros(len(points), dtype=int)
    for loop in curves.curves:
        inside += Path(loop).contains_points(points)
    assert np.mean(inside % 2 == 1) > 0.99
    assert curves.stats["offset"] > 0 and curves.stats["boundary_used"] > 0


def test_curves_do_not_depend_on_threads(frames):
    _, points, rho = frames["dam_break_2d"]
    one = brink.reconstruct_curves(points, rho, threads=1)
    two = brink.reconstruct_curves(points, rho, threads=2)
    assert len(one) == len(two)
    for a, b in zip(one.curves, two.curves):
        np.testing.assert_array_equal(a, b)


def test_curve_errors(frames, tmp_path):
    _, points, rho = frames["dam_break_2d"]
    _, bunny, bunny_rho = frames["bunny_3d"]
    with pytest.raises(ValueError, match="2D"):
        brink.reconstruct_curves(bunny, bunny_rho)
    with pytest.raises(ValueError, match="curve_field: unknown value .spline."):
        brink.reconstruct_curves(points, rho, field="spline")
    with pytest.raises(ValueError, match="offset"):
        brink.reconstruct_curves(points, rho, offset=2 * rho)
    curves = brink.reconstruct_curves(points, rho)
    with pytest.raises(ValueError):
        brink.write_curves(tmp_path / "c.ply", curves)
    assert not (tmp_path / "c.ply").exists()
