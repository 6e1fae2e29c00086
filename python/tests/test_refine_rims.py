"""refine_rims (--refine-rims): the same mesh from Python and the CLI, closed with the same genus and
accepted by CGAL, and closer to the bundled bunny's boundary particles where it splits; refused where
it has no meaning."""
import pytest

import brink
from conftest import boundary_to_vertices, run_cli


def test_refined_equals_the_clis_mesh_and_stays_closed(frames, cli, tmp_path):
    path, points, rho = frames["bunny_3d"]
    code, _, err = run_cli(cli, "reconstruct", path, "-o", tmp_path / "cli.obj", "--rho", repr(rho), "-q",
                           "--refine-rims")
    assert code == 0, err
    refined = brink.reconstruct_surface(points, rho, refine_rims=True)
    brink.write_mesh(tmp_path / "py.obj", refined)
    assert (tmp_path / "py.obj").read_bytes() == (tmp_path / "cli.obj").read_bytes()
    plain = brink.reconstruct_surface(points, rho)
    assert len(refined.triangles) > len(plain.triangles)  # some rims were split
    topology = brink.inspect_mesh(refined)
    assert topology["closed"] and topology["components"] == 1 and topology["self_intersecting_pairs"] == 0
    assert topology["euler_characteristic"] == brink.inspect_mesh(plain)["euler_characteristic"]
    assert topology["min_angle_degrees"] >= 5.0
    # The boundary particles lie on the surface: the refined vertices come closer to them on average.
    assert boundary_to_vertices(points, rho, refined) < boundary_to_vertices(points, rho, plain)


@pytest.mark.parametrize("surface", ["poisson", "colorfield"])
def test_refine_rims_is_refused_off_the_band_surfaces(frames, surface):
    _, points, rho = frames["bunny_3d"]
    with pytest.raises(ValueError, match="refine_rims"):
        brink.reconstruct_surface(points, rho, surface=surface, refine_rims=True)
