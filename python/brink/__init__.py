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
"""

from . import _brink
from ._brink import (  # noqa: F401  (re-exported)
    Evaluation,
    InputError,
    InternalError,
    Result,
    Score,
    __version__,
    method_summary,
    methods,
)

__all__ = [
    "detect", "find_boundary", "Detector", "Result", "exact_boundary", "evaluate", "Evaluation", "compare",
    "Score", "methods", "method_summary", "parameters", "read", "write", "InputError", "InternalError",
]


def detect(points, rho, method="hpr", **options):
    """Flags the boundary particles of one frame.

    Args:
        points: (N, 2) or (N, 3) array of positions, in any length unit. float64 C-contiguous arrays
            are read without a copy; float32, strided arrays and lists are converted once.
        rho: sampling radius rho, in the points' length unit (> 0). For SPH data the smoothing length h
            is a good choice (paper, Sec. 4). HPR's grid cell edge is 2 rho.
        method: "hpr" (the paper's hidden point removal), "exact" (the rho-boundary itself), "muller",
            "he", "orthmann" or "marrone"; brink.methods() lists them. The kernel methods take h = rho
            (Müller: h = 2 rho), the paper's comparison convention.
        **options: the method's named parameters, e.g. gamma=1.3, flip="spherical",
            cavity_viewpoints=False for HPR, gradient_threshold=0.3 for Müller, threads=2 for any (0 = all
            cores). brink.parameters(method) lists them with their units and defaults.

    Returns:
        (N,) bool numpy array in input order, True = boundary.

    Raises:
        brink.InputError (a ValueError): an unknown method or parameter, a value of the wrong kind or out
            of range, rho <= 0, a NaN or infinite coordinate (the message gives the particle index), more
            than 2^32 - 2 particles. ValueError also for points that are not (N, 2) or (N, 3).
        TypeError: points numpy cannot turn into float64, a parameter value that is not a number, bool or
            str.

    Example:
        >>> points, _ = brink.read("data/bunny_volume_14k.ply")
        >>> flags = brink.detect(points, rho=0.30269443325815193, threads=2)
        >>> int(flags.sum())  # doctest: +SKIP
    """
    return _brink.detect(points, rho, method, options)


def find_boundary(points, rho, method="hpr", **options):
    """Like detect(), but returns the whole brink.Result: flags, counts, HPR's viewpoints ((V, 3) array
    and their kinds, 0 = empty cell, 1 = cavity) and per-stage wall-clock seconds.

    Takes and raises what detect() does. HPR keeps its viewpoints unless keep_viewpoints=False.

    Example:
        >>> result = brink.find_boundary(points, rho=0.3027, threads=2)
        >>> result.boundary_count, result.viewpoints.shape, result.stages  # doctest: +SKIP
    """
    return _brink.find_boundary(points, rho, method, options)


class Detector(_brink.Detector):
    """One method with its options for the frames of a run: it keeps the detector's grid, neighbour and
    hull buffers between frames instead of reallocating them every frame (brink::BoundaryFinder).

    Detector(rho, method="hpr", **options) takes what detect() takes, less the points; then
    .detect(points) gives each frame's (N,) bool flags and .find_boundary(points) its brink.Result, equal
    to those of detect() and find_boundary(). .set_parameters(**options) changes parameters between
    frames (all or none), .parameters is a dict of every parameter's current value, .method the method's
    name. Calls from several Python threads take turns (each call runs on all cores by itself).

    Raises brink.InputError (ValueError) as detect() does, from the constructor for bad options and from
    .detect() for bad points.

    Example:
        >>> detector = brink.Detector(rho=0.039, threads=2)
        >>> for frame in frames:  # each an (N, 2) or (N, 3) array
        ...     flags = detector.detect(frame)
    """

    def __init__(self, rho, method="hpr", **options):
        super().__init__(rho, method, options)

    def set_parameters(self, **options):
        """Changes named parameters (as detect() takes them) for the next frames; a bad one changes none."""
        super().set_parameters(options)

    def __repr__(self):
        return "brink.Detector(method=%r, %s)" % (
            self.method, ", ".join("%s=%r" % item for item in self.parameters.items()))


def exact_boundary(points, rho, tie_tolerance=1e-9, threads=0):
    """The exact rho-boundary (Sandim et al. 2016, Sec. 2), the ground truth detectors are scored
    against: p is rho-interior when the balls of radius rho around the other particles cover the sphere
    of radius rho around p (computed from Voronoi cells).

    Args:
        points: (N, 2) or (N, 3) positions, as detect() takes them.
        rho: sampling radius, in the points' length unit (> 0).
        tie_tolerance: relative tolerance for ties, in [0, 1): a Voronoi vertex at distance
            >= rho * (1 - tie_tolerance) makes the particle boundary (lattices put vertices at exactly rho).
        threads: worker threads, 0 = all cores; the result does not depend on it.

    Returns:
        (N,) bool array, True = rho-boundary. Equals detect(points, rho, method="exact").

    Raises:
        brink.InputError (ValueError) as detect() does.
    """
    return _brink.exact_boundary(points, rho, tie_tolerance, threads)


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
        rho: sampling radius, in the points' length unit; each method runs at its default for rho (HPR
            and exact at rho, He, Orthmann and Marrone at h = rho, Müller at h = 2 rho).
        methods: names to score, in this order; None = all of brink.methods().
        threads: worker threads for every method and the truth, 0 = all cores.
        parameters: optional per-method named parameters, e.g. {"hpr": {"gamma": 1.2},
            "muller": {"gradient_threshold": 0.3}}.

    Returns:
        A list of brink.Score, one per method: method, boundary_count, seconds (its own run), tp tn fp
        fn, recall, fpr, mc; .as_dict() on each.

    Raises:
        brink.InputError (ValueError) as detect() does, and for parameters of a method not compared.
    """
    if isinstance(methods, str):
        methods = [methods]
    return _brink.compare(points, rho, None if methods is None else list(methods), threads,
                          parameters or {})


def parameters(method):
    """The named parameters of a method, as detect(..., **options) and Detector take them: a list of
    dicts with name, kind ("number", "integer", "flag" or "choice"), choices (for a choice), description
    (with its unit) and default (None for the lengths rho and h, which follow the rho given)."""
    return _brink.parameters(method)


def read(path, array=None, format=None, dim=None):
    """Reads a particle file: text (.xyz .txt .dat .csv), PLY (.ply, ASCII or binary), legacy VTK (.vtk)
    or PySPH HDF5 (.h5 .hdf5).

    Args:
        path: the file (str or os.PathLike).
        array: PySPH HDF5 only, the particle array to read (default "fluid").
        format: "text", "ply", "vtk" or "hdf5", overriding the extension.
        dim: 2 or 3 to force the dimension; None takes it from the file (text: 3 with 3 or more columns;
            PLY: 3 with a z property; VTK: 3; HDF5: 2 when z is absent or all zero). Forcing 2 keeps a
            text third column or a PLY z as an attribute.

    Returns:
        (points, attributes): points an (N, dim) float64 array; attributes a dict name -> array of
        everything else the file carried, in file order, with its original dtype, shape (N,) or (N, k).

    Raises:
        brink.InputError (ValueError) naming the file and the place for a missing, empty, malformed or
        truncated file, one with no particles, or NaN or infinite coordinates.
    """
    return _brink.read(path, array, format, dim)


def write(path, points, labels=None, attributes=None, format=None, keep=None):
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
            label values only, the authors' .out format; needs a label), .xyz -> "xyz" ("x y [z]" and
            the labels), .ply -> "ply" (binary), .vtk -> "vtk" (legacy binary POLYDATA).
        keep: optional (N,) flags; only the particles whose flag is set are written.

    Raises:
        brink.InputError (ValueError) for an unknown format, a missing directory, sizes that do not match
        the points or an unsupported dtype; brink.InternalError (RuntimeError) when writing fails.

    Example:
        >>> brink.write("out.ply", points, labels={"boundary": brink.detect(points, rho)})  # doctest: +SKIP
    """
    return _brink.write(path, points, labels or {}, attributes or {}, format, keep)
