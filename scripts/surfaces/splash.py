#!/usr/bin/python3
"""A synthetic splash: a jittered lattice pool and, above it, droplets of 1 to 20 particles, each a
random walk of steps between 0.6 and 1.6 rho, at random places at least 2.5 rho from every other
droplet and from the pool (so that each droplet is a cluster of its own at a linkage of 2 rho).
Writes binary PLY (x y z) and prints rho.

    /usr/bin/python3 scripts/surfaces/splash.py OUT.ply [--droplets 300] [--seed 0]
"""

import argparse
import os
import sys

import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "datasets"))
from brinkdata import particle_io  # noqa: E402

SPACING = 1.0
RHO = 1.3 * SPACING  # SPH's h = 1.3 dx


def droplet(rng, size):
    points = [np.zeros(3)]
    while len(points) < size:
        step = rng.normal(size=3)
        step *= rng.uniform(0.6, 1.6) * RHO / np.linalg.norm(step)
        candidate = points[rng.integers(len(points))] + step
        # Keep particles apart as a fluid does: no two closer than 0.6 spacings.
        if min(np.linalg.norm(candidate - p) for p in points) >= 0.6 * SPACING:
            points.append(candidate)
    return np.array(points)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("output")
    p.add_argument("--droplets", type=int, default=300)
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args()
    rng = np.random.default_rng(a.seed)
    g = np.mgrid[0:24, 0:24, 0:6].reshape(3, -1).T * SPACING
    pool = g + rng.uniform(-0.15, 0.15, g.shape) * SPACING
    parts = [pool]
    placed = cKDTree(pool)
    # The droplets' region grows upward with their number: 300 fit in 32 x 32 x 22 spacings, 1,000 not
    # in 3.3 times that height (870 did).
    region_lo = np.array([-4.0, -4.0, 8.0])
    height = 22.0 * (1.5 * a.droplets / 300.0 if a.droplets > 300 else 1.0)
    region_hi = np.array([28.0, 28.0, 8.0 + height])
    count, tries = 0, 0
    while count < a.droplets:
        tries += 1
        if tries > 100000 * a.droplets:
            sys.exit("splash.py: no room for %d droplets (placed %d)" % (a.droplets, count))
        d = droplet(rng, int(rng.integers(1, 21))) + rng.uniform(region_lo, region_hi)
        if placed.query(d, distance_upper_bound=2.5 * RHO)[0].min() < np.inf:
            continue  # too close to the pool or another droplet: another place
        parts.append(d)
        placed = cKDTree(np.vstack(parts))
        count += 1
    points = np.vstack(parts)
    particle_io.write_ply(a.output, points)
    print("%s: %d particles, %d droplets, rho = %g" % (a.output, len(points), a.droplets, RHO))


if __name__ == "__main__":
    main()
