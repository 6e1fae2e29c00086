#!/usr/bin/python3
"""The table of docs/surfaces.md's "A bunny without creases": on the Loop-subdivided bunnies
(datasets/make_datasets.sh: bunny_smooth_100k and bunny_smooth_113k, each with its reference
NAME_surface.obj), brink's default surface, `--pull-to-particles`, `--surface poisson` and
`--surface colorfield`, and the anchor of issue 26: Open3D's Screened Poisson (depth 8) on brink's
boundary particles with Open3D's PCA normals. Prints a markdown table: mean / p95 / max both ways
(mesh_accuracy.py, the max bounded within 0.005 rho), the volume change, and the CPU seconds of each
brink run (user + system, the whole process).

    cmake --build build -j2 --target brink_cli _brink
    PYTHONPATH=build/python /usr/bin/python3 scripts/surfaces/smooth_bunny.py [--threads 2]
"""

import argparse
import json
import os
import subprocess
import sys

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
import numpy as np  # noqa: E402
import open3d as o3d  # noqa: E402

import brink  # noqa: E402
from mesh_accuracy import accuracy, load  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
GEN = os.path.join(ROOT, "datasets", "generated")
OUT = os.path.join(ROOT, "build", "surfaces")
FRAMES = ("bunny_smooth_100k", "bunny_smooth_113k")
RUNS = (("brink, default", []), ("brink, `--pull-to-particles`", ["--pull-to-particles"]),
        ("brink `--surface poisson` (depth 8, brink's normals)", ["--surface", "poisson"]),
        ("brink `--surface colorfield` (all particles)", ["--surface", "colorfield"]))
ANCHOR = ("Open3D Screened Poisson depth 8, brink's boundary particles with Open3D's PCA normals "
          "(30 neighbours, turned away from the particles within 2 rho)")


def cpu_seconds(command):
    child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(child.pid, 0)
    if status != 0:
        sys.exit("%s failed: %s" % (" ".join(command), child.stderr.read().decode()[-500:]))
    return usage.ru_utime + usage.ru_stime


def pca_poisson(particles, rho, out):
    """Issue 26's best anchor: PCA normals on the boundary particles, each turned away from the mean of
    the particles within 2 rho (the inside), then Open3D's Poisson at depth 8."""
    boundary = particles[np.asarray(brink.detect(particles, rho=rho)).astype(bool)]
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(boundary))
    cloud.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(knn=30))
    all_points = o3d.geometry.KDTreeFlann(o3d.geometry.PointCloud(o3d.utility.Vector3dVector(particles)))
    normals = np.asarray(cloud.normals)
    for i, p in enumerate(boundary):
        _, near, _ = all_points.search_radius_vector_3d(p, 2.0 * rho)
        if np.dot(normals[i], p - particles[np.asarray(near)].mean(axis=0)) < 0.0:
            normals[i] = -normals[i]
    cloud.normals = o3d.utility.Vector3dVector(normals)
    mesh, _ = o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(cloud, depth=8)
    o3d.io.write_triangle_mesh(out, mesh)
    return mesh.is_watertight()


def cell(result):
    (m, r), volume = result
    return "%.4f / %.4f / %.3f, %.4f / %.4f / %.3f (%+.3f%%)" % (m[0], m[1], m[2], r[0], r[1], r[2], volume)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--brink", default=os.path.join(ROOT, "build", "bin", "brink"))
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()
    os.makedirs(OUT, exist_ok=True)
    rows = {name: [] for name, _ in RUNS}
    rows[ANCHOR] = []
    for frame in FRAMES:
        particles_path = os.path.join(GEN, frame + ".ply")
        if not os.path.exists(particles_path):
            sys.exit("%s missing: datasets/make_datasets.sh makes it" % particles_path)
        with open(particles_path + ".json") as f:
            rho = float(json.load(f)["rho"])
        _, RV, RT = load(os.path.join(GEN, frame + "_surface.obj"))
        for k, (name, options) in enumerate(RUNS):
            out = os.path.join(OUT, "%s_%d.ply" % (frame, k))
            seconds = cpu_seconds([args.brink, "reconstruct", particles_path, "--rho", repr(rho), "-o", out,
                                   "-q", "--threads", str(args.threads)] + options)
            _, V, T = load(out)
            rows[name].append("%s, %.2f CPU s" % (cell(accuracy(V, T, RV, RT, rho)), seconds))
        out = os.path.join(OUT, frame + "_pca_poisson.ply")
        watertight = pca_poisson(brink.read(particles_path).points, rho, out)
        _, V, T = load(out)
        rows[ANCHOR].append("%s, Open3D watertight: %s" % (cell(accuracy(V, T, RV, RT, rho)),
                                                          "yes" if watertight else "no"))
    print("| surface | %s |" % " | ".join(FRAMES))
    print("|---|" + "---|" * len(FRAMES))
    for name, cells in rows.items():
        print("| %s | %s |" % (name, " | ".join(cells)))


if __name__ == "__main__":
    main()
