"""The add-on's operators (File > Import > brink surface from particles; update; list the files again)
and its panel (Properties > Object > brink surface)."""
import os

import bpy
from bpy.props import StringProperty
from bpy_extras.io_utils import ImportHelper

from . import frames, module_path, settings


class BRINK_OT_add_surface(bpy.types.Operator, ImportHelper):
    """A new mesh object that shows the surface of the chosen particle sequence, frame by frame"""

    bl_idname = "brink.add_surface"
    bl_label = "brink surface from particles"
    bl_options = {"REGISTER", "UNDO"}

    filter_glob: StringProperty(default="*", options={"HIDDEN"})
    rho: StringProperty(name="rho", default="auto",
                        description="The sampling radius in the particles' units, or auto")

    def execute(self, context):
        name = os.path.splitext(os.path.basename(self.filepath))[0] or "brink surface"
        mesh = bpy.data.meshes.new(name)
        obj = bpy.data.objects.new(name, mesh)
        context.collection.objects.link(obj)
        s = obj.brink_surface
        s.particles, s.rho = self.filepath, self.rho
        s.first_frame = context.scene.frame_current - _place_in_sequence(self.filepath)
        s.enabled = True  # the update shows the current frame
        # A render changes frames while it draws: the handler's mesh edits need the interface locked.
        context.scene.render.use_lock_interface = True
        for other in context.view_layer.objects.selected:
            other.select_set(False)
        obj.select_set(True)
        context.view_layer.objects.active = obj
        if len(mesh.polygons) == 0:  # nothing to show at this frame, or the surface failed: say why
            self.report({"WARNING"}, s.status)
        return {"FINISHED"}


def _place_in_sequence(path):
    """The place of `path` among its sequence's files (0 where that cannot be told), so that the file
    picked is the one shown at the current frame, the others in order around it."""
    support = module_path.support(settings.preferred_module_path())
    if support is None:
        return 0
    try:
        files = [file for _, file in frames.files_of(support, bpy.path.abspath(path))]
    except (support.brink.InputError, OSError):
        return 0
    same = [k for k, file in enumerate(files) if os.path.exists(file) and os.path.samefile(file, path)]
    return same[0] if same else 0


class BRINK_OT_update_surface(bpy.types.Operator):
    """Reconstruct the active object's surface for the current frame again, listing its files anew"""

    bl_idname = "brink.update_surface"
    bl_label = "Update"

    @classmethod
    def poll(cls, context):
        obj = context.object
        return obj is not None and obj.type == "MESH" and obj.brink_surface.enabled

    def execute(self, context):
        frames.forget_files()
        frames.refresh(context.object, context.scene)
        return {"FINISHED"}


class BRINK_PT_surface(bpy.types.Panel):
    bl_label = "brink surface"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "object"

    @classmethod
    def poll(cls, context):
        return context.object is not None and context.object.type == "MESH"

    def draw_header(self, context):
        self.layout.prop(context.object.brink_surface, "enabled", text="")

    def draw(self, context):
        s = context.object.brink_surface
        layout = self.layout
        layout.use_property_split = True
        layout.active = s.enabled
        if module_path.support(settings.preferred_module_path()) is None:
            layout.label(text=module_path.error(), icon="ERROR")
        layout.prop(s, "particles")
        layout.prop(s, "frame_mode")
        layout.prop(s, "first_frame" if s.frame_mode == "index" else "offset")
        layout.prop(s, "rho")
        layout.prop(s, "cell_size")
        layout.prop(s, "smooth")
        layout.prop(s, "shading")
        layout.prop(s, "refine_rims")
        layout.prop(s, "particle_pull")
        layout.prop(s, "decimate")
        layout.prop(s, "attributes")
        layout.prop(s, "threads")
        layout.prop(s, "prefetch")
        layout.operator(BRINK_OT_update_surface.bl_idname, icon="FILE_REFRESH")
        if s.status:
            layout.label(text=s.status, icon="INFO")


def _import_menu(self, context):
    self.layout.operator(BRINK_OT_add_surface.bl_idname, text="brink surface from particles")


classes = (BRINK_OT_add_surface, BRINK_OT_update_surface, BRINK_PT_surface)


def attach():
    bpy.types.TOPBAR_MT_file_import.append(_import_menu)


def detach():
    bpy.types.TOPBAR_MT_file_import.remove(_import_menu)
