#!/usr/bin/python3
"""Distances between a mesh and a reference mesh, both ways, in units of rho: mean / p95 over 200,000
random points of each (by area, a fixed seed) to the other (Open3D's raycasting scene), the max bounded
from both sides (below: the largest distance found; above: that plus how far any point of a triangle
can lie from its nearest sample, the distance being 1-Lipschitz; the triangles that could hold a larger
one are sampled finer until the two bounds are within --tolerance rho), and the enclosed volume against
the reference's. The figures of "The fits' normals" and "Where the largest distances are" in
docs/surfaces.md.

    /usr/bin/python3 scripts/surfaces/mesh_accuracy.py MESH REFERENCE RHO [--tolerance 0.005]
"""

import argparse
import os
import sys

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
import numpy as np  # noqa: E402
import open3d as o3d  # noqa: E402

o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)


def load(path):
    m = o3d.io.read_triangle_mesh(path)
    if len(m.triangles) == 0:
        sys.exit(f"{os.path.basename(sys.argv[0])}: {path}: no triangles read")
    return m, np.asarray(m.vertices), np.asarray(m.triangles)


def scene(vertices, triangles):
    s = o3d.t.geometry.RaycastingScene()
    s.add_triangles(o3d.core.Tensor(vertices.astype(np.float32)), o3d.core.Tensor(triangles.astype(np.uint32)))
    return s


def distance(other, points):
    return other.compute_distance(o3d.core.Tensor(np.ascontiguousarray(points, dtype=np.float32))).numpy()


def volume(vertices, triangles):
    v = vertices[triangles]
    return np.einsum("ij,ij->i", v[:, 0], np.cross(v[:, 1], v[:, 2])).sum() / 6.0


def random_points(vertices, triangles, count, seed=1):
    """`count` points uniform by area (a fixed seed, so a run is repeatable)."""
    v = vertices[triangles]
    area = 0.5 * np.linalg.norm(np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]), axis=1)
    rng = np.random.default_rng(seed)
    t = rng.choice(len(triangles), size=count, p=area / area.sum())
    r1, r2 = rng.random(count), rng.random(count)
    s = np.sqrt(r1)
    return v[t, 0] * (1 - s)[:, None] + v[t, 1] * (s * (1 - r2))[:, None] + v[t, 2] * (s * r2)[:, None]


def grid_points(corners, n):
    """The barycentric grid of n subdivisions on each triangle of `corners` (T x 3 x 3)."""
    ij = [(i, j) for i in range(n + 1) for j in range(n + 1 - i)]
    w = np.array([[(n - i - j) / n, i / n, j / n] for i, j in ij])
    return np.einsum("kc,tcd->tkd", w, corners)


def max_distance(vertices, triangles, other, tolerance):
    """(lower, upper, where): the largest distance from the triangles to `other`, bounded both ways.

    Each triangle's distances lie within (the largest at its grid points) + (its longest edge / n): every
    point of it is that close to a grid point. Triangles whose upper bound is below the best lower bound
    found are done; the others are subdivided twice as finely until the bounds meet."""
    corners = vertices[triangles]
    longest = np.max([np.linalg.norm(corners[:, a] - corners[:, b], axis=1) for a, b in ((0, 1), (1, 2), (2, 0))],
                     axis=0)
    live, n, lower, where = np.arange(len(triangles)), 2, 0.0, None
    while len(live):
        for start in range(0, len(live), max(1, 2000000 // ((n + 1) * (n + 2) // 2))):
            part = live[start:start + max(1, 2000000 // ((n + 1) * (n + 2) // 2))]
            pts = grid_points(corners[part], n)
            d = distance(other, pts.reshape(-1, 3)).reshape(len(part), -1)
            best = d.argmax(axis=1)
            tri_max = d[np.arange(len(part)), best]
            if tri_max.max() > lower:
                k = tri_max.argmax()
                lower, where = float(tri_max[k]), pts[k, best[k]]
            if start == 0:
                upper_of = np.empty(len(live))
            upper_of[start:start + len(part)] = tri_max + longest[part] / n
        keep = upper_of > lower + tolerance
        upper = max(lower, upper_of.max())
        live, n = live[keep], n * 2
        if n > 4096:
            break
    return lower, (max(upper, lower) if len(live) else lower + tolerance), where


def accuracy(mesh_vertices, mesh_triangles, ref_vertices, ref_triangles, rho, samples=200000, tolerance=0.005):
    """Both ways: (mean, p95, max lower, max upper, where) in rho, and the volume change in percent."""
    mesh_scene, ref_scene = scene(mesh_vertices, mesh_triangles), scene(ref_vertices, ref_triangles)
    out = []
    for V, T, other in ((mesh_vertices, mesh_triangles, ref_scene), (ref_vertices, ref_triangles, mesh_scene)):
        d = distance(other, random_points(V, T, samples)) / rho
        lo, hi, where = max_distance(V, T, other, tolerance * rho)
        out.append((d.mean(), np.percentile(d, 95), lo / rho, hi / rho, where))
    return out, 100.0 * (volume(mesh_vertices, mesh_triangles) / volume(ref_vertices, ref_triangles) - 1.0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("mesh")
    parser.add_argument("reference")
    parser.add_argument("rho", type=float)
    parser.add_argument("--tolerance", type=float, default=0.005, help="of the max's two bounds, in rho")
    parser.add_argument("--where", action="store_true", help="also print where each max lies")
    a = parser.parse_args()
    _, V, T = load(a.mesh)
    _, RV, RT = load(a.reference)
    (m, r), vol = accuracy(V, T, RV, RT, a.rho, tolerance=a.tolerance)
    print("%s: mesh->ref %.4f / %.4f / %.3f, ref->mesh %.4f / %.4f / %.3f, volume %+.3f%%" % (
        os.path.basename(a.mesh), m[0], m[1], m[2], r[0], r[1], r[2], vol))
    if a.where:
        for name, x in (("mesh->ref", m), ("ref->mesh", r)):
            print("  %s max in [%.3f, %.3f] rho at (%.3f, %.3f, %.3f)" % (name, x[2], x[3], *x[4]))


if __name__ == "__main__":
    main()
