# Type stubs of the package brink, for type checkers and editors; python/tests/test_stubs.py checks
# that every public name has one and that the parameters agree with the module's.
import os
from typing import Any, Literal, Mapping, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str
__all__: list[str]

_Path = Union[str, os.PathLike[str]]
_Points = npt.ArrayLike  # (N, 2) or (N, 3) positions
_Flags = npt.ArrayLike  # (N,) bools or 0/1
_Rho = Union[float, Literal["auto"]]
_Value = Union[float, int, bool, str]  # a named method parameter
_BoolArray = npt.NDArray[np.bool_]
_FloatArray = npt.NDArray[np.float64]

class InputError(ValueError): ...
class InternalError(RuntimeError): ...
class BoundaryFractionWarning(UserWarning): ...

class Result:
    method: str
    is_boundary: _BoolArray
    particle_count: int
    boundary_count: int
    viewpoints: _FloatArray
    viewpoint_kinds: npt.NDArray[np.uint8]
    viewpoint_count: int
    cavity_viewpoint_count: int
    stages: dict[str, float]
    seconds: float
    def as_dict(self) -> dict[str, Any]: ...

class Evaluation:
    tp: int
    tn: int
    fp: int
    fn: int
    recall: float
    fpr: float
    mc: float
    def as_dict(self) -> dict[str, float]: ...

class Score:
    method: str
    boundary_count: int
    seconds: float
    tp: int
    tn: int
    fp: int
    fn: int
    recall: float
    fpr: float
    mc: float
    def as_dict(self) -> dict[str, Any]: ...

class Mesh:
    vertices: _FloatArray
    triangles: npt.NDArray[np.uint32]
    stats: dict[str, Any]
    normals: _FloatArray | None
    attributes: dict[str, np.ndarray]

class Curves:
    curves: list[_FloatArray]
    areas: _FloatArray
    holes: _BoolArray
    area: float
    stats: dict[str, Any]
    def __len__(self) -> int: ...

class Detector:
    method: str
    parameters: dict[str, Any]
    rho_auto: bool
    def __init__(self, rho: _Rho, method: str = "hpr", **options: _Value) -> None: ...
    def detect(self, points: _Points) -> _BoolArray: ...
    def find_boundary(self, points: _Points) -> Result: ...
    def set_parameters(self, **options: _Value) -> None: ...

class Frame(tuple[_FloatArray, dict[str, np.ndarray]]):
    time: float | None
    def __new__(cls, points: _FloatArray, attributes: dict[str, np.ndarray], time: float | None = None,
                rho: float | None = None, rho_source: str | None = None) -> Frame: ...
    @property
    def points(self) -> _FloatArray: ...
    @property
    def attributes(self) -> dict[str, np.ndarray]: ...
    @property
    def rho(self) -> float: ...
    @property
    def rho_source(self) -> str: ...

def detect(points: _Points, rho: _Rho, method: str = "hpr", **options: _Value) -> _BoolArray: ...
def find_boundary(points: _Points, rho: _Rho, method: str = "hpr", **options: _Value) -> Result: ...
def exact_boundary(points: _Points, rho: _Rho, tie_tolerance: float = 1e-9,
                   threads: int = 0) -> _BoolArray: ...
def evaluate(labels: _Flags, truth: _Flags) -> Evaluation: ...
def compare(points: _Points, rho: _Rho, methods: str | Sequence[str] | None = None, threads: int = 0,
            parameters: Mapping[str, Mapping[str, _Value]] | None = None) -> list[Score]: ...
def methods() -> list[str]: ...
def method_summary(method: str) -> str: ...
def parameters(method: str) -> list[dict[str, Any]]: ...
def read(path: _Path, array: str | None = None, format: str | None = None, dim: int | None = None,
         columns: Sequence[str | int] | None = None, drop_z: bool = False) -> Frame: ...
def estimate_rho(points: _Points) -> float: ...
def write(path: _Path, points: _Points, labels: Mapping[str, _Flags] | None = None,
          attributes: Mapping[str, npt.ArrayLike] | None = None, format: str | None = None,
          keep: _Flags | None = None, compress: bool = False, time: float | None = None,
          label_colours: bool = False) -> None: ...
def formats() -> list[dict[str, str | bool]]: ...
def frames(pattern: _Path, first: int | None = None, last: int | None = None) -> list[tuple[int, str]]: ...
def read_collection(path: _Path) -> list[tuple[float, str]]: ...
def write_collection(path: _Path, entries: Sequence[tuple[float, _Path]]) -> None: ...
def boundary_normals(points: _Points, is_boundary: _Flags, rho: _Rho, h: float = 0.0, support: float = 3.0,
                     threads: int = 0) -> _FloatArray: ...
def reconstruct(points: _Points, rho: _Rho, is_boundary: _Flags | None = None,
                normals: npt.ArrayLike | None = None, method: str | None = None,
                method_parameters: Mapping[str, _Value] | None = None,
                interpolate_attributes: Mapping[str, npt.ArrayLike] | None = None,
                **options: _Value | None) -> dict[str, Any]: ...
def reconstruct_parameters() -> list[dict[str, Any]]: ...
def reconstruct_surface(points: _Points, rho: _Rho, is_boundary: _Flags | None = None,
                        normals: npt.ArrayLike | None = None, method: str | None = None,
                        interpolate_attributes: Mapping[str, npt.ArrayLike] | None = None,
                        **options: _Value | None) -> Mesh: ...
def colorfield_surface(points: _Points, rho: _Rho, h: float | None = None,
                       interpolate_attributes: Mapping[str, npt.ArrayLike] | None = None,
                       **options: _Value | None) -> Mesh: ...
def inspect_mesh(mesh: Mesh | npt.ArrayLike, triangles: npt.ArrayLike | None = None,
                 self_intersections: bool = True) -> dict[str, Any]: ...
def decimate_mesh(mesh: Mesh | npt.ArrayLike, max_error: float, triangles: npt.ArrayLike | None = None,
                  target_fraction: float = 0.0, min_angle_degrees: float = 5.0,
                  exact_envelope: bool = False) -> Mesh: ...
def write_mesh(path: _Path, mesh: Mesh | npt.ArrayLike, triangles: npt.ArrayLike | None = None,
               format: str | None = None, normals: npt.ArrayLike | None = None,
               attributes: Mapping[str, npt.ArrayLike] | None = None) -> None: ...
def interpolate_attributes(mesh: Mesh | npt.ArrayLike, points: _Points, attributes: Mapping[str, npt.ArrayLike],
                           rho: float, h: float = 0.0, threads: int = 0) -> dict[str, np.ndarray]: ...
def reconstruct_curves(points: _Points, rho: _Rho, is_boundary: _Flags | None = None,
                       normals: npt.ArrayLike | None = None, method: str | None = None,
                       field: Literal["apss", "imls", "rbf"] | None = None,
                       **options: _Value | None) -> Curves: ...
def write_curves(path: _Path, curves: Curves, points: _Points | None = None,
                 is_boundary: _Flags | None = None) -> None: ...
def detect_share(points: _Points, owned_count: int, frame_lower: Sequence[float], rho: float,
                 method: str = "hpr", **options: _Value) -> _BoolArray: ...
def ghost_layer(rho: float, method: str = "hpr", **options: _Value) -> dict[str, float]: ...
def features() -> dict[str, bool]: ...
