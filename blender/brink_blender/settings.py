"""The add-on's settings: per object (Object.brink_surface), what it shows and how brink reconstructs
it; per Blender (the add-on's preferences), where the module brink is."""
import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, IntProperty, PointerProperty, StringProperty


def _changed(self, context):
    from . import frames  # a setting changed: the frame on screen again

    frames.refresh(self.id_data, context.scene)


class BrinkSurfaceSettings(bpy.types.PropertyGroup):
    enabled: BoolProperty(name="brink surface", default=False, update=_changed,
                          description="Show the surface of the particles of the frame on screen in this mesh")
    particles: StringProperty(
        name="Particles", subtype="FILE_PATH", update=_changed,
        description="A particle file of the sequence (its other frames differ only in the last digits of the "
                    "name), a pattern with {} for the number, or a ParaView collection (.pvd); any format brink reads")
    frame_mode: EnumProperty(
        name="Frames", default="index", update=_changed,
        items=[("index", "In order", "The files in their order, one per scene frame from the first frame"),
               ("number", "By number", "The file whose number is the scene frame plus the offset")])
    first_frame: IntProperty(name="First frame", default=1, update=_changed,
                             description="The scene frame that shows the first file")
    offset: IntProperty(name="Offset", default=0, update=_changed,
                        description="The file number shown at scene frame f is f + offset")
    rho: StringProperty(name="rho", default="auto", update=_changed,
                        description="The sampling radius in the particles' units, or auto (estimated per frame)")
    cell_size: FloatProperty(name="Cell size", default=0.5, min=0.05, max=2.0, update=_changed,
                             description="The grid's cell in units of rho (smaller: finer and slower)")
    smooth: IntProperty(name="Smoothing", default=0, min=0, max=200, update=_changed,
                        description="Taubin smoothing iterations, which keep the volume (0: none)")
    refine_rims: BoolProperty(name="Refine rims", default=False, update=_changed,
                              description="Follow rims and edges finer than the grid")
    particle_pull: BoolProperty(name="Pull to particles", default=False, update=_changed,
                                description="Pull the mesh onto the boundary particles")
    shading: EnumProperty(
        name="Shading", default="brink", update=_changed,
        items=[("brink", "brink's normals", "Smooth, with brink's vertex normals (the field's gradient) as custom "
                "normals; Blender 3.4 takes about 2 us a vertex to set them"),
               ("blender", "Blender's normals", "Smooth, with Blender's own vertex normals (faster; on the 113K bunny "
                "1.2 degrees from brink's on average, up to 59)"),
               ("flat", "Flat", "Each triangle flat")])
    decimate: FloatProperty(name="Decimate", default=0.0, min=0.0, update=_changed,
                            description="Decimate so that the mesh stays within this distance, in the particles' "
                                        "units (0: no decimation)")
    attributes: StringProperty(name="Attributes", default="", update=_changed,
                               description="Particle attributes to carry onto the mesh vertices (names separated "
                                           "by commas), for shaders: the Attribute node reads them")
    prefetch: BoolProperty(name="Prefetch", default=True,
                           description="After each frame, reconstruct the next one in the background, so that "
                                       "playback and renders wait less")
    threads: IntProperty(name="Threads", default=0, min=0, update=_changed,
                         description="Worker threads (0: all cores); the mesh does not depend on it")
    status: StringProperty(name="Status", default="", description="What the last update did")

    def as_settings(self):
        """The settings brink.blender_support.surface_options takes."""
        return {"cell_size": self.cell_size, "smooth": self.smooth, "refine_rims": self.refine_rims,
                "particle_pull": self.particle_pull, "vertex_normals": self.shading == "brink",
                "decimate": self.decimate, "threads": self.threads}


class BrinkPreferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    module_path: StringProperty(
        name="brink module folder", subtype="DIR_PATH",
        description="The folder that holds the Python package brink (the build tree's build/python, or "
                    "lib/python3.X/dist-packages under the install prefix); empty: beside the add-on or on PYTHONPATH")

    def draw(self, context):
        from . import module_path

        self.layout.prop(self, "module_path")
        if module_path.support(self.module_path) is None:
            self.layout.label(text=module_path.error(), icon="ERROR")


def preferred_module_path():
    addon = bpy.context.preferences.addons.get(__package__)
    return addon.preferences.module_path if addon else ""


classes = (BrinkSurfaceSettings, BrinkPreferences)


def attach():
    bpy.types.Object.brink_surface = PointerProperty(type=BrinkSurfaceSettings)


def detach():
    del bpy.types.Object.brink_surface
