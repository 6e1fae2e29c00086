#!/usr/bin/python3
"""3D Enright test (Enright et al. 2002; the paper's Figs. 6d and 12): a sphere of radius 0.15 at
(0.35, 0.35, 0.35) in the unit cube, advected with RK4 by
  u =  2 sin^2(pi x) sin(2 pi y) sin(2 pi z) cos(pi t/T),
  v = -sin(2 pi x) sin^2(pi y) sin(2 pi z) cos(pi t/T),
  w = -sin(2 pi x) sin(2 pi y) sin^2(pi z) cos(pi t/T),   T = 3.
The sphere is stretched into a thin sheet by t = T/2 and returns at t = T. Writes one file per time.

The paper's run had 1.9M particles (--count 1904000, its Table 1); about 2 minutes per unit of
simulated time on one core at that size.
"""

import argparse
import sys

import numpy as np

from brinkdata import flows, rk4, sampling
from brinkdata.cli import add_advection_args, add_output_args, add_sampling_args, output_path, write_dataset

CENTER, RADIUS = (0.35, 0.35, 0.35), 0.15
# The sheet at t = T/2 thins the particle layers in one direction and spreads them in the others;
# 2 lattice spacings covers the jittered lattice's holes (at most about 1.3 spacings) with margin.
RHO_PER_SPACING = 2.0


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    add_sampling_args(p, 20000, "about this many particles (default: %(default)s; the paper: 1904000)")
    add_advection_args(p, 3.0, "T of cos(pi t/T) (default: 3)", 0.01)
    p.add_argument("--times", type=float, nargs="+", default=[0.0, 0.75, 1.5, 2.25, 3.0],
                   help="times to write, in [0, T] (default: %(default)s)")
    p.add_argument("--rho", type=float,
                   help="override rho (default: %g x lattice spacing)" % RHO_PER_SPACING)
    add_output_args(p, "enright3d", fmt="ply")
    args = p.parse_args(argv)
    if any(not 0.0 <= t <= args.period for t in args.times):
        p.error("--times must lie in [0, T]")

    spacing = sampling.spacing_for_count(4.0 / 3.0 * np.pi * RADIUS**3, args.count, 3)
    points = sampling.jittered_lattice(sampling.ball(CENTER, RADIUS), CENTER, RADIUS, spacing,
                                       args.jitter, np.random.default_rng(args.seed))
    rho = args.rho or RHO_PER_SPACING * spacing
    order = np.argsort(args.times, kind="stable")
    times = [args.times[i] for i in order]
    frames = rk4.advect(points, flows.enright_3d(args.period), times, args.dt)
    for i, frame, t in zip(order, frames, times):
        write_dataset(output_path(args, "_t%g" % args.times[i]), frame, rho,
                      source="Enright 3D deformation test, jittered lattice, RK4 dt %g" % args.dt,
                      time=float(t), period=args.period, spacing=float(spacing))
    return 0


if __name__ == "__main__":
    sys.exit(main())
