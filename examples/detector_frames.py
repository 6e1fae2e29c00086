#!/usr/bin/env python3
"""The frames of a run through one brink.Detector, which keeps its grid, neighbour and hull buffers
from frame to frame instead of reallocating them.

Usage: PYTHONPATH=build/python /usr/bin/python3 examples/detector_frames.py [FRAME ...] --rho RHO
           [--out-dir DIR]
Frames are any files brink reads (.xyz .txt .dat .csv .ply .vtk .h5 .hdf5); with --out-dir each is
written again as DIR/<name>.ply with its attributes and a 'boundary' column. With no frames it makes a
short run of its own: a 2D disk of particles wound up by a vortex (faster near the centre).
"""
import argparse
import pathlib

import numpy as np

import brink


def vortex_frames(count=5, spacing=0.02):
    """A disk of radius 0.5 on a square lattice, turned by an angle that falls with the radius."""
    x, y = np.mgrid[-0.5:0.5 + spacing / 2:spacing, -0.5:0.5 + spacing / 2:spacing]
    disk = np.column_stack((x.ravel(), y.ravel()))
    disk = disk[np.hypot(disk[:, 0], disk[:, 1]) <= 0.5]
    radius = np.hypot(disk[:, 0], disk[:, 1])
    for k in range(count):
        angle = 0.6 * k * (1.0 - 2.0 * radius)
        c, s = np.cos(angle), np.sin(angle)
        yield "vortex_%02d" % k, np.column_stack((c * disk[:, 0] - s * disk[:, 1], s * disk[:, 0] + c * disk[:, 1])), {}


def file_frames(paths):
    for path in paths:
        points, attributes = brink.read(path)
        yield pathlib.Path(path).stem, points, attributes


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("frames", nargs="*", help="particle files, one per frame")
    parser.add_argument("--rho", type=float, help="sampling radius (the data's length unit); default 0.02 "
                        "for the built-in run")
    parser.add_argument("--method", default="hpr", help="one of %s" % ", ".join(brink.methods()))
    parser.add_argument("--out-dir", help="write each frame with its boundary flags here as .ply")
    args = parser.parse_args()
    if args.frames and args.rho is None:
        parser.error("--rho is needed with frame files")

    detector = brink.Detector(args.rho or 0.02, method=args.method)
    frames = file_frames(args.frames) if args.frames else vortex_frames()
    for name, points, attributes in frames:
        flags = detector.detect(points)
        print("%s: %d particles, %d boundary" % (name, len(points), int(flags.sum())))
        if args.out_dir:
            out = pathlib.Path(args.out_dir)
            out.mkdir(parents=True, exist_ok=True)
            brink.write(out / (name + ".ply"), points, labels={"boundary": flags}, attributes=attributes)


if __name__ == "__main__":
    main()
