#!/usr/bin/env python3
"""A PySPH frame into brink: the ParticleArray's coordinate columns are the points, rho is its h.

In a real run the array comes from PySPH's output,
    from pysph.solver.utils import load
    fluid = load("dam_break_2d_output/dam_break_2d_2214.hdf5")["arrays"]["fluid"]
(or straight from the file: brink.read(path, array="fluid")). Here it is built in-process: a 2D water
column of 1 m x 2 m sampled at dx = 0.03 m, PySPH's dam-break start, h = 1.3 dx.

Usage: PYTHONPATH=build/python /usr/bin/python3 examples/pysph_frame.py
"""
import numpy as np
from pysph.base.utils import get_particle_array

import brink


def make_fluid(dx=0.03, hdx=1.3):
    x, y = np.mgrid[dx / 2:1.0:dx, dx / 2:2.0:dx]
    return get_particle_array(name="fluid", x=x.ravel(), y=y.ravel(), h=hdx * dx, m=1000.0 * dx * dx, rho=1000.0)


def boundary_of(fluid):
    """Boundary flags of a PySPH ParticleArray, with rho = the smoothing length h (paper, Sec. 4)."""
    columns = (fluid.x, fluid.y) if not np.any(fluid.z) else (fluid.x, fluid.y, fluid.z)
    points = np.column_stack(columns)  # PySPH keeps each coordinate in its own array
    rho = float(np.median(fluid.h))  # PySPH's h may vary a little from particle to particle
    return brink.detect(points, rho), rho


def main():
    fluid = make_fluid()
    flags, rho = boundary_of(fluid)
    # Kept with the other particle properties, e.g. for PySPH's own output and viewers.
    fluid.add_property("boundary", type="int", data=flags.astype(np.int32))
    print("PySPH array '%s': %d particles, %d boundary (rho = h = %.4g m)"
          % (fluid.name, fluid.get_number_of_particles(), int(fluid.boundary.sum()), rho))


if __name__ == "__main__":
    main()
