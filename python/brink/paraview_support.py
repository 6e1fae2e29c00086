"""What brink's ParaView plugin (share/brink/paraview/brink_paraview.py) runs, kept out of the plugin so
that it is tested without ParaView: VTK datasets in, the plugin's arrays and meshes out, and the help
texts of its properties, taken from brink's own tables and docstrings (brink.reconstruct_parameters,
brink.parameters, brink.method_summary, the Args sections of brink.detect and brink.reconstruct) so
that they never drift from the module's.

Every function takes ParaView's objects as VTK ones (vtkmodules, ParaView's or python3-vtk9's): the
input's points become an (N, 3) float64 array (ParaView's points are 3-D; a coordinate that is the same
for every particle makes the run 2-D, as ``brink detect --dim 2`` drops it), and the outputs are numpy
arrays turned into VTK arrays with the CLI's names and types: 'boundary' UInt8, 'Normals' Float64 x 3.
"""
import re

import numpy as np

import brink
from brink._guards import rho_from_text



def _choices(option):
    """The words brink.reconstruct takes for `option`, in the table's order."""
    return tuple(next(row["choices"] for row in brink.reconstruct_parameters() if row["name"] == option))


# ParaView's enumerations are integers: these lists fix the order of the choices in the plugin (taken
# from brink's tables, so a new method or surface reaches the plugin without an edit here).
METHODS = tuple(brink.methods())
SURFACES = _choices("surface")
CURVE_FIELDS = _choices("curve_field")
DIMENSIONS = ("auto", "2", "3")
# The recheck's limit that the table states (brink reconstruct's default); the property at this value
# leaves the option out, so that poisson and colorfield, which refuse it, run.
RECHECK_TRIANGLES = int(next(row["default"] for row in brink.reconstruct_parameters()
                             if row["name"] == "recheck_triangles"))


def argument_help(function, name):
    """The text of argument `name` in the Args section of brink.`function`'s docstring, on one line."""
    doc = getattr(brink, function).__doc__ or ""
    match = re.search(r"\n(\s+)" + re.escape(name) + r": (.*?)(?=\n\1\S|\n\s*\n|\Z)", doc, re.S)
    if not match:
        raise KeyError(f"brink.{function} documents no argument '{name}'")
    return " ".join(match.group(2).split())


def option_help(name):
    """What brink.reconstruct_parameters() says of option `name`: its help, unit, default and CLI flag."""
    for row in brink.reconstruct_parameters():
        if row["name"] == name:
            default = "" if row["kind"] == "flag" else f" Default: {row['default']}."
            return f"{row['help']}.{default} (CLI {row['flag']})"
    raise KeyError(f"brink.reconstruct has no option '{name}'")


def method_help():
    """One line per detector: its name and brink.method_summary, for the 'method' property."""
    return "; ".join(f"{name}: {brink.method_summary(name)}" for name in METHODS)


def parameters_help():
    """Every method's named parameters as brink.parameters lists them (rho and threads are properties
    of their own; a kernel method's h, default None, follows rho), for the 'parameters' property."""
    lines = []
    for method in METHODS:
        entries = []
        for p in brink.parameters(method):
            if p["name"] in ("rho", "threads"):
                continue
            choices = f" ({'|'.join(p['choices'])})" if p["choices"] else ""
            entries.append(f"{p['name']}{choices}: {p['description']} [default {p['default']}]")
        if entries:
            lines.append(f"{method}: " + "; ".join(entries))
    return "\n".join(lines)


def parse_parameters(text):
    """'gamma=1.3, flip=spherical, cavity_viewpoints=false' as detect(**options) takes it: numbers
    as floats (integers as ints), true/false as bools, anything else as a string. brink checks the
    names and ranges; this only splits. Raises brink.InputError for an item without '='."""
    options = {}
    for item in filter(None, (part.strip() for part in re.split(r"[,;\n]", text or ""))):
        name, sep, value = (s.strip() for s in item.partition("="))
        if not sep or not name:
            raise brink.InputError(f"parameters: expected NAME=VALUE, got '{item}'")
        lowered = value.lower()
        if lowered in ("true", "false", "on", "off"):
            options[name] = lowered in ("true", "on")
        elif re.fullmatch(r"[+-]?\d+", value):
            options[name] = int(value)
        else:
            try:
                options[name] = float(value)
            except ValueError:
                options[name] = value
    return options


def point_coordinates(dataset):
    """The dataset's points as an (N, 3) float64 array (a copy when they are float32)."""
    from vtkmodules.util import numpy_support
    points = dataset.GetPoints()
    if points is None or dataset.GetNumberOfPoints() == 0:
        raise brink.InputError("the input has no points")
    return np.ascontiguousarray(numpy_support.vtk_to_numpy(points.GetData()), dtype=np.float64)


def point_arrays(dataset):
    """The dataset's named point arrays as numpy arrays (their own types), by name."""
    from vtkmodules.util import numpy_support
    data = dataset.GetPointData()
    arrays = {}
    for i in range(data.GetNumberOfArrays()):
        array = data.GetArray(i)  # None for a string or other non-numeric array
        if array is None or not array.GetName():
            continue
        try:
            arrays[array.GetName()] = numpy_support.vtk_to_numpy(array)
        except (TypeError, ValueError, AssertionError):  # a bit array: nothing brink could use
            continue
    return arrays


def planar_axis(points):
    """The first axis (0 x, 1 y, 2 z) whose coordinate every particle shares, or -1: what
    brink::constant_axis says, the coordinate ``--dim 2`` drops."""
    if len(points) < 2:
        return -1
    same = np.all(points == points[0], axis=0)
    return int(np.argmax(same)) if same.any() else -1


def run_coordinates(points, dim="auto"):
    """(coordinates to run brink on, dropped axis or -1). dim "auto": 2-D when a coordinate is the same
    for every particle (ParaView gives 2-D data z = 0), else 3-D; "2" drops that coordinate and refuses
    data without one (brink's message for --dim 2 without --drop-z); "3" keeps all three, so planar data
    gets brink's own refusal."""
    dim = str(dim)
    if dim not in DIMENSIONS:
        raise brink.InputError(f"dim: expected one of {', '.join(DIMENSIONS)}, got '{dim}'")
    axis = planar_axis(points)
    if dim == "3" or (dim == "auto" and axis < 0):
        return points, -1
    if axis < 0:
        raise brink.InputError("dim 2: every coordinate varies, so none can be dropped; use dim 3 or auto")
    return np.ascontiguousarray(np.delete(points, axis, axis=1)), axis


def choose_rho(text, coordinates, arrays):
    """(rho, where it came from) for the 'rho' property: a number, or "auto" as ``--rho auto`` takes
    it (brink::choose_rho, the library's rule): a point array named h or smoothing_length (any case),
    its median; else one named radius, 2 x its median; else brink's estimate from the sampling."""
    rho = rho_from_text(text)
    if rho != "auto":
        return rho, "given"
    from_arrays = brink._brink.rho_from_attributes(coordinates, arrays)
    return tuple(from_arrays) if from_arrays is not None else tuple(brink._brink.rho_from_sampling(coordinates))


def boundary(points, arrays, method="hpr", rho="auto", dim="auto", parameters="", normals=False, threads=0):
    """The 'Boundary Particles' filter: (boundary (N,) uint8 1 = boundary, normals (N, 3) float64 or
    None, rho used, its source). The flags are brink.detect's, which equal ``brink detect``'s."""
    coordinates, axis = run_coordinates(points, dim)
    rho, source = choose_rho(rho, coordinates, arrays)
    options = parse_parameters(parameters)
    options.setdefault("threads", int(threads))
    flags = brink.detect(coordinates, rho, method=method, **options)
    out_normals = None
    if normals:
        n = brink.boundary_normals(coordinates, flags, rho, threads=int(threads))
        out_normals = n if axis < 0 else np.insert(n, axis, 0.0, axis=1)
    return flags.astype(np.uint8), out_normals, rho, source


def surface(points, arrays, method="hpr", rho="auto", dim="auto", surface="apss", field="apss",
            cell_size=0.5, kernel=0.0, band=0.0, min_component=3, smooth=0, vertex_normals=False,
            interpolate="", offset="auto", threads=0, decimate=0.0, particle_vertices=0.0,
            particle_pull=False, recheck_triangles=RECHECK_TRIANGLES, refine_rims=False):
    """The 'Surface from Particles' filter: a brink.Mesh (3-D) or brink.Curves (2-D) with the axis the
    curves lie across (-1 for a mesh) and its constant value, the rho used and its source. The mesh and
    the curves are brink.reconstruct_surface's / colorfield_surface's / reconstruct_curves', which equal
    ``brink reconstruct``'s."""
    coordinates, axis = run_coordinates(points, dim)
    rho, source = choose_rho(rho, coordinates, arrays)
    threads = int(threads)
    if axis >= 0:
        offset = None if str(offset).strip().lower() == "auto" else float(offset)
        curves = brink.reconstruct_curves(coordinates, rho, method=method, field=field, offset=offset,
                                          kernel=kernel or None, threads=threads)
        return curves, axis, float(points[0, axis]), rho, source
    names = [n.strip() for n in str(interpolate or "").split(",") if n.strip()]
    missing = [n for n in names if n not in arrays]
    if missing:
        raise brink.InputError(f"interpolate_attributes: no point array {', '.join(map(repr, missing))} "
                               f"(the input has {', '.join(map(repr, arrays)) or 'none'})")
    attributes = {n: arrays[n] for n in names} or None
    # 0 in the decimate property: no decimation (the option left out).
    common = dict(threads=threads, vertex_normals=bool(vertex_normals), interpolate_attributes=attributes,
                  smooth=int(smooth), decimate=float(decimate) or None)
    if surface == "colorfield":
        mesh = brink.colorfield_surface(coordinates, rho, cell_size=cell_size, **common)
    else:
        # 0 in a kernel, band or particle_vertices property: the library's default (the option left out).
        recheck = None if int(recheck_triangles) == RECHECK_TRIANGLES else int(recheck_triangles)
        mesh = brink.reconstruct_surface(coordinates, rho, method=method, surface=surface,
                                         cell_size=cell_size, kernel=kernel or None, band=band or None,
                                         min_component=int(min_component),
                                         particle_vertices=float(particle_vertices) or None,
                                         particle_pull=bool(particle_pull), recheck_triangles=recheck,
                                         refine_rims=bool(refine_rims), **common)
    return mesh, -1, 0.0, rho, source


def _vtk_array(values, name):
    from vtkmodules.util import numpy_support
    values = np.ascontiguousarray(values)
    array = numpy_support.numpy_to_vtk(values, deep=True)
    array.SetName(name)
    return array


def add_boundary_arrays(output, flags, normals):
    """Puts 'boundary' (UInt8, the active scalars, as brink writes it) and 'Normals' (the active normals)
    on a shallow copy of the input."""
    data = output.GetPointData()
    data.AddArray(_vtk_array(flags, "boundary"))
    data.SetActiveScalars("boundary")
    if normals is not None:
        data.AddArray(_vtk_array(normals, "Normals"))
        data.SetActiveNormals("Normals")


def mesh_polydata(mesh, output):
    """Fills a vtkPolyData with a brink.Mesh: its vertices, its triangles, 'Normals' and the
    interpolated attributes as point arrays (what ``brink reconstruct -o .vtp`` writes)."""
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray
    points = vtkPoints()
    points.SetData(_vtk_array(mesh.vertices, "Points"))
    triangles = np.asarray(mesh.triangles, dtype=np.int64)
    cells = vtkCellArray()
    cells.SetData(numpy_support.numpy_to_vtkIdTypeArray(np.arange(0, 3 * len(triangles) + 1, 3), deep=True),
                  numpy_support.numpy_to_vtkIdTypeArray(triangles.ravel(), deep=True))
    output.SetPoints(points)
    output.SetPolys(cells)
    data = output.GetPointData()
    if mesh.normals is not None:
        data.AddArray(_vtk_array(mesh.normals, "Normals"))
        data.SetActiveNormals("Normals")
    for name, values in (mesh.attributes or {}).items():
        data.AddArray(_vtk_array(values, name))


def curves_polydata(curves, axis, value, output):
    """Fills a vtkPolyData with brink.Curves: one closed polyline per curve (its first point repeated
    at the end) in the plane of the input, the dropped coordinate `axis` set back to `value`, and cell
    arrays 'area' and 'hole' as ``brink reconstruct -o .vtp`` writes them."""
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray
    loops = [np.asarray(c, dtype=np.float64) for c in curves.curves]
    flat = np.concatenate(loops) if loops else np.zeros((0, 2))
    xyz = np.insert(flat, axis, value, axis=1)
    points = vtkPoints()
    points.SetData(_vtk_array(xyz, "Points"))
    sizes = np.array([len(c) for c in loops], dtype=np.int64)
    starts = np.concatenate(([0], np.cumsum(sizes)[:-1])) if len(sizes) else sizes
    connectivity = np.concatenate([np.append(np.arange(s, s + k), s) for s, k in zip(starts, sizes)]) \
        if len(sizes) else np.zeros(0, dtype=np.int64)
    offsets = np.concatenate(([0], np.cumsum(sizes + 1)))
    lines = vtkCellArray()
    lines.SetData(numpy_support.numpy_to_vtkIdTypeArray(offsets.astype(np.int64), deep=True),
                  numpy_support.numpy_to_vtkIdTypeArray(connectivity.astype(np.int64), deep=True))
    output.SetPoints(points)
    output.SetLines(lines)
    output.GetCellData().AddArray(_vtk_array(np.asarray(curves.areas, dtype=np.float64), "area"))
    output.GetCellData().AddArray(_vtk_array(np.asarray(curves.holes, dtype=np.uint8), "hole"))
