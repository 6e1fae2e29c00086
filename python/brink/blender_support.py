"""What brink's Blender add-on (blender/brink_blender, docs/blender.md) runs, kept out of the add-on so
that it is tested without Blender: which particle file a scene frame shows, the add-on's settings as
brink.reconstruct_surface's options, the surface of one file, and that surface as the flat arrays that
Blender's mesh API (foreach_set) takes. Nothing here imports bpy.

Blender keeps positions and normals in single precision, so the arrays are float32 and int32.
"""
import collections
import os
import re
import threading

import numpy as np

import brink
from brink._guards import rho_from_text

# How a scene frame picks its particle file: "index" counts the files in their order from the first
# frame (a run written every 100 steps plays one file per frame), "number" takes the file whose number
# is the scene frame plus an offset (frames without a file show nothing).
FRAME_MODES = ("index", "number")


def sequence_files(path):
    """The particle files that `path` names, as a list of (number, path) in playing order: a ParaView
    collection (.pvd) gives its files in order, numbered from 0; a file, the files of its folder that
    differ from it only in the last run of digits before the extension (fluid_0100.hdf5 names
    fluid_0000.hdf5, fluid_0100.hdf5 ...), or only itself where there is none; a name with `{}` or
    `{:04}` that is no file, the frames brink.frames matches. Raises brink.InputError naming the path
    where nothing is there, and where two files give one number (frame_7 and frame_07)."""
    path = os.fspath(path)
    if _is_collection(path):
        return [(k, file) for k, (_, file) in enumerate(brink.read_collection(path))]
    folder, name = os.path.split(path)
    if not os.path.isfile(path):
        if re.search(r"\{(:0\d+)?\}", name):
            return brink.frames(path)
        raise brink.InputError(f"{path}: no such particle file")
    stem = os.path.splitext(name)[0]  # the digits of an extension (.hdf5, .h5) are no frame number
    digits = list(re.finditer(r"\d+", stem))
    if not digits:
        return [(0, path)]
    prefix, suffix = name[:digits[-1].start()], name[digits[-1].end():]
    shape = re.compile(re.escape(prefix) + r"(\d+)" + re.escape(suffix) + r"\Z")
    numbered = {}
    for other in sorted(os.listdir(folder or ".")):
        match = shape.match(other)
        if match is None or not os.path.isfile(os.path.join(folder, other)):
            continue
        number = int(match.group(1))
        if number in numbered:
            raise brink.InputError(f"{path}: {numbered[number]} and {other} are both frame {number}")
        numbered[number] = other
    return [(number, os.path.join(folder, numbered[number])) for number in sorted(numbered)]


def _is_collection(path):
    """Whether the file is a ParaView collection, by its start (a VTKFile of type Collection)."""
    try:
        with open(path, "rb") as file:
            start = file.read(4096)
    except OSError:
        return False
    return re.search(rb"<VTKFile[^>]*type\s*=\s*[\"']Collection[\"']", start) is not None


def file_for_frame(files, frame, mode="index", first_frame=1, offset=0):
    """The path of `files` (sequence_files') that scene `frame` shows, or None where it shows none. One
    file alone shows at every frame (a still frame); else `mode` "index": the (frame - first_frame)-th
    file; "number": the file numbered frame + offset."""
    if mode not in FRAME_MODES:
        raise brink.InputError(f"frame mode: expected one of {', '.join(FRAME_MODES)}, got '{mode}'")
    if len(files) == 1:
        return files[0][1]
    if mode == "index":
        k = frame - first_frame
        return files[k][1] if 0 <= k < len(files) else None
    wanted = frame + offset
    return next((file for number, file in files if number == wanted), None)


def parse_rho(text):
    """The add-on's rho field: "auto" or a finite number > 0, as brink.reconstruct_surface takes it
    (refused here, before a frame's file is read, with the words of any other rho)."""
    return rho_from_text(text, positive=True)


def attribute_names(text):
    """The add-on's attribute field: names separated by commas or spaces, each once, in order."""
    names = [name for name in re.split(r"[,\s]+", text) if name]
    return list(dict.fromkeys(names))


def surface_options(settings):
    """brink.reconstruct_surface's keyword options from the add-on's settings, a mapping of: cell_size,
    smooth (iterations), refine_rims, particle_pull, vertex_normals, decimate (the largest distance
    from the surface, 0: none) and threads (0: all cores). The defaults are brink reconstruct's."""
    options = {
        "cell_size": float(settings.get("cell_size", 0.5)),
        "smooth": int(settings.get("smooth", 0)),
        "refine_rims": bool(settings.get("refine_rims", False)),
        "particle_pull": bool(settings.get("particle_pull", False)),
        "vertex_normals": bool(settings.get("vertex_normals", True)),
        "threads": int(settings.get("threads", 0)),
    }
    if float(settings.get("decimate", 0.0)) > 0.0:
        options["decimate"] = float(settings["decimate"])
    return options


def reconstruct_file(path, rho, options, attributes=()):
    """The surface of the particle file `path` (any format brink reads) as (brink.Mesh, the rho it used,
    where that came from), with the named particle attributes interpolated onto its vertices. rho
    "auto" is the CLI's: the file's smoothing length or particle radius where it has one, else
    estimated from the sampling (brink.Frame.rho). Raises brink.InputError naming the file: for a 2-D
    frame (curves, not a surface), a missing attribute (with the ones the file has), and for what
    brink.read and brink.reconstruct_surface refuse."""
    frame = brink.read(path)
    points = frame.points
    if points.shape[1] != 3:
        raise brink.InputError(f"{path}: {points.shape[1]}-D particles give curves, not a surface "
                               "(brink reconstruct writes them); the add-on shows 3-D surfaces")
    missing = [name for name in attributes if name not in frame.attributes]
    if missing:
        has = ", ".join(sorted(frame.attributes)) or "none"
        raise brink.InputError(f"{path}: no particle attribute {', '.join(missing)} (the file has: {has})")
    carried = {name: frame.attributes[name] for name in attributes}
    try:
        source = "given"
        if rho == "auto":
            rho, source = frame.rho, frame.rho_source
        mesh = brink.reconstruct_surface(points, rho, interpolate_attributes=carried or None, **options)
    except brink.InputError as error:
        raise brink.InputError(f"{path}: {error}") from error
    return mesh, rho, source


def blender_arrays(mesh):
    """A brink.Mesh as Blender's mesh API takes it: vertices (3V float32), loops (3T int32: the
    triangles' corners), loop_starts (T int32), normals (3V float32 or None) and attributes, a dict name
    -> (Blender's data type, its foreach_set key, flat float32 values): FLOAT for a scalar,
    FLOAT_VECTOR for 3 components, and a FLOAT per component ("name[k]") otherwise."""
    triangles = np.asarray(mesh.triangles)
    attributes = {}
    for name, values in mesh.attributes.items():
        values = np.asarray(values, dtype=np.float32)
        if values.ndim == 1:
            attributes[name] = ("FLOAT", "value", values)
        elif values.shape[1] == 3:
            attributes[name] = ("FLOAT_VECTOR", "vector", values.reshape(-1))
        else:
            for k in range(values.shape[1]):
                attributes[f"{name}[{k}]"] = ("FLOAT", "value", np.ascontiguousarray(values[:, k]))
    normals = None if mesh.normals is None else np.asarray(mesh.normals, dtype=np.float32).reshape(-1)
    return {
        "vertices": np.asarray(mesh.vertices, dtype=np.float32).reshape(-1),
        "loops": triangles.astype(np.int32).reshape(-1),
        "loop_starts": np.arange(0, 3 * len(triangles), 3, dtype=np.int32),
        "normals": normals,
        "attributes": attributes,
    }


class SurfaceCache:
    """The last `size` surfaces, by file (its path, size and modification time, so that a file written
    again is read again) and settings: scrubbing back over frames already seen costs no reconstruction.
    prefetch() computes one more in a background thread (brink's calls release the GIL), so that the
    next frame of a playback is ready or under way when it is asked for; surface() waits for it then."""

    def __init__(self, size=8):
        self.size = size
        self._entries = collections.OrderedDict()
        self._lock = threading.Lock()
        self._pending = {}  # key -> the thread of the prefetch under way (one at a time)

    @staticmethod
    def key(path, rho, options, attributes):
        stat = os.stat(path)
        return (os.path.abspath(path), stat.st_size, stat.st_mtime_ns, rho, tuple(sorted(options.items())),
                tuple(attributes))

    def _keep(self, key, entry):  # under the lock
        self._entries[key] = entry
        self._entries.move_to_end(key)
        while len(self._entries) > self.size:
            self._entries.popitem(last=False)

    @staticmethod
    def _compute(path, rho, options, attributes):
        mesh, used, source = reconstruct_file(path, rho, options, attributes)
        return blender_arrays(mesh), {**mesh.stats, "rho": used, "rho_source": source}

    def surface(self, path, rho, options, attributes=()):
        """blender_arrays of reconstruct_file's mesh, and its stats with the rho used ("rho") and where
        it came from ("rho_source"), from the cache where it holds them (a prefetch of the same under
        way is waited for)."""
        key = self.key(path, rho, options, attributes)
        with self._lock:
            thread = self._pending.get(key)
        if thread is not None:
            thread.join()
        with self._lock:
            if key in self._entries:
                self._entries.move_to_end(key)
                return self._entries[key]
        # Not cached (or the prefetch failed: the refusal is raised here, as the call's own).
        entry = self._compute(path, rho, options, attributes)
        with self._lock:
            self._keep(key, entry)
        return entry

    def prefetch(self, path, rho, options, attributes=()):
        """Starts computing surface()'s entry in a background thread, unless it is cached or another
        prefetch is under way. Returns whether it started one."""
        try:
            key = self.key(path, rho, options, attributes)
        except OSError:
            return False  # surface() will say so at that frame

        def run():
            try:
                entry = self._compute(path, rho, options, attributes)
            except Exception:  # noqa: BLE001 (surface() computes it again and raises the refusal itself)
                entry = None
            with self._lock:
                if entry is not None:
                    self._keep(key, entry)
                del self._pending[key]

        with self._lock:
            if key in self._entries or self._pending:
                return False
            thread = threading.Thread(target=run, name="brink prefetch", daemon=True)
            self._pending[key] = thread
            thread.start()
        return True

    def wait(self):
        """Waits for the prefetch under way, if any."""
        with self._lock:
            threads = list(self._pending.values())
        for thread in threads:
            thread.join()

    def clear(self):
        self.wait()
        with self._lock:
            self._entries.clear()
