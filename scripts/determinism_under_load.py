#!/usr/bin/python3
"""Same input, same bytes: every surface (and detection) from the CLI and from Python, RUNS times each,
while LOAD busy processes compete for the cores, at varying --threads. Prints one line per output kind
with the number of distinct results (1 = deterministic) and exits 1 if any has more than one.

Usage: PYTHONPATH=build/python scripts/determinism_under_load.py build/bin/brink [--runs 20] [--load 4]
A benchmark-style check (minutes: Poisson is most of it), not part of make test; its figures go in
the closing notes and docs/surfaces.md.
"""
import argparse
import hashlib
import multiprocessing
import pathlib
import subprocess
import sys
import tempfile

import brink

ROOT = pathlib.Path(__file__).resolve().parent.parent
BUNNY = ROOT / "data/bunny_volume_14k.ply"
RHO = 0.30269443325815193
CURVES = ROOT / "data/zalesak_turn1.xyz"
CURVES_RHO = 0.01706175593


def spin():
    while True:
        pass


def digest(path):
    return hashlib.sha256(pathlib.Path(path).read_bytes()).hexdigest()[:16]


def cli_run(cli, out, args, threads):
    subprocess.run([cli, *args, "-o", str(out), "-q", "--threads", str(threads)], check=True)
    return digest(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cli")
    parser.add_argument("--runs", type=int, default=20)
    parser.add_argument("--load", type=int, default=4)
    args = parser.parse_args()

    load = [multiprocessing.Process(target=spin, daemon=True) for _ in range(args.load)]
    for process in load:
        process.start()
    points, _ = brink.read(str(BUNNY))
    curve_points, _ = brink.read(str(CURVES))
    failed = False
    try:
        with tempfile.TemporaryDirectory() as scratch:
            scratch = pathlib.Path(scratch)
            kinds = {}
            for surface in ("apss", "imls", "poisson", "colorfield"):
                cli_args = ["reconstruct", str(BUNNY), "--rho", repr(RHO), "--surface", surface]
                for run in range(args.runs):
                    threads = 1 + run % 3
                    kinds.setdefault(f"{surface} CLI", set()).add(
                        cli_run(args.cli, scratch / "cli.ply", cli_args, threads))
                    if surface == "colorfield":
                        mesh = brink.colorfield_surface(points, RHO, threads=threads)
                    else:
                        mesh = brink.reconstruct_surface(points, RHO, surface=surface, threads=threads)
                    brink.write_mesh(scratch / "py.ply", mesh)
                    kinds.setdefault(f"{surface} Python", set()).add(digest(scratch / "py.ply"))
                kinds[f"{surface} CLI = Python"] = kinds[f"{surface} CLI"] | kinds[f"{surface} Python"]
                print_kind(kinds, surface)
            for run in range(args.runs):
                threads = 1 + run % 3
                kinds.setdefault("detect CLI", set()).add(cli_run(
                    args.cli, scratch / "flags.txt", ["detect", str(BUNNY), "--rho", repr(RHO)], threads))
                kinds.setdefault("curves CLI", set()).add(cli_run(
                    args.cli, scratch / "curves.vtk", ["reconstruct", str(CURVES), "--rho", repr(CURVES_RHO)],
                    threads))
                curves = brink.reconstruct_curves(curve_points, CURVES_RHO, threads=threads)
                brink.write_curves(scratch / "py.vtk", curves)
                kinds.setdefault("curves Python", set()).add(digest(scratch / "py.vtk"))
            kinds["curves CLI = Python"] = kinds["curves CLI"] | kinds["curves Python"]
            for name in ("detect", "curves"):
                print_kind(kinds, name)
            failed = any(len(hashes) != 1 for hashes in kinds.values())
    finally:
        for process in load:
            process.terminate()
    return 1 if failed else 0


def print_kind(kinds, prefix):
    for name, hashes in kinds.items():
        if name.startswith(prefix + " "):
            print(f"{name:24s} {len(hashes)} distinct result(s)", flush=True)


if __name__ == "__main__":
    sys.exit(main())
