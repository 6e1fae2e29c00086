"""particle_pull (--pull-to-particles): the same mesh from Python and the CLI, the same triangles as
without it, the vertices moved onto the boundary particles; refused where it has no meaning."""
import numpy as np
import pytest

import brink
from conftest import assert_cli_mesh, boundary_to_vertices


def test_pull_equals_the_clis_mesh_and_moves_only_vertices(frames, cli, tmp_path):
    path, points, rho = frames["bunny_3d"]
    pulled = brink.reconstruct_surface(points, rho, particle_pull=True)
    assert_cli_mesh(cli, tmp_path, path, rho, pulled, "--pull-to-particles")
    plain = brink.reconstruct_surface(points, rho)
    np.testing.assert_array_equal(pulled.triangles, plain.triangles)
    assert not np.array_equal(pulled.vertices, plain.vertices)
    topology = brink.inspect_mesh(pulled)
    assert topology["closed"] and topology["components"] == 1 and topology["self_intersecting_pairs"] == 0
    # The boundary particles closer to the mesh (by its vertices, within a spacing: a lower bound of
    # the distance's improvement would need the triangles; the vertices' nearest is an upper bound).
    assert boundary_to_vertices(points, rho, pulled) < boundary_to_vertices(points, rho, plain)


@pytest.mark.parametrize("surface", ["poisson", "colorfield"])
def test_pull_is_refused_off_the_band_surfaces(frames, surface):
    _, points, rho = frames["bunny_3d"]
    with pytest.raises(ValueError, match="particle_pull"):
        brink.reconstruct_surface(points, rho, surface=surface, particle_pull=True)
