#!/usr/bin/python3
"""Where a mesh departs most from a reference mesh, both ways, and what lies there: the places of the
largest distances (the mesh's vertices and 400,000 random points of each mesh, Open3D's sampler and
raycasting scene; places at least 3 rho apart), each with the side it lies on, the nearest boundary
particle and how far that particle lies from the mesh, the interior particles within 1.5 rho (none:
a thin part, which the band surface also wraps in an envelope), the widest angle between the
reference's face normals within rho (a crease that a smooth fit rounds off) and how far the place lies
beyond the convex hull of the boundary particles within 1.5 rho (on a reference point: how near any
surface can come that stays within its particles there, interpolating them, without extrapolating
planes past them; on a mesh point: how far the mesh overshoots them). The diagnosis behind
docs/surfaces.md's "Where the largest distances are".

    PYTHONPATH=build/python /usr/bin/python3 scripts/surfaces/where_max.py MESH REFERENCE PARTICLES RHO [--top N]
"""

import argparse
import os

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
import numpy as np  # noqa: E402
import open3d as o3d  # noqa: E402
from scipy.spatial import ConvexHull, QhullError, cKDTree  # noqa: E402

import brink  # noqa: E402
from mesh_accuracy import load, scene  # noqa: E402  (the same mesh loading and distance scene)
from surface_census import enclosed  # noqa: E402  (VTK's inside test: Open3D 0.16.1's answers 0 everywhere)

o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)


def tensor(points):
    return o3d.core.Tensor(np.atleast_2d(points).astype(np.float32))


def crease_angle(ref, ref_scene, centres, radius):
    """The widest angle (degrees) between the reference's face normals within `radius` of the point."""
    normals = np.asarray(ref.triangle_normals)
    tri_centres = np.asarray(ref.vertices)[np.asarray(ref.triangles)].mean(axis=1)
    tree = cKDTree(tri_centres)
    out = []
    for c in centres:
        ids = tree.query_ball_point(c, radius)
        closest = ref_scene.compute_closest_points(tensor(c))["primitive_ids"].numpy()[0]
        ids = set(ids) | {int(closest)}
        n = normals[list(ids)]
        out.append(np.degrees(np.arccos(np.clip((n @ n.T).min(), -1.0, 1.0))))
    return out


def beyond_hull(point, particles, tree, radius):
    """How far `point` lies outside the convex hull of the particles within `radius` (0 inside it)."""
    local = particles[tree.query_ball_point(point, radius)]
    if len(local) < 4:
        return float("nan")
    try:
        hull = ConvexHull(local)
    except QhullError:  # flat or too few: no volume
        return float("nan")
    if (hull.equations[:, :3] @ point + hull.equations[:, 3]).max() <= 0.0:
        return 0.0
    return float(scene(local, hull.simplices).compute_distance(tensor(point)).numpy()[0])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("mesh")
    parser.add_argument("reference")
    parser.add_argument("particles")
    parser.add_argument("rho", type=float)
    parser.add_argument("--top", type=int, default=8)
    parser.add_argument("--threads", type=int, default=2)
    a = parser.parse_args()
    (mesh, _, _), (ref, _, _) = load(a.mesh), load(a.reference)
    ref.compute_triangle_normals()
    points = np.asarray(brink.read(a.particles).points)
    is_boundary = np.asarray(brink.detect(points, a.rho, threads=a.threads)).astype(bool)
    boundary = np.where(is_boundary)[0]
    mesh_scene = scene(np.asarray(mesh.vertices), np.asarray(mesh.triangles))
    ref_scene = scene(np.asarray(ref.vertices), np.asarray(ref.triangles))
    to_mesh = mesh_scene.compute_distance(tensor(points[boundary])).numpy() / a.rho
    boundary_tree, interior_tree = cKDTree(points[boundary]), cKDTree(points[~is_boundary])
    print("boundary particles -> mesh: mean %.4f p95 %.4f max %.3f rho" % (
        to_mesh.mean(), np.percentile(to_mesh, 95), to_mesh.max()))
    o3d.utility.random.seed(1)
    for name, source, other in (("mesh -> reference", mesh, ref_scene), ("reference -> mesh", ref, mesh_scene)):
        pts = np.vstack([np.asarray(source.vertices), np.asarray(source.sample_points_uniformly(400000).points)])
        d = other.compute_distance(tensor(pts)).numpy() / a.rho
        target = ref if other is ref_scene else mesh
        inside = enclosed(np.asarray(target.vertices), np.asarray(target.triangles), pts)
        places = []
        for i in np.argsort(-d):
            if len(places) == a.top:
                break
            if all(np.linalg.norm(pts[i] - pts[j]) >= 3.0 * a.rho for j in places):
                places.append(i)
        creases = crease_angle(ref, ref_scene, pts[places], a.rho)
        print("%s: max %.3f rho" % (name, d.max()))
        for i, crease in zip(places, creases):
            gap, k = boundary_tree.query(pts[i])
            interior = len(interior_tree.query_ball_point(pts[i], 1.5 * a.rho))
            hull = beyond_hull(pts[i], points[boundary], boundary_tree, 1.5 * a.rho) / a.rho
            print("  %.3f rho at (%.3f, %.3f, %.3f), %s the other; nearest boundary particle %d at %.2f rho, "
                  "itself %.3f rho from the mesh; %d interior particles within 1.5 rho; crease %.0f deg; "
                  "%.3f rho beyond the boundary particles' hull"
                  % (d[i], *pts[i], "inside" if inside[i] else "outside", boundary[k], gap / a.rho, to_mesh[k],
                     interior, crease, hull))


if __name__ == "__main__":
    main()
