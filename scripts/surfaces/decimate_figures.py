#!/usr/bin/python3
"""The decimation figures of docs/surfaces.md: for one particle file, the undecimated mesh and
`--decimate D` meshes, as `brink reconstruct --json` wrote them, measured: triangles before / after,
the decimate stage's wall time and the CPU time it adds to the whole run, the largest distance both
ways in rho (Open3D's distance queries from 200,000 area-weighted points of one mesh to the other, and
from every input vertex to the result), the volume change and the smallest angle. Makes the meshes
first unless they are there:

    /usr/bin/python3 scripts/surfaces/decimate_figures.py BRINK PARTICLES RHO OUTDIR D1 [D2 ...]

(BRINK: build/bin/brink; it runs `reconstruct PARTICLES -o OUTDIR/full.ply --rho RHO --threads 1 --json`
and the same with `--decimate D` for each D.) Prints a Markdown table."""
import json
import os
import resource
import subprocess
import sys

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
import numpy as np  # noqa: E402
import open3d as o3d  # noqa: E402

o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python", "tests"))
from mesh_samples import distances_to, surface_samples  # noqa: E402


def made(brink, particles, rho, outdir, name, extra):
    mesh, summary = os.path.join(outdir, name + ".ply"), os.path.join(outdir, name + ".json")
    cpu = os.path.join(outdir, name + ".cpu")
    if not (os.path.exists(mesh) and os.path.exists(summary) and os.path.exists(cpu)):
        before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
        with open(summary, "w") as out:
            subprocess.run([brink, "reconstruct", particles, "-o", mesh, "--rho", repr(rho), "--threads", "1",
                            "--json"] + extra, stdout=out, check=True)
        with open(cpu, "w") as out:
            out.write(repr(resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime - before))
    with open(summary) as f:
        frame = json.loads(f.readline())
    with open(cpu) as f:
        frame["cpu"] = float(f.read())
    m = o3d.io.read_triangle_mesh(mesh)
    return np.asarray(m.vertices), np.asarray(m.triangles), frame


def samples(vertices, triangles):
    return surface_samples(vertices, triangles, count=200000, seed=3)


def max_distance(points, vertices, triangles):
    """The largest distance from the points to the mesh."""
    return float(distances_to(vertices, triangles, points).max())


def main(brink, particles, rho, outdir, *bounds):
    rho = float(rho)
    os.makedirs(outdir, exist_ok=True)
    v0, t0, f0 = made(brink, particles, rho, outdir, "full", [])
    print(f"{os.path.basename(particles)}, rho {rho}: undecimated {len(t0):,} triangles, "
          f"min angle {f0['mesh']['min_angle_degrees']:.2f} deg, surface stage {f0['stages'].get('apss', 0):.3f} s")
    print("| --decimate | triangles | kept | decimate stage, wall (s) | decimate, CPU (s) | decimated -> input max "
          "| input vertices -> decimated max | input -> decimated max | volume change | min angle |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    s0 = samples(v0, t0)
    for d in bounds:
        v, t, f = made(brink, particles, rho, outdir, "d" + d, ["--decimate", d])
        there = max_distance(samples(v, t), v0, t0) / rho
        vertices_back = max_distance(v0, v, t) / rho
        back = max_distance(s0, v, t) / rho
        change = f["mesh"]["volume"] / f0["mesh"]["volume"] - 1
        print(f"| {d} | {len(t0):,} -> {len(t):,} | {100 * len(t) / len(t0):.1f}% | {f['stages']['decimate']:.2f} "
              f"| {f['cpu'] - f0['cpu']:.2f} | {there:.4f} rho | {vertices_back:.4f} rho | {back:.4f} rho "
              f"| {100 * change:+.3f}% | {f['mesh']['min_angle_degrees']:.2f} deg |")


if __name__ == "__main__":
    if len(sys.argv) < 6:
        sys.exit(__doc__)
    main(*sys.argv[1:])
