#!/usr/bin/python3
"""Regenerates the tables and figures of docs/surfaces.md: the bunny's surfaces against its
reference mesh, the Enright sphere's volume through the deformation, and their pictures.

    cmake --build build -j2 --target brink_cli surface_bench
    xvfb-run -a /usr/bin/python3 scripts/surfaces/make_surfaces.py             # about 3 min on 2 cores
    xvfb-run -a /usr/bin/python3 scripts/surfaces/make_surfaces.py --figures-only

Inputs: datasets/generated/bunny_114k.ply and enright3d_t*.ply with their JSON sidecars (rho), and
the npm bunny (datasets/make_datasets.sh makes all of them). Tables go between the
`<!-- BEGIN name -->` / `<!-- END name -->` markers of docs/surfaces.md; figures to docs/figures/;
meshes and the reference OBJ to build/surfaces/. Every run is `nice -n 19` with OMP_WAIT_POLICY=passive
(a shared machine); the timings are surface_bench's medians of 5 runs, CPU seconds beside wall-clock
ones.
"""

import argparse
import glob
import json
import math
import os
import re
import subprocess
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
GEN = os.path.join(ROOT, "datasets", "generated")
OUT = os.path.join(ROOT, "build", "surfaces")
DOC = os.path.join(ROOT, "docs", "surfaces.md")
FIG = os.path.join(ROOT, "docs", "figures")
BUNNY = os.path.join(GEN, "bunny_114k.ply")
BUNNY_JS = os.path.join(GEN, "npm", "node_modules", "bunny", "index.js")
ENRIGHT_RADIUS = 0.15  # the sphere of datasets/enright3d.py

sys.path.insert(0, os.path.join(ROOT, "datasets"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))


def rho_of(path):
    with open(path + ".json") as f:
        return float(json.load(f)["rho"])


def run(args):
    print("+ " + " ".join(os.path.relpath(a, ROOT) if a.startswith(ROOT) else a for a in args), flush=True)
    env = dict(os.environ, OMP_WAIT_POLICY="passive")
    return subprocess.run(["nice", "-n", "19"] + args, check=True, capture_output=True, text=True, env=env).stdout


def number(pattern, text):
    m = re.search(pattern, text)
    if not m:
        raise RuntimeError("no match for %r in:\n%s" % (pattern, text))
    return [float(g) for g in m.groups()]


def bench(build, reference, extra, output):
    text = run([os.path.join(build, "bin", "surface_bench"), BUNNY, repr(rho_of(BUNNY)), "--reference", reference,
                "--repeat", "5", "--output", output] + extra)
    print(text)
    row = {}
    row["depth"] = number(r"depth (\d+)", text)[0] if "depth" in text.split("\n")[0] else None
    row["detect"], row["normals"], _, row["surface"] = number(
        r"wall: detect ([\d.]+) s \| normals ([\d.]+) s \(([\d.]+)x detect\) \| surface ([\d.]+) s", text)
    row["detect_cpu"], row["normals_cpu"], _, row["surface_cpu"], row["whole_cpu"], row["ratio_cpu"], row["us"] = \
        number(r"cpu:  detect ([\d.]+) s \| normals ([\d.]+) s \(([\d.]+)x detect\) \| surface ([\d.]+) s \| "
               r"whole ([\d.]+) s = ([\d.]+)x detect \| ([\d.]+) us", text)
    row["ratio"] = number(r"whole [\d.]+ s = ([\d.]+)x detect\n", text)[0]
    row["triangles"], row["closed"], row["manifold"], row["components"] = re.search(
        r"(\d+) triangles, closed (\w+), manifold (\w+), (\d+) components", text).groups()
    row["there"] = number(r"mesh->ref mean ([\d.]+) p95 ([\d.]+) max ([\d.]+)", text)
    row["back"] = number(r"ref->mesh mean ([\d.]+) p95 ([\d.]+) max ([\d.]+)", text)
    row["volume"] = number(r"volume ([+-][\d.]+)% of the reference", text)[0]
    return row


def bunny_table(build):
    from reference_mesh import write_obj
    reference = os.path.join(OUT, "bunny_reference.obj")
    write_obj(BUNNY_JS, reference)
    rows = [
        ("APSS in the band (default), 1 thread", bench(build, reference, ["--threads", "1", "--surface", "apss"],
                                                       os.path.join(OUT, "bunny_apss.ply"))),
        ("APSS in the band (default), 2 threads", bench(build, reference, ["--threads", "2", "--surface", "apss"],
                                                        os.path.join(OUT, "bunny_apss_2.ply"))),
        ("IMLS in the band, 1 thread", bench(build, reference, ["--threads", "1", "--surface", "imls"],
                                             os.path.join(OUT, "bunny_imls.ply"))),
        ("Screened Poisson, depth 8, 1 thread", bench(build, reference, ["--threads", "1", "--surface", "poisson"],
                                                      os.path.join(OUT, "bunny_poisson.ply"))),
        ("Screened Poisson, depth 8, 2 threads", bench(build, reference, ["--threads", "2", "--surface",
                                                                          "poisson"],
                                                       os.path.join(OUT, "bunny_poisson_2.ply"))),
        ("colour field (all particles), 1 thread", bench(build, reference, ["--threads", "1", "--surface",
                                                                            "colorfield"],
                                                         os.path.join(OUT, "bunny_colorfield.ply"))),
    ]
    lines = ["| surface | mesh -> ref mean / p95 / max | ref -> mesh mean / p95 / max | volume | closed, "
             "manifold, components | detect / normals / surface, wall s (CPU s) | whole / detect (CPU) | "
             "us per particle and core |",
             "|---|---|---|---|---|---|---|---|"]
    for name, r in rows:
        colour = "colour" in name
        times = ("- / - / %.2f (%.2f)" % (r["surface"], r["surface_cpu"]) if colour else
                 "%.3f / %.3f / %.2f (%.3f / %.3f / %.2f)" % (r["detect"], r["normals"], r["surface"],
                                                            r["detect_cpu"], r["normals_cpu"], r["surface_cpu"]))
        lines.append("| %s | %.3f / %.3f / %.2f | %.3f / %.3f / %.2f | %+.2f%% | %s, %s, %s | %s | %s | %.1f |" % (
            name, *r["there"], *r["back"], r["volume"], r["closed"], r["manifold"], r["components"], times,
            "-" if colour else "%.1fx (%.1fx)" % (r["ratio"], r["ratio_cpu"]), r["us"]))
    return "\n".join(lines) + "\n"


def enright_table(build):
    frames = sorted(glob.glob(os.path.join(GEN, "enright3d_t*.ply")),
                    key=lambda p: float(re.search(r"_t([\d.]+)\.ply$", p).group(1)))
    frames = [f for f in frames if "1904k" not in f]
    if not frames:
        return "(no Enright frames: run datasets/make_datasets.sh)\n"
    rho = rho_of(frames[0])
    text = run([os.path.join(build, "bin", "brink"), "reconstruct"] + frames +
               ["--output-dir", os.path.join(OUT, "enright"), "--rho", repr(rho), "--threads", "2"])
    print(text)
    exact = 4.0 / 3.0 * math.pi * ENRIGHT_RADIUS ** 3
    lines = ["| t | boundary particles | triangles | closed manifold | components | volume / sphere's | "
             "volume / t = 0 mesh's |",
             "|---|---|---|---|---|---|---|"]
    first = None
    for line in text.strip().split("\n"):
        if line.startswith("total:"):  # the sequence's summary line
            continue
        t = re.search(r"_t([\d.]+)\.ply:", line).group(1)
        boundary = re.search(r"(\d+) boundary", line).group(1)
        triangles, state, comps, volume = re.search(
            r"(\d+) triangles, (closed manifold|closed|NOT closed), (\d+) components?, volume ([\d.e+-]+)", line).groups()
        first = first or float(volume)
        lines.append("| %s | %s | %s | %s | %s | %.4f | %.4f |" % (
            t, boundary, triangles, "yes" if state == "closed manifold" else state, comps, float(volume) / exact,
            float(volume) / first))
    return "\n".join(lines) + "\n"


def replace_block(text, name, body):
    pat = re.compile(r"(<!-- BEGIN %s -->\n).*?(<!-- END %s -->)" % (name, name), re.S)
    if not pat.search(text):
        raise RuntimeError("docs/surfaces.md has no block " + name)
    return pat.sub(lambda m: m.group(1) + body + m.group(2), text)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--build", default=os.path.join(ROOT, "build"))
    p.add_argument("--figures-only", action="store_true")
    args = p.parse_args()
    for need in (BUNNY, BUNNY_JS):
        if not os.path.exists(need):
            sys.exit("missing %s: run datasets/make_datasets.sh first" % os.path.relpath(need, ROOT))
    os.makedirs(OUT, exist_ok=True)
    os.makedirs(FIG, exist_ok=True)
    if not args.figures_only:
        bunny = bunny_table(args.build)
        enright = enright_table(args.build)
        with open(DOC) as f:
            doc = f.read()
        doc = replace_block(doc, "bunny", bunny)
        doc = replace_block(doc, "enright", enright)
        with open(DOC, "w") as f:
            f.write(doc)
        print(bunny + "\n" + enright)
    run([os.path.join(args.build, "bin", "brink"), "detect", BUNNY, "-o", os.path.join(OUT, "bunny_normals.ply"),
         "--rho", repr(rho_of(BUNNY)), "--normals", "--boundary-only", "-q"])
    import render
    render.bunny_figure(OUT, os.path.join(FIG, "surfaces_bunny.png"), rho_of(BUNNY))
    render.enright_figure(os.path.join(OUT, "enright"), os.path.join(FIG, "surfaces_enright.png"))


if __name__ == "__main__":
    main()
