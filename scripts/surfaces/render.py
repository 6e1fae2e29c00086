"""Offscreen VTK pictures for docs/surfaces.md (run under xvfb-run): the bunny's boundary particles
with their normals beside its two surfaces coloured by their distance to the reference mesh, and the
Enright sphere's surfaces through the deformation."""

import glob
import os
import re

import vtk


def read(path):
    reader = {".ply": vtk.vtkPLYReader, ".obj": vtk.vtkOBJReader, ".stl": vtk.vtkSTLReader,
              ".vtk": vtk.vtkUnstructuredGridReader}[os.path.splitext(path)[1]]()
    reader.SetFileName(path)
    reader.Update()
    if path.endswith(".vtk"):  # brink's mesh .vtk is a grid of triangles: as polydata for the filters
        surface = vtk.vtkGeometryFilter()
        surface.SetInputConnection(reader.GetOutputPort())
        surface.Update()
        return surface.GetOutput()
    return reader.GetOutput()


def distance_coloured(mesh, reference, rho, top):
    """The mesh with point scalars |distance to reference| / rho, and its actor coloured 0..top."""
    implicit = vtk.vtkImplicitPolyDataDistance()
    implicit.SetInput(reference)
    values = vtk.vtkDoubleArray()
    values.SetName("distance_rho")
    points = mesh.GetPoints()
    for i in range(mesh.GetNumberOfPoints()):
        values.InsertNextValue(abs(implicit.EvaluateFunction(points.GetPoint(i))) / rho)
    mesh.GetPointData().SetScalars(values)
    lut = vtk.vtkLookupTable()
    lut.SetHueRange(0.66, 0.0)
    lut.SetTableRange(0.0, top)
    lut.Build()
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(mesh)
    mapper.SetLookupTable(lut)
    mapper.SetScalarRange(0.0, top)
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    return actor, lut


def normals_actor(particles, every=6, length=0.2):
    """Boundary particles as points and every `every`-th normal as a line of `length`."""
    pts = vtk.vtkPoints()
    lines = vtk.vtkCellArray()
    data = particles.GetPointData().GetArray("Normals")
    for i in range(0, particles.GetNumberOfPoints(), every):
        p = particles.GetPoint(i)
        n = data.GetTuple3(i)
        a = pts.InsertNextPoint(p)
        b = pts.InsertNextPoint([p[k] + length * n[k] for k in range(3)])
        line = vtk.vtkLine()
        line.GetPointIds().SetId(0, a)
        line.GetPointIds().SetId(1, b)
        lines.InsertNextCell(line)
    poly = vtk.vtkPolyData()
    poly.SetPoints(pts)
    poly.SetLines(lines)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(poly)
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.55, 0.3, 0.1)
    verts = vtk.vtkVertexGlyphFilter()
    verts.SetInputData(particles)
    pmapper = vtk.vtkPolyDataMapper()
    pmapper.SetInputConnection(verts.GetOutputPort())
    pmapper.ScalarVisibilityOff()
    pactor = vtk.vtkActor()
    pactor.SetMapper(pmapper)
    pactor.GetProperty().SetColor(0.8, 0.1, 0.1)
    pactor.GetProperty().SetPointSize(2)
    return [pactor, actor]


def label(text):
    t = vtk.vtkTextActor()
    t.SetInput(text)
    t.GetTextProperty().SetFontSize(18)
    t.GetTextProperty().SetColor(0, 0, 0)
    t.SetPosition(10, 10)
    return t


def save(window, png):
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(png)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    print("wrote " + png)


def panels(groups, png, size=(480, 440), camera=None, shared_camera=True):
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(size[0] * len(groups), size[1])
    shared = None
    for i, actors in enumerate(groups):
        ren = vtk.vtkRenderer()
        ren.SetViewport(i / len(groups), 0, (i + 1) / len(groups), 1)
        ren.SetBackground(1, 1, 1)
        for a in actors:
            (ren.AddViewProp if isinstance(a, (vtk.vtkTextActor, vtk.vtkScalarBarActor)) else ren.AddActor)(a)
        if shared is None or not shared_camera:
            ren.ResetCamera()
            if camera:
                camera(ren.GetActiveCamera())
                ren.ResetCamera()
            shared = ren.GetActiveCamera()
        elif shared_camera:
            ren.SetActiveCamera(shared)
        window.AddRenderer(ren)
    save(window, png)


def bunny_figure(out, png, rho, top=0.1):
    reference = read(os.path.join(out, "bunny_reference.obj"))
    particles = read(os.path.join(out, "bunny_normals.ply"))
    apss, lut = distance_coloured(read(os.path.join(out, "bunny_apss.ply")), reference, rho, top)
    poisson, _ = distance_coloured(read(os.path.join(out, "bunny_poisson.ply")), reference, rho, top)
    colour, _ = distance_coloured(read(os.path.join(out, "bunny_colorfield.ply")), reference, rho, top)
    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(lut)
    bar.SetTitle("distance / rho")
    bar.SetNumberOfLabels(3)
    bar.SetWidth(0.12)
    bar.SetHeight(0.5)
    bar.SetPosition(0.85, 0.3)
    bar.GetTitleTextProperty().SetColor(0, 0, 0)
    bar.GetLabelTextProperty().SetColor(0, 0, 0)
    panels([normals_actor(particles) + [label("boundary particles and normals")],
            [apss, label("APSS in the band (default)")],
            [poisson, label("Screened Poisson (depth 8)")],
            [colour, label("colour field, all particles"), bar]], png)


def enright_figure(folder, png):
    frames = sorted(glob.glob(os.path.join(folder, "enright3d_t*.ply")),
                    key=lambda p: float(re.search(r"_t([\d.]+)\.ply$", p).group(1)))
    groups = []
    for f in frames:
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputData(read(f))
        actor = vtk.vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(0.55, 0.7, 0.9)
        groups.append([actor, label("t = " + re.search(r"_t([\d.]+)\.ply$", f).group(1))])
    if groups:
        panels(groups, png, size=(300, 300), camera=lambda c: c.Azimuth(35) or c.Elevation(25),
               shared_camera=False)
