#!/usr/bin/python3
"""Finds the flow time of each of the authors' single-vortex frames (pdata.K.dat), the analysis
behind vortex2d.py --authors-frames.

The vortex field is a steady field f times cos(pi t / T), so a trajectory only depends on the flow
time tau = integral of cos(pi s / T) ds. This script advects the authors' undeformed disk (frame
200) through the steady field in small RK4 steps and, for every frame, takes the tau whose
positions match it best (same particles, same order). Result: tau_K = 0.02 min(K, 200 - K) to
within the step, in the clockwise sense, with residuals at the files' 6-digit rounding.
"""

import argparse
import os
import sys

import numpy as np

from brinkdata import flows, rk4


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("folder", help="folder with the authors' pdata.1.dat ... pdata.200.dat")
    p.add_argument("--step", type=float, default=0.001, help="tau resolution (default: 0.001)")
    p.add_argument("--tau-max", type=float, default=2.5)
    args = p.parse_args(argv)

    frames = {}
    for k in range(1, 1000):
        path = os.path.join(args.folder, "pdata.%d.dat" % k)
        if os.path.exists(path):
            frames[k] = np.loadtxt(path)
    if not frames:
        p.error("no pdata.K.dat in %s" % args.folder)
    last = max(frames)
    # Steady field (a period so long that cos(pi t / T) = 1), clockwise like the authors' frames.
    steady = flows.single_vortex_2d(period=1e300, sense=-1.0)
    taus = np.arange(0.0, args.tau_max + 0.5 * args.step, args.step)
    states = rk4.advect(frames[last], steady, taus, args.step)
    worst_tau, worst_err = 0.0, 0.0
    print("frame\ttau\texpected\tmax_error")
    for k, frame in sorted(frames.items()):
        errors = [np.abs(s - frame).max() for s in states]
        i = int(np.argmin(errors))
        expected = 0.02 * min(k, last - k)
        worst_tau = max(worst_tau, abs(taus[i] - expected))
        worst_err = max(worst_err, errors[i])
        print("%d\t%.3f\t%.3f\t%.2e" % (k, taus[i], expected, errors[i]))
    print("# largest |tau - 0.02 min(K, %d - K)|: %.3g; largest position error: %.2e"
          % (last, worst_tau, worst_err), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
