"""Type stubs of psoplan (see __init__.py for the documentation of each call).

python/tests/test_stub.py checks them against the module: every public name, class, method,
property and attribute with the same parameters, both ways; change them with the API."""
from fractions import Fraction
from typing import Any, Iterable, Iterator, List, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

__version__: str
Point = Tuple[float, float]
Bounds = Tuple[float, float, float, float]

class InputError(ValueError): ...
class InputWarning(UserWarning): ...

class Circle:
    x: float
    y: float
    R: float
    def __init__(self, x: float, y: float, R: float) -> None: ...
    def __iter__(self) -> Iterator[float]: ...

class Plan:
    report: dict
    status: str  # "ok" | "no_path" | "not_found" | "timeout"
    path: npt.NDArray[np.float64]  # shape (k, 2); (k, 3) rows (x, y, t) on a world with moving obstacles
    arrival_time: Optional[float]
    static_lower_bound: Optional[float]
    convergence: npt.NDArray[np.float64]
    length: Optional[float]
    clearance: Optional[float]
    valid: bool
    time_ms: float
    reason: Optional[str]
    optimal_length: Optional[float]
    gap: Optional[float]
    optimal_proven: Optional[bool]
    optimal_unproven_reason: Optional[str]
    no_path_proof: Optional[dict]  # status "no_path": {"obstacles": [...], "bounds": bool, "curve": array (k, 2)}
    curve: Optional[str]  # WKT COMPOUNDCURVE, with curves=True
    curve_note: Optional[str]
    def __init__(self, raw: dict) -> None: ...  # made by World.plan, from the C++ side's dict
    @property
    def ok(self) -> bool: ...
    def linestring(self) -> Any: ...  # shapely.geometry.LineString

class Check:
    valid: bool
    length: float
    clearance: Optional[float]
    violation: Optional[str]
    shortfall: Optional[Fraction]
    kind: Optional[str]
    time_interval: Optional[Tuple[float, float]]
    piece_interval: Optional[Tuple[Fraction, Fraction]]
    arrival_time: Optional[float]
    report: dict
    def __init__(self, raw: dict) -> None: ...  # made by World.validate
    def __bool__(self) -> bool: ...

class World:
    def __init__(self, obstacles: Iterable[Any] = ..., robot_radius: float = ..., bounds: Optional[Sequence[float]] = ...,
                 disk_sides: int = ..., cspace: str = ..., moving: Iterable[Any] = ...,
                 robot_speed: Optional[float] = ..., after_arrival: str = ...) -> None: ...
    @classmethod
    def from_file(cls, path: str, robot_radius: Optional[float] = ..., bounds: Optional[Sequence[float]] = ...,
                  disk_sides: int = ..., cspace: str = ...) -> World: ...
    @property
    def robot_radius(self) -> float: ...
    @property
    def bounds(self) -> Optional[Bounds]: ...
    @property
    def disk_sides(self) -> int: ...
    @property
    def cspace(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def robot_speed(self) -> Optional[float]: ...
    @property
    def after_arrival(self) -> str: ...
    @property
    def moving_count(self) -> int: ...
    def __len__(self) -> int: ...
    def plan(self, start: Sequence[float], goal: Sequence[float], planner: str = ..., seed: int = ...,
             time_limit_ms: Optional[float] = ..., compare_optimal: bool = ..., curves: bool = ...,
             **planner_parameters: Any) -> Plan: ...
    def validate(self, path: Any, start: Optional[Sequence[float]] = ..., goal: Optional[Sequence[float]] = ...) -> Check: ...
    def svg(self, path: Any = ..., show_grid: bool = ..., title: Optional[str] = ...,
            time: Optional[float] = ...) -> str: ...
    def animation_svg(self, path: Any = ..., title: Optional[str] = ...) -> str: ...
    def instants_svg(self, path: Any = ..., instants: int = ..., title: Optional[str] = ...) -> str: ...
    def write_svg(self, filename: str, path: Any = ..., show_grid: bool = ..., title: Optional[str] = ...,
                  time: Optional[float] = ...) -> None: ...
    def prepare(self) -> None: ...
    def write_prepared(self, filename: str) -> None: ...
    def load_prepared(self, filename: str) -> None: ...
    def cspace_wkt(self) -> str: ...
    def kgon_cspace_wkt(self) -> str: ...

class Scenario:
    world: World
    start: Point
    goal: Point
    name: str
    warnings: List[str]
    def __init__(self, raw: dict) -> None: ...  # made by load_scenario
    def plan(self, **options: Any) -> Plan: ...
    def svg(self, path: Any = ..., show_grid: bool = ..., title: Optional[str] = ...,
            time: Optional[float] = ...) -> str: ...
    def animation_svg(self, path: Any = ..., title: Optional[str] = ...) -> str: ...
    def instants_svg(self, path: Any = ..., instants: int = ..., title: Optional[str] = ...) -> str: ...
    def write_svg(self, filename: str, path: Any = ..., show_grid: bool = ..., title: Optional[str] = ...,
                  time: Optional[float] = ...) -> None: ...

def load_scenario(path: str, disk_sides: int = ..., cspace: str = ..., robot_speed: Optional[float] = ...) -> Scenario: ...
def planners() -> List[dict]: ...

class BatchSummary:
    results_file: str
    items: int
    ok: int
    no_path: int
    not_found: int
    bad_input: int
    timeout: int
    internal_error: int
    median_gap: Optional[float]
    max_gap: Optional[float]
    median_plan_ms: Optional[float]
    seconds: Optional[float]
    peak_rss_mb: Optional[float]
    skipped: int
    replanned: int
    missing: int
    missing_shards: int
    status: str  # "ok" | "no_path" | "not_found" | "timeout" | "bad_input" | "internal_error"
    table: str
    def __init__(self, raw: dict) -> None: ...  # made by batch and merge
    def results(self) -> List[dict]: ...

def batch(inputs: Any, out_dir: Any, planner: str = ..., seed: int = ..., time_limit_ms: Optional[float] = ...,
          compare_optimal: bool = ..., start: Optional[Sequence[float]] = ..., goal: Optional[Sequence[float]] = ...,
          robot_radius: Optional[float] = ..., disk_sides: int = ..., cspace: str = ..., svg: bool = ...,
          jobs: Optional[int] = ..., shard: Any = ..., resume: bool = ..., worlds: Iterable[Any] = ...,
          obstacles: Any = ..., robot_speed: Optional[float] = ..., movers: Any = ...,
          **planner_parameters: Any) -> BatchSummary: ...
def merge(dirs: Iterable[Any], out_dir: Any, allow_incomplete: bool = False) -> BatchSummary: ...
