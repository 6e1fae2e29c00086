"""The meshes that the checkers users run accept (issue 26, item 2): Open3D's is_watertight() (edge and
vertex manifold, no self-intersecting pair), CGAL's exact test, no zero-area or near-degenerate
triangle, min angle >= 5 degrees; and inspect_mesh's quality figures against numpy's."""
import re

import numpy as np
import pytest

import brink

from conftest import requires, run_cli

o3d_checks = pytest.importorskip("open3d_checks")


@pytest.fixture(scope="module")
def bunny(frames):
    path, points, rho = frames["bunny_3d"]
    return path, points, rho, brink.detect(points, rho)


def angles_and_edges(vertices, triangles):
    p = np.asarray(vertices)[np.asarray(triangles)]
    lengths = np.stack([np.linalg.norm(p[:, (k + 1) % 3] - p[:, k], axis=1) for k in range(3)], axis=1)
    a, b, c = lengths[:, 1], lengths[:, 2], lengths[:, 0]  # opposite corners 0, 1, 2
    cosines = [(b * b + c * c - a * a) / (2 * b * c), (a * a + c * c - b * b) / (2 * a * c),
               (a * a + b * b - c * c) / (2 * a * b)]
    return np.degrees(np.arccos(np.clip(np.stack(cosines, axis=1), -1, 1))), lengths


def lattice_grid():
    """numpy.mgrid[0:10, 0:10, 0:10] at rho 1.3: 138 zero-area triangles of 9,216 before (issue 26)."""
    return np.mgrid[0:10, 0:10, 0:10].reshape(3, -1).T.astype(np.float64), 1.3


def expect_accepted(mesh, min_angle=5.0):
    vertices, triangles = np.asarray(mesh.vertices), np.asarray(mesh.triangles)
    verdict = o3d_checks.open3d_verdict(vertices, triangles)
    assert verdict == {"edge_manifold": True, "vertex_manifold": True, "self_intersecting_pairs": 0,
                       "watertight": True}
    top = brink.inspect_mesh(mesh)
    assert top["manifold"] and top["watertight"]
    assert top["zero_area_triangles"] == 0 and top["near_degenerate_triangles"] == 0
    assert top["self_intersecting_pairs"] == 0
    angles, lengths = angles_and_edges(vertices, triangles)
    assert top["min_angle_degrees"] == pytest.approx(angles.min(), abs=1e-6)
    assert top["shortest_edge_ratio"] == pytest.approx(lengths.min() / np.median(lengths), rel=1e-3)
    if min_angle is not None:
        assert angles.min() >= min_angle
    return top


def test_bundled_bunny_is_accepted(bunny):
    _, points, rho, flags = bunny
    top = expect_accepted(brink.reconstruct_surface(points, rho, is_boundary=flags))
    assert top["euler_characteristic"] == 2  # no handle since the fits take the planes' normals (issue 26)


def test_lattice_aligned_grid_is_accepted():
    points, rho = lattice_grid()
    top = expect_accepted(brink.reconstruct_surface(points, rho))
    assert top["euler_characteristic"] == 2


@requires("open3d")
@pytest.mark.parametrize("case", ["bunny", "grid"])
def test_poisson_meshes_are_accepted(bunny, case):
    # Screened Poisson's octree is not one grid: its slivers go, its smallest angles stay near 3 to 8
    # degrees, so the angle is not asked for here.
    if case == "bunny":
        _, points, rho, flags = bunny
    else:
        (points, rho), flags = lattice_grid(), None
    mesh = brink.reconstruct_surface(points, rho, is_boundary=flags, surface="poisson")
    expect_accepted(mesh, min_angle=None)


def test_quality_of_a_sliver_and_of_crossing_cubes():
    # A unit cube, then the same with a vertex 1e-4 from a corner on one face's diagonal.
    corners = np.array([[x, y, z] for z in (0, 1) for y in (0, 1) for x in (0, 1)], dtype=float)
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    cube = np.array([t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))])
    top = brink.inspect_mesh(corners, cube)
    assert top["min_angle_degrees"] == pytest.approx(45) and top["shortest_edge_ratio"] == pytest.approx(1)
    assert top["watertight"] and top["self_intersecting_pairs"] == 0
    assert brink.inspect_mesh(corners, cube, self_intersections=False)["self_intersecting_pairs"] is None
    split = np.vstack([corners, [[1e-4, 1e-4, 0]]])
    sliver = np.vstack([[[0, 2, 8], [8, 2, 3], [8, 3, 1], [0, 8, 1]], cube[2:]])
    top = brink.inspect_mesh(split, sliver)
    angles, lengths = angles_and_edges(split, sliver)
    assert top["manifold"] and top["near_degenerate_triangles"] == int((angles.min(axis=1) < 1).sum()) == 2
    assert top["min_angle_degrees"] == pytest.approx(angles.min(), abs=1e-6)
    # Two cubes through each other: manifold, but not watertight for CGAL nor for Open3D.
    two = np.vstack([corners, corners + [0.5, 0.25, 0.25]])
    crossing = np.vstack([cube, cube + 8])
    top = brink.inspect_mesh(two, crossing)
    assert top["manifold"] and top["self_intersecting_pairs"] > 0 and not top["watertight"]
    assert o3d_checks.open3d_verdict(two, crossing)["self_intersecting_pairs"] > 0


def test_open3d_pieces_find_what_the_whole_call_finds(bunny):
    # The quadratic whole-mesh call on a piece of the bunny's mesh with its slivers made worse: every
    # vertex moved by up to a fifth of the median edge, so that triangles cross (a tenth left none
    # once the sliver removal ran cube by cube: the shortest edge is 0.17 of the median).
    _, points, rho, flags = bunny
    mesh = brink.reconstruct_surface(points, rho, is_boundary=flags)
    vertices, triangles = np.asarray(mesh.vertices), np.asarray(mesh.triangles)
    keep = vertices[triangles].mean(axis=1)[:, 2] < np.percentile(vertices[:, 2], 15)
    part = triangles[keep]
    _, lengths = angles_and_edges(vertices, part)
    moved = vertices + np.random.default_rng(1).uniform(-0.2, 0.2, vertices.shape) * np.median(lengths)
    whole = {tuple(sorted(map(int, p))) for p in
             np.asarray(o3d_checks.legacy_mesh(moved, part).get_self_intersecting_triangles())}
    assert whole  # the test needs some
    assert o3d_checks.self_intersecting_pairs(moved, part, per_piece=300) == whole


def test_cli_summary_reports_the_quality(bunny, cli, tmp_path):
    path, points, rho, flags = bunny
    top = brink.inspect_mesh(brink.reconstruct_surface(points, rho, is_boundary=flags))
    code, out, err = run_cli(cli, "reconstruct", path, "-o", tmp_path / "m.ply", "--rho", repr(rho))
    assert code == 0, err
    angle = float(re.search(r"min angle ([0-9.]+) deg", out).group(1))
    assert angle == pytest.approx(top["min_angle_degrees"], rel=1e-2)
    assert "0 zero-area" in out and "self-intersections not checked" in out
    code, out, err = run_cli(cli, "reconstruct", path, "-o", tmp_path / "m.ply", "--rho", repr(rho), "--check-mesh")
    assert code == 0, err
    assert "0 self-intersecting" in out
