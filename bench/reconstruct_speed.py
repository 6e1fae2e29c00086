#!/usr/bin/python3
"""The speed of `brink reconstruct` in issue 26's units: for each frame, the whole process (read,
detect, normals, surface, cleanup, check, write) in CPU microseconds per particle and core, its ratio
to `brink detect` of the same frame (also the whole process), the stages' wall seconds as the CLI's
--json reports them, and the peak resident memory (MB = 1e6 bytes; per particle it includes the
program's own 20 to 30 MB, which dominate small frames); with 1 and 2 threads.

    bench/reconstruct_speed.py [--brink build/bin/brink] [--threads 1 2] [--repeats 3]
                               [--frame FILE RHO]... [--block-frame COUNT]... [--no-colorfield]
                               [--option=ARG]...  # e.g. --option=--refine-rims: reconstruct's options

Frames: the bundled 14K bunny, and the 113K bunny and the 1.9M Enright frame of datasets/manifest.tsv
when `make datasets` made them (or --frame FILE RHO, any format brink reads). CPU seconds are user +
system of the child (getrusage), so they count every core's work and stay comparable on a shared
machine where wall seconds do not; each figure is the median of --repeats runs, OMP_WAIT_POLICY=passive.
The colour-field baseline (`--surface colorfield`, marching over every particle) runs on the same frame
and threads, its CPU seconds beside brink's. --block-frame COUNT writes a dam-break-like frame of about
COUNT particles (bench/block_frame.py, rho 2) to a temporary folder first: 20000000 is the issue's 20M
frame (480 MB, about 5 GB of memory per run; not in `make bench`).
Targets (issue 26): whole reconstruct <= 3x detect, <= 3.5 us per particle and core. Prints figures;
asserts nothing.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUNDLED = ("data/bunny_volume_14k.ply", "0.30269443325815193")
MANIFEST_FRAMES = ("bunny_114k", "enright3d_1904k_t1.5")


def run_measured(command, env):
    """(wall s, cpu s, peak bytes, stdout) of one run; exits on failure."""
    start = time.monotonic()
    child = subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    out = child.stdout.read()
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.monotonic() - start
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit("failed (%d): %s" % (os.waitstatus_to_exitcode(status), " ".join(command)))
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss * 1024, out


def manifest_frames():
    path = os.path.join(ROOT, "datasets/manifest.tsv")
    frames = []
    if not os.path.exists(path):
        return frames
    with open(path) as f:
        for line in f:
            row = line.rstrip("\n").split("\t")
            if row[0] in MANIFEST_FRAMES and os.path.exists(os.path.join(ROOT, row[1])):
                frames.append((os.path.join(ROOT, row[1]), row[3]))
    return frames


def particles_of(out):
    for line in out.decode().splitlines():
        record = json.loads(line)
        if record.get("kind") == "frame":
            return record
    sys.exit("no frame record in brink's --json output")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--brink", default=os.path.join(ROOT, "build/bin/brink"))
    p.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--frame", nargs=2, action="append", default=[], metavar=("FILE", "RHO"))
    p.add_argument("--block-frame", type=int, action="append", default=[], metavar="COUNT")
    p.add_argument("--no-colorfield", action="store_true", help="leave out the colour-field baseline")
    p.add_argument("--option", action="append", default=[], metavar="ARG",
                   help="one more argument for brink reconstruct (repeat it; e.g. --option=--refine-rims)")
    args = p.parse_args(argv)
    frames = [(os.path.join(ROOT, BUNDLED[0]), BUNDLED[1])] + manifest_frames() + [tuple(f) for f in args.frame]
    env = dict(os.environ, OMP_WAIT_POLICY="passive")
    skipped = [name for name in MANIFEST_FRAMES if not any(name in f for f, _ in frames)]
    if skipped:
        print("skipping %s (make datasets, or --frame FILE RHO)" % ", ".join(skipped))
    header = ("| frame | particles | threads | reconstruct CPU s | detect CPU s | ratio | us per particle and core "
              "| peak MB (B/particle) | colorfield CPU s | stages, wall s |")
    print(header)
    print("|---" * (header.count("|") - 1) + "|")
    with tempfile.TemporaryDirectory(prefix="brink-reconstruct-speed-") as work:
        mesh, flags = os.path.join(work, "mesh.ply"), os.path.join(work, "flags.ply")
        for count in args.block_frame:
            path = os.path.join(work, "block_%d.ply" % count)
            subprocess.run([sys.executable, os.path.join(ROOT, "bench/block_frame.py"), path, "--count", str(count)],
                           check=True, stdout=subprocess.DEVNULL)
            frames.append((path, "2"))
        for frame, rho in frames:
            for threads in args.threads:
                common = ["--rho", rho, "--threads", str(threads), "--json"]
                rec, det = [], []
                for _ in range(args.repeats):  # interleaved, so both see the same load
                    rec.append(run_measured([args.brink, "reconstruct", frame, "-o", mesh] + common + args.option,
                                            env))
                    det.append(run_measured([args.brink, "detect", frame, "-o", flags] + common, env))
                colorfield = "" if args.no_colorfield else "%.3f" % statistics.median(
                    run_measured([args.brink, "reconstruct", frame, "-o", mesh, "--surface", "colorfield"] + common,
                                 env)[1] for _ in range(args.repeats))
                record = particles_of(rec[-1][3])
                n = record["particles"]
                cpu = statistics.median(r[1] for r in rec)
                detect_cpu = statistics.median(r[1] for r in det)
                peak = max(r[2] for r in rec)
                stages = ", ".join("%s %.3f" % (k, v) for k, v in record["stages"].items())
                print("| %s | %d | %d | %.3f | %.3f | %.2fx | %.2f | %.1f (%.0f) | %s | %s |" %
                      (os.path.basename(frame), n, threads, cpu, detect_cpu, cpu / detect_cpu, 1e6 * cpu / n,
                       peak / 1e6, peak / n, colorfield, stages))
                sys.stdout.flush()
    print("targets (issue 26): ratio <= 3x (bunny, 2 threads); <= 3.5 us per particle and core (1.9M, 20M)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
