#!/usr/bin/python3
"""Writes a closed surface that datasets/ reads (the npm bunny's index.js, STL, OBJ, PLY) as a
Wavefront OBJ with duplicate vertices merged: the reference mesh of the surface benchmarks.

    /usr/bin/python3 scripts/surfaces/reference_mesh.py SURFACE OUT.obj
"""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "datasets"))
from brinkdata import surfaces  # noqa: E402


def write_obj(source, target):
    vertices, triangles = surfaces.read_surface(source)
    vertices, triangles = surfaces.merge_duplicate_vertices(vertices, triangles)
    surfaces.write_obj(target, vertices, triangles, "reference surface from %s" % os.path.basename(source))
    print("%s: %d vertices, %d triangles, volume %.6g" % (target, len(vertices), len(triangles),
                                                         surfaces.enclosed_volume(vertices, triangles)))


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    write_obj(sys.argv[1], sys.argv[2])


if __name__ == "__main__":
    main()
