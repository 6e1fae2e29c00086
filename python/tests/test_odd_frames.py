"""Odd frames through reconstruct, the CLI and Python alike: a closed, manifold mesh that crosses
itself nowhere, or brink's own error and no file; never an open mesh, a crash or a half-written file.
The same bytes at 1 and 3 threads. Found by a sweep of odd inputs (session 26): rho below the spacing
gave an open mesh with exit 0, a frame of one droplet an error about a plane, and Screened Poisson 1e7
from the origin an open mesh."""
import json

import numpy as np
import pytest

import brink
from conftest import requires, run_cli


def lattice(nx, ny, nz):
    return np.stack(np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij"), -1).reshape(-1, 3) * 1.0


def ball(radius):
    n = 2 * int(radius) + 1
    p = lattice(n, n, n)
    return p[np.linalg.norm(p - radius, axis=1) < radius]


def two_overlapping_balls():
    b = ball(5.0)
    return np.concatenate([b, b + [9.6, 0.0, 0.0]])


# name -> (points, rho, options, expected: None for a mesh, else a piece of the error)
CASES = {
    "rho_below_spacing": (two_overlapping_balls(), "0.6", [], "the mesh would be open"),
    "rho_below_spacing_refined": (two_overlapping_balls(), "0.6", ["--refine-rims", "--pull-to-particles"],
                                  "the mesh would be open"),
    "one_droplet_of_sheets": (lattice(2, 2, 3), "3", [], None),
    "twelve_random_auto": (np.random.default_rng(7).uniform(0, 2, (12, 3)), "auto", [], None),
    "far_from_origin": (lattice(8, 8, 8) + 1e7, "1.5", [], None),
    "far_from_origin_refined": (lattice(8, 8, 8) + 1e7, "1.5", ["--refine-rims", "--pull-to-particles"], None),
    "tripled_points": (np.repeat(lattice(6, 6, 6), 3, axis=0), "1.5", ["--refine-rims"], None),
    "rod": (lattice(20, 2, 2), "1.5", ["--pull-to-particles"], None),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_a_closed_mesh_or_brinks_error(cli, tmp_path, name):
    points, rho, options, error = CASES[name]
    path = tmp_path / f"{name}.xyz"
    np.savetxt(path, points, fmt="%.17g")
    outputs = []
    for threads in (1, 3):
        out = tmp_path / f"{name}_{threads}.ply"
        code, stdout, err = run_cli(cli, "reconstruct", path, "--rho", rho, "-o", out, "--threads", threads, "--json",
                                    "--check-mesh", *options)
        if error is not None:
            assert code == 1 and error in err, err
            assert not out.exists()
            continue
        assert code == 0, err
        mesh = [json.loads(line) for line in stdout.splitlines() if '"frame"' in line][0]["mesh"]
        assert mesh["closed"] and mesh["manifold"], mesh
        assert mesh["self_intersecting_pairs"] == 0, mesh
        outputs.append(out.read_bytes())
    if error is None:
        assert outputs[0] == outputs[1]
    # Python: the same answer.
    points = brink.read(path).points
    kwargs = dict(refine_rims="--refine-rims" in options, particle_pull="--pull-to-particles" in options)
    rho_value = rho if rho == "auto" else float(rho)
    if error is not None:
        with pytest.raises(ValueError, match=error):
            brink.reconstruct_surface(points, rho=rho_value, **kwargs)
    else:
        mesh = brink.reconstruct_surface(points, rho=rho_value, **kwargs)
        topology = brink.inspect_mesh(mesh.vertices, mesh.triangles)
        assert topology["closed"] and topology["manifold"] and topology["self_intersecting_pairs"] == 0


@requires("open3d")
def test_screened_poisson_far_from_the_origin_is_the_ball_at_it(tmp_path):
    near = ball(6.0)
    meshes = []
    for shift in (0.0, 1e7):
        mesh = brink.reconstruct_surface(near + shift, rho=1.5, surface="poisson")
        meshes.append((np.asarray(mesh.vertices) - shift, brink.inspect_mesh(mesh.vertices, mesh.triangles)))
    (a, ta), (b, tb) = meshes
    assert tb["closed"] and tb["manifold"] and tb["euler_characteristic"] == 2
    assert tb["volume"] == pytest.approx(ta["volume"], rel=1e-6)
    assert np.abs(np.sort(a, axis=0) - np.sort(b, axis=0)).max() < 0.01
