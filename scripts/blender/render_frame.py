"""Renders one particle frame's brink surface through the Blender add-on (docs/figures/blender_addon.png):
Cycles on the CPU, smooth shading from brink's vertex normals, coloured by an interpolated particle
attribute (the Attribute node reads it from the mesh), over a floor.

    blender -b --factory-startup --python scripts/blender/render_frame.py -- BUILD_DIR PARTICLES OUT.png \
        [--attribute u] [--rho auto] [--smooth 0] [--samples 48] [--size 960 540]

The add-on is the build tree's (BUILD_DIR/blender), registered directly, so nothing is installed.
"""
import argparse
import math
import sys

import bpy

parser = argparse.ArgumentParser()
parser.add_argument("build")
parser.add_argument("particles")
parser.add_argument("out")
parser.add_argument("--attribute", default="u")
parser.add_argument("--rho", default="auto")
parser.add_argument("--smooth", type=int, default=0)
parser.add_argument("--samples", type=int, default=48)
parser.add_argument("--size", type=int, nargs=2, default=(960, 540))
args = parser.parse_args(sys.argv[sys.argv.index("--") + 1:])

sys.path.insert(0, f"{args.build}/blender")
import brink_blender  # noqa: E402

brink_blender.register()
for obj in list(bpy.data.objects):
    bpy.data.objects.remove(obj)
scene = bpy.context.scene
bpy.ops.brink.add_surface(filepath=args.particles, rho=args.rho)
surface = bpy.context.object
surface.brink_surface.attributes = args.attribute
surface.brink_surface.smooth = args.smooth
print(surface.brink_surface.status)
if not surface.data.polygons:
    sys.exit(f"render_frame: no surface: {surface.brink_surface.status}")

# Blue to white by the attribute, its range over the mesh.
values = [0.0] * len(surface.data.vertices)
surface.data.attributes[args.attribute].data.foreach_get("value", values)
low, high = min(values), max(values)
material = bpy.data.materials.new("fluid")
material.use_nodes = True
nodes, links = material.node_tree.nodes, material.node_tree.links
shader = nodes["Principled BSDF"]
shader.inputs["Roughness"].default_value = 0.25
attribute = nodes.new("ShaderNodeAttribute")
attribute.attribute_name = args.attribute
scale = nodes.new("ShaderNodeMapRange")
scale.inputs["From Min"].default_value, scale.inputs["From Max"].default_value = low, high
ramp = nodes.new("ShaderNodeValToRGB")
ramp.color_ramp.elements[0].color = (0.02, 0.12, 0.45, 1.0)
ramp.color_ramp.elements[1].color = (0.85, 0.93, 1.0, 1.0)
links.new(attribute.outputs["Fac"], scale.inputs["Value"])
links.new(scale.outputs["Result"], ramp.inputs["Fac"])
links.new(ramp.outputs["Color"], shader.inputs["Base Color"])
surface.data.materials.append(material)

# A floor under the particles' box, a sun and a camera that frames the box from the front and above.
box = [[min(v.co[k] for v in surface.data.vertices), max(v.co[k] for v in surface.data.vertices)] for k in range(3)]
centre = [(lo + hi) / 2 for lo, hi in box]
extent = max(hi - lo for lo, hi in box)
bpy.ops.mesh.primitive_plane_add(size=4 * extent, location=(centre[0], centre[1], box[2][0]))
floor_material = bpy.data.materials.new("floor")
floor_material.diffuse_color = (0.6, 0.6, 0.6, 1.0)
bpy.context.object.data.materials.append(floor_material)
sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", type="SUN"))
sun.data.energy = 3.0
sun.rotation_euler = (math.radians(40), math.radians(15), math.radians(30))
scene.collection.objects.link(sun)
camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
scene.collection.objects.link(camera)
camera.location = (centre[0] + 0.45 * extent, centre[1] - 1.9 * extent, centre[2] + 1.0 * extent)
direction = [c - p for c, p in zip(centre, camera.location)]
camera.rotation_euler = (math.atan2(math.hypot(direction[0], direction[1]), -direction[2]), 0.0,
                         math.atan2(direction[1], direction[0]) - math.pi / 2)
scene.camera = camera
scene.world.color = (0.8, 0.85, 0.9)
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = args.samples
scene.cycles.use_denoising = False  # Debian's Blender has no OpenImageDenoise
scene.render.resolution_x, scene.render.resolution_y = args.size
scene.render.resolution_percentage = 100
scene.render.filepath = args.out
bpy.ops.render.render(write_still=True)
print(f"render_frame: wrote {args.out}")
