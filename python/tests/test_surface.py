"""Normals and surfaces: equal to `brink detect --normals` and `brink reconstruct` bit for bit, closed
meshes, thread-count invariance, errors."""
import numpy as np
import pytest

import brink
from conftest import requires, run_cli


@pytest.fixture(scope="module")
def ball(tmp_path_factory):
    """A jittered lattice ball of radius 7 spacings (about 1400 particles), written for the CLI; rho is
    the spacing. Small enough that a reconstruction takes a fraction of a second."""
    grid = np.stack(np.meshgrid(*[np.arange(-7.0, 8.0)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
    points = grid[np.linalg.norm(grid, axis=1) <= 7] + np.random.default_rng(2).uniform(-0.1, 0.1, (1, 3))
    path = tmp_path_factory.mktemp("ball") / "ball.ply"
    brink.write(path, points)
    return path, points, 1.0, brink.detect(points, 1.0)


@pytest.fixture(scope="module")
def bunny(frames):
    path, points, rho = frames["bunny_3d"]
    return path, points, rho, brink.detect(points, rho)


def test_normals_equal_the_clis_columns(bunny, cli, tmp_path):
    path, points, rho, flags = bunny
    code, _, err = run_cli(cli, "detect", path, "-o", tmp_path / "n.ply", "--rho", repr(rho), "--normals", "-q")
    assert code == 0, err
    _, attributes = brink.read(tmp_path / "n.ply")
    expected = np.column_stack([attributes[name] for name in ("nx", "ny", "nz")])
    normals = brink.boundary_normals(points, flags, rho)
    np.testing.assert_array_equal(normals, expected)
    lengths = np.linalg.norm(normals, axis=1)
    assert np.all(lengths[~flags] == 0)
    assert np.mean(np.abs(lengths[flags] - 1) < 1e-12) > 0.99
    # Outward: on the bunny, boundary normals point away from the centre more often than not.
    outward = np.einsum("ij,ij->i", normals[flags], points[flags] - points.mean(axis=0)) > 0
    assert outward.mean() > 0.8


def test_normals_do_not_depend_on_threads(frames):
    _, points, rho = frames["dam_break_2d"]
    flags = brink.detect(points, rho)
    one = brink.boundary_normals(points, flags, rho, threads=1)
    assert one.shape == (len(points), 2)
    np.testing.assert_array_equal(brink.boundary_normals(points, flags, rho, threads=2), one)


@pytest.mark.parametrize("surface", ["apss", "imls", pytest.param("poisson", marks=requires("open3d"))])
def test_reconstruction_equals_the_clis_mesh_and_is_closed(ball, cli, tmp_path, surface):
    path, points, rho, flags = ball
    code, _, err = run_cli(cli, "reconstruct", path, "-o", tmp_path / "cli.obj", "--rho", repr(rho), "-q",
                           "--surface", surface)
    assert code == 0, err
    mesh = brink.reconstruct_surface(points, rho, surface=surface)
    brink.write_mesh(tmp_path / "py.obj", mesh)
    assert (tmp_path / "py.obj").read_bytes() == (tmp_path / "cli.obj").read_bytes()
    assert mesh.vertices.dtype == np.float64 and mesh.triangles.dtype == np.uint32
    assert mesh.triangles.shape[1] == 3 and mesh.triangles.max() < len(mesh.vertices)
    topology = brink.inspect_mesh(mesh)
    assert topology["closed"] and topology["triangles"] == len(mesh.triangles)
    # One shell, between the balls through the second layer of particles and half a spacing outside.
    assert topology["components"] == 1 and 4 / 3 * np.pi * 6 ** 3 < topology["volume"] < 4 / 3 * np.pi * 7.5 ** 3
    # Given flags and normals explicitly, the same mesh.
    again = brink.reconstruct_surface(points, rho, is_boundary=flags, surface=surface,
                                      normals=brink.boundary_normals(points, flags, rho))
    np.testing.assert_array_equal(again.vertices, mesh.vertices)
    np.testing.assert_array_equal(again.triangles, mesh.triangles)


@requires("open3d")
def test_poisson_mesh_does_not_depend_on_threads(bunny, cli, tmp_path):
    # Open3D's threaded solve changed the mesh from run to run (and crashed at 4 threads on 2 cores):
    # brink solves on one thread, so every thread count and the CLI give the same bytes.
    path, points, rho, flags = bunny
    meshes = [brink.reconstruct_surface(points, rho, is_boundary=flags, surface="poisson", threads=t)
              for t in (1, 2, 4)]
    for mesh in meshes[1:]:
        np.testing.assert_array_equal(mesh.vertices, meshes[0].vertices)
        np.testing.assert_array_equal(mesh.triangles, meshes[0].triangles)
    brink.write_mesh(tmp_path / "py.ply", meshes[0])
    code, _, err = run_cli(cli, "reconstruct", path, "-o", tmp_path / "cli.ply", "--rho", repr(rho), "-q",
                           "--surface", "poisson", "--threads", "3")
    assert code == 0, err
    assert (tmp_path / "py.ply").read_bytes() == (tmp_path / "cli.ply").read_bytes()


def test_colour_field_surface_equals_the_clis(ball, cli, tmp_path):
    path, points, rho, _ = ball
    code, _, err = run_cli(cli, "reconstruct", path, "-o", tmp_path / "cli.obj", "--rho", repr(rho),
                           "--surface", "colorfield", "-q")
    assert code == 0, err
    mesh = brink.colorfield_surface(points, rho)
    brink.write_mesh(tmp_path / "py.obj", mesh.vertices, mesh.triangles)
    assert (tmp_path / "py.obj").read_bytes() == (tmp_path / "cli.obj").read_bytes()
    assert brink.inspect_mesh(mesh)["manifold"]


def test_surface_errors(frames, ball, tmp_path):
    _, points, rho = frames["dam_break_2d"]
    with pytest.raises(ValueError):
        brink.reconstruct_surface(points, rho)  # 2D
    with pytest.raises(ValueError):
        brink.boundary_normals(points, np.zeros(3, bool), rho)  # flag count
    _, ball_points, ball_rho, _ = ball
    with pytest.raises(ValueError, match="surface: unknown value .marching."):
        brink.reconstruct_surface(ball_points, ball_rho, surface="marching")
    with pytest.raises(ValueError, match="band_radius"):
        brink.reconstruct_surface(ball_points, ball_rho, band=0.5)
    with pytest.raises(ValueError):
        brink.inspect_mesh(np.zeros((3, 3)), np.array([[0, 1, 7]]))  # no vertex 7
    with pytest.raises(ValueError):
        brink.write_mesh(tmp_path / "m.xyz", np.zeros((3, 3)), np.array([[0, 1, 2]]))
    # A NaN normal is refused, naming the particle (it used to reach the fit).
    _, _, _, ball_flags = ball
    normals = brink.boundary_normals(ball_points, ball_flags, ball_rho)
    normals[int(np.flatnonzero(ball_flags)[3])] = np.nan
    with pytest.raises(brink.InputError, match=r"the normal of particle \d+ has a non-finite component"):
        brink.reconstruct_surface(ball_points, ball_rho, is_boundary=ball_flags, normals=normals)


def test_stats_count_the_particles_of_a_one_particle_sheet(ball):
    _, points, rho, _ = ball
    assert brink.reconstruct_surface(points, rho).stats["sheet_points"] == 0
    # A film one particle thick: the cap z > 2 of a sphere of radius 8 at spacing 1 (Fibonacci points).
    n = round(4 * np.pi * 64)
    z = 1 - 2 * (np.arange(n) + 0.5) / n
    angle = np.pi * (3 - np.sqrt(5)) * np.arange(n)
    sphere = 8 * np.column_stack([np.sqrt(1 - z * z) * np.cos(angle), np.sqrt(1 - z * z) * np.sin(angle), z])
    film = sphere[sphere[:, 2] > 2]  # rho 1.5 spacings: each particle has its ring of neighbours within rho
    mesh = brink.reconstruct_surface(film, 1.5, is_boundary=np.ones(len(film), bool))
    assert mesh.stats["sheet_points"] == mesh.stats["input_points"] == len(film)
    assert brink.inspect_mesh(mesh)["closed"]
