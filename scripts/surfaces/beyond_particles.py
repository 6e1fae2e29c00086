#!/usr/bin/python3
"""How far a reference surface lies beyond its own boundary particles: for points of the reference (its
vertices and 400,000 random points), the distance outside the convex hull of the boundary particles
within 1.5 rho. A mesh that stays within that hull (one that interpolates its particles there, with no
plane extrapolated past them) is at least that far from the reference point, so the largest of these
bounds what any such reconstruction can reach on the reference -> mesh side. Only points farther than
--floor rho from every boundary particle are tried (the hull holds its particles, so a point nearer one
lies less far outside it). Prints the count over each of 0.15 / 0.2 / 0.25 rho, the max, and the
largest places at least 3 rho apart.

    PYTHONPATH=build/python /usr/bin/python3 scripts/surfaces/beyond_particles.py REFERENCE PARTICLES RHO [--top N]
"""

import argparse
import os

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
import numpy as np  # noqa: E402
import open3d as o3d  # noqa: E402
from scipy.spatial import cKDTree  # noqa: E402

import brink  # noqa: E402
from mesh_accuracy import load  # noqa: E402
from where_max import beyond_hull  # noqa: E402

o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("reference")
    parser.add_argument("particles")
    parser.add_argument("rho", type=float)
    parser.add_argument("--floor", type=float, default=0.15, help="rho (default 0.15)")
    parser.add_argument("--top", type=int, default=6)
    parser.add_argument("--threads", type=int, default=2)
    a = parser.parse_args()
    ref, _, _ = load(a.reference)
    points = np.asarray(brink.read(a.particles).points)
    boundary = points[np.asarray(brink.detect(points, a.rho, threads=a.threads)).astype(bool)]
    tree = cKDTree(boundary)
    o3d.utility.random.seed(1)
    pts = np.vstack([np.asarray(ref.vertices), np.asarray(ref.sample_points_uniformly(400000).points)])
    gap, _ = tree.query(pts)
    tried = np.where(gap > a.floor * a.rho)[0]
    excess = np.array([beyond_hull(pts[i], boundary, tree, 1.5 * a.rho) for i in tried]) / a.rho
    excess = np.nan_to_num(excess)
    print("%s: %d reference points, %d farther than %.2f rho from every boundary particle" % (
        os.path.basename(a.particles), len(pts), len(tried), a.floor))
    print("beyond the boundary particles' hull (1.5 rho): max %.3f rho; over 0.15 / 0.20 / 0.25 rho: %d / %d / %d"
          % (excess.max(initial=0.0), (excess > 0.15).sum(), (excess > 0.2).sum(), (excess > 0.25).sum()))
    places = []
    for k in np.argsort(-excess):
        if len(places) == a.top or excess[k] <= 0.0:
            break
        if all(np.linalg.norm(pts[tried[k]] - pts[tried[j]]) >= 3.0 * a.rho for j in places):
            places.append(k)
    for k in places:
        print("  %.3f rho at (%.3f, %.3f, %.3f), %.2f rho from the nearest boundary particle"
              % (excess[k], *pts[tried[k]], gap[tried[k]] / a.rho))


if __name__ == "__main__":
    main()
