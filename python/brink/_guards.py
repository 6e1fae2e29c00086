"""The CLI's guards for Python callers: rho as a number or "auto" (brink's estimate, as ``--rho auto``)
and the warning for a boundary fraction that points to a wrong rho. The C++ library words both, for the
CLI and for these, so the texts are the CLI's (planar 3-D points are refused inside _brink)."""
import numbers
import warnings

import numpy as np

from . import _brink


class BoundaryFractionWarning(UserWarning):
    """More than 90% or fewer than 0.1% of 1000 or more particles came out boundary: rho is probably
    wrong (below the particle spacing, or far above it). The text is the warning ``brink detect``
    prints for the same flags, with rho='auto' where the CLI says --rho auto."""


def _expected(got):
    return f"rho: expected a number (the sampling radius, > 0) or 'auto', got {got}"


def rho_number(rho):
    """rho as a float, None for "auto"; brink's own TypeError / InputError naming rho otherwise."""
    if isinstance(rho, str):
        if rho == "auto":
            return None
        raise _brink.InputError(_expected(repr(rho)))
    if isinstance(rho, (bool, np.bool_)):  # a bool is an int to Python, never a radius
        raise TypeError(_expected(repr(rho)))
    scalar = isinstance(rho, np.ndarray) and rho.ndim == 0 and rho.dtype.kind in "iuf"
    if isinstance(rho, numbers.Real) or scalar:
        return float(rho)
    raise TypeError(_expected("None" if rho is None else type(rho).__name__))


def rho_from_text(text, positive=False):
    """A rho typed as text (ParaView's property, Blender's setting): "auto" (any case, spaces around) or
    the number it spells, with `positive` only a finite one > 0; brink's InputError naming rho
    otherwise."""
    value = str(text).strip()
    if value.lower() == "auto":
        return "auto"
    try:
        rho = float(value)
    except ValueError:
        rho = None
    if rho is None or (positive and not 0.0 < rho < float("inf")):
        raise _brink.InputError(_expected(f"'{value}'"))
    return rho


def resolve_rho(points, rho):
    """The rho to run at: the number, or for "auto" brink's estimate from the sampling, the value
    ``brink detect --rho auto`` takes for a file without a smoothing length (brink.estimate_rho)."""
    number = rho_number(rho)
    return _brink.rho_from_sampling(points)[0] if number is None else number


def refuse_auto(rho, why):
    """rho as a float where "auto" cannot work; `why` completes the InputError."""
    number = rho_number(rho)
    if number is None:
        raise _brink.InputError("rho='auto' " + why)
    return number


def warn_fraction(flags, rho, above):
    """Warns as the CLI does when the flags' boundary fraction points to a wrong rho. The warning is
    attributed to the caller `above` frames above the function calling this one."""
    text = _brink.boundary_fraction_warning(int(np.count_nonzero(flags)), len(flags), rho)
    if text:
        warnings.warn(text, BoundaryFractionWarning, stacklevel=above + 2)
