#!/usr/bin/python3
"""Volumetric particles from a closed triangle surface, as the paper made its Bunny and Armadillo
sets: gmsh tetrahedralizes the enclosed volume and the tetrahedra's vertices become the particles.

Surface formats: .stl (ascii or binary), .obj, .ply, and the npm `bunny` module's index.js (or a
JSON object with `positions` and `cells`). The surface must be closed and consistently oriented.

rho is the mean edge length of the tetrahedra (each unique edge counted once). The paper set
"tetrahedron element size and rho" equal: rho is meant to be the size of the elements. gmsh's
tetrahedra come out 1.3-1.5x longer than the surface triangles bounding them (and 1.2-1.3x
longer than the requested element size), so rho = the surface's mean edge (this script's choice before) made
almost every particle rho-boundary by definition (bunny_14k: 13,857 of 14,354 at rho = 0.2047,
against about 6,000 at the tetrahedra's 0.3027). The bounding surface's mean edge is still
recorded in the sidecar (`surface_mean_edge`) and in a PLY comment; --rho-from surface restores
the old choice. The element size defaults to the input surface's mean edge, the paper's recipe.
"""

import argparse
import os
import sys
import time

import numpy as np

from brinkdata import surfaces, tetmesh
from brinkdata.cli import add_output_args, output_path, write_dataset


def mesh_particles(vertices, triangles, size, remesh, feature_angle):
    """gmsh's mesh and the mean edge of the triangle surface bounding it."""
    nodes, tets, tris = tetmesh.tetrahedralize(vertices, triangles, size, remesh, feature_angle)
    return nodes, tets, tris, surfaces.mean_edge_length(nodes, tris)


def search_size(vertices, triangles, target, feature_angle, tolerance=0.02, max_runs=6):
    """Element size whose remeshed volume has about `target` vertices (--target-count).

    The count goes roughly as size^-3; start from a coarse run at a quarter of the target (cheap)
    and correct by a secant in log-log space. Prints every try so the found size can be written
    into a deterministic command.
    """
    volume = abs(surfaces.enclosed_volume(vertices, triangles))
    size = (volume / (target / 4.0)) ** (1.0 / 3.0)
    tries = []
    for _ in range(max_runs):
        nodes, tets, tris, rho = mesh_particles(vertices, triangles, size, True, feature_angle)
        tries.append((np.log(size), np.log(len(nodes))))
        print("  size %.6g: %d particles" % (size, len(nodes)), flush=True)
        if abs(len(nodes) / target - 1.0) <= tolerance:
            return size, (nodes, tets, tris, rho)
        if len(tries) == 1:
            slope = -3.0
        else:
            (s0, n0), (s1, n1) = tries[-2], tries[-1]
            slope = (n1 - n0) / (s1 - s0) if s1 != s0 else -3.0
            slope = min(-1.5, max(-4.5, slope))  # guard against noise in the count
        size = float(np.exp(tries[-1][0] + (np.log(target) - tries[-1][1]) / slope))
    raise RuntimeError("no size within %g%% of %d particles after %d runs"
                       % (100 * tolerance, target, max_runs))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("surface", help="closed triangle surface (.stl .obj .ply .json, bunny index.js)")
    size = p.add_mutually_exclusive_group()
    size.add_argument("--size", type=float,
                      help="element size (default: the input surface's average edge length)")
    size.add_argument("--target-count", type=int,
                      help="search the --remesh size that gives about this many particles "
                           "(several gmsh runs; prints the size for a reproducible --size)")
    p.add_argument("--remesh", action="store_true",
                   help="remesh the surface at --size before filling the volume")
    p.add_argument("--feature-angle", type=float, default=40.0,
                   help="with --remesh: dihedral angle in degrees above which an edge is kept "
                        "as a crease (default: %(default)s)")
    p.add_argument("--subdivide", type=int, default=0, metavar="N",
                   help="Loop-subdivide the surface N times first (Open3D): a smooth surface without "
                        "the input's creases, written next to the particles as NAME_surface.obj, "
                        "the reference of the accuracy scripts (default: 0, the surface as given)")
    p.add_argument("--fast", action="store_true",
                   help="gmsh's HXT algorithm: about 7x faster, but not deterministic (the count "
                        "varies by ~0.1%% between runs)")
    p.add_argument("--rho-from", choices=("tetrahedra", "surface"), default="tetrahedra",
                   help="rho = mean edge of the tetrahedra (default) or of the triangle surface "
                        "bounding them (the old choice; far too small for gmsh's meshes)")
    p.add_argument("--scale", type=float, default=1.0,
                   help="scale the surface's coordinates first (default: 1)")
    add_output_args(p, None, fmt="ply")
    args = p.parse_args(argv)
    if not tetmesh.gmsh_available():
        p.error("the gmsh Python module is missing (Debian: apt-get install python3-gmsh); "
                "lattice_volume.py samples a surface without gmsh")
    if args.subdivide < 0:
        p.error("--subdivide must be 0 or more")
    if args.name is None:
        args.name = os.path.splitext(os.path.basename(args.surface))[0] + "_volume"
    if args.fast:
        tetmesh.ALGORITHM_3D = 10

    vertices, triangles = surfaces.read_surface(args.surface)
    vertices = vertices * args.scale
    if not surfaces.is_closed_manifold(triangles):
        p.error("%s is not a closed, consistently oriented surface" % args.surface)
    if surfaces.enclosed_volume(vertices, triangles) < 0:
        triangles = triangles[:, ::-1]  # inward normals: flip so gmsh sees a positive volume
    if args.subdivide > 0:
        vertices, triangles = surfaces.loop_subdivide(vertices, triangles, args.subdivide)
        print("Loop-subdivided %d times: %d triangles, largest dihedral %.1f degrees" % (
            args.subdivide, len(triangles), surfaces.largest_dihedral_degrees(vertices, triangles)))
    input_edge = surfaces.mean_edge_length(vertices, triangles)
    start = time.time()
    if args.target_count:
        args.size, result = search_size(vertices, triangles, args.target_count, args.feature_angle)
        args.remesh = True
        print("found --size %.6g --remesh" % args.size)
    else:
        args.size = args.size or input_edge
        result = mesh_particles(vertices, triangles, args.size, args.remesh, args.feature_angle)
    nodes, tets, tris, surface_edge = result
    tet_edge = tetmesh.mean_tet_edge_length(nodes, tets)
    rho = tet_edge if args.rho_from == "tetrahedra" else surface_edge
    print("gmsh: %d tetrahedra in %.1f s; mean edge: tetrahedra %.6g, bounding surface %.6g "
          "(ratio %.3f)" % (len(tets), time.time() - start, tet_edge, surface_edge,
                            tet_edge / surface_edge))
    write_dataset(output_path(args), nodes, rho,
                  source="gmsh tetrahedra vertices of %s%s (%s, element size %.6g)"
                         % (surfaces.surface_label(args.surface),
                            ", Loop-subdivided %d times" % args.subdivide if args.subdivide else "",
                            "remeshed surface" if args.remesh else "input surface kept",
                            args.size),
                  comments=["surface_mean_edge %.17g" % surface_edge],
                  rho_from=("tet_mean_edge" if args.rho_from == "tetrahedra"
                            else "surface_mean_edge"),
                  element_size=args.size, remesh=bool(args.remesh), tetrahedra=len(tets),
                  **({"subdivide": args.subdivide} if args.subdivide else {}),
                  input_mean_edge=input_edge, surface_mean_edge=surface_edge,
                  tet_mean_edge=tet_edge)
    if args.subdivide > 0:  # the reference, once the particles are written
        reference = os.path.join(args.out_dir, args.name + "_surface.obj")
        surfaces.write_obj(reference, vertices, triangles, "%s, Loop-subdivided %d times"
                           % (surfaces.surface_label(args.surface), args.subdivide))
        print("%s: the reference surface" % reference)
    return 0


if __name__ == "__main__":
    sys.exit(main())
