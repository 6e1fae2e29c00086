"""Decimation with a stated bound from Python: brink.decimate_mesh and reconstruct's decimate keyword.
Every input vertex stays within max_error of the result and the result within max_error of the input
(Open3D's distance queries, independent of brink's tracking and of CGAL), Open3D finds it watertight and
not self-intersecting, and kept vertices carry the input's normals and attributes exactly."""
import numpy as np
import pytest

import brink

o3d_checks = pytest.importorskip("open3d_checks")
o3d = o3d_checks.o3d
mesh_samples = pytest.importorskip("mesh_samples")
distance_to = mesh_samples.distances_to


def torus(big=8.0, r=3.0, n=120, m=45):
    u, w = np.meshgrid(2 * np.pi * np.arange(n) / n, 2 * np.pi * np.arange(m) / m, indexing="ij")
    vertices = np.stack([(big + r * np.cos(w)) * np.cos(u), (big + r * np.cos(w)) * np.sin(u), r * np.sin(w)],
                        axis=-1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(n), np.arange(m), indexing="ij")
    a, b = i * m + j, ((i + 1) % n) * m + j
    c, d = ((i + 1) % n) * m + (j + 1) % m, i * m + (j + 1) % m
    triangles = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    return vertices, triangles.astype(np.uint32)


def surface_samples(vertices, triangles):
    return mesh_samples.surface_samples(vertices, triangles, count=50000, seed=5)


def test_torus_within_the_bound_and_watertight():
    vertices, triangles = torus()
    max_error = 0.05
    out = brink.decimate_mesh(vertices, max_error, triangles)
    assert out.stats["triangles_after"] == len(out.triangles) < len(triangles) / 3
    # float32 distances: a margin of float32's rounding at |x| ~ 11.
    d = distance_to(vertices, triangles, surface_samples(out.vertices, out.triangles))
    assert d.max() <= max_error + 1e-5
    back = distance_to(out.vertices, out.triangles, vertices)
    assert back.max() <= max_error + 1e-5 and out.stats["input_vertex_error"] <= max_error
    assert o3d_checks.open3d_verdict(out.vertices, out.triangles) == {
        "edge_manifold": True, "vertex_manifold": True, "self_intersecting_pairs": 0, "watertight": True}
    top = brink.inspect_mesh(out)
    assert top["euler_characteristic"] == 0 and top["components"] == 1
    kept = out.stats["kept_vertices"]
    assert np.array_equal(out.vertices, vertices[kept])


def test_normals_and_attributes_carried_over_through_reconstruct():
    g = np.mgrid[-7:8, -7:8, -7:8].reshape(3, -1).T.astype(np.float64)
    points = g[np.linalg.norm(g, axis=1) <= 6.5]
    rho = 1.5
    speed = points[:, 0] + 2 * points[:, 1]
    full = brink.reconstruct(points, rho, vertex_normals=True, interpolate_attributes={"speed": speed})["mesh"]
    r = brink.reconstruct(points, rho, vertex_normals=True, decimate=0.1,
                          interpolate_attributes={"speed": speed})
    assert [name for name, _ in r["stages"]].count("decimate") == 1
    mesh = r["mesh"]
    assert len(mesh.triangles) < len(full.triangles)
    # Decimating the undecimated mesh by hand gives the same mesh, its normals kept by index.
    by_hand = brink.decimate_mesh(full, 0.1 * rho)
    assert np.array_equal(by_hand.vertices, mesh.vertices) and np.array_equal(by_hand.triangles, mesh.triangles)
    kept = by_hand.stats["kept_vertices"]
    assert np.array_equal(by_hand.normals, full.normals[kept])
    assert np.array_equal(by_hand.attributes["speed"], full.attributes["speed"][kept])
    # reconstruct() decimates before interpolating: the same values at the same vertices.
    assert np.array_equal(mesh.normals, full.normals[kept])
    assert np.array_equal(mesh.attributes["speed"], full.attributes["speed"][kept])
    d = distance_to(full.vertices, full.triangles, surface_samples(mesh.vertices, mesh.triangles))
    assert d.max() <= 0.1 * rho + 1e-5
    assert o3d_checks.open3d_verdict(mesh.vertices, mesh.triangles)["watertight"]


def test_exact_envelope_keeps_both_bounds():
    vertices, triangles = torus(n=48, m=18)
    max_error = 0.05
    fast = brink.decimate_mesh(vertices, max_error, triangles)
    exact = brink.decimate_mesh(vertices, max_error, triangles, exact_envelope=True)
    for out in (fast, exact):
        assert len(out.triangles) < len(triangles)
        assert distance_to(vertices, triangles, surface_samples(out.vertices, out.triangles)).max() <= max_error + 1e-5
        assert distance_to(out.vertices, out.triangles, vertices).max() <= max_error + 1e-5


def test_bad_input_is_refused():
    vertices, triangles = torus(n=20, m=10)
    with pytest.raises(brink.InputError, match="max_error"):
        brink.decimate_mesh(vertices, 0.0, triangles)
    with pytest.raises(brink.InputError, match="closed and manifold"):
        brink.decimate_mesh(vertices, 0.1, triangles[:-1])
    with pytest.raises(brink.InputError, match="decimate"):
        brink.reconstruct(np.random.default_rng(1).random((200, 2)) * 10, 1.0, decimate=0.1)
