#!/usr/bin/python3
"""Topology census of brink's default surface (apss) on particle frames: per frame the particle
clusters (particles linked within 2 rho), the mesh components and their Euler characteristics, how
clusters and components match (lost: a cluster no component holds; split: a cluster held by several;
merged: a component holding several; spurious: a component holding no particle), the particles
outside the mesh (interior particles outside, by VTK's vtkSelectEnclosedPoints; boundary particles
more than rho / 4 outside), and the boundary particles' distance to the surface (mean, p95,
max, in rho); with --checkers also what the checkers users run say (Open3D's is_watertight and its
self-intersecting pairs, python/tests/open3d_checks.py, and CGAL's exact pairs) and the smallest
triangle angle (brink.inspect_mesh). The tables in docs/surfaces.md ("Topology census") come from it.

    PYTHONPATH=build/python /usr/bin/python3 scripts/surfaces/surface_census.py \\
        FRAME.ply:RHO [FRAME.ply:RHO ...] [--cell-size 0.5] [--threads 1] [--markdown] [--checkers] \\
        [--option NAME=VALUE ...]

A component "holds" a particle when the particle lies inside it or within rho / 4 of it (nearest
component by the closest triangle).
"""

import argparse
import os
import sys
import time

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
import numpy as np  # noqa: E402
import open3d as o3d  # noqa: E402
import vtk  # noqa: E402
from scipy.sparse import coo_matrix  # noqa: E402
from scipy.sparse.csgraph import connected_components  # noqa: E402
from scipy.spatial import cKDTree  # noqa: E402
from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy  # noqa: E402

import brink  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python", "tests"))
from open3d_checks import open3d_verdict  # noqa: E402

o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
LINK = 2.0  # clusters: particles within 2 rho of each other (SPH's kernel support at rho = h)
NEAR = 0.25  # a boundary particle this close (in rho) outside still lies on the surface


def clusters(points, rho):
    pairs = cKDTree(points).query_pairs(LINK * rho, output_type="ndarray")
    n = len(points)
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    return connected_components(graph, directed=False)


def mesh_components(vertices, triangles):
    """Component of each triangle (through shared vertices) and each component's Euler characteristic."""
    n = len(vertices)
    a, b = triangles.ravel(), np.roll(triangles, -1, axis=1).ravel()
    count, vertex_label = connected_components(coo_matrix((np.ones(len(a)), (a, b)), shape=(n, n)),
                                               directed=False)
    label = vertex_label[triangles[:, 0]]
    edges = np.unique(np.sort(np.stack([a, b], axis=1), axis=1), axis=0)
    used = np.unique(triangles)
    chi = (np.bincount(vertex_label[used], minlength=count)
           - np.bincount(vertex_label[edges[:, 0]], minlength=count) + np.bincount(label, minlength=count))
    present = np.unique(label)  # labels of vertices no triangle uses are no component
    remap = -np.ones(count, int)
    remap[present] = np.arange(len(present))
    return remap[label], chi[present]


def vtk_points(points):
    result = vtk.vtkPoints()
    result.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=True))
    return result


def enclosed(vertices, triangles, points):
    """Whether each point lies inside the closed mesh (VTK's ray casting; Open3D 0.16's ray casting
    scene counts no intersections in Debian's build)."""
    surface = vtk.vtkPolyData()
    surface.SetPoints(vtk_points(vertices))
    cells = np.hstack([np.full((len(triangles), 1), 3, np.int64), triangles.astype(np.int64)]).ravel()
    polys = vtk.vtkCellArray()
    polys.SetCells(len(triangles), numpy_to_vtkIdTypeArray(cells, deep=True))
    surface.SetPolys(polys)
    query = vtk.vtkPolyData()
    query.SetPoints(vtk_points(points))
    select = vtk.vtkSelectEnclosedPoints()
    select.SetSurfaceData(surface)
    select.CheckSurfaceOff()  # closed by construction; inspect_mesh checks it
    select.SetInputData(query)
    select.SetTolerance(1e-9)
    select.Update()
    return vtk_to_numpy(select.GetOutput().GetPointData().GetArray("SelectedPoints")).astype(bool)


def census(path, rho, cell_size, threads, checkers=False, options=None):
    points = np.asarray(brink.read(path).points, dtype=float)
    start = time.perf_counter()
    is_boundary = np.asarray(brink.detect(points, rho, threads=threads), dtype=np.uint8)
    mesh = brink.reconstruct_surface(points, rho, is_boundary=is_boundary, cell_size=cell_size,
                                     threads=threads, **(options or {}))
    seconds = time.perf_counter() - start
    vertices, triangles = np.asarray(mesh.vertices), np.asarray(mesh.triangles, dtype=np.int64)
    cluster_count, cluster = clusters(points, rho)
    label, chi = mesh_components(vertices, triangles)
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(vertices.astype(np.float32)),
                        o3d.core.Tensor(triangles.astype(np.uint32)))
    query = o3d.core.Tensor(points.astype(np.float32))
    inside = enclosed(vertices, triangles, points)
    distance = scene.compute_distance(query).numpy() / rho
    nearest = scene.compute_closest_points(query)["primitive_ids"].numpy().astype(np.int64)
    held = inside | (distance <= NEAR)
    component_of = np.where(held, label[nearest], -1)
    # Which clusters each component holds, and the reverse.
    pairs = np.unique(np.stack([cluster[held], component_of[held]], axis=1), axis=0)
    per_cluster = np.bincount(pairs[:, 0], minlength=cluster_count)
    per_component = np.bincount(pairs[:, 1], minlength=len(chi))
    boundary = is_boundary.astype(bool)
    on = distance[boundary]
    checks = {}
    if checkers:
        verdict = open3d_verdict(vertices, triangles)
        top = brink.inspect_mesh(mesh)
        checks = {"open3d_watertight": verdict["watertight"], "open3d_pairs": verdict["self_intersecting_pairs"],
                  "cgal_pairs": top["self_intersecting_pairs"], "min_angle": top["min_angle_degrees"]}
    return checks | {
        "frame": os.path.basename(path), "particles": len(points), "boundary": int(boundary.sum()),
        "clusters": cluster_count, "components": len(chi),
        "euler": {int(k): int(v) for k, v in zip(*np.unique(chi, return_counts=True))},
        "lost": int((per_cluster == 0).sum()), "split": int((per_cluster > 1).sum()),
        "merged": int((per_component > 1).sum()), "spurious": int((per_component == 0).sum()),
        "interior_outside": int((~boundary & ~inside).sum()),
        "boundary_outside": int((boundary & ~inside & (distance > NEAR)).sum()),
        "mean": float(on.mean()), "p95": float(np.percentile(on, 95)), "max": float(on.max()),
        "seconds": seconds,
    }


def euler_text(euler):
    return ", ".join("%d x%d" % (k, v) for k, v in sorted(euler.items(), reverse=True))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("frames", nargs="+", help="FILE:RHO")
    p.add_argument("--cell-size", type=float, default=0.5)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--markdown", action="store_true", help="one table row per frame")
    p.add_argument("--checkers", action="store_true",
                   help="also Open3D's and CGAL's verdicts and the smallest angle (seconds per 100K triangles)")
    p.add_argument("--option", action="append", default=[], metavar="NAME=VALUE",
                   help="a reconstruct_surface option besides the defaults, e.g. particle_pull=true (repeatable)")
    a = p.parse_args()
    options = {}
    for o in a.option:
        name, value = o.split("=", 1)
        options[name] = {"true": True, "false": False}.get(value.lower(), value)
        if isinstance(options[name], str):
            options[name] = float(value)
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    if a.markdown:
        extra = " Open3D watertight / pairs | CGAL pairs | min angle (deg) |" if a.checkers else ""
        print("| frame | particles | clusters | components | Euler (value x count) | lost / split / merged / "
              "spurious | interior / boundary outside | boundary to surface mean / p95 / max (rho) |" + extra)
        print("|---|---|---|---|---|---|---|---|" + ("---|---|---|" if a.checkers else ""))
    for frame in a.frames:
        path, rho = frame.rsplit(":", 1)
        c = census(path, float(rho), a.cell_size, a.threads, a.checkers, options)
        if a.markdown:
            extra = ""
            if a.checkers:
                extra = " %s / %d | %d | %.2f |" % ("yes" if c["open3d_watertight"] else "no", c["open3d_pairs"],
                                                   c["cgal_pairs"], c["min_angle"])
            print("| %s | %d | %d | %d | %s | %d / %d / %d / %d | %d / %d | %.3f / %.3f / %.3f |%s" % (
                c["frame"], c["particles"], c["clusters"], c["components"], euler_text(c["euler"]), c["lost"],
                c["split"], c["merged"], c["spurious"], c["interior_outside"], c["boundary_outside"],
                c["mean"], c["p95"], c["max"], extra))
        else:
            print(c)
        sys.stdout.flush()


if __name__ == "__main__":
    main()
