#!/usr/bin/python3
"""Regenerates the tables and figures of docs/surfaces_2d.md: Zalesak's disk after one turn against the
analytic slotted disk (the paper's Fig. 10) for each implicit field, the authors' vortex frames and the
PySPH dam break as pictures, and the curve stage's time beside detection.

    cmake --build build -j2 --target curve_report curve_bench
    /usr/bin/python3 scripts/surfaces/make_curves_2d.py [--vortex-dir DIR] [--figures-only]

Inputs: data/zalesak_turn1.xyz, data/sandim_vortex_frame100.dat, data/dam_break_2d_t0.4.xyz (in the
repository); --vortex-dir: the authors' single-vortex frames pdata.K.dat (repository
marcos-sandim/boundary-detection, data/vortex-spin), for the frames 25, 50, 75 and 200 as well. Tables go
between the `<!-- BEGIN name -->` / `<!-- END name -->` markers of docs/surfaces_2d.md; figures to
docs/figures/curves_*.png (matplotlib, Agg: drawn offscreen) from the .vtk files that curve_report
wrote, read back with VTK's reader; the curves to build/curves/. Every run is `nice -n 19 ... --threads
2` (a shared machine).
"""

import argparse
import json
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DOC = os.path.join(ROOT, "docs", "surfaces_2d.md")
FIG = os.path.join(ROOT, "docs", "figures")
OUT = os.path.join(ROOT, "build", "curves")
ZALESAK = ("data/zalesak_turn1.xyz", 0.017061755926470475)
VORTEX = ("data/sandim_vortex_frame100.dat", 0.022105)
DAM = ("data/dam_break_2d_t0.4.xyz", 0.038973316441317865)
FIELD_NAME = {"apss": "APSS (circles fitted locally)", "imls": "IMLS (tangent lines averaged)",
              "rbf": "RBF, thin plate + off-surface points (the paper's, Carr et al.)"}


def run(args):
    print("+ " + " ".join(os.path.relpath(a, ROOT) if a.startswith(ROOT) else a for a in args), flush=True)
    return subprocess.run(["nice", "-n", "19"] + args, check=True, capture_output=True, text=True,
                          cwd=ROOT).stdout


def report(build, path, rho, *extra, name=None):
    """curve_report's JSON; with `name`, also the curves (build/curves/NAME.vtk) and flags."""
    args = [os.path.join(build, "bin", "curve_report"), path, "--rho", repr(rho), "--threads", "2"]
    if name:
        args += ["--curves", os.path.join(OUT, name + ".vtk"), "--flags", os.path.join(OUT, name + ".flags")]
    return json.loads(run(args + list(extra)))


def zalesak_table(build):
    lines = ["| field | curve at | curves | area vs the analytic disk | symmetric difference | "
             "vertex distance mean / max (rho) | curve stage (ms) |",
             "|---|---|---|---|---|---|---|"]
    for field in ("apss", "imls", "rbf"):
        for offset, where in (("0", "the boundary particles' centres (paper)"),
                              ("nan", "half a spacing out (default)")):
            r = report(build, ZALESAK[0], ZALESAK[1], "--zalesak", "--field", field, "--offset", offset,
                       name="zalesak_%s_%s" % (field, "0" if offset == "0" else "half"))
            lines.append("| %s | %s | %d | %+.2f%% | %.2f%% | %.3f / %.3f | %.1f |" % (
                FIELD_NAME[field], where, r["curves"], -r["area_loss_percent"], r["symdiff_percent"],
                r["mean_distance_rho"], r["max_distance_rho"], 1e3 * r["curve_s"]))
    return "\n".join(lines) + "\n"


def sensitivity_table(build):
    lines = ["| APSS, default offset, but | area | symmetric difference | vertex distance mean / max (rho) |",
             "|---|---|---|---|"]
    rho = ZALESAK[1]
    for label, extra in (("(the defaults: h = rho, cell rho / 4)", []),
                         ("h = rho / 2", ["--kernel-radius", repr(0.5 * rho)]),
                         ("h = 1.5 rho", ["--kernel-radius", repr(1.5 * rho)]),
                         ("cell rho / 8", ["--cell-size", repr(rho / 8)]),
                         ("offset 0.45 spacings (the boundary particles' mean depth here)",
                          ["--offset", repr(0.45 * 0.008530877963235237)])):
        r = report(build, ZALESAK[0], rho, "--zalesak", *extra)
        lines.append("| %s | %+.2f%% | %.2f%% | %.3f / %.3f |" % (
            label, -r["area_loss_percent"], r["symdiff_percent"], r["mean_distance_rho"], r["max_distance_rho"]))
    return "\n".join(lines) + "\n"


def frames_table(build, vortex_dir):
    frames = [("authors' vortex, frame 100", VORTEX[0], VORTEX[1], "vortex100")]
    if vortex_dir:
        for k in (25, 50, 75, 200):
            frames.append(("authors' vortex, frame %d" % k, os.path.join(vortex_dir, "pdata.%d.dat" % k),
                           VORTEX[1], "vortex%d" % k))
        frames.sort(key=lambda f: int(re.search(r"frame (\d+)", f[0]).group(1)))
    frames.append(("PySPH dam break, t = 0.4 s", DAM[0], DAM[1], "dam_break"))
    lines = ["| frame | particles | boundary | curves (holes) | disks | area | particles x spacing^2 | "
             "area, curve through the centres |",
             "|---|---|---|---|---|---|---|---|"]
    for label, path, rho, name in frames:
        r = report(build, path, rho, name=name)
        r0 = report(build, path, rho, "--offset", "0", name=name + "_0")
        lines.append("| %s | %d | %d | %d (%d) | %d | %.5g | %.5g | %.5g |" % (
            label, r["particles"], r["boundary"], r["curves"], r["holes"], r["disks"], r["area"],
            r["particles"] * r["spacing"] ** 2, r0["area"]))
    return "\n".join(lines) + "\n"


def bench_block(build):
    text = run([os.path.join(build, "bin", "curve_bench")])
    print(text)
    return "```\n" + text.rstrip() + "\n```\n"


# --- pictures -------------------------------------------------------------------------------------


def read_curves(path):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkUnstructuredGridReader()  # one LINE cell per segment, cell data 'curve' says whose
    reader.SetFileName(path)
    reader.ReadAllFieldsOn()
    reader.Update()
    data = reader.GetOutput()
    points = vtk_to_numpy(data.GetPoints().GetData())[:, :2]
    owner = vtk_to_numpy(data.GetCellData().GetArray("curve"))
    ids, curves = vtk.vtkIdList(), {}
    for c in range(data.GetNumberOfCells()):
        data.GetCellPoints(c, ids)
        curves.setdefault(int(owner[c]), []).append(ids.GetId(0))
    return [points[first + [first[0]]] for first in curves.values()]  # each closed by its first point


def particles(path, name):
    import numpy as np
    xy = np.loadtxt(os.path.join(ROOT, path))[:, :2]
    flags = np.loadtxt(os.path.join(OUT, name + ".flags")).astype(bool)
    return xy, flags


def slotted_disk():
    import numpy as np
    a, r, cx, cy, top = 0.025, 0.15, 0.5, 0.75, 0.85
    yb = cy - np.sqrt(r * r - a * a)
    t = np.linspace(np.arctan2(yb - cy, a), np.arctan2(yb - cy, -a) + 2 * np.pi, 2000)
    return np.r_[cx + r * np.cos(t), cx - a, cx + a, cx + a], np.r_[cy + r * np.sin(t), top, top, yb]


def draw(ax, xy, flags, curve_sets, size=4):
    ax.scatter(xy[~flags, 0], xy[~flags, 1], s=size, c="#b0b0b0", linewidths=0, label="interior particles")
    ax.scatter(xy[flags, 0], xy[flags, 1], s=size * 1.4, c="#d62728", linewidths=0, label="boundary (HPR)")
    for curves, style, label in curve_sets:
        for k, c in enumerate(curves):
            ax.plot(list(c[:, 0]), list(c[:, 1]), style, lw=0.9, label=label if k == 0 else None)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])


def figures():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # Zalesak: the default curve and the paper's, over the analytic disk; and a close-up of the slot.
    xy, flags = particles(ZALESAK[0], "zalesak_apss_half")
    sets = [(read_curves(os.path.join(OUT, "zalesak_apss_half.vtk")), "k-", "APSS, half a spacing out (default)"),
            (read_curves(os.path.join(OUT, "zalesak_rbf_0.vtk")), "b-", "RBF through the centres (paper)")]
    fig, axes = plt.subplots(1, 2, figsize=(11, 6.0))
    fig.subplots_adjust(left=0.01, right=0.99, top=0.94, bottom=0.06, wspace=0.03)
    for ax, box in zip(axes, (None, (0.43, 0.57, 0.58, 0.72))):
        draw(ax, xy, flags, sets, size=6 if box is None else 14)
        ax.plot(*slotted_disk(), "--", color="#17becf", lw=1.0, label="analytic slotted disk")
        if box:
            ax.set_xlim(box[0], box[1])
            ax.set_ylim(box[2], box[3])
            ax.set_title("the slot's mouth")
        else:
            ax.set_title("Zalesak's disk after one turn (798 particles)")
            fig.legend(loc="lower center", ncol=5, fontsize=7, frameon=False)
    fig.savefig(os.path.join(FIG, "curves_zalesak.png"), dpi=110)
    plt.close(fig)

    for name, path, title, size in (("vortex100", VORTEX[0], "authors' vortex, frame 100 (1698 particles)", (7, 7)),
                                    ("dam_break", DAM[0], "PySPH dam break, t = 0.4 s (2278 particles)", (10, 5.4))):
        xy, flags = particles(path, name)
        fig, ax = plt.subplots(figsize=size, constrained_layout=True)
        draw(ax, xy, flags, [(read_curves(os.path.join(OUT, name + ".vtk")), "k-", "APSS, half a spacing out"),
                             (read_curves(os.path.join(OUT, name + "_0.vtk")), "b-",
                              "APSS through the centres")], size=5)
        ax.set_title(title)
        ax.legend(loc="upper right", fontsize=7, framealpha=0.9)
        fig.savefig(os.path.join(FIG, "curves_%s.png" % name), dpi=110)
        plt.close(fig)


def replace_block(text, name, body):
    pattern = re.compile(r"(<!-- BEGIN %s -->\n).*?(<!-- END %s -->)" % (name, name), re.S)
    if not pattern.search(text):
        print("docs/surfaces_2d.md has no block %s; printed only" % name)
        return text
    return pattern.sub(lambda m: m.group(1) + body + m.group(2), text)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--build", default=os.path.join(ROOT, "build"), help="build folder (default: build)")
    p.add_argument("--vortex-dir", help="the authors' pdata.K.dat frames, for frames 25, 50, 75 and 200 too")
    p.add_argument("--figures-only", action="store_true", help="redraw the pictures from build/curves/")
    args = p.parse_args()
    os.makedirs(OUT, exist_ok=True)
    if not args.figures_only:
        blocks = {"zalesak": zalesak_table(args.build), "sensitivity": sensitivity_table(args.build),
                  "frames": frames_table(args.build, args.vortex_dir), "bench": bench_block(args.build)}
        with open(DOC) as f:
            text = f.read()
        for name, body in blocks.items():
            print(body)
            text = replace_block(text, name, body)
        with open(DOC, "w") as f:
            f.write(text)
    figures()
    return 0


if __name__ == "__main__":
    sys.exit(main())
