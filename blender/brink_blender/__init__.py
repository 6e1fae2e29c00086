"""brink's Blender add-on: a mesh object that shows the surface of a particle sequence, reconstructed
by brink for the frame on screen (and for each frame a render draws). docs/blender.md tells how to
install it; the work is brink.blender_support's (tested without Blender), this package only declares
the settings and the panel and hands the arrays to Blender's mesh."""

bl_info = {
    "name": "brink: surfaces from particles",
    "author": "the brink developers",
    "version": (1, 0, 0),
    "blender": (3, 4, 0),
    "location": "File > Import > brink surface from particles; Properties > Object > brink surface",
    "description": "The closed surface of particle frames (SPH, MPS, FLIP, PBF), by brink, frame by frame",
    "category": "Import-Export",
}

import bpy

from . import frames, settings, ui

_classes = settings.classes + ui.classes


def register():
    for cls in _classes:
        bpy.utils.register_class(cls)
    settings.attach()
    ui.attach()
    frames.attach()


def unregister():
    frames.detach()
    ui.detach()
    settings.detach()
    for cls in reversed(_classes):
        bpy.utils.unregister_class(cls)
