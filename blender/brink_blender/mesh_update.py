"""Replacing a Blender mesh's geometry with brink's arrays (brink.blender_support.blender_arrays), in
bulk (foreach_set): triangles, smooth shading with brink's vertex normals as custom normals, and the
interpolated particle attributes as point attributes. Written for Blender 3.4 (tested) and the API
changes of 4.1 (auto smooth and writable polygon sizes gone; untested)."""
import numpy as np

# The names of the attributes the last update made, kept on the mesh, so the next one removes them.
_MADE = "brink_attributes"


def clear(mesh):
    """Leaves the mesh empty (a frame without particles, or one whose surface failed)."""
    _remove_made(mesh)
    mesh.clear_geometry()
    mesh.update()


def _remove_made(mesh):
    for name in mesh.get(_MADE, []):
        attribute = mesh.attributes.get(name)
        if attribute is not None:
            mesh.attributes.remove(attribute)
    mesh[_MADE] = []


def _new_attribute(mesh, name, data_type):
    """A new point attribute, or None where Blender has or keeps the name itself (position, ...)."""
    if mesh.attributes.get(name) is not None:
        return None
    try:
        return mesh.attributes.new(name=name, type=data_type, domain="POINT")
    except (RuntimeError, TypeError):
        return None


def fill(mesh, arrays, smooth=True):
    """Puts the arrays into `mesh`, which keeps its name, materials and users: shaded smooth (with the
    arrays' normals as custom normals where they have them) or flat."""
    _remove_made(mesh)
    mesh.clear_geometry()
    vertices, loops, starts = arrays["vertices"], arrays["loops"], arrays["loop_starts"]
    mesh.vertices.add(len(vertices) // 3)
    mesh.vertices.foreach_set("co", vertices)
    mesh.loops.add(len(loops))
    mesh.loops.foreach_set("vertex_index", loops)
    mesh.polygons.add(len(starts))
    mesh.polygons.foreach_set("loop_start", starts)
    try:  # Blender 4.1 and later derive it from the starts
        mesh.polygons.foreach_set("loop_total", np.full(len(starts), 3, dtype=np.int32))
    except (AttributeError, TypeError, RuntimeError):
        pass
    mesh.update(calc_edges=True)
    normals = arrays["normals"]
    mesh.polygons.foreach_set("use_smooth", np.full(len(starts), smooth, dtype=bool))
    if smooth:
        if normals is not None:
            if hasattr(mesh, "use_auto_smooth"):  # up to Blender 4.0, custom normals need it on
                mesh.use_auto_smooth = True
            mesh.normals_split_custom_set_from_vertices(normals.reshape(-1, 3))
    made = []
    for name, (data_type, key, values) in arrays["attributes"].items():
        attribute = _new_attribute(mesh, name, data_type) or _new_attribute(mesh, f"{name}_particles", data_type)
        if attribute is None:
            continue
        attribute.data.foreach_set(key, values)
        made.append(attribute.name)
    mesh[_MADE] = made
    mesh.update()
