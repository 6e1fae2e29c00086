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


class _BrinkFilter(VTKPythonAlgorithmBase):
    """The properties both filters share; ParaView lists them in the order of the method names."""

    def __init__(self, output_type):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=1, nOutputPorts=1, outputType=output_type)
        self._method, self._rho, self._dim, self._threads = 0, "auto", 0, 0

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
        self._parameters, self._normals = "", 0

    def RequestDataObject(self, request, inInfo, outInfo):
        # The output is the input's type (an unstructured grid stays one, polydata stays polydata).
        data = vtkDataObject.GetData(inInfo[0])
        output = vtkDataObject.GetData(outInfo)
        if data is not None and (output is None or output.GetClassName() != data.GetClassName()):
            outInfo.GetInformationObject(0).Set(vtkDataObject.DATA_OBJECT(), data.NewInstance())
        return 1

    @smproperty.intvector(name="method", default_values=0)
    @_enumeration(support.METHODS)
    @_doc("method: the detector. " + support.method_help() + " (CLI --method)")
    def SetA01Method(self, value):
        self._set("_method", value)

    @smproperty.stringvector(name="rho", default_values="auto")
    @_doc(_RHO_HELP)
    def SetA02Rho(self, value):
        self._set("_rho", value)

    @smproperty.intvector(name="dim", default_values=0)
    @_enumeration(support.DIMENSIONS)
    @_doc(_DIM_HELP)
    def SetA03Dim(self, value):
        self._set("_dim", value)

    @smproperty.intvector(name="normals", default_values=0)
    @smdomain.xml('<BooleanDomain name="bool"/>')
    @_doc("normals: also 'Normals', outward unit normals at the boundary particles (zero at interior "
          "ones), by brink.boundary_normals. (CLI --normals)")
    def SetA04Normals(self, value):
        self._set("_normals", value)

    @smproperty.stringvector(name="parameters", default_values="")
    @_doc("parameters: the method's named parameters, NAME=VALUE separated by commas, e.g. gamma=1.3, "
          "flip=spherical (CLI --param METHOD.NAME=VALUE). Each method's, from brink.parameters:\n" +
          support.parameters_help())
    def SetA05Parameters(self, value):
        self._set("_parameters", value)

    @smproperty.intvector(name="threads", default_values=0)
    @_doc(_THREADS_HELP)
    def SetA06Threads(self, value):
        self._set("_threads", value)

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
        self._surface, self._field, self._cell_size, self._kernel, self._band = 0, 0, 0.5, 0.0, 0.0
        self._min_component, self._smooth, self._vertex_normals = 3, 0, 0
        self._interpolate, self._offset, self._decimate, self._particle_vertices = "", "auto", 0.0, 0.0

    @smproperty.intvector(name="method", default_values=0)
    @_enumeration(support.METHODS)
    @_doc("method: the detector that finds the boundary particles the surface is fitted to. " +
          support.method_help() + " (CLI --method)")
    def SetA01Method(self, value):
        self._set("_method", value)

    @smproperty.stringvector(name="rho", default_values="auto")
    @_doc(_RHO_HELP)
    def SetA02Rho(self, value):
        self._set("_rho", value)

    @smproperty.intvector(name="dim", default_values=0)
    @_enumeration(support.DIMENSIONS)
    @_doc(_DIM_HELP)
    def SetA03Dim(self, value):
        self._set("_dim", value)

    @smproperty.intvector(name="surface", default_values=0)
    @_enumeration(support.SURFACES)
    @_doc("surface: " + support.option_help("surface"))
    def SetA04Surface(self, value):
        self._set("_surface", value)

    @smproperty.doublevector(name="cell_size", default_values=0.5)
    @_doc("cell_size (3-D): " + support.option_help("cell_size"))
    def SetA05CellSize(self, value):
        self._set("_cell_size", value)

    @smproperty.doublevector(name="kernel", default_values=0.0)
    @_doc("kernel: " + support.option_help("kernel") + " 0 here: the default.")
    def SetA06Kernel(self, value):
        self._set("_kernel", value)

    @smproperty.doublevector(name="band", default_values=0.0)
    @_doc("band (3-D): " + support.option_help("band") + " 0 here: the default.")
    def SetA07Band(self, value):
        self._set("_band", value)

    @smproperty.intvector(name="min_component", default_values=3)
    @_doc("min_component: " + support.option_help("min_component"))
    def SetA08MinComponent(self, value):
        self._set("_min_component", value)

    @smproperty.intvector(name="smooth", default_values=0)
    @_doc("smooth: " + support.option_help("smooth"))
    def SetA09Smooth(self, value):
        self._set("_smooth", value)

    @smproperty.intvector(name="vertex_normals", default_values=0)
    @smdomain.xml('<BooleanDomain name="bool"/>')
    @_doc("vertex_normals: " + support.option_help("vertex_normals") + " As the point array 'Normals'.")
    def SetA10VertexNormals(self, value):
        self._set("_vertex_normals", value)

    @smproperty.stringvector(name="interpolate_attributes", default_values="")
    @_doc("interpolate_attributes (3-D): names of the input's point arrays, separated by commas, to "
          "carry onto the mesh's vertices: " +
          support.argument_help("reconstruct", "interpolate_attributes") +
          " (CLI --interpolate-attributes)")
    def SetA11Interpolate(self, value):
        self._set("_interpolate", value)

    @smproperty.intvector(name="field", default_values=0)
    @_enumeration(support.CURVE_FIELDS)
    @_doc("field: " + support.option_help("curve_field"))
    def SetA12Field(self, value):
        self._set("_field", value)

    @smproperty.stringvector(name="offset", default_values="auto")
    @_doc("offset (2-D): " + support.option_help("offset") + " 'auto' here: the default.")
    def SetA13Offset(self, value):
        self._set("_offset", value)

    @smproperty.intvector(name="threads", default_values=0)
    @_doc(_THREADS_HELP)
    def SetA14Threads(self, value):
        self._set("_threads", value)

    @smproperty.doublevector(name="decimate", default_values=0.0)
    @_doc("decimate (3-D): " + support.option_help("decimate") + " 0 here: no decimation.")
    def SetA15Decimate(self, value):
        self._set("_decimate", value)

    @smproperty.doublevector(name="particle_vertices", default_values=0.0)
    @_doc("particle_vertices (3-D): " + support.option_help("particle_vertices") + " 0 here: off.")
    def SetA16ParticleVertices(self, value):
        self._set("_particle_vertices", value)

    def RequestData(self, request, inInfo, outInfo):
        try:
            _, points, arrays = self._inputs(inInfo)
            shape, axis, value, rho, _ = support.surface(
                points, arrays, method=support.METHODS[self._method], rho=self._rho,
                dim=support.DIMENSIONS[self._dim], surface=support.SURFACES[self._surface],
                field=support.CURVE_FIELDS[self._field], cell_size=self._cell_size, kernel=self._kernel,
                band=self._band, min_component=self._min_component, smooth=self._smooth,
                vertex_normals=bool(self._vertex_normals), interpolate=self._interpolate,
                offset=self._offset, threads=self._threads, decimate=self._decimate,
                particle_vertices=self._particle_vertices)
        except (ValueError, TypeError, RuntimeError) as error:
            return _report("Surface from Particles", error)
        output = vtkPolyData.GetData(outInfo)
        if axis >= 0:
            support.curves_polydata(shape, axis, value, output)
        else:
            support.mesh_polydata(shape, output)
        _add_rho(output, rho)
        return 1
