#!/usr/bin/python3
"""The PySPH 3D dam break (SPHERIC benchmark 2) through brink's default surface: the boundary particles'
distance to the mesh, the mesh's components against the particles' own clusters, and a picture.
Regenerates the `dam_break` block of docs/surfaces.md and docs/figures/surfaces_dam_break.png.

    # a short, coarse run (dx 0.05 m: 5,016 fluid particles; about 10 min to compile, then minutes;
    # PySPH also writes t = 0.4 s among the frames)
    OMP_NUM_THREADS=2 nice -n 19 /usr/bin/python3 datasets/sph/run_case.py dam_break_3d \\
        -d datasets/generated/sph_db3d/run --dx 0.05 --tf 0.5 --openmp --pfreq 400
    # a longer one, past the obstacle to the far wall (droplets at t = 0.66 to 0.78 s; about 15 min)
    OMP_NUM_THREADS=2 nice -n 19 /usr/bin/python3 datasets/sph/run_case.py dam_break_3d \\
        -d datasets/generated/sph_db3d/late --dx 0.05 --tf 1.1 --openmp --pfreq 100
    # the frames of docs/surfaces.md: t = 0.4, 0.5 and 0.72 s (the first file of --run is skipped)
    mkdir -p build/surfaces/db_sel && ln -sf $PWD/datasets/generated/sph_db3d/run/dam_break_3d_0{0000,0718,0893}.hdf5 \\
        $PWD/datasets/generated/sph_db3d/late/dam_break_3d_01300.hdf5 build/surfaces/db_sel/
    PYTHONPATH=build/python xvfb-run -a /usr/bin/python3 scripts/surfaces/dam_break_3d.py --run build/surfaces/db_sel
    # the block in docs/surfaces.md now: one run at --dx 0.04 --tf 0.6, frames 00000 (skipped), 00891 (t = 0.4 s)
    # and 01348 (t = 0.6 s) linked into build/surfaces/db_sel

Reads the run's .hdf5 frames (the fluid array; rho = h = 1.3 dx, the particles' own h), reconstructs
each with brink.reconstruct_surface (HPR, normals, APSS in the band), and measures:
  - every boundary particle's distance to the mesh (VTK's vtkImplicitPolyDataDistance), in rho;
  - the particle clusters (particles joined within 1.5 dx by union-find, scipy's cKDTree) and how many
    of them a mesh component encloses or touches: a droplet or a sheet one particle thick that the
    surface dropped shows up as a cluster without a component.
Never run by the tests (minutes of PySPH).
"""

import argparse
import glob
import os
import re
import sys

import numpy as np
from scipy.sparse.csgraph import connected_components
from scipy.sparse import coo_matrix
from scipy.spatial import cKDTree

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import brink  # noqa: E402


def clusters(points, reach):
    pairs = cKDTree(points).query_pairs(reach, output_type="ndarray")
    n = len(points)
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    return connected_components(graph, directed=False)


def measure(path, out_dir):
    import vtk
    from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    points, _ = brink.read(path, array="fluid")
    import h5py
    with h5py.File(path, "r") as f:
        h = float(np.median(f["particles/fluid/arrays/h"][()]))
        t = float(f.attrs["t"]) if "t" in f.attrs else float(f["solver_data"].attrs["t"])
    rho = h
    flags = brink.detect(points, rho, threads=2)
    # With the field's vertex normals, so that the picture is smooth-shaded as a user's renderer would show it.
    mesh = brink.reconstruct_surface(points, rho, is_boundary=flags, threads=2, vertex_normals=True)
    top = brink.inspect_mesh(mesh)
    name = os.path.join(out_dir, "dam_break_3d_t%.2f.ply" % t)
    brink.write_mesh(name, mesh)
    # Distances of the boundary particles to the mesh.
    poly = vtk.vtkPolyData()
    pts = vtk.vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(mesh.vertices), deep=True))
    poly.SetPoints(pts)
    cells = np.hstack([np.full((len(mesh.triangles), 1), 3), mesh.triangles.astype(np.int64)]).ravel()
    tri = vtk.vtkCellArray()
    tri.SetCells(len(mesh.triangles), numpy_to_vtkIdTypeArray(cells, deep=True))
    poly.SetPolys(tri)
    distance = vtk.vtkImplicitPolyDataDistance()
    distance.SetInput(poly)
    d = np.array([abs(distance.EvaluateFunction(p)) for p in points[flags]]) / rho
    # Particle clusters against mesh components: a cluster is kept when one of its particles lies
    # inside the mesh or within rho of it.
    dx = h / 1.3
    count, label = clusters(points, 1.5 * dx)
    sizes = np.bincount(label)
    inside = vtk.vtkSelectEnclosedPoints()
    inside.SetSurfaceData(poly)
    inside.Initialize(poly)
    # bool: IsInsideSurface gives an int, and an int array would index particles, not select them
    near = np.array([bool(inside.IsInsideSurface(*p)) or abs(distance.EvaluateFunction(p)) <= rho for p in points])
    kept = np.zeros(count, bool)
    kept[label[near]] = True
    small = sizes <= 20
    return dict(t=t, n=len(points), boundary=int(flags.sum()), rho=rho, triangles=top["triangles"],
                closed=top["closed"], manifold=top["manifold"], components=top["components"],
                euler=top["euler_characteristic"],
                mean=d.mean(), p95=np.percentile(d, 95), max=d.max(), clusters=count,
                small_clusters=int(small.sum()), kept=int(kept.sum()), small_kept=int(kept[small].sum()),
                single=int((sizes == 1).sum()), mesh=name, points=points, flags=flags,
                seconds=mesh.stats["reconstruction_seconds"])


# The tank's box and the obstacle particles' (PySPH's dam_break_3d, in m), drawn as outlines: they give every
# panel the same frame, so the camera fits the whole tank whichever frame comes first.
TANK = (0.0, 3.22, -0.5, 0.5, 0.0, 0.6)
OBSTACLE = (2.45, 2.55, -0.2, 0.2, 0.0, 0.15)


def outline(bounds):
    import vtk
    box = vtk.vtkOutlineSource()
    box.SetBounds(*bounds)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(box.GetOutputPort())
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.55, 0.55, 0.55)
    return actor


def figure(rows, png):
    import vtk
    import render
    groups = []
    for r in rows:
        surf = render.read(r["mesh"])
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputData(surf)
        actor = vtk.vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(0.35, 0.6, 0.9)
        actor.GetProperty().SetInterpolationToPhong()  # smooth shading from the mesh's vertex normals
        pts = vtk.vtkPoints()
        for p in r["points"][r["flags"]]:
            pts.InsertNextPoint(p)
        cloud = vtk.vtkPolyData()
        cloud.SetPoints(pts)
        verts = vtk.vtkVertexGlyphFilter()
        verts.SetInputData(cloud)
        pm = vtk.vtkPolyDataMapper()
        pm.SetInputConnection(verts.GetOutputPort())
        pa = vtk.vtkActor()
        pa.SetMapper(pm)
        pa.GetProperty().SetColor(0.8, 0.1, 0.1)
        pa.GetProperty().SetPointSize(2)
        count = r["components"]
        label = "t = %.2f s: %d component%s" % (r["t"], count, "" if count == 1 else "s")
        groups.append([actor, pa, render.label(label)] + [outline(b) for b in (TANK, OBSTACLE)])

    def camera(c):
        c.SetPosition(2.5, -3.0, 2.0)
        c.SetFocalPoint(1.6, 0.0, 0.2)
        c.SetViewUp(0, 0, 1)

    render.panels(groups, png, size=(560, 440), camera=camera)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--run", default=os.path.join(ROOT, "datasets", "generated", "sph_db3d", "run"))
    p.add_argument("--out", default=os.path.join(ROOT, "build", "surfaces", "dam_break_3d"))
    p.add_argument("--doc", default=os.path.join(ROOT, "docs", "surfaces.md"))
    args = p.parse_args()
    frames = sorted(glob.glob(os.path.join(args.run, "*.hdf5")),
                    key=lambda f: int(re.search(r"_(\d+)\.hdf5$", f).group(1)))[1:]  # not the start
    if not frames:
        sys.exit("no frames in %s: run PySPH first (see the header)" % args.run)
    os.makedirs(args.out, exist_ok=True)
    rows = [measure(f, args.out) for f in frames]
    lines = ["| t (s) | particles | boundary | triangles | closed, manifold | mesh components | Euler characteristic "
             "| boundary particles "
             "to the mesh, mean / p95 / max (rho) | particle clusters (of <= 20) | clusters the mesh keeps (of "
             "<= 20) | surface s |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| %.2f | %d | %d | %d | %s, %s | %d | %d | %.3f / %.3f / %.2f | %d (%d) | %d (%d) | %.2f |" % (
            r["t"], r["n"], r["boundary"], r["triangles"], "yes" if r["closed"] else "no",
            "yes" if r["manifold"] else "no", r["components"], r["euler"], r["mean"], r["p95"], r["max"],
            r["clusters"],
            r["small_clusters"], r["kept"], r["small_kept"], r["seconds"]))
    table = "\n".join(lines) + "\n"
    print(table)
    with open(args.doc) as f:
        doc = f.read()
    pat = re.compile(r"(<!-- BEGIN dam_break -->\n).*?(<!-- END dam_break -->)", re.S)
    if not pat.search(doc):
        raise RuntimeError("docs/surfaces.md has no block dam_break")
    with open(args.doc, "w") as f:
        f.write(pat.sub(lambda m: m.group(1) + table + m.group(2), doc))
    figure(rows, os.path.join(ROOT, "docs", "figures", "surfaces_dam_break.png"))


if __name__ == "__main__":
    main()
