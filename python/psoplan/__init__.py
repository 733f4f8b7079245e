"""psoplan: exact, collision-free paths for a disk robot among polygon and circle obstacles.

A World holds the obstacles, the robot radius and the bounds, and builds its configuration space
(and visibility graph) once, on first use; plan and validate it as often as you like, from as
many threads as you like (planning and validation release the GIL).

    import psoplan
    world = psoplan.World(["POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))", (4, 4, 0.5)], robot_radius=0.2)
    plan = world.plan((0, 0), (5, 5))
    plan.status, plan.length, plan.path          # "ok", 7.1..., numpy array (k, 2)
    world.validate(plan.path).valid              # exact, against the true disk

Valid means distance >= r from every obstacle, decided in exact rational arithmetic: touching
at exactly r is valid, one ulp closer is not.
"""
from __future__ import annotations

import fractions
import json
import warnings
from typing import Any, Iterable, List, Optional, Sequence, Tuple

import numpy as np

from . import _psoplan
from ._psoplan import InputError

InputError.__module__ = "psoplan"  # shown as psoplan.InputError in tracebacks

__version__ = _psoplan.version
__all__ = ["World", "Circle", "Plan", "Check", "Scenario", "InputError", "InputWarning", "load_scenario",
           "planners", "__version__"]


class InputWarning(UserWarning):
    """Input that was read but partly ignored (z / m coordinates, an unknown scenario field)."""


def _warn(messages) -> None:
    for m in messages:
        warnings.warn(m, InputWarning, stacklevel=3)

Point = Tuple[float, float]
Bounds = Tuple[float, float, float, float]


class Circle:
    """A circle obstacle of radius R > 0 centred at (x, y)."""

    __slots__ = ("x", "y", "R")

    def __init__(self, x: float, y: float, R: float) -> None:
        self.x, self.y, self.R = float(x), float(y), float(R)

    def __iter__(self):
        return iter((self.x, self.y, self.R))

    def __repr__(self) -> str:
        return f"Circle({self.x!r}, {self.y!r}, {self.R!r})"


def _ring_wkt(ring: Sequence[Sequence[float]]) -> str:
    # repr of a float reads back as the same double: the WKT is exact
    return "(" + ", ".join(f"{float(p[0])!r} {float(p[1])!r}" for p in ring) + ")"


def _geo_interface_wkt(geo: dict, where: str) -> str:
    kind, coords = geo.get("type"), geo.get("coordinates")
    if kind == "Polygon":
        return "POLYGON(" + ", ".join(_ring_wkt(r) for r in coords) + ")"
    if kind == "MultiPolygon":
        return "MULTIPOLYGON(" + ", ".join("(" + ", ".join(_ring_wkt(r) for r in p) + ")" for p in coords) + ")"
    raise InputError(f"{where}: geometry type {kind} is not an obstacle (expected Polygon or MultiPolygon)")


def _obstacle_item(item: Any, where: str):
    """WKT text, or a circle tuple, for the C++ side."""
    if isinstance(item, str):
        return item
    if isinstance(item, Circle):
        return tuple(item)
    if hasattr(item, "__geo_interface__"):  # Shapely and other GIS objects; exact coordinates
        return _geo_interface_wkt(item.__geo_interface__, where)
    if hasattr(item, "wkt"):
        return item.wkt
    if isinstance(item, (tuple, list)) and len(item) == 3:
        try:
            return tuple(float(v) for v in item)
        except (TypeError, ValueError):
            pass
    raise InputError(f"{where}: expected WKT text, a Shapely Polygon / MultiPolygon, a Circle or an (x, y, R) tuple, "
                     f"found {type(item).__name__}")


def _bounds(bounds: Optional[Sequence[float]]) -> Optional[Bounds]:
    if bounds is None:
        return None
    b = tuple(float(v) for v in bounds)
    if len(b) != 4:
        raise InputError("bounds: expected (xmin, ymin, xmax, ymax)")
    return b  # type: ignore[return-value]


def _point(p: Sequence[float], what: str) -> Point:
    try:
        x, y = p
        return float(x), float(y)
    except (TypeError, ValueError):
        raise InputError(f"{what}: expected a point (x, y)") from None


def _path_array(path: Any) -> np.ndarray:
    """A (k, 2) float64 array from an array-like, a Shapely LineString or WKT text."""
    if isinstance(path, str):  # the C++ reader: exact, and names the fault as the CLI does
        return _psoplan.parse_linestring(path)
    if hasattr(path, "__geo_interface__") and not isinstance(path, np.ndarray):
        geo = path.__geo_interface__
        if geo.get("type") != "LineString":
            raise InputError(f"path: expected a LineString, found {geo.get('type')}")
        return np.asarray(geo["coordinates"], dtype=np.float64)[:, :2]
    a = np.asarray(path, dtype=np.float64)
    if a.ndim != 2 or a.shape[1] != 2:
        raise InputError(f"path: expected an array of shape (k, 2), found shape {a.shape}")
    return a


class Plan:
    """The answer to World.plan: what happened and, when ok, the exactly valid path."""

    def __init__(self, raw: dict) -> None:
        self.report: dict = json.loads(raw["report"])
        #: "ok" | "no_path" | "timeout"
        self.status: str = raw["status"]
        #: the path, start ... goal, shape (k, 2), float64 (empty when there is none)
        self.path: np.ndarray = raw["path"] if self.status != "no_path" else np.zeros((0, 2))
        self.convergence: np.ndarray = raw["convergence"]
        r = self.report
        self.length: Optional[float] = r.get("length")
        self.clearance: Optional[float] = r.get("clearance")
        self.valid: bool = bool(r.get("valid"))
        self.time_ms: float = r["time_ms"]
        self.reason: Optional[str] = r.get("reason")
        self.optimal_length: Optional[float] = r.get("optimal_length")
        self.gap: Optional[float] = r.get("gap")

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    def linestring(self):
        """The path as a Shapely LineString (needs Shapely)."""
        from shapely.geometry import LineString

        return LineString(self.path)

    def __repr__(self) -> str:
        return f"Plan(status={self.status!r}, length={self.length!r}, points={len(self.path)})"


class Check:
    """The exact verdict of World.validate."""

    def __init__(self, raw: dict) -> None:
        self.valid: bool = raw["valid"]
        self.length: float = raw["length"]
        #: min distance from the path to any obstacle's surface (None without obstacles)
        self.clearance: Optional[float] = raw["clearance"]
        #: None, or the first violation, e.g. "segment 1 comes closer than r to obstacle 0 ..."
        self.violation: Optional[str] = raw["violation"]
        #: r^2 - d^2 (or for bounds the excess), exactly, for an obstacle or bounds violation
        self.shortfall: Optional[fractions.Fraction] = (
            fractions.Fraction(raw["shortfall"]) if raw["shortfall"] is not None else None)

    def __bool__(self) -> bool:
        return self.valid

    def __repr__(self) -> str:
        return f"Check(valid={self.valid!r}, clearance={self.clearance!r}, violation={self.violation!r})"


class World:
    """Obstacles, robot radius and bounds, with the configuration space built once on first use.

    obstacles: an iterable of WKT strings (POLYGON / MULTIPOLYGON), objects with a
        __geo_interface__ (Shapely Polygon / MultiPolygon) or a .wkt attribute, and circles as
        Circle(x, y, R) or (x, y, R) tuples. Polygons are checked as files are (closed, simple,
        holes inside); a fault raises InputError naming obstacles[i].
    robot_radius: r >= 0; the robot is a disk of this radius.
    bounds: None or (xmin, ymin, xmax, ymax); the whole disk must stay inside.
    disk_sides: the K-gon (3 ... 4096) that contains the disk: the certified filter in front of the
        true disk's exact test (cspace "disk"), or the robot itself (cspace "kgon").
    cspace: "disk" (decide with the true disk, exact; the default) or "kgon" (the K-gon alone).
    """

    def __init__(self, obstacles: Iterable[Any] = (), robot_radius: float = 0.0, bounds: Optional[Sequence[float]] = None,
                 disk_sides: int = 32, cspace: str = "disk") -> None:
        items = [_obstacle_item(o, f"obstacles[{i}]") for i, o in enumerate(obstacles)]
        self._world, ignored = _psoplan.make_world(items, float(robot_radius), _bounds(bounds), int(disk_sides), str(cspace))
        _warn(ignored)

    @classmethod
    def from_file(cls, path: str, robot_radius: float = 0.0, bounds: Optional[Sequence[float]] = None,
                  disk_sides: int = 32, cspace: str = "disk") -> "World":
        """The obstacles of a WKT polygon file or a GeoJSON file."""
        world = cls.__new__(cls)
        world._world, ignored = _psoplan.load_world(str(path), float(robot_radius), _bounds(bounds), int(disk_sides),
                                                    str(cspace))
        _warn(ignored)
        return world

    @property
    def robot_radius(self) -> float:
        return self._world.robot_radius

    @property
    def bounds(self) -> Optional[Bounds]:
        return self._world.bounds

    @property
    def disk_sides(self) -> int:
        return self._world.disk_sides

    @property
    def cspace(self) -> str:
        return self._world.cspace

    def __len__(self) -> int:
        return self._world.obstacle_count

    def plan(self, start: Sequence[float], goal: Sequence[float], planner: str = "pso", seed: int = 1,
             time_limit: Optional[float] = None, compare_optimal: bool = False, **planner_parameters: Any) -> Plan:
        """Plan a path from start to goal.

        planner: "pso" (default), "visibility" (the exact optimum in the C-space) or "paper" (the
            paper's planner); psoplan.planners() lists each one's parameters.
        seed: every random choice flows from it (an integer 0 ... 2**64 - 1); same seed, same
            path, bit for bit the one `psoplan plan --seed` writes.
        time_limit: seconds of planning at most; reached, the status is "timeout" with what the
            planner had.
        compare_optimal: also run the visibility planner: plan.optimal_length and plan.gap.
        planner_parameters: the planner's parameters by name (particles=40, clearance_weight=2.0,
            ...); a name the planner does not take raises TypeError, a value out of range
            InputError.
        A start or goal outside the bounds or closer than r to an obstacle raises InputError.
        """
        if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2 ** 64:
            raise InputError(f"seed: expected an integer from 0 to 18446744073709551615, got {seed!r}")
        return Plan(_psoplan.plan(self._world, _point(start, "start"), _point(goal, "goal"), planner, seed,
                                  None if time_limit is None else float(time_limit), bool(compare_optimal),
                                  planner_parameters))

    def validate(self, path: Any, start: Optional[Sequence[float]] = None,
                 goal: Optional[Sequence[float]] = None) -> Check:
        """Judge a path exactly against the true disk.

        path: a (k, 2) array-like, a Shapely LineString or WKT LINESTRING text.
        start, goal: when given, the path must begin and end exactly there.
        """
        return Check(_psoplan.validate(self._world, _path_array(path),
                                       None if start is None else _point(start, "start"),
                                       None if goal is None else _point(goal, "goal")))

    def svg(self, path: Any = None, show_grid: bool = False, title: Optional[str] = None) -> str:
        """The figure (SVG 1.1) of the obstacles, the C-space and, if given, the path."""
        return _psoplan.svg(self._world, None if path is None else _path_array(path), bool(show_grid), title,
                            None, None)

    def write_svg(self, filename: str, path: Any = None, show_grid: bool = False, title: Optional[str] = None) -> None:
        """Write the figure of World.svg to a file."""
        text = self.svg(path=path, show_grid=show_grid, title=title)
        with open(filename, "w", encoding="utf-8") as f:
            f.write(text)

    def prepare(self) -> None:
        """Build the C-space now (otherwise the first plan does; it is built once either way)."""
        self._world.prepare()

    def write_prepared(self, filename: str) -> None:
        """Write the world's C-space as a prepared world (as `psoplan prepare` does)."""
        self._world.write_prepared(filename)

    def load_prepared(self, filename: str) -> None:
        """Take the C-space from a prepared world instead of building it (before the first plan).

        Raises InputError when the file was made from another world (obstacles, radius, bounds,
        disk sides or cspace), is damaged, or this world's C-space was built already."""
        self._world.load_prepared(filename)

    def cspace_wkt(self) -> str:
        """The exact C-space (CGAL Minkowski sums, joined) as a WKT MULTIPOLYGON."""
        return self._world.cspace_wkt()

    def __repr__(self) -> str:
        return f"World({len(self)} obstacles, robot_radius={self.robot_radius!r}, bounds={self.bounds!r})"


class Scenario:
    """A scenario file: its world, start, goal and name."""

    def __init__(self, raw: dict) -> None:
        self.world = World.__new__(World)
        self.world._world = raw["world"]
        self.start: Point = raw["start"]
        self.goal: Point = raw["goal"]
        self.name: str = raw["name"]
        #: what was read but ignored (unknown fields, z coordinates)
        self.warnings: List[str] = list(raw["warnings"])

    def plan(self, **options: Any) -> Plan:
        """World.plan from the scenario's start to its goal."""
        return self.world.plan(self.start, self.goal, **options)


def load_scenario(path: str, disk_sides: int = 32, cspace: str = "disk") -> Scenario:
    """Read a scenario JSON file (start, goal, robot_radius, bounds, obstacles)."""
    scenario = Scenario(_psoplan.load_scenario(str(path), int(disk_sides), str(cspace)))
    _warn(scenario.warnings)
    return scenario


def planners() -> List[dict]:
    """Every planner with its parameters: name, type, default, range and help (the registry's)."""
    return _psoplan.planners()
