#!/usr/bin/env python3
"""What the checkers users run say about brink's surfaces, and how close they lie to the particles.

    /usr/bin/python3 scripts/surfaces/mesh_quality.py PARTICLES RHO [--surface apss|poisson|colorfield]
        [--mesh M.ply]  # check a mesh already made instead of reconstructing one
        [--row]  # one markdown row instead: frame | triangles | Euler | min angle | Open3D | CGAL pairs

Reconstructs PARTICLES with brink's Python module (the defaults) unless --mesh is given, then prints one
line: Open3D's is_watertight / is_edge_manifold / is_vertex_manifold and its self-intersecting pairs,
CGAL's exact verdict (brink.inspect_mesh), the smallest triangle angle, the shortest / median edge, and the
distances (units of rho, mean / p95 / max) from the boundary particles to the mesh (Open3D's
RaycastingScene) and from the mesh's vertices and triangle centres to the nearest boundary particle.
Never run by the tests (Open3D's checks take seconds on large meshes); the tests check the same
properties on smaller sets.
"""
import argparse
import os
import sys

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
os.environ.setdefault("OMP_NUM_THREADS", "2")

import numpy as np  # noqa: E402
import open3d as o3d  # noqa: E402
from scipy.spatial import cKDTree  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "build", "python"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "python", "tests"))
import brink  # noqa: E402
from open3d_checks import open3d_verdict  # noqa: E402


def angles_and_edges(vertices, triangles):
    p = vertices[triangles]
    edges = np.stack([p[:, 1] - p[:, 0], p[:, 2] - p[:, 1], p[:, 0] - p[:, 2]], axis=1)
    lengths = np.linalg.norm(edges, axis=2)
    angles = []
    for k in range(3):
        a, b = -edges[:, (k + 2) % 3], edges[:, k]  # the two edges leaving corner k
        cosine = np.einsum("ij,ij->i", a, b) / np.maximum(lengths[:, (k + 2) % 3] * lengths[:, k], 1e-300)
        angles.append(np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0))))
    return np.stack(angles, axis=1), lengths


def stats(d, rho):
    d = np.asarray(d) / rho
    return f"{d.mean():.4f} / {np.percentile(d, 95):.4f} / {d.max():.4f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("particles")
    ap.add_argument("rho", type=float)
    ap.add_argument("--surface", default="apss")
    ap.add_argument("--mesh", help="a mesh to check instead of reconstructing one")
    ap.add_argument("--write", help="write the reconstructed mesh here")
    ap.add_argument("--row", action="store_true",
                    help="one row of docs/surfaces.md's checker tables (frame, triangles, Euler, min angle, Open3D "
                         "watertight and pairs, CGAL's pairs)")
    a = ap.parse_args()
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)

    points, _ = brink.read(a.particles)
    flags = brink.detect(points, a.rho)
    boundary = points[np.asarray(flags, dtype=bool)]
    if a.mesh:
        m = o3d.io.read_triangle_mesh(a.mesh)
        vertices, triangles = np.asarray(m.vertices), np.asarray(m.triangles)
    else:
        if a.surface == "colorfield":
            mesh = brink.colorfield_surface(points, a.rho)
        else:
            mesh = brink.reconstruct_surface(points, a.rho, is_boundary=flags, surface=a.surface)
        vertices, triangles = np.asarray(mesh.vertices), np.asarray(mesh.triangles)
        if a.write:
            brink.write_mesh(a.write, mesh)
    top = brink.inspect_mesh(vertices, triangles)
    m = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(vertices), o3d.utility.Vector3iVector(triangles))
    verdict = open3d_verdict(vertices, triangles)
    angles, lengths = angles_and_edges(vertices, triangles)
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.t.geometry.TriangleMesh.from_legacy(m))
    to_mesh = scene.compute_distance(o3d.core.Tensor(boundary.astype(np.float32))).numpy()
    centres = vertices[triangles].mean(axis=1)
    to_particles, _ = cKDTree(boundary).query(np.vstack([vertices, centres]))
    if a.row:
        print(f"| {os.path.basename(a.particles)} | {len(triangles):,} | {top['euler_characteristic']} | "
              f"{angles.min():.2f} | {'yes' if verdict['watertight'] else 'no'} "
              f"({verdict['self_intersecting_pairs']}) | {top['self_intersecting_pairs']} |")
        return
    print(f"{a.particles} ({a.mesh or a.surface}): {len(triangles)} triangles, euler {top['euler_characteristic']}; "
          f"open3d watertight {verdict['watertight']}, edge manifold {verdict['edge_manifold']}, "
          f"vertex manifold {verdict['vertex_manifold']}, self-intersecting pairs {verdict['self_intersecting_pairs']}; "
          f"min angle {angles.min():.2f} deg, shortest / median edge {lengths.min() / np.median(lengths):.3g}, "
          f"triangles with an edge < 1e-3 median {int((lengths.min(axis=1) < 1e-3 * np.median(lengths)).sum())}; "
          f"particles -> mesh {stats(to_mesh, a.rho)}, mesh -> particles {stats(to_particles, a.rho)} (rho)")
    for key in ("min_angle_degrees", "shortest_edge_ratio", "zero_area_triangles", "near_degenerate_triangles",
                "self_intersecting_pairs"):
        if key in top:
            print(f"  inspect_mesh {key}: {top[key]}")


if __name__ == "__main__":
    main()
