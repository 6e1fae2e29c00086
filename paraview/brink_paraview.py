"""brink's ParaView plugin: the filters 'Boundary Particles' and 'Surface from Particles'.

Load it from Tools > Manage Plugins > Load New (this file), or put its folder on PV_PLUGIN_PATH; in
pvpython/pvbatch, paraview.simple.LoadPlugin(path, ns=globals()). It calls the Python module brink,
the one installed with this file (cmake --install: the prefix's lib/pythonX.Y/{dist,site}-packages;
in the build tree: build/python) or else any ParaView's Python imports (PYTHONPATH).

The work is brink.paraview_support's, so that it is tested without ParaView; this file only declares
the properties (brink's option names, their help from brink's own tables and docstrings) and hands
ParaView's datasets over. Both filters run per time step: the pipeline asks them for the step it
shows (UPDATE_TIME_STEP goes upstream) and their outputs carry the input's TIME_STEPS.
"""
import glob
import html
import os
import sys

from paraview.util.vtkAlgorithm import VTKPythonAlgorithmBase, smdomain, smhint, smproperty, smproxy
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkOutputWindow
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkPointSet, vtkPolyData


def _import_brink():
    """brink.paraview_support from the brink installed with this file (the build tree's python/, or the
    install prefix's lib/pythonX.Y/{dist,site}-packages), so that the plugin and the module agree; else
    from wherever ParaView's Python finds brink (PYTHONPATH, a pip install)."""
    here = os.path.dirname(os.path.abspath(__file__))
    version = f"python{sys.version_info[0]}.{sys.version_info[1]}"
    candidates = [os.path.join(here, "..", "python")]  # build tree: <build>/paraview, <build>/python
    prefix = os.path.join(here, "..", "..", "..")      # installed: <prefix>/share/brink/paraview
    candidates += sorted(glob.glob(os.path.join(prefix, "lib*", version, "*-packages")))
    for path in candidates:
        if os.path.isfile(os.path.join(path, "brink", "paraview_support.py")):
            path = os.path.abspath(path)
            if path not in sys.path:
                sys.path.insert(0, path)
            break
    try:
        from brink import paraview_support
    except ImportError as error:
        raise ImportError("brink ParaView plugin: ParaView's Python cannot import brink.paraview_support "
                          f"({error}); install brink (cmake --install) or put its folder on PYTHONPATH "
                          "(the build tree's build/python)") from error
    return paraview_support


support = _import_brink()
brink = support.brink

paraview_plugin_name = "brink"
paraview_plugin_version = brink.__version__


def _doc(text):
    return smdomain.xml(f"<Documentation>{html.escape(text)}</Documentation>")


def _enumeration(values):
    entries = "".join(f'<Entry value="{i}" text="{html.escape(v)}"/>' for i, v in enumerate(values))
    return smdomain.xml(f'<EnumerationDomain name="enum">{entries}</EnumerationDomain>')


def _report(filter_name, error):
    """A failed run: one line naming the filter and brink's message, no traceback; the output is empty."""
    vtkOutputWindow.GetInstance().DisplayErrorText(f"{filter_name}: {error}\n")
    return 0


def _add_rho(output, rho):
    """The rho the run used, as field data 'rho' (what --rho auto chose is worth seeing)."""
    array = vtkDoubleArray()
    array.SetName("rho")
    array.InsertNextValue(rho)
    output.GetFieldData().AddArray(array)


_RHO_HELP = ("rho: " + support.argument_help("detect", "rho") +
             " 'auto' as --rho auto takes it: a point array h or smoothing_length (median), else 2 x "
             "radius, else the estimate. (CLI --rho)")
_DIM_HELP = ("dim: auto runs 2-D when one coordinate is the same for every particle (ParaView gives "
             "2-D data z = 0) and drops it, as --dim 2 does; 2 or 3 forces it. (CLI --dim)")
_THREADS_HELP = "threads: worker threads, 0 = all cores; the result does not depend on it. (CLI --threads)"


def _setter(order, kind, name, default, doc, domain=None):
    """The setter of ParaView property NAME, stored in attribute _NAME (its default: the property's).
    ParaView reads only a class's own methods and lists them by name, so each filter declares its own
    (SetA01..., in panel order); this builds them, so that a property both filters have is written once."""

    def setter(self, value):
        self._set("_" + name, value)

    setter.__name__ = f"SetA{order:02d}" + name.title().replace("_", "")
    setter.brink_default = (name, default[0] if isinstance(default, list) else default)
    decorated = _doc(doc)(setter)
    if domain is not None:
        decorated = domain(decorated)
    return getattr(smproperty, kind)(name=name, default_values=default)(decorated)


_BOOLEAN = smdomain.xml('<BooleanDomain name="bool"/>')


def _method(order, doc):
    return _setter(order, "intvector", "method", 0, doc, _enumeration(support.METHODS))


def _rho(order):
    return _setter(order, "stringvector", "rho", "auto", _RHO_HELP)


def _dim(order):
    return _setter(order, "intvector", "dim", 0, _DIM_HELP, _enumeration(support.DIMENSIONS))


def _threads(order):
    return _setter(order, "intvector", "threads", 0, _THREADS_HELP)


class _BrinkFilter(VTKPythonAlgorithmBase):
    """What both filters share: one input port of point sets, and every property's attribute at its default."""

    def __init__(self, output_type):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=1, nOutputPorts=1, outputType=output_type)
        for key, member in type(self).__dict__.items():
            original = getattr(member, "_pv_original_func", None)
            if hasattr(original, "brink_default"):
                # ParaView sorts by the key but calls the function's name: they must be one.
                assert original.__name__ == key, f"{key} declares {original.__name__}"
                name, default = original.brink_default
                setattr(self, "_" + name, default)

    def FillInputPortInformation(self, port, info):
        info.Set(self.INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet")
        return 1

    def _set(self, name, value):
        if getattr(self, name) != value:
            setattr(self, name, value)
            self.Modified()

    def _inputs(self, inInfo):
        data = vtkPointSet.GetData(inInfo[0])
        return data, support.point_coordinates(data), support.point_arrays(data)


@smproxy.filter(name="BrinkBoundaryParticles", label="Boundary Particles")
@smhint.xml('<ShowInMenu category="brink"/>')
@smproperty.input(name="Input", port_index=0)
@smdomain.datatype(dataTypes=["vtkPointSet"], composite_data_supported=False)
class BoundaryParticles(_BrinkFilter):
    """The input's points with 'boundary' (UInt8, 1 = boundary, what brink detect writes) and, on
    request, 'Normals' (outward unit normals at the boundary particles, zero elsewhere)."""

    def __init__(self):
        _BrinkFilter.__init__(self, "vtkPointSet")

    def RequestDataObject(self, request, inInfo, outInfo):
        # The output is the input's type (an unstructured grid stays one, polydata stays polydata).
        data = vtkDataObject.GetData(inInfo[0])
        output = vtkDataObject.GetData(outInfo)
        if data is not None and (output is None or output.GetClassName() != data.GetClassName()):
            outInfo.GetInformationObject(0).Set(vtkDataObject.DATA_OBJECT(), data.NewInstance())
        return 1

    SetA01Method = _method(1, "method: the detector. " + support.method_help() + " (CLI --method)")
    SetA02Rho = _rho(2)
    SetA03Dim = _dim(3)
    SetA04Normals = _setter(
        4, "intvector", "normals", 0,
        "normals: also 'Normals', outward unit normals at the boundary particles (zero at interior "
        "ones), by brink.boundary_normals. (CLI --normals)", _BOOLEAN)
    SetA05Parameters = _setter(
        5, "stringvector", "parameters", "",
        "parameters: the method's named parameters, NAME=VALUE separated by commas, e.g. gamma=1.3, "
        "flip=spherical (CLI --param METHOD.NAME=VALUE). Each method's, from brink.parameters:\n" +
        support.parameters_help())
    SetA06Threads = _threads(6)

    def RequestData(self, request, inInfo, outInfo):
        try:
            data, points, arrays = self._inputs(inInfo)
            flags, normals, rho, _ = support.boundary(
                points, arrays, method=support.METHODS[self._method], rho=self._rho,
                dim=support.DIMENSIONS[self._dim], parameters=self._parameters, normals=bool(self._normals),
                threads=self._threads)
        except (ValueError, TypeError, RuntimeError) as error:
            return _report("Boundary Particles", error)
        output = vtkPointSet.GetData(outInfo)
        output.ShallowCopy(data)
        support.add_boundary_arrays(output, flags, normals)
        _add_rho(output, rho)
        return 1


@smproxy.filter(name="BrinkSurfaceFromParticles", label="Surface from Particles")
@smhint.xml('<ShowInMenu category="brink"/>')
@smproperty.input(name="Input", port_index=0)
@smdomain.datatype(dataTypes=["vtkPointSet"], composite_data_supported=False)
class SurfaceFromParticles(_BrinkFilter):
    """The free surface (brink reconstruct): a closed triangle mesh for 3-D particles, closed polylines
    (cell arrays 'area', 'hole') for 2-D ones."""

    def __init__(self):
        _BrinkFilter.__init__(self, "vtkPolyData")

    SetA01Method = _method(1, "method: the detector that finds the boundary particles the surface is fitted "
                           "to. " + support.method_help() + " (CLI --method)")
    SetA02Rho = _rho(2)
    SetA03Dim = _dim(3)
    SetA04Surface = _setter(4, "intvector", "surface", 0, "surface: " + support.option_help("surface"),
                            _enumeration(support.SURFACES))
    SetA05CellSize = _setter(5, "doublevector", "cell_size", 0.5,
                             "cell_size (3-D): " + support.option_help("cell_size"))
    SetA06Kernel = _setter(6, "doublevector", "kernel", 0.0,
                           "kernel: " + support.option_help("kernel") + " 0 here: the default.")
    SetA07Band = _setter(7, "doublevector", "band", 0.0,
                         "band (3-D): " + support.option_help("band") + " 0 here: the default.")
    SetA08MinComponent = _setter(8, "intvector", "min_component", 3,
                                 "min_component: " + support.option_help("min_component"))
    SetA09Smooth = _setter(9, "intvector", "smooth", 0, "smooth: " + support.option_help("smooth"))
    SetA10VertexNormals = _setter(
        10, "intvector", "vertex_normals", 0,
        "vertex_normals: " + support.option_help("vertex_normals") + " As the point array 'Normals'.", _BOOLEAN)
    SetA11InterpolateAttributes = _setter(
        11, "stringvector", "interpolate_attributes", "",
        "interpolate_attributes (3-D): names of the input's point arrays, separated by commas, to carry onto "
        "the mesh's vertices: " + support.argument_help("reconstruct", "interpolate_attributes") +
        " (CLI --interpolate-attributes)")
    SetA12Field = _setter(12, "intvector", "field", 0, "field: " + support.option_help("curve_field"),
                          _enumeration(support.CURVE_FIELDS))
    SetA13Offset = _setter(13, "stringvector", "offset", "auto",
                           "offset (2-D): " + support.option_help("offset") + " 'auto' here: the default.")
    SetA14Threads = _threads(14)
    SetA15Decimate = _setter(15, "doublevector", "decimate", 0.0,
                             "decimate (3-D): " + support.option_help("decimate") + " 0 here: no decimation.")
    SetA16ParticleVertices = _setter(
        16, "doublevector", "particle_vertices", 0.0,
        "particle_vertices (3-D): " + support.option_help("particle_vertices") + " 0 here: off.")
    SetA17ParticlePull = _setter(17, "intvector", "particle_pull", 0,
                                 "particle_pull (3-D): " + support.option_help("particle_pull"), _BOOLEAN)
    SetA18RecheckTriangles = _setter(18, "intvector", "recheck_triangles", support.RECHECK_TRIANGLES,
                                     "recheck_triangles (3-D): " + support.option_help("recheck_triangles") +
                                     " The default here leaves the option out (poisson and colorfield refuse it).")
    SetA19RefineRims = _setter(19, "intvector", "refine_rims", 0,
                               "refine_rims (3-D): " + support.option_help("refine_rims"), _BOOLEAN)

    def RequestData(self, request, inInfo, outInfo):
        try:
            _, points, arrays = self._inputs(inInfo)
            shape, axis, value, rho, _ = support.surface(
                points, arrays, method=support.METHODS[self._method], rho=self._rho,
                dim=support.DIMENSIONS[self._dim], surface=support.SURFACES[self._surface],
                field=support.CURVE_FIELDS[self._field], cell_size=self._cell_size, kernel=self._kernel,
                band=self._band, min_component=self._min_component, smooth=self._smooth,
                vertex_normals=bool(self._vertex_normals), interpolate=self._interpolate_attributes,
                offset=self._offset, threads=self._threads, decimate=self._decimate,
                particle_vertices=self._particle_vertices, particle_pull=bool(self._particle_pull),
                recheck_triangles=self._recheck_triangles, refine_rims=bool(self._refine_rims))
        except (ValueError, TypeError, RuntimeError) as error:
            return _report("Surface from Particles", error)
        output = vtkPolyData.GetData(outInfo)
        if axis >= 0:
            support.curves_polydata(shape, axis, value, output)
        else:
            support.mesh_polydata(shape, output)
        _add_rho(output, rho)
        return 1
