#!/usr/bin/env python3
"""An Open3D point cloud into brink: np.asarray(pcd.points) is an (N, 3) float64 view of Open3D's own
buffer, which brink reads in place. Colours the boundary particles red and writes the cloud.

Usage: PYTHONPATH=build/python /usr/bin/python3 examples/open3d_cloud.py [CLOUD.ply RHO] [-o OUT.ply]
(default: data/bunny_volume_14k.ply, rho 0.30269443325815193).
"""
import argparse
import os
import pathlib

# Open3D and brink share OpenMP's threads; left spinning between calls (OpenMP's default) they would
# take the cores from each other. Must be set before either library loads.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

import numpy as np  # noqa: E402
import open3d as o3d  # noqa: E402

import brink  # noqa: E402

DATA = pathlib.Path(__file__).resolve().parent.parent / "data"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cloud", nargs="?", default=str(DATA / "bunny_volume_14k.ply"))
    parser.add_argument("rho", nargs="?", type=float, default=0.30269443325815193)
    parser.add_argument("-o", "--output", help="write the coloured cloud here (.ply)")
    parser.add_argument("--threads", type=int, default=0, help="brink's threads (0 = all cores)")
    args = parser.parse_args()

    pcd = o3d.io.read_point_cloud(args.cloud)
    points = np.asarray(pcd.points)
    flags = brink.detect(points, args.rho, threads=args.threads)

    colors = np.where(flags[:, None], [0.9, 0.1, 0.1], [0.7, 0.7, 0.7])
    pcd.colors = o3d.utility.Vector3dVector(colors)
    surface = pcd.select_by_index(np.flatnonzero(flags))  # the boundary particles as a cloud of their own
    print("%s: %d points, %d boundary; boundary extent %s" % (
        os.path.basename(args.cloud), len(points), len(surface.points),
        np.round(surface.get_max_bound() - surface.get_min_bound(), 3)))
    if args.output:
        o3d.io.write_point_cloud(args.output, pcd)


if __name__ == "__main__":
    main()
