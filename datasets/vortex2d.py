#!/usr/bin/python3
"""2D single vortex (Enright et al. 2002; the paper's Fig. 8): a disk of radius 0.15 at (0.5, 0.75)
in the unit square, advected with RK4 by u = -sin^2(pi x) sin(2 pi y) cos(pi t/T),
v = sin^2(pi y) sin(2 pi x) cos(pi t/T), T = 8. Writes one particle file per requested time.

The authors' frames (pdata.K.dat, K = 1..200) are this flow turned clockwise (--sense authors) and
sampled evenly in "flow time" tau = integral of cos(pi t/T) dt: tau_K = 0.02 min(K, 200 - K). With
--authors-frames and --sampling rings this script reproduces their files to their 6 printed digits.
"""

import argparse
import sys

import numpy as np

from brinkdata import flows, rk4, sampling
from brinkdata.cli import add_advection_args, add_output_args, add_sampling_args, output_path, write_dataset

CENTER, RADIUS = (0.5, 0.75), 0.15
# The authors' rho relative to the mean spacing of their disk, sqrt(area / 1698); their value,
# unusually large, copes with the spacing that the spiral stretches by frame 100.
RHO_PER_SPACING = sampling.AUTHORS_VORTEX_RHO / np.sqrt(np.pi * RADIUS**2 / 1698)
AUTHORS_TAU_STEP, AUTHORS_LAST_FRAME = 0.02, 200


def authors_frame_time(frame, period):
    """Time t in our cos(pi t/T) schedule at which the flow has reached the authors' frame."""
    if not 1 <= frame <= AUTHORS_LAST_FRAME:
        raise ValueError("authors' frames are 1..%d" % AUTHORS_LAST_FRAME)
    tau = AUTHORS_TAU_STEP * min(frame, AUTHORS_LAST_FRAME - frame)
    tau_max = period / np.pi  # tau reached at t = T/2
    if tau > tau_max:
        raise ValueError("period %g too short to reach tau = %g (needs T >= %g)"
                         % (period, tau, np.pi * tau))
    t = tau_max * np.arcsin(tau / tau_max)
    return t if frame <= AUTHORS_LAST_FRAME // 2 else period - t


def initial_disk(args):
    if args.sampling == "rings":
        return sampling.authors_vortex_disk(CENTER, RADIUS), sampling.AUTHORS_VORTEX_RHO
    spacing = sampling.spacing_for_count(np.pi * RADIUS**2, args.count, 2)
    rng = np.random.default_rng(args.seed)
    points = sampling.jittered_lattice(sampling.disk(CENTER, RADIUS), CENTER, RADIUS, spacing,
                                       args.jitter, rng)
    return points, RHO_PER_SPACING * spacing


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    when = p.add_mutually_exclusive_group()
    when.add_argument("--times", type=float, nargs="+", default=[0.0, 2.0, 4.0, 6.0, 8.0],
                      help="times to write, in [0, T] (default: %(default)s)")
    when.add_argument("--authors-frames", type=int, nargs="+", metavar="K",
                      help="write the states of the authors' frames pdata.K.dat (implies "
                           "--sense authors unless given)")
    p.add_argument("--sampling", choices=("jittered", "rings"), default="jittered",
                   help="jittered square lattice of about --count particles, or the authors' "
                        "1698-particle concentric rings (default: %(default)s)")
    add_sampling_args(p, 1698, "particles for --sampling jittered")
    add_advection_args(p, 8.0, "T of cos(pi t/T) (default: 8)", 0.01)
    p.add_argument("--sense", choices=("enright", "authors"),
                   help="enright: counter-clockwise as in the formula; authors: clockwise, as in "
                        "the authors' frames (the mirror image x -> 1 - x)")
    p.add_argument("--rho", type=float, help="override rho (default: 0.022105 for rings, else "
                                             "%.3f x lattice spacing)" % RHO_PER_SPACING)
    add_output_args(p, "vortex2d")
    args = p.parse_args(argv)

    sense = args.sense or ("authors" if args.authors_frames else "enright")
    if args.authors_frames:
        labels = ["_frame%03d" % k for k in args.authors_frames]
        times = [authors_frame_time(k, args.period) for k in args.authors_frames]
    else:
        if any(not 0.0 <= t <= args.period for t in args.times):
            p.error("--times must lie in [0, T]")
        labels = ["_t%g" % t for t in args.times]
        times = args.times
    order = np.argsort(times, kind="stable")
    points, rho = initial_disk(args)
    rho = args.rho or rho
    field = flows.single_vortex_2d(args.period, sense=-1.0 if sense == "authors" else 1.0)
    frames = rk4.advect(points, field, [times[i] for i in order], args.dt)
    for i, frame in zip(order, frames):
        write_dataset(output_path(args, labels[i]), frame, rho,
                      source="single vortex 2D (Enright et al. 2002), %s sampling, sense %s, "
                             "RK4 dt %g" % (args.sampling, sense, args.dt),
                      time=float(times[i]), period=args.period)
    return 0


if __name__ == "__main__":
    sys.exit(main())
