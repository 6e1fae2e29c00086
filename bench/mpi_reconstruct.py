#!/usr/bin/python3
"""mpirun -np P brink reconstruct on one frame against the serial run: the whole process's wall time
at each P (one thread per rank) and whether the mesh file equals the serial one byte for byte.

  bench/mpi_reconstruct.py FRAME.ply --rho RHO [--build build] [--np 1 2 4] [--threads 1]

FRAME: e.g. the paper's 1.9M Enright frame (datasets/make_datasets.sh makes enright3d_1904k_t1.5.ply;
or python3 datasets/enright3d.py --count 1904000 --times 1.5 --name enright3d_1904k --format ply).
Ranks beyond the cores run oversubscribed (their times then say so, not how it scales)."""

import argparse
import filecmp
import os
import re
import subprocess
import sys
import tempfile
import time


def run(command, env):
    start = time.perf_counter()
    done = subprocess.run(command, env=env, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if done.returncode != 0:
        sys.exit("failed (%d): %s\n%s" % (done.returncode, " ".join(command), done.stderr))
    return seconds, done.stdout.strip()


STAGES = re.compile(r"detect [0-9.]+ s, normals [0-9.]+ s, \w+ [0-9.]+ s, cleanup [0-9.]+ s")


def stages(summary):
    """The summary line's stage times (rank 0's, wall clock)."""
    found = STAGES.search(summary)
    return found.group(0) if found else ""


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("frame")
    p.add_argument("--rho", required=True)
    p.add_argument("--build", default="build")
    p.add_argument("--np", type=int, nargs="+", default=[1, 2, 4])
    p.add_argument("--threads", type=int, default=1, help="per rank (default: %(default)s)")
    p.add_argument("--mpiexec", default="mpirun")
    args = p.parse_args()
    brink = os.path.join(args.build, "bin", "brink")
    env = dict(os.environ, OMP_NUM_THREADS=str(args.threads), OMP_WAIT_POLICY="passive",
               OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    common = ["reconstruct", args.frame, "--rho", args.rho, "--threads", str(args.threads)]
    cores = os.cpu_count()
    with tempfile.TemporaryDirectory() as out:
        serial = os.path.join(out, "serial.ply")
        seconds, summary = run([brink] + common + ["-o", serial], env)
        print("%s (%d cores here)" % (args.frame, cores))
        print("serial: %.2f s  %s; %s" % (seconds, summary.split("; ")[-3] if summary else "", stages(summary)))
        print("%4s %9s %7s  %s" % ("np", "wall s", "speedup", "mesh; stages"))
        for np_ in args.np:
            mesh = os.path.join(out, "np%d.ply" % np_)
            t, line = run([args.mpiexec, "-n", str(np_), brink] + common + ["-o", mesh], env)
            same = filecmp.cmp(serial, mesh, shallow=False)
            note = " (oversubscribed)" if np_ * args.threads > cores else ""
            print("%4d %9.2f %7.2f  %s%s; %s" % (np_, t, seconds / t,
                                                 "equals the serial mesh byte for byte" if same else "DIFFERS",
                                                 note, stages(line)))
            if not same:
                return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
