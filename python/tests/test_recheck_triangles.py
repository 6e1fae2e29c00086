"""recheck_triangles (--recheck-triangles): reaches the surface from Python as from the CLI; the
bundled bunny has no place the sliver removal made cross, so every limit gives its default mesh
(tests/surface/sliver_removal_test.cpp has the films where it matters); refused off the band surfaces."""
import pytest

import brink
from conftest import run_cli


def test_the_limit_reaches_the_surface_from_python_and_the_cli(frames, cli, tmp_path):
    path, points, rho = frames["bunny_3d"]
    code, _, err = run_cli(cli, "reconstruct", path, "-o", tmp_path / "cli.obj", "--rho", repr(rho), "-q",
                           "--recheck-triangles", "0")
    assert code == 0, err
    brink.write_mesh(tmp_path / "never.obj", brink.reconstruct_surface(points, rho, recheck_triangles=0))
    brink.write_mesh(tmp_path / "default.obj", brink.reconstruct_surface(points, rho))
    assert (tmp_path / "never.obj").read_bytes() == (tmp_path / "cli.obj").read_bytes()
    assert (tmp_path / "never.obj").read_bytes() == (tmp_path / "default.obj").read_bytes()


@pytest.mark.parametrize("surface", ["poisson", "colorfield"])
def test_the_limit_is_refused_off_the_band_surfaces(frames, surface):
    _, points, rho = frames["bunny_3d"]
    with pytest.raises(ValueError, match="recheck_triangles"):
        brink.reconstruct_surface(points, rho, surface=surface, recheck_triangles=10)
