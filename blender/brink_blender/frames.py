"""The frame handler: after every frame change (on screen, and for each frame a render draws), each
object with its brink surface on shows the surface of the particle file of that frame."""
import os
import time
import traceback

import bpy
from bpy.app.handlers import persistent

from . import mesh_update, module_path, settings

_cache = None      # brink.blender_support.SurfaceCache, once brink imports
_sequences = {}    # particle path -> its files (sequence_files), listed once per path
# Per mesh: the arrays it holds (kept alive, so compared by identity), so that a frame showing the same
# surface (a still, a setting that changes nothing) does not fill the mesh again (2.5M triangles: seconds).
_shown = {}


def _support():
    global _cache
    support = module_path.support(settings.preferred_module_path())
    if support is not None and _cache is None:
        _cache = support.SurfaceCache()
    return support


def forget_files():
    """Lists every sequence's files again at the next update (files added since), and drops the surfaces
    kept."""
    _sequences.clear()
    _shown.clear()
    if _cache is not None:
        _cache.clear()


def files_of(support, path):
    """The particle files of the sequence `path` names (support.sequence_files), listed once per path
    until forget_files()."""
    if path not in _sequences:
        _sequences[path] = support.sequence_files(path)
    return _sequences[path]


def wait_for_prefetch():
    """Waits for the background reconstruction under way, if any (tests; Blender's exit does not)."""
    if _cache is not None:
        _cache.wait()


def refresh(obj, scene):
    """Shows in `obj`'s mesh the surface of the scene's current frame (or nothing, saying why)."""
    if obj is None or obj.type != "MESH" or not obj.brink_surface.enabled:
        return
    s = obj.brink_surface
    support = _support()
    if support is None:
        s.status = module_path.error()
        return
    brink = support.brink
    frame = scene.frame_current
    try:
        path = bpy.path.abspath(s.particles)
        if not s.particles:
            raise brink.InputError("no particle file chosen")
        files = files_of(support, path)
        file = support.file_for_frame(files, frame, s.frame_mode, s.first_frame, s.offset)
        if file is None:
            _shown.pop(obj.data.as_pointer(), None)
            mesh_update.clear(obj.data)
            s.status = f"frame {frame}: no particle file ({len(files)} in the sequence)"
            return
        start = time.perf_counter()
        rho, options = support.parse_rho(s.rho), support.surface_options(s.as_settings())
        attributes = support.attribute_names(s.attributes)
        arrays, stats = _cache.surface(file, rho, options, attributes)
        if s.prefetch:  # the frame a playback or a render shows next, while this one fills the mesh
            following = support.file_for_frame(files, frame + scene.frame_step, s.frame_mode,
                                               s.first_frame, s.offset)
            if following is not None and following != file:
                _cache.prefetch(following, rho, options, attributes)
        smooth = s.shading != "flat"
        shown = _shown.get(obj.data.as_pointer())
        if shown is None or shown[0] is not arrays or shown[1:] != (smooth, len(obj.data.vertices)):
            mesh_update.fill(obj.data, arrays, smooth=smooth)
            _shown[obj.data.as_pointer()] = (arrays, smooth, len(obj.data.vertices))
        s.status = (f"frame {frame}: {os.path.basename(file)}, {len(arrays['vertices']) // 3} vertices, "
                    f"{len(arrays['loop_starts'])} triangles, rho {stats['rho']:.6g} ({stats['rho_source']}), "
                    f"{time.perf_counter() - start:.2f} s")
    except Exception as error:  # noqa: BLE001 (brink's refusals and anything else: no half-filled mesh)
        _shown.pop(obj.data.as_pointer(), None)
        mesh_update.clear(obj.data)
        known = isinstance(error, (brink.InputError, OSError))
        s.status = f"frame {frame}: {error}" if known else f"frame {frame}: {type(error).__name__}: {error}"
        print(f"brink surface {obj.name}: {s.status}")
        if not known:
            traceback.print_exc()


@persistent
def _on_frame_change(scene, depsgraph=None):
    for obj in scene.objects:
        if obj.type == "MESH" and obj.brink_surface.enabled:
            refresh(obj, scene)


def attach():
    if _on_frame_change not in bpy.app.handlers.frame_change_post:
        bpy.app.handlers.frame_change_post.append(_on_frame_change)


def detach():
    if _on_frame_change in bpy.app.handlers.frame_change_post:
        bpy.app.handlers.frame_change_post.remove(_on_frame_change)
