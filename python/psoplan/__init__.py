"""psoplan: exact, collision-free paths for a disk robot among polygon and circle obstacles.

A World holds the obstacles, the robot radius and the bounds, and builds its configuration space
(and visibility graph) once, on first use; plan and validate it as often as you like, from as
many threads as you like (planning and validation release the GIL).

    import psoplan
    world = psoplan.World(["POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))", (4, 4, 0.5)], robot_radius=0.2)
    plan = world.plan((0, 0), (5, 5))
    plan.status, plan.length, plan.path          # "ok", 7.1..., numpy array (k, 2)
    world.validate(plan.path).valid              # exact, against the true disk

Obstacles may move on known courses (World(..., moving=[{"circle": (3, 0, 0.5), "motion": [[0, 0, 0],
[4, 0, 4]]}], robot_speed=1)): plans there are timed, (k, 3) arrays of (x, y, t), and validate
judges (k, 3) paths with their times. World.animation_svg, World.instants_svg and
World.svg(time=t) (and a Scenario's, titled by its name) draw them as `psoplan render` does.

Valid means distance >= r from every obstacle, decided in exact rational arithmetic: touching
at exactly r is valid, one ulp closer is not.

Time limits are in milliseconds, as everywhere in psoplan: plan(..., time_limit_ms=50).

One exception per kind of fault:

    psoplan.InputError (a ValueError)  a value psoplan cannot use: bad WKT or GeoJSON, an empty
                                       polygon, a number out of range, NaN or inf, a start closer
                                       than r, a scenario without a start, a file's bad contents
                                       (and an obstacle file a scenario names that cannot be read:
                                       the scenario's fault), Plan.linestring() of a plan without
                                       a path
    TypeError                          an argument of the wrong type: a string where a number
                                       goes (also in a path's rows), one obstacle where a list
                                       of them goes, a keyword
                                       the call or planner does not take (time_limit=)
    OSError (FileNotFoundError,        a file that cannot be read or written: a missing file
      PermissionError,                 or folder, no permission, a folder where a file goes
      IsADirectoryError, ...)
    RuntimeError                       psoplan's own fault (a planned path failed validation):
                                       please report it
    psoplan.InputWarning (a warning)   input read but partly ignored (z coordinates, an unknown
                                       scenario field) or a figure's text cut to fit its page,
                                       through Python's warnings
"""
from __future__ import annotations

import errno
import fractions
import json
import math
import numbers
import os
import sys
import warnings
from typing import Any, Iterable, List, Optional, Sequence, Tuple

from . import _build_info


def _not_here(missing: str, remedy: str) -> str:
    """What to do when this interpreter lacks something psoplan needs: the interpreter it was
    built for (recorded by the build, python/psoplan/_build_info.py.in), or the remedy here."""
    here = f"{sys.executable} (Python {sys.version.split()[0]})"
    if os.path.realpath(sys.executable) == os.path.realpath(_build_info.python):
        return f"psoplan: this Python, {here}, has no {missing}: {remedy}"
    return (f"psoplan: this Python, {here}, has no {missing}; psoplan was built for {_build_info.python} "
            f"(Python {_build_info.python_version}): run your program with {_build_info.python}, or {remedy}")


try:
    import numpy as np
except ImportError as _e:
    _debian = os.path.realpath(sys.executable).startswith("/usr/bin/")
    raise ModuleNotFoundError(_not_here("NumPy", f"install NumPy for it ({sys.executable} -m pip install numpy"
                                        + ("; or apt-get install python3-numpy)" if _debian else ")")),
                              name=_e.name) from _e
try:
    from . import _psoplan
except ImportError as _e:
    raise ImportError(_not_here(f"psoplan module built for it ({_e})", f"build psoplan for it ({sys.executable} -m pip "
                                "install ./python in the psoplan checkout)"), name="psoplan._psoplan") from _e
from ._psoplan import InputError

InputError.__module__ = "psoplan"  # shown as psoplan.InputError in tracebacks

__version__ = _psoplan.version
__all__ = ["World", "Circle", "Plan", "Check", "Scenario", "InputError", "InputWarning", "load_scenario",
           "planners", "batch", "merge", "BatchSummary", "__version__"]


class InputWarning(UserWarning):
    """Input that was read but partly ignored (z / m coordinates, an unknown scenario field), or
    a figure's text that did not fit even at 6 pt and was cut (World.svg)."""


def _warn(messages) -> None:
    for m in messages:
        warnings.warn(m, InputWarning, stacklevel=3)


def _write_text(filename: Any, text: str) -> None:
    with open(_filename(filename), "w", encoding="utf-8") as f:
        f.write(text)


def _real(value: Any, name: str) -> float:
    """A number given from Python as a float; anything else (a string, a bool) is a TypeError."""
    if isinstance(value, numbers.Real) and not isinstance(value, bool):
        try:
            return float(value)
        except OverflowError:  # an int beyond a double: bad input, as 1e200 is
            raise InputError(f"{name}: an integer of {len(str(abs(value)))} digits is larger in magnitude "
                             "than 1e150") from None
    raise TypeError(f"{name}: expected a number, found {type(value).__name__} {value!r}")


def _integer(value: Any, name: str) -> int:
    if isinstance(value, numbers.Integral) and not isinstance(value, bool):
        v = int(value)
        if not -2 ** 63 <= v < 2 ** 64:  # beyond what the C++ side takes: out of every range
            raise InputError(f"{name}: {v} is out of range")
        return v
    raise TypeError(f"{name}: expected an integer, found {type(value).__name__} {value!r}")


def _flag(value: Any, name: str) -> bool:
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise TypeError(f"{name}: expected True or False, found {type(value).__name__} {value!r}")


def _text(value: Any, name: str) -> str:
    if isinstance(value, str):
        return value
    raise TypeError(f"{name}: expected a string, found {type(value).__name__} {value!r}")


def _filename(path: Any) -> str:
    if isinstance(path, (str, os.PathLike)):
        return os.fspath(path)
    raise TypeError(f"expected a file name (str or os.PathLike), found {type(path).__name__} {path!r}")


def _readable(path: Any) -> str:
    """The file name, after open() has said (as FileNotFoundError, PermissionError, ...) why it cannot be read."""
    name = _filename(path)
    with open(name, "rb"):
        pass
    return name


def _writable(path: Any) -> str:
    """The file name, or the OSError subclass that open(path, "w") would raise for its folder."""
    name = _filename(path)
    if name == "-":  # a file of that name, as open() takes it (the library's writer takes "-" for stdout)
        name = os.path.join(".", name)
    folder = os.path.dirname(name) or "."
    if os.path.isdir(name):
        raise IsADirectoryError(errno.EISDIR, os.strerror(errno.EISDIR), name)
    if not os.path.exists(folder):
        raise FileNotFoundError(errno.ENOENT, os.strerror(errno.ENOENT), name)
    if not os.path.isdir(folder):
        raise NotADirectoryError(errno.ENOTDIR, os.strerror(errno.ENOTDIR), name)
    if not os.access(folder, os.W_OK):
        raise PermissionError(errno.EACCES, os.strerror(errno.EACCES), name)
    return name

Point = Tuple[float, float]
Bounds = Tuple[float, float, float, float]


class Circle:
    """A circle obstacle of radius R > 0 centred at (x, y)."""

    __slots__ = ("x", "y", "R")

    def __init__(self, x: float, y: float, R: float) -> None:
        self.x, self.y, self.R = _real(x, "x"), _real(y, "y"), _real(R, "R")

    def __iter__(self):
        return iter((self.x, self.y, self.R))

    def __repr__(self) -> str:
        return f"Circle({self.x!r}, {self.y!r}, {self.R!r})"


def _ring_wkt(ring: Sequence[Sequence[float]]) -> str:
    # repr of a float reads back as the same double: the WKT is exact. Every value is kept (z
    # too): the WKT reader checks them and warns that z is ignored, as for WKT text.
    return "(" + ", ".join(" ".join(repr(_real(v, "coordinate")) for v in p) for p in ring) + ")"


def _geo_interface_wkt(geo: dict, where: str) -> str:
    kind, coords = geo.get("type"), geo.get("coordinates")
    if kind not in ("Polygon", "MultiPolygon"):
        raise InputError(f"{where}: geometry type {kind} is not an obstacle (expected Polygon or MultiPolygon)")
    polygons = [coords] if kind == "Polygon" else list(coords)
    if not polygons or any(len(p) == 0 for p in polygons):
        raise InputError(f"{where}: empty {kind} (an obstacle needs a ring of at least 3 corners)")
    values = max(len(point) for polygon in polygons for ring in polygon for point in ring)
    tag = {3: " Z", 4: " ZM"}.get(values, "")
    if kind == "Polygon":
        return f"POLYGON{tag}(" + ", ".join(_ring_wkt(r) for r in coords) + ")"
    return f"MULTIPOLYGON{tag}(" + ", ".join("(" + ", ".join(_ring_wkt(r) for r in p) + ")" for p in coords) + ")"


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
        return tuple(_real(v, f"{where}[{k}]") for k, v in enumerate(item))
    raise TypeError(f"{where}: expected WKT text, a Shapely Polygon / MultiPolygon, a Circle or an (x, y, R) tuple, "
                    f"found {type(item).__name__}")


def _obstacle_items(obstacles: Any) -> list:
    """The list of obstacles for the C++ side; one obstacle given alone is a TypeError."""
    if isinstance(obstacles, (str, bytes, Circle)) or hasattr(obstacles, "__geo_interface__") or hasattr(obstacles, "wkt"):
        raise TypeError(f"obstacles: expected a list of obstacles, found one {type(obstacles).__name__}: "
                        "give World([obstacle], ...)")
    try:
        items = list(obstacles)
    except TypeError:
        raise TypeError(f"obstacles: expected a list of obstacles, found {type(obstacles).__name__}") from None
    return [_obstacle_item(o, f"obstacles[{i}]") for i, o in enumerate(items)]


def _motion(motion: Any, where: str) -> List[Tuple[float, float, float]]:
    """A motion's keys [t, dx, dy] as float triples (the C++ side checks the numbers: motion_fault)."""
    if isinstance(motion, (str, bytes)) or not hasattr(motion, "__iter__"):
        raise TypeError(f"{where}: expected a list of [t, dx, dy], found {type(motion).__name__} {motion!r}")
    keys = []
    for k, key in enumerate(motion):
        if isinstance(key, (str, bytes)) or not hasattr(key, "__len__"):
            raise TypeError(f"{where}[{k}]: expected [t, dx, dy], found {type(key).__name__} {key!r}")
        if len(key) != 3:
            raise InputError(f"{where}[{k}]: expected [t, dx, dy], found {len(key)} values")
        keys.append(tuple(_real(v, f"{where}[{k}][{j}]") for j, v in enumerate(key)))
    return keys


_MOVING_SHAPES = ("wkt", "circle", "shape")


def _moving_shape(entry: dict, where: str):
    """The one shape of a moving obstacle: "wkt" (text), "circle" ((x, y, R) or a Circle) or
    "shape" (anything World's obstacles may be)."""
    given = [k for k in _MOVING_SHAPES if k in entry]
    if len(given) != 1:
        found = "none" if not given else " and ".join(f'"{k}"' for k in given)
        raise InputError(f'{where}: expected one shape, "wkt", "circle" or "shape", found {found}')
    key = given[0]
    value, name = entry[key], f"{where}.{key}"
    if key == "wkt":
        return _text(value, name)
    if key == "circle" and not isinstance(value, Circle):
        if isinstance(value, (str, bytes)) or not hasattr(value, "__len__"):
            raise TypeError(f"{name}: expected (x, y, R), found {type(value).__name__} {value!r}")
        if len(value) != 3:
            raise InputError(f"{name}: expected (x, y, R), found {len(value)} values")
        value = tuple(value)
    return _obstacle_item(value, name)


def _moving_item(entry: Any, where: str):
    """(shape, motion, name) of one moving obstacle, for the C++ side."""
    if not isinstance(entry, dict):
        raise TypeError(f'{where}: expected a dict {{"wkt": ..., "motion": [[t, dx, dy], ...]}}, '
                        f"found {type(entry).__name__}")
    unknown = sorted(str(k) for k in entry if k not in _MOVING_SHAPES + ("motion", "name"))
    if unknown:
        raise InputError(f'{where}: unknown key {unknown[0]!r} (a moving obstacle has "wkt", "circle" or "shape", '
                         '"motion" and optionally "name")')
    shape = _moving_shape(entry, where)
    if "motion" not in entry:
        raise InputError(f'{where}: no "motion" (a list of [t, dx, dy]; an obstacle that stands still goes in obstacles)')
    name = _text(entry["name"], f"{where}.name") if "name" in entry else ""
    if "name" in entry and not name:
        raise InputError(f'{where}.name: expected a non-empty string, found ""')
    return shape, _motion(entry["motion"], f"{where}.motion"), name


def _moving_items(moving: Any) -> list:
    if isinstance(moving, (str, bytes, dict)):
        raise TypeError(f"moving: expected a list of moving obstacles, found one {type(moving).__name__}: "
                        "give moving=[obstacle]")
    try:
        items = list(moving)
    except TypeError:
        raise TypeError(f"moving: expected a list of moving obstacles, found {type(moving).__name__}") from None
    return [_moving_item(m, f"moving[{i}]") for i, m in enumerate(items)]


def _bounds(bounds: Optional[Sequence[float]]) -> Optional[Bounds]:
    if bounds is None:
        return None
    if isinstance(bounds, (str, bytes)) or not hasattr(bounds, "__len__"):
        raise TypeError(f"bounds: expected (xmin, ymin, xmax, ymax), found {type(bounds).__name__}")
    b = tuple(_real(v, f"bounds[{i}]") for i, v in enumerate(bounds))
    if len(b) != 4:
        raise InputError("bounds: expected (xmin, ymin, xmax, ymax)")
    return b  # type: ignore[return-value]


def _point(p: Sequence[float], what: str) -> Point:
    if isinstance(p, (str, bytes)) or not hasattr(p, "__len__"):
        raise TypeError(f"{what}: expected a point (x, y), found {type(p).__name__} {p!r}")
    if len(p) != 2:
        raise InputError(f"{what}: expected a point (x, y), found {len(p)} values")
    return _real(p[0], f"{what}[0]"), _real(p[1], f"{what}[1]")


def _number_array(path: Any) -> np.ndarray:
    """A path's rows as float64; a value that is not a number (a string, a bool) is a TypeError
    naming it, as _real says of a single number (numpy would read "0" as 0.0 and True as 1)."""
    try:  # a numpy array of numbers as it is; anything else value by value
        raw = path if isinstance(path, np.ndarray) and path.dtype.kind in "iuf" else np.array(path, dtype=object)
    except (TypeError, ValueError):  # ragged rows and the like
        raise TypeError(f"path: expected a (k, 2) or (k, 3) array-like, a Shapely LineString or WKT text, "
                        f"found {type(path).__name__}") from None
    if raw.dtype.kind in "iuf" or raw.size == 0:
        return raw.astype(np.float64)
    if raw.ndim == 2 and all(issubclass(t, numbers.Real) and not issubclass(t, bool) for t in set(map(type, raw.flat))):
        try:  # numbers only (the common case, at numpy's speed)
            return raw.astype(np.float64)
        except OverflowError:  # an int beyond a double: named below
            pass
    if raw.ndim != 2:
        raise TypeError(f"path: expected a (k, 2) or (k, 3) array-like of numbers, a Shapely LineString or WKT text, "
                        f"found {type(path).__name__} of shape {raw.shape}")
    rows = [[_real(v.item() if isinstance(v, np.generic) else v, f"path[{i}][{j}]") for j, v in enumerate(row)]
            for i, row in enumerate(raw)]
    return np.asarray(rows, dtype=np.float64).reshape(raw.shape)


def _path(path: Any) -> Tuple[Any, List[str]]:
    """WKT text (the C++ reader takes it: exact, curves too, the CLI's messages), or a (k, 2)
    float64 array from an array-like or a Shapely LineString, or a timed (k, 3) array of
    (x, y, t); and what was ignored (z)."""
    if isinstance(path, str):
        return path, []
    if hasattr(path, "__geo_interface__") and not isinstance(path, np.ndarray):
        geo = path.__geo_interface__
        if geo.get("type") != "LineString":
            raise InputError(f"path: expected a LineString, found {geo.get('type')}")
        if len(geo["coordinates"]) == 0:
            return np.zeros((0, 2)), []
        a = _number_array(geo["coordinates"])
        if a.ndim != 2 or a.shape[1] not in (2, 3):
            raise InputError(f"path: expected a LineString of (x, y) or (x, y, z) points, found shape {a.shape}")
        if a.shape[1] == 2:
            return a, []
        if not np.isfinite(a[:, 2:]).all():
            raise InputError("path: z coordinates must be finite numbers")
        return np.ascontiguousarray(a[:, :2]), ["path: z coordinates ignored (LineString Z): psoplan plans in 2-D"]
    a = _number_array(path)
    if a.ndim != 2 or a.shape[1] not in (2, 3):
        raise InputError(f"path: expected an array of shape (k, 2), or (k, 3) of (x, y, t) for a timed path, "
                         f"found shape {a.shape}")
    return a, []


class Plan:
    """The answer to World.plan: what happened and, when ok, the exactly valid path."""

    # the attributes with their documentation (help(psoplan.Plan) lists them)
    __slots__ = {
        "status": '"ok" | "no_path" (proven: start and goal in different free regions) | "not_found" (the planner '
                  'ended without a path; none is proven not to exist) | "timeout"',
        "no_path_proof": 'with status "no_path": the proof, a dict: "obstacles" (the indices of the obstacles whose '
                         'grown shapes close the start\'s region), "bounds" (True when the bounds close it too) and '
                         '"curve" (a closed polygon, numpy array (k, 2), every point of it closer than r to an obstacle '
                         'or outside the bounds, round one endpoint and not the other); else None',
        "path": "the path, start ... goal, numpy array of shape (k, 2), float64 (empty when there is none; "
                "at a time limit what the planner had, which may stop short of the goal); "
                "bit for bit the path `psoplan plan` writes. On a world with moving obstacles a timed path, "
                "shape (k, 3): rows (x, y, t), t from 0",
        "arrival_time": "on a world with moving obstacles: the path's last t, in seconds (None on a static world "
                        "or without a path)",
        "static_lower_bound": "on a world with moving obstacles: the shortest static path's length over the robot "
                              "speed, which no arrival time beats (the straight line's where that shortest path is "
                              "not proven; None on a static world)",
        "length": "the path's length (None without a path)",
        "clearance": "the least distance from the path to an obstacle's surface (None without a path or obstacles)",
        "valid": "True when the path is exactly valid for the true disk",
        "time_ms": "milliseconds of planning (without building the C-space)",
        "reason": "why, when the status is not ok (else None)",
        "optimal_length": "with compare_optimal (or the visibility planner): the optimum's length",
        "gap": "with compare_optimal: length / optimal_length - 1",
        "optimal_proven": "with optimal_length: False when that optimum is not proven the shortest "
                          "(optimal_unproven_reason says why), else True (None without optimal_length)",
        "optimal_unproven_reason": "why optimal_length is not proven the shortest (else None): a passage exactly "
                                   "2r wide is near, or the path is the corners' fallback polyline",
        "curve": "with curves=True: the true disk's route as WKT COMPOUNDCURVE (tangent segments and "
                 "CIRCULARSTRING arcs), as `psoplan plan --curves --wkt` writes it; None when the path is not "
                 "that route (curve_note says why) or without curves=True",
        "curve_note": "with curves=True and no curve: why there is none (else None)",
        "convergence": "the planner's convergence series, numpy array (NaN: nothing feasible yet)",
        "report": "the JSON report of `psoplan plan --json`, as a dict",
    }

    def __init__(self, raw: dict) -> None:
        self.report = json.loads(raw["report"])
        self.status = raw["status"]
        self.path = raw["path"] if self.status not in ("no_path", "not_found") else np.zeros((0, raw["path"].shape[1]))
        proof = self.report.get("no_path_proof")
        self.no_path_proof = None if proof is None else {
            "obstacles": list(proof["obstacles"]), "bounds": bool(proof["bounds"]),
            "curve": np.array(proof["curve"], dtype=np.float64).reshape(-1, 2)}
        self.arrival_time = raw["arrival_time"]
        self.static_lower_bound = raw["static_lower_bound"]
        self.convergence = raw["convergence"]
        self.curve = raw["curve"]
        self.curve_note = raw["curve_note"]
        r = self.report
        self.length = r.get("length")
        self.clearance = r.get("clearance")
        self.valid = bool(r.get("valid"))
        self.time_ms = r["time_ms"]
        self.reason = r.get("reason")
        self.optimal_length = r.get("optimal_length")
        self.gap = r.get("gap")
        self.optimal_proven = None if self.optimal_length is None else r.get("optimal_proven", True)
        self.optimal_unproven_reason = r.get("optimal_unproven_reason")

    @property
    def ok(self) -> bool:
        """status == "ok"."""
        return self.status == "ok"

    def linestring(self):
        """The path as a Shapely LineString (needs Shapely); InputError when the plan has no path.
        A timed path's (x, y) only: its times are no coordinate."""
        if len(self.path) < 2:
            raise InputError(f"linestring: the plan has no path (status {self.status}: {self.reason})")
        from shapely.geometry import LineString

        return LineString(self.path[:, :2])

    def __repr__(self) -> str:
        r = self.report
        why = f", reason={self.reason!r}" if self.reason else ""
        timed = "" if self.arrival_time is None else f", arrival_time={self.arrival_time!r}"
        return (f"Plan(status={self.status!r}, length={self.length!r}, clearance={self.clearance!r}{timed}, "
                f"points={len(self.path)}, planner={r.get('planner')!r}, seed={r.get('seed')!r}{why})")


class Check:
    """The exact verdict of World.validate."""

    __slots__ = {
        "valid": "True when the path is exactly valid: it runs from start to goal, keeps the disk inside the bounds "
                 "and at distance >= r from every obstacle",
        "length": "the path's length",
        "clearance": "the least distance from the path to any obstacle's surface (None without obstacles)",
        "violation": 'None, or the first violation, e.g. "segment 1 comes closer than r to obstacle 0 ..."',
        "shortfall": "r^2 - d^2 (or for bounds the excess), exactly, as a fractions.Fraction, for an obstacle or "
                     "bounds violation (else None)",
        "kind": 'the violation\'s kind (None when valid): "start_mismatch", "goal_mismatch", "out_of_bounds", '
                '"obstacle", "bad_arc"; for a timed path also "bad_timing" (t does not start at 0 or decreases), '
                '"too_fast" (a segment faster than the robot speed) and "moving_obstacle"',
        "time_interval": "too_fast: the segment's (t_from, t_to); moving_obstacle: (t_from, t_to) holding the times "
                         "of the first piece in which the disk comes closer than r, rounded outward (else None)",
        "piece_interval": "moving_obstacle: the exact time interval of the piece the exact test judged, a pair of "
                          "fractions.Fraction (else None)",
        "arrival_time": "a timed path's last t (None for an untimed path)",
        "report": "the JSON report of `psoplan validate --json`, as a dict (the violation's fields under "
                  '"violation")',
    }

    def __init__(self, raw: dict) -> None:
        self.valid = raw["valid"]
        self.length = raw["length"]
        self.clearance = raw["clearance"]
        self.violation = raw["violation"]
        self.shortfall = fractions.Fraction(raw["shortfall"]) if raw["shortfall"] is not None else None
        self.arrival_time = raw["arrival_time"]
        self.report = json.loads(raw["report"])
        v = self.report.get("violation", {})
        self.kind = v.get("kind")
        self.time_interval = tuple(v["time_interval"]) if "time_interval" in v else None
        piece = v.get("piece_exact")  # "[p/q, p/q]"
        self.piece_interval = tuple(fractions.Fraction(t) for t in piece.strip("[]").split(",")) if piece else None

    def __bool__(self) -> bool:
        return self.valid

    def __repr__(self) -> str:
        return (f"Check(valid={self.valid!r}, length={self.length!r}, clearance={self.clearance!r}, "
                f"violation={self.violation!r})")


def _planner_seed(call: str, seed: Any, planner_parameters: dict) -> int:
    """The seed as an integer 0 ... 2**64 - 1, after refusing time_limit= among the planner's
    parameters (the time limit is time_limit_ms)."""
    if "time_limit" in planner_parameters:
        raise TypeError(f"{call}() got an unexpected keyword argument 'time_limit': the time limit is "
                        "time_limit_ms, in milliseconds (time_limit_ms=50 for 50 ms)")
    seed = _integer(seed, "seed")
    if not 0 <= seed < 2 ** 64:
        raise InputError(f"seed: expected an integer from 0 to 18446744073709551615, got {seed!r}")
    return seed


def _time_limit_ms(value: Any) -> Optional[float]:
    if value is None:
        return None
    return _real(value, "time_limit_ms")  # its range, (0, 1e12] ms, is solve's: one message


class World:
    """Obstacles, robot radius and bounds, with the configuration space built once on first use.

    obstacles: a list (any iterable) of WKT strings (POLYGON / MULTIPOLYGON), objects with a
        __geo_interface__ (Shapely Polygon / MultiPolygon) or a .wkt attribute, and circles as
        Circle(x, y, R) or (x, y, R) tuples. Polygons are checked as files are (closed, simple,
        holes inside); a fault raises InputError naming obstacles[i]. z values are ignored with
        an InputWarning.
    robot_radius: r >= 0; the robot is a disk of this radius.
    bounds: None or (xmin, ymin, xmax, ymax); the whole disk must stay inside.
    disk_sides: the K-gon (3 ... 4096) that contains the disk: the certified filter in front of the
        true disk's exact test (cspace "disk"), or the robot itself (cspace "kgon").
    cspace: "disk" (decide with the true disk, exact; the default) or "kgon" (the K-gon alone).
    moving: obstacles on known courses, each a dict {"wkt": "POLYGON(...)", "motion": M},
        {"circle": (x, y, R), "motion": M} or {"shape": obstacle, "motion": M} (obstacle: anything
        obstacles takes), with M = [[t0, dx0, dy0], [t1, dx1, dy1], ...]: the shape as written,
        translated by (dx, dy) at time t (seconds, strictly increasing), linear in between,
        holding its first offset before t0 and its last after the last time; optionally a
        "name" for messages (default "moving[i]"). As the scenario format's moving obstacles.
        A fault raises InputError naming the entry (moving[2].motion[1]: ...).
    robot_speed: the robot's top speed v > 0; required with moving obstacles (with them, r > 0
        too), where plans and validated paths are timed: (k, 3) arrays of (x, y, t).
    after_arrival: among moving obstacles, "stay" (the default: the robot stays at its goal, and
        plans and validate hold it there until every mover's last key) or "leave" (it leaves the
        floor at its arrival), as the scenario format's "after_arrival".
    """

    __slots__ = ("_world",)

    def __init__(self, obstacles: Iterable[Any] = (), robot_radius: float = 0.0, bounds: Optional[Sequence[float]] = None,
                 disk_sides: int = 32, cspace: str = "disk", moving: Iterable[Any] = (),
                 robot_speed: Optional[float] = None, after_arrival: str = "stay") -> None:
        items = _obstacle_items(obstacles)
        self._world, ignored = _psoplan.make_world(items, _real(robot_radius, "robot_radius"), _bounds(bounds),
                                                   _integer(disk_sides, "disk_sides"), _text(cspace, "cspace"),
                                                   _moving_items(moving),
                                                   None if robot_speed is None else _real(robot_speed, "robot_speed"),
                                                   _text(after_arrival, "after_arrival"))
        _warn(ignored)

    @classmethod
    def from_file(cls, path: str, robot_radius: Optional[float] = None, bounds: Optional[Sequence[float]] = None,
                  disk_sides: int = 32, cspace: str = "disk") -> "World":
        """The obstacles of a WKT polygon file or a GeoJSON file, for a robot of radius robot_radius.

        Such a file holds no radius, so robot_radius is required (as `psoplan plan FILE` requires
        --radius; without it, TypeError); a scenario file (start, goal, radius) is read by
        psoplan.load_scenario."""
        if robot_radius is None:
            raise TypeError(f"World.from_file({path!r}): robot_radius is required: an obstacle file holds no robot "
                            "radius (give robot_radius=R; a scenario file, with its radius, is read by "
                            "psoplan.load_scenario)")
        world = cls.__new__(cls)
        world._world, ignored = _psoplan.load_world(_readable(path), _real(robot_radius, "robot_radius"),
                                                    _bounds(bounds), _integer(disk_sides, "disk_sides"),
                                                    _text(cspace, "cspace"))
        _warn(ignored)
        return world

    @property
    def robot_radius(self) -> float:
        """The robot's radius r."""
        return self._world.robot_radius

    @property
    def bounds(self) -> Optional[Bounds]:
        """(xmin, ymin, xmax, ymax) the whole disk stays inside, or None."""
        return self._world.bounds

    @property
    def disk_sides(self) -> int:
        """The sides of the K-gon that contains the disk."""
        return self._world.disk_sides

    @property
    def cspace(self) -> str:
        """The C-space model: "disk" (the true disk) or "kgon"."""
        return self._world.cspace

    @property
    def source(self) -> str:
        """Where the obstacles came from: the file, or "python"."""
        return self._world.source

    @property
    def robot_speed(self) -> Optional[float]:
        """The robot's top speed v, or None when not given."""
        return self._world.robot_speed

    @property
    def after_arrival(self) -> str:
        """What the robot does at its goal among moving obstacles: "stay" or "leave"."""
        return self._world.after_arrival

    @property
    def moving_count(self) -> int:
        """The number of moving obstacles (len(world) counts the static ones)."""
        return self._world.moving_count

    def __len__(self) -> int:
        return self._world.obstacle_count

    def plan(self, start: Sequence[float], goal: Sequence[float], planner: str = "pso", seed: int = 1,
             time_limit_ms: Optional[float] = None, compare_optimal: bool = False, curves: bool = False,
             **planner_parameters: Any) -> Plan:
        """Plan a path from start to goal.

        planner: "pso" (default), "visibility" (the exact optimum in the C-space), "paper" (the
            paper's planner) or "sipp" (the earliest arrival among moving obstacles);
            psoplan.planners() lists each one's parameters and whether it takes moving obstacles.
            On a world with moving obstacles only those that do plan (pso and sipp; the others
            raise InputError); plan.path is then timed, (k, 3) rows (x, y, t) from t = 0, with
            plan.arrival_time and plan.static_lower_bound.
        seed: every random choice flows from it (an integer 0 ... 2**64 - 1); same seed, same
            path, bit for bit the one `psoplan plan --seed` writes.
        time_limit_ms: milliseconds of planning at most (a number in (0, 1e12], as the CLI's
            --time-limit); reached, the status is "timeout" with what the planner had.
        compare_optimal: also run the visibility planner: plan.optimal_length and plan.gap.
        curves: also keep the true disk's route with its arcs, plan.curve (WKT COMPOUNDCURVE, as
            `psoplan plan --curves --wkt` writes it), when the path is that route; else
            plan.curve is None and plan.curve_note says why. plan.path is the same either way.
        planner_parameters: the planner's parameters by name (particles=40, clearance_weight=2.0,
            ...); a name the planner does not take raises TypeError, a value out of range
            InputError.
        A start or goal outside the bounds or closer than r to an obstacle raises InputError.
        """
        seed = _planner_seed("plan", seed, planner_parameters)
        return Plan(_psoplan.plan(self._world, _point(start, "start"), _point(goal, "goal"), _text(planner, "planner"),
                                  seed, _time_limit_ms(time_limit_ms), _flag(compare_optimal, "compare_optimal"),
                                  _flag(curves, "curves"),
                                  planner_parameters))

    def validate(self, path: Any, start: Optional[Sequence[float]] = None,
                 goal: Optional[Sequence[float]] = None) -> Check:
        """Judge a path exactly against the true disk.

        path: a (k, 2) array-like, a Shapely LineString, or WKT text: a LINESTRING, or a
            CIRCULARSTRING / COMPOUNDCURVE whose arcs are judged exactly (plan.curve, or what
            `psoplan plan --curves --wkt` writes), as `psoplan validate` reads a path file.
            Or a timed path, a (k, 3) array-like of (x, y, t) or WKT LINESTRING M (x y t, ...)
            (what `psoplan plan --wkt` writes on a moving scenario): t from 0, never decreasing, each
            segment no faster than robot_speed (unchecked when the world has none), and the disk
            at distance >= r from every moving obstacle from t = 0 to the last point, all
            decided exactly. On a world with moving obstacles a path must be timed (an untimed
            one raises InputError).
        start, goal: when given, the path must begin and end exactly there.
        """
        points, ignored = _path(path)
        raw = _psoplan.validate(self._world, points, None if start is None else _point(start, "start"),
                                None if goal is None else _point(goal, "goal"))
        _warn(ignored + raw["warnings"])
        return Check(raw)

    def svg(self, path: Any = None, show_grid: bool = False, title: Optional[str] = None,
            time: Optional[float] = None) -> str:
        """The figure (SVG 1.1) of the obstacles, the C-space and, if given, the path (any form
        validate takes; a curve is drawn with its arcs, a timed path's points without times).

        time: the scene at time t >= 0 instead (`psoplan render --time T`): each moving obstacle
            where it is then, and the robot disk where the timed path (if given) has it; the
            title gets " at t = ..." (show_grid is not drawn there)."""
        return self._svg(path, show_grid, title, time, None, None, None)

    def animation_svg(self, path: Any = None, title: Optional[str] = None) -> str:
        """An animated SVG (SMIL, looping) of the moving obstacles and the robot disk along a
        timed path ((k, 3) array of (x, y, t), or WKT LINESTRING M), as `psoplan render
        --animation-svg` draws it. InputError when nothing moves (no moving obstacle, no path)."""
        return self._motion_svg("animation", path, None, 5, title, None, None, None)

    def instants_svg(self, path: Any = None, instants: int = 5, title: Optional[str] = None) -> str:
        """Each moving obstacle's outline and the robot disk at `instants` (1 ... 20) times evenly
        spaced up to the arrival (`psoplan render --instants-svg --instants N`)."""
        return self._motion_svg("instants", path, None, instants, title, None, None, None)

    def write_svg(self, filename: str, path: Any = None, show_grid: bool = False, title: Optional[str] = None,
                  time: Optional[float] = None) -> None:
        """Write the figure of World.svg to a file."""
        _write_text(filename, self.svg(path=path, show_grid=show_grid, title=title, time=time))

    # name: the title when none is given (a scenario's name; else the world's source)
    def _svg(self, path, show_grid, title, time, name, start, goal) -> str:
        title = None if title is None else _text(title, "title")
        if time is not None:
            if _flag(show_grid, "show_grid"):
                raise InputError("show_grid: the grid lines are drawn on the static figure, not at a time (leave out time)")
            return self._motion_svg("time", path, _real(time, "time"), 5, title, name, start, goal)
        points, ignored = (None, []) if path is None else _path(path)
        if isinstance(points, np.ndarray) and points.shape[1] == 3:
            points = np.ascontiguousarray(points[:, :2])
        text, read_ignored = _psoplan.svg(self._world, points, _flag(show_grid, "show_grid"),
                                          name if title is None else title, start, goal)
        _warn(ignored + read_ignored)
        return text

    def _motion_svg(self, kind, path, time, instants, title, name, start, goal) -> str:
        points, ignored = (None, []) if path is None else _path(path)
        text, drawn_ignored = _psoplan.motion_svg(self._world, kind, points, time, _integer(instants, "instants"),
                                                  None if title is None else _text(title, "title"), name, start, goal)
        _warn(ignored + drawn_ignored)
        return text

    def prepare(self) -> None:
        """Build the C-space now (otherwise the first plan does; it is built once either way)."""
        self._world.prepare()

    def write_prepared(self, filename: str) -> None:
        """Write the world's C-space as a prepared world (as `psoplan prepare` does)."""
        self._world.write_prepared(_writable(filename))

    def load_prepared(self, filename: str) -> None:
        """Take the C-space from a prepared world instead of building it (before the first plan).

        Raises InputError when the file was made from another world (obstacles, radius, bounds,
        disk sides or cspace), is damaged, or this world's C-space was built already."""
        self._world.load_prepared(_readable(filename))

    def cspace_wkt(self) -> str:
        """The C-space this world decides with, as `psoplan plan --cspace-wkt` writes it: with
        cspace "disk" the obstacles grown by the true disk as WKT MULTISURFACE of CURVEPOLYGONs
        (arcs exact, straight pieces outward within ~1e-10), with "kgon" kgon_cspace_wkt().
        An obstacle grown otherwise (a polygon whose edges' lengths span more than 2^41, grown
        by a 64-gon: see docs/exactness.md) gives an InputWarning naming it."""
        text, drawn_otherwise = self._world.cspace_wkt()
        _warn(drawn_otherwise)
        return text

    def kgon_cspace_wkt(self) -> str:
        """The C-space of the K-gon that contains the disk (disk_sides) as a WKT MULTIPOLYGON (CGAL
        Minkowski sums, joined; as `psoplan plan --kgon-cspace-wkt` writes it)."""
        return self._world.kgon_cspace_wkt()

    def __repr__(self) -> str:
        n, m = len(self), self.moving_count
        moving = f", {m} moving" if m else ""
        speed = "" if self.robot_speed is None else f", robot_speed={self.robot_speed!r}"
        return (f"World({n} obstacle{'' if n == 1 else 's'}{moving} from {self.source!r}, "
                f"robot_radius={self.robot_radius!r}{speed}, bounds={self.bounds!r}, disk_sides={self.disk_sides!r}, "
                f"cspace={self.cspace!r})")


class Scenario:
    """A scenario file: its world, start, goal and name."""

    __slots__ = {
        "world": "the World of the scenario's obstacles, radius and bounds",
        "start": "(x, y)",
        "goal": "(x, y)",
        "name": "the scenario's name (its \"name\", else the file's stem)",
        "warnings": "what was read but ignored (unknown fields, z coordinates)",
    }

    def __init__(self, raw: dict) -> None:
        self.world = World.__new__(World)
        self.world._world = raw["world"]
        self.start = raw["start"]
        self.goal = raw["goal"]
        self.name = raw["name"]
        self.warnings = list(raw["warnings"])

    def plan(self, **options: Any) -> Plan:
        """World.plan from the scenario's start to its goal (options as World.plan takes them)."""
        return self.world.plan(self.start, self.goal, **options)

    def svg(self, path: Any = None, show_grid: bool = False, title: Optional[str] = None,
            time: Optional[float] = None) -> str:
        """World.svg with the scenario's start and goal, titled by its name (`psoplan render`)."""
        return self.world._svg(path, show_grid, title, time, self.name, self.start, self.goal)

    def animation_svg(self, path: Any = None, title: Optional[str] = None) -> str:
        """World.animation_svg with the scenario's start and goal, titled by its name."""
        return self.world._motion_svg("animation", path, None, 5, title, self.name, self.start, self.goal)

    def instants_svg(self, path: Any = None, instants: int = 5, title: Optional[str] = None) -> str:
        """World.instants_svg with the scenario's start and goal, titled by its name."""
        return self.world._motion_svg("instants", path, None, instants, title, self.name, self.start, self.goal)

    def write_svg(self, filename: str, path: Any = None, show_grid: bool = False, title: Optional[str] = None,
                  time: Optional[float] = None) -> None:
        """Write the figure of Scenario.svg to a file."""
        _write_text(filename, self.svg(path=path, show_grid=show_grid, title=title, time=time))

    def __repr__(self) -> str:
        return f"Scenario({self.name!r}, start={self.start!r}, goal={self.goal!r}, world={self.world!r})"


def load_scenario(path: str, disk_sides: int = 32, cspace: str = "disk",
                  robot_speed: Optional[float] = None) -> Scenario:
    """Read a scenario JSON file (start, goal, robot_radius, robot_speed, bounds, obstacles;
    obstacles with a "motion" are the world's moving obstacles, see World).

    robot_speed: the robot's top speed v > 0, in place of the file's robot_speed (a scenario
        with moving obstacles needs one), as `psoplan plan --speed`."""
    speed = None if robot_speed is None else _real(robot_speed, "robot_speed")
    scenario = Scenario(_psoplan.load_scenario(_readable(path), _integer(disk_sides, "disk_sides"),
                                               _text(cspace, "cspace"), speed))
    _warn(scenario.warnings)
    return scenario


def planners() -> List[dict]:
    """Every planner with its parameters (name, type, default, range and help) and its
    capabilities (the registry's): runs_swarm (swarm figures), has_convergence (Plan.convergence),
    convergence_is_path_cost (else convergence_note says what the series sums), returns_optimum
    (its path is the certified optimum, what compare_optimal runs), honours_time_limit,
    takes_moving_obstacles (plans on a world with moving obstacles: pso and sipp)."""
    return _psoplan.planners()


class BatchSummary:
    """What psoplan.batch (or psoplan.merge) left in its folder: results.jsonl counted by status,
    as `psoplan batch` prints it (summary.table is that Markdown table)."""

    __slots__ = {
        "results_file": "the folder's results.jsonl: one JSON line per item, in input order, as `psoplan batch` writes",
        "items": "the lines of results.jsonl (with resume: those kept too)",
        "ok": "items with an exactly valid path",
        "no_path": "items proven to have no path (start and goal in different free regions)",
        "not_found": "items for which the planner ended without a path, none proven not to exist",
        "bad_input": "items psoplan could not plan (a bad CSV row, a start in an obstacle, an unreadable file)",
        "timeout": "items that reached time_limit_ms",
        "internal_error": "items whose planned path failed exact validation (a bug: please report it)",
        "median_gap": "with compare_optimal: the median of length / optimal_length - 1 (else None)",
        "max_gap": "with compare_optimal: the largest gap (else None)",
        "median_plan_ms": "the median planning time in ms (None without items)",
        "seconds": "psoplan.batch: wall-clock seconds of the call (psoplan.merge: None)",
        "peak_rss_mb": "psoplan.batch: the process's peak resident memory in MB (psoplan.merge: None)",
        "skipped": "with resume: earlier results kept",
        "replanned": "with resume: earlier results planned again (input changed, bad input, or no longer an input)",
        "missing": "psoplan.merge with allow_incomplete: items a folder's batch.json lists without a result (else 0)",
        "missing_shards": "psoplan.merge with allow_incomplete: shards K/N recorded but not given (else 0)",
        "status": 'the gravest status present: "internal_error", "bad_input", "timeout", "not_found", "no_path" or '
                  '"ok" (the CLI\'s exit code follows it)',
        "table": "the Markdown table `psoplan batch` prints",
    }

    def __init__(self, raw: dict) -> None:
        for name in self.__slots__:
            setattr(self, name, raw[name])

    def results(self) -> List[dict]:
        """The lines of results.jsonl, each a dict (the report of `psoplan plan --json` with the item's
        id, index, CSV columns and input hash)."""
        with open(self.results_file, encoding="utf-8") as f:
            return [json.loads(line) for line in f]

    def __repr__(self) -> str:
        counts = ", ".join(f"{name}={getattr(self, name)!r}" for name in
                           ("items", "ok", "no_path", "not_found", "bad_input", "timeout", "internal_error"))
        resumed = f", skipped={self.skipped!r}, replanned={self.replanned!r}" if self.skipped or self.replanned else ""
        return f"BatchSummary({counts}{resumed}, status={self.status!r}, results_file={self.results_file!r})"


def _paths(value: Any, name: str) -> List[str]:
    """One file name, or an iterable of them, as a list."""
    if isinstance(value, (str, os.PathLike)):
        return [os.fspath(value)]
    try:
        items = list(value)
    except TypeError:
        raise TypeError(f"{name}: expected a file name or a list of them, found {type(value).__name__}") from None
    for i, item in enumerate(items):
        if not isinstance(item, (str, os.PathLike)):
            raise TypeError(f"{name}[{i}]: expected a file name (str or os.PathLike), found {type(item).__name__}")
    return [os.fspath(item) for item in items]


def _existing(path: str) -> str:
    """A folder as it is, a file after open() has said why it cannot be read."""
    return path if os.path.isdir(path) else _readable(path)


def _shard(shard: Any) -> Optional[str]:
    """None, "K/N" or (K, N) as the "K/N" the C++ side parses (and checks: 0 <= K < N)."""
    if shard is None or isinstance(shard, str):
        return shard
    if isinstance(shard, (tuple, list)) and len(shard) == 2:
        return f"{_integer(shard[0], 'shard[0]')}/{_integer(shard[1], 'shard[1]')}"
    raise TypeError(f"shard: expected (K, N) or \"K/N\", found {type(shard).__name__} {shard!r}")


def batch(inputs: Any, out_dir: Any, planner: str = "pso", seed: int = 1, time_limit_ms: Optional[float] = None,
          compare_optimal: bool = False, start: Optional[Sequence[float]] = None,
          goal: Optional[Sequence[float]] = None, robot_radius: Optional[float] = None, disk_sides: int = 32,
          cspace: str = "disk", svg: bool = False, jobs: Optional[int] = None, shard: Any = None,
          resume: bool = False, worlds: Iterable[Any] = (), obstacles: Any = None,
          robot_speed: Optional[float] = None, movers: Any = None, **planner_parameters: Any) -> BatchSummary:
    """Plan many scenarios and queries on worker threads into out_dir, as `psoplan batch` does:
    the same results.jsonl, batch.json, <name>.wkt and (svg=True) <name>.svg.

    inputs: a file name or a list of them: scenario files, polygon or GeoJSON files (with start,
        goal and robot_radius), folders of *.json scenarios, queries *.csv.
    planner, seed, time_limit_ms, compare_optimal, planner_parameters: as World.plan takes them,
        for every item.
    start, goal, robot_radius: for every item, in place of its own (or of a CSV's columns).
    robot_speed: the robot's top speed for every item, in place of its scenario's robot_speed
        (moving scenarios need one; `psoplan batch --speed`).
    disk_sides, cspace: as World takes them.
    jobs: worker threads, 1 ... 1024 (None: the machine's cores).
    shard: (K, N) or "K/N": only the items whose index is K modulo N (psoplan.merge joins them).
    resume: keep the results already in out_dir planned with these settings and inputs.
    worlds: prepared worlds (World.write_prepared) for the items' worlds.
    obstacles: the obstacle file of every queries-CSV row, standing in for an obstacles column.
        A CSV row's map (column or obstacles) may be a scenario JSON: its obstacles, static and
        moving, its robot_speed and bounds; the row gives start, goal and radius.
    movers: a movers file (JSON {"obstacles": [{..., "motion": ...}], "robot_speed": v}) whose
        moving obstacles join the world of every queries-CSV row (`psoplan batch --movers`); every
        input must then be a CSV.

    A bad item is a bad_input line of results.jsonl; bad options or inputs (a CSV without its
    columns, resume over other settings) raise InputError before anything is written. Input read
    but partly ignored warns with InputWarning. The planning releases the GIL."""
    seed = _planner_seed("batch", seed, planner_parameters)
    jobs = 0 if jobs is None else _integer(jobs, "jobs")
    if not 1 <= jobs <= 1024 and jobs != 0:
        raise InputError(f"jobs: expected 1 ... 1024 worker threads (None: the cores), got {jobs!r}")
    raw = _psoplan.batch([_existing(p) for p in _paths(inputs, "inputs")], _filename(out_dir),
                         _text(planner, "planner"), seed, _time_limit_ms(time_limit_ms),
                         _flag(compare_optimal, "compare_optimal"), None if start is None else _point(start, "start"),
                         None if goal is None else _point(goal, "goal"),
                         None if robot_radius is None else _real(robot_radius, "robot_radius"),
                         None if robot_speed is None else _real(robot_speed, "robot_speed"),
                         _integer(disk_sides, "disk_sides"), _text(cspace, "cspace"), _flag(svg, "svg"), jobs,
                         _shard(shard), _flag(resume, "resume"), [_readable(w) for w in _paths(worlds, "worlds")],
                         "" if obstacles is None else _readable(obstacles),
                         "" if movers is None else _readable(movers), planner_parameters)
    _warn(raw["warnings"])
    return BatchSummary(raw)


def merge(dirs: Iterable[Any], out_dir: Any, allow_incomplete: bool = False) -> BatchSummary:
    """Join the folders of a batch's shards into out_dir, as `psoplan merge` does: results.jsonl
    in index order, batch.json with every input hash. InputError when a folder has no results or
    batch.json, the folders were planned with other settings, or a folder lacks items its
    batch.json lists (a shard stopped before its end) or shards are missing (nothing is written
    then). allow_incomplete: merge them anyway; batch.json lists what is missing under
    "incomplete", summary.missing counts it, and an InputWarning says so."""
    raw = _psoplan.merge(_paths(dirs, "dirs"), _filename(out_dir), _flag(allow_incomplete, "allow_incomplete"))
    _warn(raw["warnings"])
    return BatchSummary(raw)
