"""The picture of docs/paraview.md, rendered through the plugin itself:
pvbatch scripts/paraview/screenshot.py PLUGIN OUT.png (PYTHONPATH=build/python; the sandbox's pvbatch
runs it under xvfb). Left: 'Boundary Particles' on the bundled bunny, coloured by 'boundary' (red 1, grey
0) and cut in half so the interior shows; right: 'Surface from Particles' with its vertex normals."""
import os
import sys
import tempfile

from paraview import simple

plugin, out = sys.argv[1:3]
simple.LoadPlugin(plugin, ns=globals())
import brink  # noqa: E402

source_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
points, _ = brink.read(os.path.join(source_dir, "data", "bunny_volume_14k.ply"))
path = os.path.join(tempfile.mkdtemp(), "bunny.vtu")
brink.write(path, points)
rho = "0.30269443325815193"
reader = simple.XMLUnstructuredGridReader(FileName=[path])
flagged = BoundaryParticles(Input=reader, rho=rho)
half = simple.Clip(Input=flagged, ClipType="Plane", Crinkleclip=1)
half.ClipType.Origin = list(points.mean(axis=0))
half.ClipType.Normal = [0.0, 0.0, 1.0]
surface = SurfacefromParticles(Input=reader, rho=rho, vertex_normals=1)

layout = simple.CreateLayout("brink")
left = simple.CreateView("RenderView")
right = simple.CreateView("RenderView")
layout.SplitHorizontal(0, 0.5)
layout.AssignView(1, left)
layout.AssignView(2, right)
for view in (left, right):
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass

shown = simple.Show(half, left)
shown.SetRepresentationType("Points")
shown.RenderPointsAsSpheres = 1
shown.PointSize = 4
simple.ColorBy(shown, ("POINTS", "boundary"))
lut = simple.GetColorTransferFunction("boundary")
lut.InterpretValuesAsCategories = 1
lut.Annotations = ["0", "interior", "1", "boundary"]
lut.IndexedColors = [0.7, 0.7, 0.7, 0.85, 0.1, 0.1]
shown.SetScalarBarVisibility(left, False)  # the caption says it: red boundary, grey interior

mesh = simple.Show(surface, right)
mesh.ColorArrayName = ["POINTS", ""]
mesh.DiffuseColor = [0.85, 0.75, 0.6]
mesh.Specular = 0.3

for view in (left, right):
    view.CameraPosition = [0.35, 0.25, 1.0]   # the bunny's y is up, it faces +z
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.ResetCamera()
    simple.Render(view)
simple.SaveScreenshot(out, layout, ImageResolution=[960, 420])

try:  # 96 colours are plenty for two flat-shaded panels: a third of the bytes
    from PIL import Image
    Image.open(out).convert("RGB").quantize(96).save(out, optimize=True)
except ImportError:
    pass
print("wrote", out)
