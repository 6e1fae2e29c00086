"""The Blender add-on in Blender (ctest blender_addon; blender/tests/run_checks.sh runs it):

    blender -b --factory-startup --python-exit-code 1 --python addon_checks.py -- WORK_DIR

with the add-on under $BLENDER_USER_SCRIPTS/addons/brink_blender (a link to the build tree's copy, which
finds the build's module by itself). Each check compares what Blender holds with brink's own result
for the same file: the mesh to the float32 bit, its normals, its attributes, its topology; then the
frame changes, the refusals, a saved and reopened .blend, and two frames of an animation render."""
import math
import os
import sys

import addon_utils
import bmesh
import bpy
import numpy as np

work = sys.argv[sys.argv.index("--") + 1]
RHO = 0.30269443325815193
failures = []


def check(condition, what):
    print(("ok    " if condition else "FAIL  ") + what)
    if not condition:
        failures.append(what)


addon = addon_utils.enable("brink_blender", default_set=True, handle_error=None)
check(addon is not None, "the add-on is enabled")
from brink_blender import module_path  # noqa: E402

support = module_path.support()
check(support is not None, f"the add-on imports brink by itself ({module_path.error()})")
brink = support.brink
source = os.path.join(os.environ["BRINK_SOURCE_DIR"], "data", "bunny_volume_14k.ply")
points = brink.read(source).points
paths = []
for k, scale in enumerate((1.0, 1.1, 1.2)):
    paths.append(os.path.join(work, f"bunny_{k:03d}.ply"))
    brink.write(paths[-1], points * scale,
                attributes={"speed": np.linalg.norm(points, axis=1) * scale, "velocity": points * scale})
with open(os.path.join(work, "bunny_003.ply"), "w") as bad:  # a fourth frame that is no PLY
    bad.write("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nend_header\n1\n")


def expected(path, **settings):
    mesh = brink.reconstruct_surface(brink.read(path).points, RHO, **support.surface_options(settings))
    return mesh


def mesh_arrays(obj):
    mesh = obj.data
    vertices = np.empty(3 * len(mesh.vertices), dtype=np.float32)
    mesh.vertices.foreach_get("co", vertices)
    loops = np.empty(len(mesh.loops), dtype=np.int32)
    mesh.loops.foreach_get("vertex_index", loops)
    return vertices, loops


scene = bpy.context.scene
scene.frame_start, scene.frame_end = 1, 4
scene.frame_set(1)
bpy.ops.brink.add_surface(filepath=paths[0], rho=str(RHO))
obj = bpy.context.object
s = obj.brink_surface
print(s.status)

# Frame 1: brink's mesh, to the bit of Blender's single precision.
first = expected(paths[0])
vertices, loops = mesh_arrays(obj)
check(np.array_equal(vertices, first.vertices.astype(np.float32).reshape(-1)), "frame 1: brink's vertices")
check(np.array_equal(loops, first.triangles.reshape(-1).astype(np.int32)), "frame 1: brink's triangles")
check(all(p.loop_total == 3 for p in obj.data.polygons), "every polygon a triangle")
bm = bmesh.new()
bm.from_mesh(obj.data)
closed = all(len(e.link_faces) == 2 for e in bm.edges)
euler = len(bm.verts) - len(bm.edges) + len(bm.faces)
bm.free()
check(closed and euler == 2, f"closed, Euler characteristic 2 in Blender's own edges (got {euler})")
# Smooth shading with brink's normals: each corner's normal is its vertex's (custom normals are kept
# in a compressed form, hence the tolerance of a degree).
if hasattr(obj.data, "calc_normals_split"):
    obj.data.calc_normals_split()
corner_normals = np.empty(3 * len(obj.data.loops), dtype=np.float32)
obj.data.loops.foreach_get("normal", corner_normals)
wanted = first.normals[loops].reshape(-1, 3)
cosines = np.sum(corner_normals.reshape(-1, 3) * wanted, axis=1)
check(np.min(cosines) > math.cos(math.radians(1.0)), f"corner normals within 1 degree of brink's (min cos "
      f"{np.min(cosines):.6f})")
check(all(p.use_smooth for p in obj.data.polygons) and obj.data.has_custom_normals, "shaded smooth, custom normals")
s.shading = "blender"
check(all(p.use_smooth for p in obj.data.polygons) and not obj.data.has_custom_normals,
      "Blender's normals: smooth, no custom normals")
check(np.array_equal(mesh_arrays(obj)[0], first.vertices.astype(np.float32).reshape(-1)),
      "Blender's normals: the same mesh")
s.shading = "flat"
check(not any(p.use_smooth for p in obj.data.polygons) and not obj.data.has_custom_normals, "flat")
s.shading = "brink"

# Attributes, for shaders.
s.attributes = "speed, velocity"
carried = brink.reconstruct_surface(points, RHO, interpolate_attributes={
    "speed": np.linalg.norm(points, axis=1), "velocity": points}, **support.surface_options({}))
speed = obj.data.attributes.get("speed")
velocity = obj.data.attributes.get("velocity")
check(speed is not None and speed.data_type == "FLOAT" and speed.domain == "POINT", "speed: a float per vertex")
check(velocity is not None and velocity.data_type == "FLOAT_VECTOR", "velocity: a vector per vertex")
if speed is not None and velocity is not None:
    got = np.empty(len(obj.data.vertices), dtype=np.float32)
    speed.data.foreach_get("value", got)
    check(np.array_equal(got, carried.attributes["speed"].astype(np.float32)), "speed: brink's interpolation")
    got = np.empty(3 * len(obj.data.vertices), dtype=np.float32)
    velocity.data.foreach_get("vector", got)
    check(np.array_equal(got, carried.attributes["velocity"].astype(np.float32).reshape(-1)),
          "velocity: brink's interpolation")

# Prefetch: after frame 1 the next frame's surface is computed in the background, and frame 2 takes it.
from brink_blender import frames  # noqa: E402

frames.forget_files()
scene.frame_set(1)
frames.wait_for_prefetch()
options = support.surface_options(s.as_settings())
key = frames._cache.key(paths[1], RHO, options, ["speed", "velocity"])
check(key in frames._cache._entries, "after frame 1, frame 2's surface is prefetched")
computed, real = [], support.reconstruct_file
support.reconstruct_file = lambda *a: (computed.append(a[0]), real(*a))[1]
scene.frame_set(2)
support.reconstruct_file = real
second = expected(paths[1])
check(paths[1] not in computed and mesh_arrays(obj)[0].size == 3 * len(second.vertices),
      f"frame 2 takes the prefetched surface (computed again: {computed})")
frames.wait_for_prefetch()

# Frame changes: the k-th file at frame k + 1; none past the end; the bad file named.
scene.frame_set(3)
third = expected(paths[2])
check(mesh_arrays(obj)[0].size == 3 * len(third.vertices) and "bunny_002.ply" in s.status,
      f"frame 3 shows bunny_002.ply ({s.status})")
check(obj.data.attributes.get("speed") is not None, "frame 3 keeps the attributes")
scene.frame_set(4)
check(len(obj.data.polygons) == 0 and "bunny_003.ply" in s.status, f"frame 4: empty, the bad file named ({s.status})")
scene.frame_set(5)
check(len(obj.data.polygons) == 0 and "no particle file" in s.status, f"frame 5: empty ({s.status})")
s.frame_mode, s.offset = "number", -1
scene.frame_set(2)
check(len(obj.data.vertices) == len(expected(paths[1]).vertices), f"by number, offset -1: frame 2 shows file 1 "
      f"({s.status})")
s.frame_mode, s.offset = "index", 0

# Another file picked: it shows at the current frame, the next one at the next frame.
bpy.ops.brink.add_surface(filepath=paths[1], rho=str(RHO))
picked = bpy.context.object
check(picked.brink_surface.first_frame == 1 and "bunny_001.ply" in picked.brink_surface.status,
      f"the second file picked at frame 2 shows there ({picked.brink_surface.status})")
scene.frame_set(3)
check("bunny_002.ply" in picked.brink_surface.status, f"and the third at frame 3 ({picked.brink_surface.status})")
bpy.data.objects.remove(picked)
bpy.context.view_layer.objects.active = obj
scene.frame_set(2)

# Refusals: the panel's status says why, the mesh is empty, nothing raises.
s.rho = "0,3"
check(len(obj.data.polygons) == 0 and "rho: expected a number" in s.status, f"a bad rho: {s.status}")
s.rho = str(RHO)
s.attributes = "pressure"
check(len(obj.data.polygons) == 0 and "no particle attribute pressure" in s.status, f"a missing attribute: {s.status}")
s.attributes = "speed"
check(len(obj.data.polygons) > 0 and obj.data.attributes.get("velocity") is None,
      "an attribute left out is removed from the mesh")

# Options reach brink: two smoothing iterations give brink's smoothed mesh.
s.smooth = 2
vertices, _ = mesh_arrays(obj)
smoothed = brink.reconstruct_surface(brink.read(paths[1]).points, RHO, **support.surface_options({"smooth": 2}))
check(np.array_equal(vertices, smoothed.vertices.astype(np.float32).reshape(-1)), "smoothing: brink's smoothed mesh")
s.smooth = 0

# A collection (.pvd) of the frames, played in its order.
brink.write_collection(os.path.join(work, "run.pvd"), [(0.0, paths[2]), (1.0, paths[0])])
s.particles = os.path.join(work, "run.pvd")
scene.frame_set(1)
check(len(obj.data.vertices) == len(third.vertices), f"a .pvd: frame 1 shows its first file ({s.status})")
s.particles = paths[0]

# A still frame (a name without digits) shows at every frame, its mesh filled once.
still = os.path.join(work, "still.ply")
brink.write(still, points)
from brink_blender import mesh_update  # noqa: E402

fills, fill = [], mesh_update.fill
mesh_update.fill = lambda *a, **k: (fills.append(1), fill(*a, **k))
s.particles, s.attributes = still, ""
for f in (1, 2, 3):
    scene.frame_set(f)
mesh_update.fill = fill
check(len(fills) == 1 and len(obj.data.vertices) == len(first.vertices), f"a still: filled once for 3 frames "
      f"({len(fills)})")
# A failure inside the update (here a fill that raises) leaves the mesh empty, the error in the status.
def failing_fill(*a, **k):
    raise RuntimeError("no room")


mesh_update.fill = failing_fill
s.smooth = 1  # another surface, so the mesh is filled again
mesh_update.fill = fill
check(len(obj.data.polygons) == 0 and "RuntimeError: no room" in s.status, f"a failing fill: {s.status}")
s.smooth = 0

# An attribute named like one of Blender's own keeps its values under another name.
brink.write(still, points, attributes={"position": points})
s.attributes = "position"
mine = obj.data.attributes.get("position_particles")
check(mine is not None and mine.data_type == "FLOAT_VECTOR", "'position' becomes 'position_particles'")
s.particles, s.attributes = paths[0], "speed"

# Saved and opened again: the settings and the handler are there.
blend, name = os.path.join(work, "scene.blend"), obj.name
bpy.ops.wm.save_as_mainfile(filepath=blend)
bpy.ops.wm.open_mainfile(filepath=blend)
scene = bpy.context.scene
obj = scene.objects[name]
scene.frame_set(3)
check(obj.brink_surface.enabled and len(obj.data.vertices) == len(third.vertices),
      f"reopened: frame 3 shows bunny_002.ply ({obj.brink_surface.status})")

# An animation render changes frames itself: two frames of different sizes give different pictures.
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 4
scene.cycles.use_denoising = False  # Debian's Blender has no OpenImageDenoise
scene.render.resolution_x = scene.render.resolution_y = 48
scene.render.resolution_percentage = 100
scene.render.film_transparent = True
camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
scene.collection.objects.link(camera)
camera.location = (0.0, -25.0, 4.0)
camera.rotation_euler = (math.radians(83), 0.0, 0.0)
scene.camera = camera
light = bpy.data.objects.new("sun", bpy.data.lights.new("sun", type="SUN"))
scene.collection.objects.link(light)
scene.frame_start, scene.frame_end = 1, 3
scene.frame_step = 2
scene.render.filepath = os.path.join(work, "render_")
scene.render.image_settings.file_format = "PNG"
bpy.ops.render.render(animation=True)
pictures = [os.path.join(work, f"render_{f:04d}.png") for f in (1, 3)]
check(all(os.path.isfile(p) for p in pictures), "the render wrote frames 1 and 3")
if all(os.path.isfile(p) for p in pictures):
    # With a transparent film the surface's pixels are the opaque ones.
    covered = [int(np.count_nonzero(np.array(bpy.data.images.load(p).pixels[:])[3::4] > 0.5)) for p in pictures]
    check(0 < covered[0] < covered[1], f"frame 3's larger bunny covers more pixels (opaque: {covered})")

print("addon checks: " + ("all passed" if not failures else f"{len(failures)} failed: " + "; ".join(failures)))
sys.exit(1 if failures else 0)
