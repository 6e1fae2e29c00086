#!/usr/bin/python3
"""Regenerates the tables and figures of docs/results.md from datasets/generated/, data/ and the
authors' vortex frames, with build/bin/brink.

    /usr/bin/python3 scripts/results/make_results.py --vortex-dir DIR        # everything (minutes)
    /usr/bin/python3 scripts/results/make_results.py --vortex-dir DIR --big  # also the 797K and 1.9M sets
    /usr/bin/python3 scripts/results/make_results.py --figures-only          # the two method figures

DIR holds the authors' 200 single-vortex frames, pdata.1.dat ... pdata.200.dat (from their
repository, marcos-sandim/boundary-detection); only frame 100 is in data/.

Tables go between the `<!-- BEGIN name -->` / `<!-- END name -->` markers of docs/results.md (the
text around them is left alone) and are also printed; figures go to docs/figures/. Every brink
run is `nice -n 19 ... --threads 2` (a shared 2-core machine). rho of every generated file is read
from its JSON sidecar (full precision), so a regenerated dataset is picked up as it is.

Missing inputs: the small generated sets are made by `datasets/make_datasets.sh --small`; the big
ones (double dam break, water crown, bunny 114K, 797K, 1.9M) by `datasets/make_datasets.sh` (11
min); rows whose file is still missing are left out and reported.
"""

import argparse
import glob
import json
import math
import os
import tempfile
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BRINK = os.path.join(ROOT, "build", "bin", "brink")
GEN = os.path.join(ROOT, "datasets", "generated")
VORTEX_RHO = 0.022105
DAM_RHO = 0.038973316441317865
DOC = os.path.join(ROOT, "docs", "results.md")
FIG = os.path.join(ROOT, "docs", "figures")
METHODS = ["muller", "he", "orthmann", "marrone", "hpr", "exact"]
LABEL = {"muller": "Müller", "he": "He", "orthmann": "Orthmann", "marrone": "Marrone",
         "hpr": "HPR (ours)", "exact": "exact"}

# Table 2 of the paper: MC of Müller, He, Orthmann, Marrone, Ours.
PAPER = {
    "dam": ("2D Dam Break (Fig. 7)", [0.796, 0.795, 0.885, 0.949, 0.978]),
    "vortex": ("Single Vortex (Fig. 8)", [0.256, 0.708, 0.596, 0.873, 0.944]),
    "armadillo": ("Armadillo (Fig. 6a)", [0.000, 0.078, 0.822, 0.947, 0.995]),
    "bunny": ("Bunny (Fig. 6b)", [0.017, 0.027, 0.740, 0.921, 0.994]),
    "crown": ("Water Crown (Fig. 6c)", [0.058, 0.848, 0.931, 0.957, 0.971]),
    "enright": ("Enright (Fig. 6d)", [0.926, 0.938, 0.904, 0.968, 0.989]),
    "ddb": ("Double Dam Break", [0.589, 0.074, 0.919, 0.892, 0.974]),
}


def rel(path):
    return os.path.relpath(path, ROOT)


def sidecar_rho(path):
    with open(path + ".json") as f:
        return float(json.load(f)["rho"])


def brink_json(args, timeout=None):
    cmd = ["nice", "-n", "19", BRINK] + args + ["--threads", "2", "--json"]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True, timeout=timeout).stdout
    return json.loads(out)


def compare(path, rho):
    return {r["method"]: r for r in brink_json(["compare", path, "--rho", repr(rho)])}


def count_particles(path):
    if path.endswith(".ply"):
        with open(path, "rb") as f:
            head = f.read(4096).split(b"end_header")[0].decode("ascii", "replace")
        return int(re.search(r"element vertex (\d+)", head).group(1))
    with open(path) as f:
        return sum(1 for line in f if line.strip() and not line.startswith("#"))


# ---------------------------------------------------------------------------------------------
# Inputs

def table2_cases():
    """(group, label, path, rho, paper key or None, note)."""
    g = lambda name: os.path.join(GEN, name)
    cases = [("2D", "2D dam break t = 0.4 s (`data/`)", os.path.join(ROOT, "data",
                                                                      "dam_break_2d_t0.4.xyz"),
              DAM_RHO, "dam", "PySPH, dx 0.03, rho = h")]
    for p in sorted(glob.glob(g("dam_break_2d_t*.xyz"))):
        t = re.search(r"_t([\d.]+)\.xyz$", p).group(1)
        cases.append(("2D", "2D dam break t = %s s" % t, p, None, "dam", "PySPH"))
    cases += [
        ("2D", "Single vortex, authors' frame 100", os.path.join(ROOT, "data",
                                                                 "sandim_vortex_frame100.dat"),
         VORTEX_RHO, "vortex", "the paper's own data"),
        ("2D", "Single vortex, rings repro, frame 100", g("vortex2d_rings_frame100.xyz"), None,
         "vortex", "`vortex2d.py --sampling rings`"),
        ("2D", "Single vortex, rings repro, frame 50", g("vortex2d_rings_frame050.xyz"), None,
         "vortex", ""),
    ]
    for t in (0, 2, 4, 6, 8):
        cases.append(("2D", "Single vortex, jittered, t = %d" % t, g("vortex2d_t%d.xyz" % t), None,
                      "vortex", "t = 0, 8: undeformed disk" if t in (0, 8) else ""))
    cases += [
        ("2D", "Zalesak disk, turn 0.5", g("zalesak_turn0.5.xyz"), None, None, "Fig. 10, no MC in paper"),
        ("2D", "Zalesak disk, turn 1", g("zalesak_turn1.xyz"), None, None, "Fig. 10, no MC in paper"),
        ("3D", "Bunny, input surface kept (3.6K)", g("bunny_input_surface.ply"), None, "bunny",
         "paper's recipe, coarse npm bunny"),
        ("3D", "Bunny 14K (`data/bunny_volume_14k.ply`)", g("bunny_14k.ply"), None, "bunny",
         "remeshed at 0.25"),
        ("3D", "Bunny 114K", g("bunny_114k.ply"), None, "bunny", "remeshed at 0.1154"),
        ("3D", "Bunny 114K, jittered lattice", g("bunny_lattice_114k.ply"), None, "bunny",
         "no gmsh; rho = 2 spacing"),
        ("3D", "Torus knot 17K (Armadillo stand-in)", g("torus_knot_17k.ply"), None, "armadillo", ""),
        ("3D", "Enright 20K, t = 1.5", g("enright3d_t1.5.ply"), None, "enright", "maximum stretch"),
        ("3D", "Enright 20K, t = 3", g("enright3d_t3.ply"), None, "enright", "back to the sphere"),
    ]
    for p in sorted(glob.glob(g("double_dam_break_275k_t*.ply"))):
        t = re.search(r"_t([\d.]+)\.ply$", p).group(1)
        cases.append(("3D", "Double dam break 275K, t = %s" % t, p, None, "ddb",
                      "t = 0: cubic lattice" if t == "0" else "PySPH"))
    for p in sorted(glob.glob(g("water_crown_297k_t*.ply"))):
        t = re.search(r"_t([\d.]+)\.ply$", p).group(1)
        cases.append(("3D", "Water crown 297K, t = %s" % t, p, None, "crown",
                      "t = 0: cubic lattice" if t == "0" else "PySPH"))
    return cases


def ensure_inputs(big):
    small = ["vortex2d_rings_frame100.xyz", "vortex2d_t4.xyz", "zalesak_turn1.xyz",
             "enright3d_t1.5.ply", "bunny_14k.ply", "torus_knot_17k.ply"]
    large = ["bunny_114k.ply", "double_dam_break_275k_t0.ply", "water_crown_297k_t0.ply"]
    if big:
        large += ["torus_knot_797k.ply", "enright3d_1904k_t1.5.ply"]
    if any(not os.path.exists(os.path.join(GEN, f)) for f in small):
        subprocess.run([os.path.join(ROOT, "datasets", "make_datasets.sh"), "--small"], check=True)
    if any(not os.path.exists(os.path.join(GEN, f)) for f in large):
        subprocess.run([os.path.join(ROOT, "datasets", "make_datasets.sh")], check=True)


# ---------------------------------------------------------------------------------------------
# Tables

def fmt_mc(x):
    return "%.3f" % x


def run_table2():
    rows, missing = [], []
    for group, label, path, rho, key, note in table2_cases():
        if not os.path.exists(path):
            missing.append(rel(path))
            continue
        rho = rho if rho is not None else sidecar_rho(path)
        start = time.time()
        res = compare(path, rho)
        print("  %-45s %8d  %.1f s" % (label, count_particles(path), time.time() - start),
              flush=True)
        rows.append(dict(group=group, label=label, path=rel(path), rho=rho, key=key, note=note,
                         n=count_particles(path), res=res))
    return rows, missing


def md_table2(rows):
    out = ["| Dataset | Particles | rho | Müller | He | Orthmann | Marrone | HPR | exact s | HPR s |"
           " Paper (M / He / O / Ma / Ours) |",
           "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for r in rows:
        res = r["res"]
        mcs = [res[m]["mc"] for m in ("muller", "he", "orthmann", "marrone", "hpr")]
        best = max(mcs)
        cells = [("**%s**" % fmt_mc(x)) if abs(x - best) < 5e-4 else fmt_mc(x) for x in mcs]
        paper = " / ".join("%.3f" % v for v in PAPER[r["key"]][1]) if r["key"] else "-"
        out.append("| %s | %s | %.6g | %s | %.3f | %.3f | %s |" % (
            r["label"], format(r["n"], ","), r["rho"], " | ".join(cells),
            res["exact"]["seconds"], res["hpr"]["seconds"], paper))
    return "\n".join(out)


def md_table2_recall(rows):
    out = ["| Dataset | Müller | He | Orthmann | Marrone | HPR | exact boundary |",
           "|---|---|---|---|---|---|---:|"]
    for r in rows:
        res = r["res"]
        cells = ["%.3f / %.3f" % (res[m]["recall"], res[m]["fpr"])
                 for m in ("muller", "he", "orthmann", "marrone", "hpr")]
        out.append("| %s | %s | %s |" % (r["label"], " | ".join(cells), boundary_share(r)))
    return "\n".join(out)


def boundary_share(r):
    # The exact method's own output counts the rho-boundary; eval of exact against itself has it.
    e = r.get("exact_counts")
    return "%s (%.1f%%)" % (format(e, ","), 100.0 * e / r["n"]) if e is not None else "-"


def exact_counts(rows):
    for r in rows:
        res = brink_json(["eval", os.path.join(ROOT, r["path"]), "--rho", repr(r["rho"]),
                          "--method", "exact"])
        r["exact_counts"] = res["tp"]


def run_big(big):
    """HPR alone (eval, which also runs exact for the score) on the Table 1 sizes."""
    cases = [("Bunny 114K", "bunny_114k.ply"), ("Double dam break 275K, t = 0",
                                                "double_dam_break_275k_t0.ply"),
             ("Water crown 297K, t = 0", "water_crown_297k_t0.ply")]
    if big:
        cases += [("Torus knot 797K (Armadillo 797K)", "torus_knot_797k.ply"),
                  ("Enright 1.9M, t = 1.5", "enright3d_1904k_t1.5.ply")]
    paper = {"bunny_114k.ply": "114K, 0.9 s", "double_dam_break_275k_t0.ply": "275K, 1.6 s",
             "water_crown_297k_t0.ply": "297K, 1.8 s", "torus_knot_797k.ply": "797K, 7.5 s",
             "enright3d_1904k_t1.5.ply": "1904K, 44.7 s"}
    rows = []
    for label, name in cases:
        path = os.path.join(GEN, name)
        if not os.path.exists(path):
            continue
        rho = sidecar_rho(path)
        start = time.time()
        try:
            res = brink_json(["eval", path, "--rho", repr(rho), "--method", "hpr"], timeout=900)
        except subprocess.TimeoutExpired:
            print("  %s: timed out" % label)
            continue
        wall = time.time() - start
        print("  %-40s HPR %.1f s (wall of eval %.1f s)" % (label, res["seconds"], wall), flush=True)
        bd = res["tp"] + res["fn"]
        rows.append("| %s | %s | %.6g | %.3f | %.3f | %.3f | 1:%.1f | %.1f | %s |" % (
            label, format(res["tp"] + res["tn"] + res["fp"] + res["fn"], ","), rho,
            res["recall"], res["fpr"], res["mc"], (res["tp"] + res["tn"] + res["fp"] + res["fn"]
                                                   - bd) / max(bd, 1),
            res["seconds"], paper[name]))
    head = ["| Dataset | Particles | rho | HPR Recall | HPR FPR | HPR MC | Bd:Int (exact) |"
            " HPR s (2 threads) | Paper (Table 1: size, time on 4 cores) |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---|"]
    return "\n".join(head + rows)


def run_vortex(folder):
    frames = []
    for k in range(1, 201):
        path = os.path.join(folder, "pdata.%d.dat" % k)
        frames.append((k, compare(path, VORTEX_RHO)))
    return frames


def md_vortex(frames):
    hpr = [(k, r["hpr"]) for k, r in frames]
    mcs = [h["mc"] for _, h in hpr]
    kmin = min(hpr, key=lambda kh: kh[1]["mc"])
    kmax = max(hpr, key=lambda kh: kh[1]["mc"])
    mean = lambda xs: sum(xs) / len(xs)
    lines = ["| Method | mean MC | min MC (frame) | max MC (frame) | mean Recall | mean FPR |",
             "|---|---:|---:|---:|---:|---:|"]
    for m in ("muller", "he", "orthmann", "marrone", "hpr"):
        vals = [(k, r[m]) for k, r in frames]
        lo = min(vals, key=lambda kv: kv[1]["mc"])
        hi = max(vals, key=lambda kv: kv[1]["mc"])
        lines.append("| %s | %.4f | %.4f (%d) | %.4f (%d) | %.4f | %.4f |" % (
            LABEL[m], mean([v["mc"] for _, v in vals]), lo[1]["mc"], lo[0], hi[1]["mc"], hi[0],
            mean([v["recall"] for _, v in vals]), mean([v["fpr"] for _, v in vals])))
    summary = "\n".join(lines)
    every = ["| Frame | HPR Recall | HPR FPR | HPR MC | Marrone MC | HPR s |",
             "|---:|---:|---:|---:|---:|---:|"]
    for k, r in frames:
        if k == 1 or k % 10 == 0:
            every.append("| %d | %.4f | %.4f | %.4f | %.4f | %.4f |" % (
                k, r["hpr"]["recall"], r["hpr"]["fpr"], r["hpr"]["mc"], r["marrone"]["mc"],
                r["hpr"]["seconds"]))
    stats = dict(mean=mean(mcs), min=kmin[1]["mc"], kmin=kmin[0], max=kmax[1]["mc"], kmax=kmax[0])
    return summary, "\n".join(every), stats


# ---------------------------------------------------------------------------------------------
# Figures

def plot_vortex(frames, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ks = [k for k, _ in frames]
    fig, ax = plt.subplots(figsize=(9, 4.2))
    styles = {"hpr": ("C3", 2.0), "marrone": ("C0", 1.2), "orthmann": ("C2", 1.0),
              "he": ("C1", 1.0), "muller": ("C7", 1.0)}
    for m in ("muller", "he", "orthmann", "marrone", "hpr"):
        c, lw = styles[m]
        ax.plot(ks, [r[m]["mc"] for _, r in frames], color=c, lw=lw, label=LABEL[m])
    ax.axhline(0.944, color="C3", ls=":", lw=1, label="paper, Ours (Table 2): 0.944")
    ax.set_xlabel("authors' frame K (flow time 0.02 min(K, 200 - K); 100 = most stretched)")
    ax.set_ylabel("MC = Recall (1 - FPR)")
    ax.set_xlim(1, 200)
    ax.set_ylim(0, 1.02)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower left", fontsize=8, ncol=2)
    ax.set_title("Single vortex, the authors' 200 frames (1698 particles, rho = 0.022105)")
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def plot_methods(path_in, rho, title, out_png, tmp, xlim=None, ylim=None, size=4.0,
                 legend_loc="upper right"):
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    colours = {0: "#d0d0d0", 1: "#d62728", 2: "#1f77b4", 3: "#ff9f1c"}
    names = {0: "TN", 1: "TP", 2: "FP", 3: "FN"}
    data = {}
    for m in METHODS:
        out = os.path.join(tmp, "%s_%s.xyz" % (os.path.basename(out_png)[:-4], m))
        res = brink_json(["eval", path_in, "--rho", repr(rho), "--method", m, "-o", out])
        data[m] = (np.loadtxt(out), res)
    x0, y0 = data["exact"][0][:, 0], data["exact"][0][:, 1]
    w = (x0.max() - x0.min()) if xlim is None else xlim[1] - xlim[0]
    h = (y0.max() - y0.min()) if ylim is None else ylim[1] - ylim[0]
    fig, axes = plt.subplots(2, 3, figsize=(3 * 4.6, 2 * (4.6 * h / w + 0.35) + 0.5),
                             layout="constrained")
    for ax, m in zip(axes.flat, METHODS):
        a, res = data[m]
        order = np.argsort(a[:, 2] != 0, kind="stable")  # TN first, outcomes on top
        a = a[order]
        ax.scatter(a[:, 0], a[:, 1], c=[colours[int(o)] for o in a[:, 2]], s=size, linewidths=0)
        ax.set_aspect("equal")
        if xlim:
            ax.set_xlim(*xlim)
        if ylim:
            ax.set_ylim(*ylim)
        ax.set_xticks([])
        ax.set_yticks([])
        if m == "exact":
            ax.set_title("exact rho-boundary (ground truth): %d" % res["tp"], fontsize=10)
        else:
            ax.set_title("%s: MC %.3f (R %.3f, FPR %.3f)" % (LABEL[m], res["mc"], res["recall"],
                                                             res["fpr"]), fontsize=10)
    handles = [plt.Line2D([], [], ls="", marker="o", color=colours[o], label=names[o])
               for o in (1, 0, 2, 3)]
    axes.flat[-1].legend(handles=handles, loc=legend_loc, ncol=2, fontsize=9)
    fig.suptitle(title)
    fig.savefig(out_png, dpi=110)
    plt.close(fig)
    return {m: data[m][1] for m in METHODS}


# ---------------------------------------------------------------------------------------------

def replace_block(text, name, body):
    pat = re.compile(r"(<!-- BEGIN %s -->\n).*?(<!-- END %s -->)" % (name, name), re.S)
    if not pat.search(text):
        print("docs/results.md has no block %s; printed only" % name)
        return text
    return pat.sub(lambda m: m.group(1) + body + "\n" + m.group(2), text)


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--big", action="store_true",
                   help="also HPR on torus_knot_797k and enright3d_1904k (minutes, 2+ GB)")
    p.add_argument("--figures-only", action="store_true",
                   help="only the two method-comparison figures (seconds)")
    p.add_argument("--tmp", default=os.path.join(tempfile.gettempdir(), "brink_results"),
                   help="scratch folder for brink's per-particle outputs (default: %(default)s)")
    p.add_argument("--vortex-dir",
                   help="folder with the authors' pdata.1.dat ... pdata.200.dat (required but with "
                   "--figures-only)")
    args = p.parse_args()
    if not args.figures_only:
        if not args.vortex_dir:
            p.error("--vortex-dir is required (the authors' 200 vortex frames; see --help)")
        if not os.path.exists(os.path.join(args.vortex_dir, "pdata.200.dat")):
            p.error("no pdata.200.dat in %s" % args.vortex_dir)
    if not os.path.exists(BRINK):
        sys.exit("build brink first: cmake --build build -j2 --target brink_cli")
    os.makedirs(args.tmp, exist_ok=True)
    os.makedirs(FIG, exist_ok=True)
    ensure_inputs(args.big)
    t0 = time.time()
    blocks = {}
    if args.figures_only:
        figures(args.tmp)
        return 0

    print("Table 2 (compare, all methods):", flush=True)
    rows, missing = run_table2()
    exact_counts(rows)
    blocks["table2"] = md_table2(rows)
    blocks["table2_recall"] = md_table2_recall(rows)
    if missing:
        print("missing, left out: %s" % ", ".join(missing))

    print("Table 1 sizes (HPR):", flush=True)
    blocks["table1"] = run_big(args.big)

    print("Authors' vortex frames:", flush=True)
    frames = run_vortex(args.vortex_dir)
    summary, every, stats = md_vortex(frames)
    blocks["vortex_summary"] = summary
    blocks["vortex_frames"] = every
    plot_vortex(frames, os.path.join(FIG, "vortex_mc.png"))
    with open(os.path.join(args.tmp, "vortex_frames.json"), "w") as f:
        json.dump(frames, f)

    figures(args.tmp)

    for name, body in blocks.items():
        print("\n<!-- %s -->\n%s" % (name, body))
    if os.path.exists(DOC):
        with open(DOC) as f:
            text = f.read()
        for name, body in blocks.items():
            text = replace_block(text, name, body)
        with open(DOC, "w") as f:
            f.write(text)
    print("\ndone in %.0f s" % (time.time() - t0))
    return 0


def figures(tmp):
    print("Figures:", flush=True)
    plot_methods(os.path.join(ROOT, "data", "dam_break_2d_t0.4.xyz"), DAM_RHO,
                 "2D dam break, t = 0.4 s (2278 particles, rho = h = 0.03897), as the paper's Fig. 7",
                 os.path.join(FIG, "dam_break_2d_methods.png"), tmp, size=5.0)
    plot_methods(os.path.join(ROOT, "data", "sandim_vortex_frame100.dat"), VORTEX_RHO,
                 "Single vortex, the authors' frame 100 (1698 particles, rho = 0.022105), "
                 "as the paper's Fig. 8", os.path.join(FIG, "vortex100_methods.png"), tmp,
                 xlim=(0.08, 0.92), ylim=(0.10, 0.93), size=7.0, legend_loc="lower right")


if __name__ == "__main__":
    sys.exit(main())
