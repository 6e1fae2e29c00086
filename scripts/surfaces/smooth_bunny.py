#!/usr/bin/python3
"""The table of docs/surfaces.md's "A bunny without creases": on the Loop-subdivided bunnies
(datasets/make_datasets.sh: bunny_smooth_100k and bunny_smooth_113k, each with its reference
NAME_surface.obj), brink's default surface, `--refine-rims`, `--pull-to-particles`, both,
`--surface poisson` and `--surface colorfield`, and the anchor of issue 26: Open3D's Screened Poisson (depth 8) on brink's
boundary particles with Open3D's PCA normals. Prints a markdown table: mean / p95 / max both ways
(mesh_accuracy.py, the max bounded within 0.005 rho), the volume change, and the CPU seconds of each
brink run (user + system, the whole process).

With --rotations N instead: the max both ways of the default, the refinement, the pull and the pull on
finer grids, for each frame turned N times about a random axis by 2 to 10 degrees (a fixed seed), particles and
reference alike: how much of the max is where the grid happens to fall on the ears' rims.

    cmake --build build -j2 --target brink_cli _brink
    PYTHONPATH=build/python /usr/bin/python3 scripts/surfaces/smooth_bunny.py [--threads 2] [--rotations N]
"""

import argparse
import json
import os
import sys

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
import numpy as np  # noqa: E402
import open3d as o3d  # noqa: E402

import brink  # noqa: E402
from mesh_accuracy import accuracy, load  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "datasets"))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from brinkdata.particle_io import write_particles  # noqa: E402
from memory_bench import run_measured  # noqa: E402  ((wall, CPU, peak) of one run; exits on failure)

GEN = os.path.join(ROOT, "datasets", "generated")
OUT = os.path.join(ROOT, "build", "surfaces")
FRAMES = ("bunny_smooth_100k", "bunny_smooth_113k")
RUNS = (("brink, default", []), ("brink, `--refine-rims`", ["--refine-rims"]),
        ("brink, `--pull-to-particles`", ["--pull-to-particles"]),
        ("brink, `--refine-rims --pull-to-particles`", ["--refine-rims", "--pull-to-particles"]),
        ("brink `--surface poisson` (depth 8, brink's normals)", ["--surface", "poisson"]),
        ("brink `--surface colorfield` (all particles)", ["--surface", "colorfield"]))
ANCHOR = ("Open3D Screened Poisson depth 8, brink's boundary particles with Open3D's PCA normals "
          "(30 neighbours, turned away from the particles within 2 rho)")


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


ROTATED = (("default", []), ("refine", ["--refine-rims"]), ("pull", ["--pull-to-particles"]),
           ("pull, cell 0.45", ["--pull-to-particles", "--cell-size", "0.45"]),
           ("pull, cell 0.4", ["--pull-to-particles", "--cell-size", "0.4"]))


def rotation(rng):
    """A rotation about a random axis by 2 to 10 degrees (Rodrigues)."""
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    angle = np.radians(rng.uniform(2.0, 10.0))
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * k @ k, np.degrees(angle)


def rotated(args):
    rng = np.random.default_rng(7)
    print("| frame | turned by | %s |" % " | ".join(name for name, _ in ROTATED))
    print("|---|---|" + "---|" * len(ROTATED))
    for frame in FRAMES:
        path = os.path.join(GEN, frame + ".ply")
        with open(path + ".json") as f:
            rho = float(json.load(f)["rho"])
        points = brink.read(path).points
        _, RV, RT = load(os.path.join(GEN, frame + "_surface.obj"))
        for _ in range(args.rotations):
            turn, degrees = rotation(rng)
            turned = os.path.join(OUT, frame + "_turned.ply")
            write_particles(turned, points @ turn.T)
            cells = []
            for name, options in ROTATED:
                out = os.path.join(OUT, frame + "_turned_mesh.ply")
                run_measured([args.brink, "reconstruct", turned, "--rho", repr(rho), "-o", out, "-q",
                              "--threads", str(args.threads)] + options, None)
                _, V, T = load(out)
                (m, r), _ = accuracy(V, T, RV @ turn.T, RT, rho)
                cells.append("%.3f / %.3f" % (m[2], r[2]))
            print("| %s | %.1f deg | %s |" % (frame, degrees, " | ".join(cells)), flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--brink", default=os.path.join(ROOT, "build", "bin", "brink"))
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--rotations", type=int, default=0)
    args = parser.parse_args()
    os.makedirs(OUT, exist_ok=True)
    if args.rotations > 0:
        return rotated(args)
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
            command = [args.brink, "reconstruct", particles_path, "--rho", repr(rho), "-o", out, "-q",
                       "--threads", str(args.threads)] + options
            _, seconds, _ = run_measured(command, None)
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
