"""refine_rims (--refine-rims): the same mesh from Python and the CLI, closed with the same genus and
accepted by CGAL, and closer to the bundled bunny's boundary particles where it splits; refused where
it has no meaning."""
import pytest

import brink
from conftest import assert_cli_mesh, boundary_to_vertices


def test_refined_equals_the_clis_mesh_and_stays_closed(frames, cli, tmp_path):
    path, points, rho = frames["bunny_3d"]
    refined = brink.reconstruct_surface(points, rho, refine_rims=True)
    assert_cli_mesh(cli, tmp_path, path, rho, refined, "--refine-rims")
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
