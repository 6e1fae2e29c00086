#!/usr/bin/python3
"""Zalesak's disk (Zalesak 1979; the paper's Fig. 10): a disk of radius 0.15 at (0.5, 0.75) with a
slot 0.05 wide cut 0.25 deep from its bottom, rigidly rotated counter-clockwise about (0.5, 0.5),
one full turn, integrated with RK4. Writes one particle file per requested time.

Zalesak's period is 628 time units (angular velocity pi/314), so the default --dt 1 makes 628 RK4
steps per turn; RK4's error after a turn is then about 1e-10, far below the particle spacing.
"""

import argparse
import sys

import numpy as np

from brinkdata import flows, rk4, sampling
from brinkdata.cli import add_advection_args, add_output_args, add_sampling_args, output_path, write_dataset

CENTER, RADIUS, SLOT_WIDTH, SLOT_DEPTH = (0.5, 0.75), 0.15, 0.05, 0.25
# Rigid motion keeps the spacing, so rho only needs to cover the jittered lattice's holes
# (at most about 1.06 spacings in 2D for jitter 0.5); 2 spacings leaves a margin.
RHO_PER_SPACING = 2.0


def initial_disk(count, jitter, seed):
    area = sampling.slotted_disk_area(RADIUS, SLOT_WIDTH, SLOT_DEPTH)
    spacing = sampling.spacing_for_count(area, count, 2)
    inside = sampling.slotted_disk(CENTER, RADIUS, SLOT_WIDTH, SLOT_DEPTH)
    points = sampling.jittered_lattice(inside, CENTER, RADIUS, spacing, jitter,
                                       np.random.default_rng(seed))
    return points, spacing


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    add_sampling_args(p, 800, "about this many particles (default: 800, the paper's Fig. 10)")
    add_advection_args(p, 628.0, "time of one turn (default: 628)", 1.0)
    p.add_argument("--turns", type=float, nargs="+", default=[0.0, 0.25, 0.5, 0.75, 1.0],
                   help="fractions of a turn to write (default: %(default)s)")
    p.add_argument("--rho", type=float,
                   help="override rho (default: %g x lattice spacing)" % RHO_PER_SPACING)
    add_output_args(p, "zalesak")
    args = p.parse_args(argv)
    if any(f < 0 for f in args.turns):
        p.error("--turns must be non-negative")

    points, spacing = initial_disk(args.count, args.jitter, args.seed)
    rho = args.rho or RHO_PER_SPACING * spacing
    order = np.argsort(args.turns, kind="stable")
    times = [args.turns[i] * args.period for i in order]
    frames = rk4.advect(points, flows.rigid_rotation_2d(args.period, (0.5, 0.5)), times, args.dt)
    for i, frame, t in zip(order, frames, times):
        write_dataset(output_path(args, "_turn%g" % args.turns[i]), frame, rho,
                      source="Zalesak's slotted disk, jittered lattice, RK4 dt %g of period %g"
                             % (args.dt, args.period),
                      time=float(t), period=args.period, spacing=float(spacing))
    return 0


if __name__ == "__main__":
    sys.exit(main())
