"""brink: boundary particles of particle fluids (hidden point removal, Sandim et al. 2016).

Every function takes particle positions as an (N, 2) or (N, 3) numpy array in the data's own length
unit; a float64 C-contiguous array is read in place (no copy), others are converted once. The work runs
in C++ with the GIL released, on all cores unless ``threads`` says otherwise; the flags never depend on
the number of threads and equal those of the ``brink`` command line bit for bit.

    >>> import numpy as np, brink
    >>> points = np.random.default_rng(1).random((5000, 3))
    >>> flags = brink.detect(points, rho=0.05)           # (5000,) bool, True = boundary
    >>> brink.evaluate(flags, brink.exact_boundary(points, rho=0.05)).mc  # doctest: +SKIP

Errors: wrong input (a bad parameter, a malformed file, a NaN coordinate) raises brink.InputError, a
ValueError; a failure inside brink (a write that failed) raises brink.InternalError, a RuntimeError. The
message is the library's own.

The command line's guards hold here too, in its words: 3-D points with one coordinate the same for
every particle are refused (a 3-D run would flag them all); rho="auto" runs at brink's estimate of rho
from the sampling (brink.estimate_rho; a file's own smoothing length is brink.read(...).rho), and a
boundary fraction above 90% or below 0.1% warns with a brink.BoundaryFractionWarning.

brink.features() says which optional parts (HDF5, .npz, Open3D's Poisson, MPI) this build has; asking
for one left out raises brink.InputError saying what to install.
"""

import os
import textwrap

from . import _brink
from . import _guards
from ._guards import BoundaryFractionWarning  # noqa: F401  (re-exported)
from ._brink import (  # noqa: F401  (re-exported)
    Curves,
    Evaluation,
    InputError,
    InternalError,
    Mesh,
    Result,
    Score,
    __version__,
    method_summary,
    methods,
)

__all__ = [
    "detect", "find_boundary", "Detector", "Result", "exact_boundary", "evaluate", "Evaluation", "compare",
    "Score", "methods", "method_summary", "parameters", "read", "Frame", "write", "formats", "frames",
    "read_collection",
    "write_collection", "boundary_normals", "estimate_rho",
    "reconstruct", "reconstruct_parameters", "reconstruct_surface", "colorfield_surface", "Mesh", "inspect_mesh", "decimate_mesh", "write_mesh", "interpolate_attributes",
    "reconstruct_curves",
    "Curves", "write_curves", "InputError", "InternalError", "BoundaryFractionWarning", "detect_share",
    "ghost_layer", "features",
]


def _flags(points, rho, method, options, above):
    """detect() for it and for the reconstructions; the warning names the caller `above` frames up."""
    rho = _guards.resolve_rho(points, rho)
    flags = _brink.detect(points, rho, method, options)
    _guards.warn_fraction(flags, rho, above + 1)
    return flags


def features():
    """The optional parts of this brink build, as a dict name -> bool (True = built): "hdf5" (PySPH
    .h5 .hdf5 input, libhdf5), "npz" (.npz input, libzip), "open3d" (surface="poisson", Open3D) and
    "mpi" (the brink command under mpirun; the module itself never uses MPI). A part left out raises
    brink.InputError (a ValueError) where it is asked for, naming the file, what is missing and the
    package to rebuild with; `brink --version` lists the same.

    Example:
        >>> brink.features()  # doctest: +SKIP
        {'hdf5': True, 'mpi': True, 'npz': True, 'open3d': True}
    """
    return dict(_brink.features())


def detect(points, rho, method="hpr", **options):
    """Flags the boundary particles of one frame.

    Args:
        points: (N, 2) or (N, 3) array of positions, in any length unit. float64 C-contiguous arrays
            are read without a copy; float32, strided arrays and lists are converted once.
        rho: sampling radius rho, in the points' length unit (> 0). For SPH data the smoothing length h
            is a good choice (paper, Sec. 4). HPR's grid cell edge is 2 rho. "auto": brink's estimate
            from the sampling, brink.estimate_rho(points), what ``brink detect --rho auto`` takes for a
            file without a smoothing length (for a file: brink.read(path).rho).
        method: "hpr" (the paper's hidden point removal), "exact" (the rho-boundary itself), "muller",
            "he", "orthmann" or "marrone"; brink.methods() lists them. The kernel methods take h = rho
            (Müller: h = 2 rho), the paper's comparison convention.
        **options: the method's named parameters, e.g. gamma=1.3, flip="spherical",
            cavity_viewpoints=False for HPR, gradient_threshold=0.3 for Müller, threads=2 for any (0 = all
            cores). brink.parameters(method) lists them with their units and defaults.

    Returns:
        (N,) bool numpy array in input order, True = boundary.

    Warns:
        brink.BoundaryFractionWarning: more than 90% or fewer than 0.1% of 1000 or more particles are
            boundary, which usually means a wrong rho; the text is the CLI's warning.

    Raises:
        brink.InputError (a ValueError): an unknown method or parameter, a value of the wrong kind or out
            of range, rho <= 0 or a string other than "auto", a NaN or infinite coordinate (the message
            gives the particle index), 3-D points with one coordinate the same for all (planar: run
            them as (N, 2)), more than 2^32 - 2 particles. ValueError also for points that are not
            (N, 2) or (N, 3).
        TypeError: points numpy cannot turn into float64, a rho that is not a number (None, say), a
            parameter value that is not a number, bool or str.

    Example:
        >>> points, _ = brink.read("data/bunny_volume_14k.ply")
        >>> flags = brink.detect(points, rho=0.30269443325815193, threads=2)
        >>> int(flags.sum())  # doctest: +SKIP
    """
    return _flags(points, rho, method, options, above=1)


def find_boundary(points, rho, method="hpr", **options):
    """Like detect(), but returns the whole brink.Result: flags, counts, HPR's viewpoints ((V, 3) array
    and their kinds, 0 = empty cell, 1 = cavity) and per-stage wall-clock seconds.

    Takes, warns and raises what detect() does. HPR keeps its viewpoints unless keep_viewpoints=False.

    Example:
        >>> result = brink.find_boundary(points, rho=0.3027, threads=2)
        >>> result.boundary_count, result.viewpoints.shape, result.stages  # doctest: +SKIP
    """
    rho = _guards.resolve_rho(points, rho)
    result = _brink.find_boundary(points, rho, method, options)
    _guards.warn_fraction(result.is_boundary, rho, above=1)
    return result


class Detector(_brink.Detector):
    """One method with its options for the frames of a run: it keeps the detector's grid, neighbour and
    hull buffers between frames instead of reallocating them every frame (brink::BoundaryFinder).

    Detector(rho, method="hpr", **options) takes what detect() takes, less the points; then
    .detect(points) gives each frame's (N,) bool flags and .find_boundary(points) its brink.Result, equal
    to those of detect() and find_boundary(). .set_parameters(**options) changes parameters between
    frames (all or none), .parameters is a dict of every parameter's current value, .method the method's
    name. Calls from several Python threads take turns (each call runs on all cores by itself).

    rho="auto" runs each frame at its own estimate (brink.estimate_rho of that frame), the method's
    defaults at it and then the options given, as ``brink detect --rho auto`` does for each frame of a
    batch; .parameters are then the last frame's (rho, or h, None before the first) and .rho_auto is
    True.

    Warns and raises as detect() does: brink.InputError (ValueError) from the constructor for bad
    options and from .detect() for bad points.

    Example:
        >>> detector = brink.Detector(rho=0.039, threads=2)
        >>> for frame in frames:  # each an (N, 2) or (N, 3) array
        ...     flags = detector.detect(frame)
    """

    def __init__(self, rho, method="hpr", **options):
        super().__init__(_guards.rho_number(rho), method, options)  # None: "auto"

    def detect(self, points):
        """Boundary flags of one frame: an (N,) bool array, True = boundary, as detect() gives them."""
        flags, rho = self._detect(points)
        _guards.warn_fraction(flags, rho, above=1)
        return flags

    def find_boundary(self, points):
        """The full brink.Result of one frame, as find_boundary() gives it."""
        result, rho = self._find_boundary(points)
        _guards.warn_fraction(result.is_boundary, rho, above=1)
        return result

    def set_parameters(self, **options):
        """Changes named parameters (as detect() takes them) for the next frames; a bad one changes none."""
        self._set_parameters(options)

    def __repr__(self):
        parameters = self.parameters
        if self.rho_auto:
            parameters = {"rho": "auto", **{k: v for k, v in parameters.items() if k != "rho"}}
        return "brink.Detector(method=%r, %s)" % (
            self.method, ", ".join("%s=%r" % item for item in parameters.items()))


def exact_boundary(points, rho, tie_tolerance=1e-9, threads=0):
    """The exact rho-boundary (Sandim et al. 2016, Sec. 2), the ground truth detectors are scored
    against: p is rho-interior when the balls of radius rho around the other particles cover the sphere
    of radius rho around p (computed from Voronoi cells).

    Args:
        points: (N, 2) or (N, 3) positions, as detect() takes them.
        rho: sampling radius, in the points' length unit (> 0), or "auto" as detect() takes it.
        tie_tolerance: relative tolerance for ties, in [0, 1): a Voronoi vertex at distance
            >= rho * (1 - tie_tolerance) makes the particle boundary (lattices put vertices at exactly rho).
        threads: worker threads, 0 = all cores; the result does not depend on it.

    Returns:
        (N,) bool array, True = rho-boundary. Equals detect(points, rho, method="exact").

    Warns and raises as detect() does.
    """
    rho = _guards.resolve_rho(points, rho)
    flags = _brink.exact_boundary(points, rho, tie_tolerance, threads)
    _guards.warn_fraction(flags, rho, above=1)
    return flags


def evaluate(labels, truth):
    """Scores a classification against a reference, flag by flag (non-zero or True = boundary).

    Returns a brink.Evaluation with the counts tp, tn, fp, fn ("positive" = boundary) and recall =
    TP / (TP + FN), fpr = FP / (FP + TN), mc = recall * (1 - fpr) (paper, Sec. 4); .as_dict() gives
    them as a dict. Raises brink.InputError (ValueError) when the two differ in length.

    Example:
        >>> brink.evaluate(brink.detect(points, rho), brink.exact_boundary(points, rho)).mc  # doctest: +SKIP
    """
    return _brink.evaluate(labels, truth)


def compare(points, rho, methods=None, threads=0, parameters=None):
    """Scores methods against the exact rho-boundary, computed once (the paper's Table 2).

    Args:
        points: (N, 2) or (N, 3) positions, as detect() takes them.
        rho: sampling radius, in the points' length unit, or "auto" as detect() takes it; each method
            runs at its default for rho (HPR and exact at rho, He, Orthmann and Marrone at h = rho,
            Müller at h = 2 rho).
        methods: names to score, in this order; None = all of brink.methods().
        threads: worker threads for every method and the truth, 0 = all cores.
        parameters: optional per-method named parameters, e.g. {"hpr": {"gamma": 1.2},
            "muller": {"gradient_threshold": 0.3}}.

    Returns:
        A list of brink.Score, one per method: method, boundary_count, seconds (its own run), tp tn fp
        fn, recall, fpr, mc; .as_dict() on each.

    Raises:
        brink.InputError (ValueError) as detect() does, and for parameters of a method not compared.
        No brink.BoundaryFractionWarning, as ``brink compare`` gives none.
    """
    if isinstance(methods, str):
        methods = [methods]
    rho = _guards.resolve_rho(points, rho)
    return _brink.compare(points, rho, None if methods is None else list(methods), threads,
                          parameters or {})


def parameters(method):
    """The named parameters of a method, as detect(..., **options) and Detector take them: a list of
    dicts with name, kind ("number", "integer", "flag" or "choice"), choices (for a choice), description
    (with its unit) and default (None for the lengths rho and h, which follow the rho given)."""
    return _brink.parameters(method)


class Frame(tuple):
    """What read() returns: the pair (points, attributes), so that ``points, attributes = brink.read(p)``
    unpacks it, with the frame's simulation time as ``time`` and the rho ``--rho auto`` takes as ``rho``.

    Attributes:
        points: (N, dim) float64 array (also frame[0]).
        attributes: dict name -> array of everything else the file carried (also frame[1]).
        time: the frame's time as a float when the file says it (PySPH HDF5's /solver_data attribute t,
            a PySPH .npz's t, a VTK FieldData TimeValue in .vtk, .vtu or .vtp), None otherwise.
        rho: the rho ``brink detect FILE --rho auto`` runs this file at: the median of a one-component
            attribute h or smoothing_length (any case; PySPH's h), else 2 x the median of one named
            radius or particle_radius, else brink.estimate_rho(points) (computed on first use). So
            detect(frame.points, frame.rho) gives the CLI's --rho auto flags.
        rho_source: where rho came from, in the words the CLI prints ("the file's smoothing length 'h'
            (median)", ...).
    """

    def __new__(cls, points, attributes, time=None, rho=None, rho_source=None):
        frame = super().__new__(cls, (points, attributes))
        frame.time = time
        frame._rho = None if rho is None else (float(rho), rho_source)  # None: from the sampling, later
        return frame

    def __getnewargs__(self):  # pickle and copy rebuild the pair with its time and rho
        return (self[0], self[1], self.time, *(self._rho or ()))

    points = property(lambda self: self[0])
    attributes = property(lambda self: self[1])

    def _rho_choice(self):
        if self._rho is None:
            self._rho = tuple(_brink.rho_from_sampling(self[0]))
        return self._rho

    rho = property(lambda self: self._rho_choice()[0])
    rho_source = property(lambda self: self._rho_choice()[1])

    def __repr__(self):
        return (f"<brink.Frame {len(self[0])} points, {len(self[1])} attributes, time {self.time!r}>")


def read(path, array=None, format=None, dim=None, columns=None, drop_z=False):
    """Reads a particle file: text (.xyz .txt .dat .csv), PLY (.ply, ASCII or binary), legacy VTK (.vtk),
    VTK XML (.vtu .vtp: ascii, binary, appended, zlib, either byte order), PySPH HDF5 (.h5 .hdf5),
    numpy/PySPH .npz, BGEO (.bgeo .bgeo.gz, Houdini/partio) or raw float32 x y z triples (.raw3f,
    splashsurf's binary .xyz); the text, PLY, VTK, VTK XML and raw3f files also gzip-compressed as
    NAME.EXT.gz (brink.formats()' `gzip`; bombs and truncated streams raise brink.InputError).

    Args:
        path: the file (str or os.PathLike).
        array: PySPH HDF5 and .npz dumps only, the particle array to read (default "fluid").
        format: "text", "ply", "vtk", "vtkxml", "hdf5", "npz", "bgeo" or "raw3f", overriding the extension.
        dim: 2 or 3 to force the dimension; None takes it from the file (text: 3 with 3 or more columns;
            PLY: 3 with a z property, except a 2-D file brink wrote; VTK: 3; HDF5, npz, BGEO, raw3f: 2
            when z is absent or all zero). Forcing 2 keeps a text third column or a PLY z as an
            attribute. On 3-D particles it drops the coordinate that is one value for all (z, else x
            or y); it is refused when none is, unless drop_z.
        columns: text only, the coordinate columns x, y[, z] as header names ("Pos.x [m]" or "Pos.x")
            or column numbers from 1 (str); None takes the header's x/X/Pos.x/Points:0 columns, or the
            first 2 or 3 columns of a file without a header.
        drop_z: with dim=2, drop z even when it varies instead of refusing.

    Returns:
        A brink.Frame, the tuple (points, attributes): points an (N, dim) float64 array; attributes a
        dict name -> array of everything else the file carried, in file order, with its original dtype,
        shape (N,) or (N, k). Its ``time`` is the frame's simulation time (PySPH HDF5 /solver_data t,
        PySPH .npz t, VTK FieldData TimeValue), None when the file has none. Its ``rho`` is what
        ``brink detect --rho auto`` takes for the file (its smoothing length h, else 2 x a particle
        radius, else brink.estimate_rho), ``rho_source`` says which.

    Raises:
        brink.InputError (ValueError) naming the file and the place for a missing, empty, malformed or
        truncated file, one with no particles, or NaN or infinite coordinates; naming the file and what
        is missing for .h5 .hdf5 or .npz input in a build without that part (brink.features()).
    """
    if columns is not None:
        columns = [str(c) for c in columns]
    points, attributes, time, file_rho = _brink.read(path, array, format, dim, columns, drop_z)
    return Frame(points, attributes, time, *(file_rho or ()))


def estimate_rho(points):
    """Estimates rho from the sampling alone, in the points' length unit: 2 x the median, over the
    particles, of the distance to the (2 dim)-th nearest other particle (the 4th in 2-D, the 6th in
    3-D): 2 s on a lattice of spacing s. What ``brink detect --rho auto`` uses when a file carries no
    smoothing length h, and rho="auto" everywhere; calibrated and its failures described in
    docs/choosing_rho.md. A PySPH frame carries h: brink.read(path).rho takes it, as --rho auto does.

    Raises:
        brink.InputError (ValueError) for fewer than 2 dim + 1 points, non-finite coordinates, or a
        median distance of 0 (mostly duplicates).
    """
    return _brink.estimate_rho(points)


def write(path, points, labels=None, attributes=None, format=None, keep=None, compress=False, time=None,
          label_colours=False):
    """Writes particles with attributes and 8-bit label columns (such as detect()'s flags).

    Args:
        path: the file (str or os.PathLike); written to a temporary name beside it and renamed, so a
            failure never leaves a partial file.
        points: (N, 2) or (N, 3) positions.
        labels: dict name -> (N,) bools or integers 0..255, each written as an unsigned 8-bit column,
            e.g. {"boundary": flags}.
        attributes: dict name -> (N,) or (N, k) array of int8 ... uint64, float32 or float64 (bool as
            uint8), written in its own type where the format allows; a label of the same name wins.
        format: "" or None chooses by extension: .txt .out -> "text" (one line per particle with the
            label values only, the authors' .out format; needs a label), .xyz -> "xyz" ("x y z" and
            the labels, z = 0 for 2-D points; ParaView opens .xyz as PLOT3D), .csv -> "csv" (a header
            x,y[,z], then the attributes, k-component ones as NAME:0 ... NAME:k-1, and the labels:
            ParaView's CSV reader and brink.read take it), .ply -> "ply" (binary; z = 0 for 2-D points),
            .vtk -> "vtk" (legacy binary UNSTRUCTURED_GRID), .vtu -> "vtu", .vtp -> "vtp" (VTK XML, raw
            appended arrays, 2-D points marked so brink reads them back as 2-D; the ones to open in
            ParaView), .bgeo / .bgeo.gz -> "bgeo" / "bgeo.gz" (classic BGEO, 32-bit values, labels as int
            attributes). ParaView's PLY reader drops labels, and a .ply point cloud has no cells: only
            ParaView's Point Gaussian representation shows it.
        keep: optional (N,) flags; only the particles whose flag is set are written.
        compress: .vtu/.vtp only, zlib-compress the arrays.
        time: .vtu/.vtp/.vtk only, the frame's time, stored as FieldData TimeValue.
        label_colours: PLY only, also write the first label as vertex colours (0 grey, 1 red, 2 blue),
            the one form of it that ParaView's PLY reader keeps.

    Raises:
        brink.InputError (ValueError) for an unknown format, a missing directory, sizes that do not match
        the points, an unsupported dtype, a non-finite position or no particles to write (brink's
        readers refuse both); brink.InternalError (RuntimeError) when writing fails.

    Example:
        >>> brink.write("out.ply", points, labels={"boundary": brink.detect(points, rho)})  # doctest: +SKIP
    """
    return _brink.write(path, points, labels or {}, attributes or {}, format, keep, compress, time,
                        label_colours)


def formats():
    """brink's format table, one dict per extension in the order help texts list them: `extension`
    (lower case, ".bgeo.gz" as one); what brink.read reads it as (`reads_as`, the name `format=`
    takes), what brink.write, write_mesh and write_curves write there (`particles_as`, `mesh_as`,
    `curves_as`; "" for none); whether a particle file there carries normals (`normals`), can be a
    frame of a .pvd (`in_collection`), is read in per-rank shares under MPI (`ranges`), is also read
    gzip-compressed as NAME.EXT.gz (`gzip`); `what` it is and `alias_of` (another extension's name for
    the same output). Extensions match in any case."""
    return _brink.formats()


def frames(pattern, first=None, last=None):
    """The frames of a run named by a pattern, as the CLI and splashsurf read them: a list of
    (number, path) in the order of the numbers. `{}` in the file name matches every number, padded or
    not (PySPH's fluid_0.hdf5, fluid_100.hdf5 ...: gaps are fine), `{:04}` only 4-digit names; first
    and last (inclusive) bound the numbers. Raises brink.InputError (ValueError) naming the pattern and
    folder when nothing matches, and when two files give one number (frame_7 and frame_07)."""
    return _brink.frames(os.fspath(pattern), first, last)


def read_collection(path):
    """Reads a ParaView collection (.pvd): a list of (time, file) in file order, each file resolved
    against the .pvd's folder. Raises brink.InputError (ValueError) naming the file and line for
    malformed XML, a VTKFile that is not a Collection or a timestep that is not a number."""
    return _brink.read_collection(path)


def write_collection(path, entries):
    """Writes a ParaView collection (.pvd) of (time, file) entries, in the order given; files inside
    the .pvd's folder are written relative to it, so the folder can move. Open it in ParaView to play
    the frames at their times (ParaView's collection reader takes .vtu/.vtp frames). Written to a
    temporary name and renamed. Raises brink.InputError (ValueError) for a time that is not finite or a
    missing directory."""
    return _brink.write_collection(path, [(float(t), os.fspath(f)) for t, f in entries])


def boundary_normals(points, is_boundary, rho, h=0.0, support=3.0, threads=0):
    """Outward unit normals at the boundary particles (Sandim et al. 2016, Sec. 5, after Müller et al.
    2003): the direction in which the particles' Gaussian-smoothed colour field falls fastest, away from
    the fluid at a free surface and into the hole at a cavity.

    Args:
        points: (N, 2) or (N, 3) positions, as detect() takes them.
        is_boundary: (N,) flags, e.g. from detect().
        rho: the sampling radius the boundary was found with (the points' length unit), or "auto" as
            detect() takes it.
        h: smoothing length of the Gaussian exp(-r^2 / h^2), same unit; 0 = rho.
        support: the kernel is cut at support * h, in [1, 10].
        threads: 0 = all cores; the result does not depend on it.

    Returns:
        (N, dim) float64 array: unit vectors at boundary particles, zero at interior ones and where no
        direction is defined (an isolated particle, the centre of a symmetric cluster).

    Raises:
        brink.InputError (ValueError) for bad points, a flag count other than N, an option out of range.
    """
    rho = _guards.resolve_rho(points, rho)
    return _brink.boundary_normals(points, is_boundary, rho, h, support, threads)


def _options_doc(dim):
    """The named options of brink.reconstruct for `dim` (0: both), from the library's table."""
    lines = []
    for row in _brink.reconstruct_parameters():
        if row["name"] == "threads" or dim and row["dim"] not in (0, dim):
            continue
        unit = {"rho": ", in units of rho", "length": ", in the points' unit"}.get(row["unit"], "")
        default = "" if row["kind"] == "flag" else f"; default {row['default']}"
        lines.append(textwrap.fill(f"{row['name']} ({row['kind']}{unit}{default}): {row['help']}", 104,
                                   initial_indent=" " * 12, subsequent_indent=" " * 16))
    return "\n".join(lines)


def reconstruct(points, rho, is_boundary=None, normals=None, method=None, method_parameters=None,
                interpolate_attributes=None, **options):
    """The paper's Sec. 5 chain on one frame, as `brink reconstruct` runs it: detect -> outward normals ->
    a closed triangle mesh (3D) or closed curves (2D), or the colour-field baseline (surface="colorfield").

    Args:
        points: (N, 2) or (N, 3) positions, in any length unit.
        rho: sampling radius, in the points' length unit, or "auto" as detect() takes it (estimated
            once, for every stage).
        is_boundary: (N,) flags; None = detect with `method` (warns as detect() does).
        normals: (N, dim) outward normals; None = boundary_normals(points, is_boundary, rho, normal_h).
        method: the detector, any of brink.methods(); None = hpr. method_parameters: its named
            parameters (brink.parameters(method)), as detect()'s keyword arguments.
        interpolate_attributes: 3D: dict name -> (N,) or (N, k) per-particle array, interpolated onto
            the mesh vertices (mesh.attributes) by the Shepard-normalised cubic-spline SPH sum within 2h.
        threads: 0 = all cores; no result depends on it.
        **options: the named options below (brink.reconstruct_parameters() lists them with their
            ranges); an option left out or None takes its default, one that does not apply to the
            points' dimension or the surface is refused.
OPTIONS0

    Returns:
        dict: is_boundary ((N,) bool, or None when given), boundary_count, normals ((N, dim) or None for
        colorfield), mesh (brink.Mesh, 3D) or curves (brink.Curves, 2D), stages (list of (name,
        seconds) in order), seconds.

    Raises:
        brink.InputError (ValueError) for bad points (planar 3-D ones too, as detect()), a bad rho, an
        unknown option, a value of the wrong kind or out of range, an option that does not apply, and
        as each stage does (fewer than 8 oriented boundary particles in 3D, 3 in 2D, ...);
        surface="poisson" in a build without Open3D (brink.features()["open3d"] False) or without its
        plug-in libbrink_open3d.so (looked for beside this module, then in the build tree and
        <prefix>/lib/brink, or at $BRINK_POISSON_MODULE); brink.InternalError (RuntimeError) when
        Poisson's library fails.

    Example:
        >>> result = brink.reconstruct(points, rho=0.3027, vertex_normals=True)
        >>> brink.write_mesh("bunny.vtp", result["mesh"])  # doctest: +SKIP
    """
    return _reconstructed(points, rho, is_boundary, normals, method, method_parameters, interpolate_attributes,
                          options, 0, "reconstruct")


def _reconstructed(points, rho, is_boundary, normals, method, method_parameters, attributes, options, dim,
                   caller):
    rho = _guards.resolve_rho(points, rho)
    result = _brink.reconstruct(points, rho, is_boundary, normals, method, dict(method_parameters or {}),
                                attributes, dict(options), dim, caller)
    if result["is_boundary"] is not None:
        _guards.warn_fraction(result["is_boundary"], rho, 2)
    return result


def reconstruct_surface(points, rho, is_boundary=None, normals=None, method=None, interpolate_attributes=None,
                        **options):
    """The fluid's free surface as a closed triangle mesh (the paper's Sec. 5) from the boundary
    particles and their outward normals: brink.reconstruct for (N, 3) points, returning the mesh.

    surface="apss" (the default): at the grid vertices within `band` of a boundary particle, the
    signed distance to the sphere fitted by Gaussian-weighted least squares to the nearby boundary
    particles and their normals (algebraic point set surfaces), contoured by marching tetrahedra:
    closed and manifold by construction. "imls" averages the particles' tangent planes instead.
    "poisson": Screened Poisson (Kazhdan & Hoppe 2013, by Open3D), then a cleanup (degenerate and
    doubled triangles, non-manifold edges and vertices cut apart). Every method then drops the
    components with fewer than min_component boundary particles nearest to them.

    Args:
        points: (N, 3) positions (3D only), in any length unit.
        rho, is_boundary, normals, method, interpolate_attributes: as brink.reconstruct.
        threads: 0 = all cores.
        **options (left out or None: the default):
OPTIONS3

    Returns:
        A brink.Mesh: vertices (V, 3) float64, triangles (T, 3) uint32 counter-clockwise seen from outside
        the fluid, stats (octree depth, field values computed, removed parts, seconds), normals ((V, 3) or
        None), attributes (dict, float32 where the particles' array was).

    Raises:
        brink.InputError (ValueError) for 2D points, and as brink.reconstruct.

    Example:
        >>> mesh = brink.reconstruct_surface(points, rho=0.3027)
        >>> brink.inspect_mesh(mesh)["closed"], brink.write_mesh("bunny.obj", mesh)  # doctest: +SKIP
    """
    return _reconstructed(points, rho, is_boundary, normals, method, None, interpolate_attributes, options, 3,
                          "reconstruct_surface")["mesh"]


def colorfield_surface(points, rho, h=None, interpolate_attributes=None, **options):
    """The usual SPH surface, for comparison (the paper's Fig. 13 baseline): the normalised colour field
    of all particles (cubic spline of smoothing length h in the points' unit, None = rho) contoured at
    `iso` on a grid of spacing cell_size * rho by marching tetrahedra: brink.reconstruct with
    surface="colorfield". (N, 3) points only; rho may be "auto" as detect() takes it. Options: iso,
    cell_size, vertex_normals (minus the colour field's gradient at each vertex), smooth, attribute_h,
    threads, as brink.reconstruct takes them. Returns a brink.Mesh, closed and manifold by construction.
    Raises brink.InputError (ValueError) for bad points (planar ones too, as detect()), a bad rho or bad
    options."""
    options = dict(options, surface="colorfield", colorfield_h=h)
    return _reconstructed(points, rho, None, None, None, None, interpolate_attributes, options, 3,
                          "colorfield_surface")["mesh"]


def reconstruct_parameters():
    """brink.reconstruct's named options, as the CLI's reconstruct flags are made from them: a list of
    dicts with name, flag (the CLI's), kind, choices, unit ("rho": given in units of rho, "length": in
    the points' unit, "" for counts, flags and words), default (what leaving it out means), range,
    dim (2 or 3: only for that dimension; 0: both) and help."""
    return _brink.reconstruct_parameters()




def _mesh_arrays(mesh, triangles):
    if triangles is None:
        return mesh.vertices, mesh.triangles
    return mesh, triangles


def interpolate_attributes(mesh, points, attributes, rho, h=0.0, threads=0):
    """Per-particle attributes interpolated onto mesh vertices, as splashsurf's
    --interpolate-attributes: A(x) = sum_j W(x - x_j) A_j / sum_j W(x - x_j) over the particles within
    2h, W the cubic spline (h = rho when 0). Constants come out exactly; a field linear in x comes out
    at the neighbours' weighted mean position, which at a free surface lies inside the fluid. A vertex
    with no particle within 2h takes the nearest particle's values.

    Args:
        mesh: a brink.Mesh or (V, 3) vertices.
        points: (N, 3) particle positions.
        attributes: dict name -> (N,) or (N, k) array.
        rho: the particles' sampling radius (a float).
        h: smoothing length in the points' unit; 0 = rho.

    Returns:
        dict name -> (V,) or (V, k) array (float32 where the input was float32, else float64).

    Raises:
        brink.InputError (ValueError) for 2D points, arrays whose rows are not the particles, non-finite
        values or a bad rho or h."""
    vertices = mesh.vertices if isinstance(mesh, Mesh) else mesh
    return _brink.interpolate_attributes(vertices, points, dict(attributes), rho, h, threads)


def inspect_mesh(mesh, triangles=None, self_intersections=True):
    """What a triangle mesh is, checked on its half-edges: a dict of vertices, triangles, edges,
    boundary_edges, non_manifold_edges, misoriented_edges, non_manifold_vertices, degenerate_triangles
    (a repeated vertex), components, euler_characteristic, volume (signed, enclosed), area, closed and
    manifold; and what Open3D's and CGAL's checks would flag: min_angle_degrees, shortest_edge_ratio
    (shortest over median edge), zero_area_triangles (three distinct vertices on one line, CGAL's exact
    test), near_degenerate_triangles (smallest angle under 1 degree), self_intersecting_pairs (CGAL's
    exact test, about 9 us per triangle; None with self_intersections=False or when the triangles do
    not form a manifold mesh CGAL can build) and watertight (manifold, no zero-area triangle, no
    self-intersection found: what Open3D's is_watertight() asks).

    Takes a brink.Mesh, or vertices (V, 3) and triangles (T, 3). Raises brink.InputError (ValueError)
    when a triangle names a vertex that does not exist."""
    return _brink.inspect_mesh(*_mesh_arrays(mesh, triangles), bool(self_intersections))


def decimate_mesh(mesh, max_error, triangles=None, target_fraction=0.0, min_angle_degrees=5.0,
                  exact_envelope=False):
    """A closed, manifold mesh decimated by half-edge collapses (CGAL's Surface_mesh_simplification)
    so that every input vertex lies within `max_error` (data length unit) of the result (tracked
    through every collapse) and the result within `max_error` of the input (proven along every new
    edge, tested inside the triangles; with `exact_envelope` also CGAL's polyhedral envelope on every
    new triangle, proven everywhere but about 2 ms a collapse); no collapse turns a triangle over,
    makes a triangle with an angle below
    `min_angle_degrees` (unless the ones it replaces had a smaller one) or changes the topology.
    Every vertex of the result is an input vertex: its position, normal and attributes are the
    input's, and stats["kept_vertices"] gives its input index. `target_fraction` in (0, 1): stop at
    that share of the triangles; 0: collapse while the bound allows. Deterministic.

    Takes a brink.Mesh (its normals and attributes carried over), or vertices (V, 3) and triangles
    (T, 3). Returns a brink.Mesh whose stats are triangles_before/after, vertices_before/after,
    volume_before/after, min_angle_before/after (degrees), collapses, input_vertex_error (the largest
    tracked distance from an input vertex to the result), seconds and kept_vertices. Raises
    brink.InputError (ValueError) for max_error <= 0, options out of range, or a mesh that is not
    closed and manifold."""
    normals = attributes = None
    if triangles is None and isinstance(mesh, Mesh):
        normals, attributes = mesh.normals, dict(mesh.attributes)
    vertices, triangles = _mesh_arrays(mesh, triangles)
    return _brink.decimate_mesh(vertices, triangles, normals, attributes, float(max_error),
                                float(target_fraction), float(min_angle_degrees), bool(exact_envelope))


def write_mesh(path, mesh, triangles=None, format=None, normals=None, attributes=None):
    """Writes a triangle mesh (a brink.Mesh, or vertices and triangles) with its vertex normals and
    attributes (a Mesh's own, or `normals` (V, 3) and `attributes` dict name -> (V,) or (V, k)): format
    None chooses by extension, .vtp (VTK XML PolyData: Normals as the active normals, every attribute),
    .ply (binary; nx ny nz, attributes as properties a or a_0 ... a_k-1), .vtk (legacy UNSTRUCTURED_GRID of
    triangles, which meshio reads too; Normals as VECTORS, SCALARS, VECTORS, FIELD), .obj (text, exact decimals; vn lines, no attributes) or .stl (binary,
    float32; neither). Written to a temporary name and renamed. Raises brink.InputError (ValueError)
    for an unknown format, a missing directory, a non-finite vertex (brink's readers refuse one), arrays
    of the wrong size or attributes for .obj/.stl,
    brink.InternalError (RuntimeError) when writing fails."""
    if triangles is None and isinstance(mesh, Mesh):
        normals = mesh.normals if normals is None else normals
        attributes = mesh.attributes if attributes is None else attributes
    vertices, triangles = _mesh_arrays(mesh, triangles)
    _brink.write_mesh(path, vertices, triangles, format or "", normals,
                      None if attributes is None else dict(attributes))


def reconstruct_curves(points, rho, is_boundary=None, normals=None, method=None, field=None, **options):
    """The free surface of a 2D fluid as closed curves (the paper's Sec. 5, Figs. 9-10): an implicit
    function of the boundary particles and their normals, negative inside, contoured by marching
    squares; one curve per droplet, a clockwise one per hole: brink.reconstruct for (N, 2) points,
    returning the curves.

    Args:
        points: (N, 2) positions (2D only).
        rho, is_boundary, normals, method: as brink.reconstruct.
        field: the curve_field option below ("apss", "imls" or "rbf").
        threads: 0 = all cores. The curves do not depend on it.
        **options (left out or None: the default):
OPTIONS2

    Returns:
        A brink.Curves: curves (list of (K, 2) arrays), areas, holes, area, stats.

    Raises:
        brink.InputError (ValueError) for 3D points, and as brink.reconstruct (fewer than 3 oriented
        boundary particles, boundary particles on one line, every particle being boundary).

    Example:
        >>> curves = brink.reconstruct_curves(points, rho=0.0171)
        >>> curves.area, brink.write_curves("disk.vtk", curves)  # doctest: +SKIP
    """
    options = dict(options, curve_field=field)
    return _reconstructed(points, rho, is_boundary, normals, method, None, None, options, 2,
                          "reconstruct_curves")["curves"]


def write_curves(path, curves, points=None, is_boundary=None):
    """Writes a brink.Curves by extension: .vtk (legacy UNSTRUCTURED_GRID, one LINE cell per segment, cell
    data curve, area and hole: what meshio reads too), .vtp (VTK XML PolyData) or .svg (a quick look, drawn over `points` with the
    boundary particles red when they are given). Written to a temporary name and renamed. Raises
    brink.InputError (ValueError) for another extension or a missing directory."""
    _brink.write_curves(path, curves, points, is_boundary)


def detect_share(points, owned_count, frame_lower, rho, method="hpr", **options):
    """Flags of the particles a process owns, from them and a layer of ghosts around them: what a
    solver with its own domain decomposition calls each step (docs/scaling.md). Equal bit for bit to
    detect() on the whole frame for those particles when the ghosts hold the ghost_layer() around them.

    Args:
        points: (N, 2) or (N, 3) positions, the owned_count owned particles first, then the ghosts.
        owned_count: how many of the leading points the process owns.
        frame_lower: the lower corner of the whole frame, one value per axis: the minimum over every
            process (with mpi4py: comm.allreduce(points[:owned_count].min(axis=0), op=MPI.MIN)). It
            anchors the method's grid, so it must be the same on every process.
        rho, method, **options: as detect(); "hpr" and "exact" have a share version. rho must be a
            number, the same on every process: "auto" is refused (brink.estimate_rho on the whole
            frame gives one).

    Returns:
        (owned_count,) bool numpy array, True = boundary.

    Raises:
        brink.InputError (ValueError): as detect(), for a method without a share version, owned_count
            above N, a frame_lower of the wrong length or above some particle.

    Example:
        >>> layer = brink.ghost_layer(rho=1.0)   # {'cells': 5, 'cell_edge': 2.0, 'width': 12.0}
        >>> flags = brink.detect_share(np.vstack([mine, ghosts]), len(mine), lower, rho=1.0)  # doctest: +SKIP
    """
    rho = _guards.refuse_auto(rho, "cannot be used by detect_share: an estimate from each process's "
                              "share could differ between processes; estimate rho once over the whole "
                              "frame (brink.estimate_rho) and pass the number")
    return _brink.detect_share(points, owned_count, list(frame_lower), rho, method, options)


def ghost_layer(rho, method="hpr", **options):
    """The ghosts a share needs, as a dict: 'cells' (layers of the method's grid cells around each
    owned particle's cell), 'cell_edge' (2 rho for HPR and exact) and 'width' ((cells + 1) * cell_edge:
    every particle within this distance, per axis, of an owned particle suffices; add 1% for rounding).
    Raises brink.InputError for a method without a share version, bad options and rho="auto" (there
    are no points to estimate it from)."""
    rho = _guards.refuse_auto(rho, "cannot be used by ghost_layer: there are no points to estimate rho "
                              "from; pass the number, e.g. brink.estimate_rho(points)")
    return _brink.ghost_layer(rho, method, options)


# The options of the docstrings, from the library's table (brink.reconstruct_parameters()).
for _function, _dim in ((reconstruct, 0), (reconstruct_surface, 3), (reconstruct_curves, 2)):
    if _function.__doc__:  # python -OO drops docstrings
        _function.__doc__ = _function.__doc__.replace("OPTIONS%d" % _dim, _options_doc(_dim))
