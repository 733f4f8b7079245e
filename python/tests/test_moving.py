"""Moving obstacles from Python (issue 24): worlds with movers, timed plans as (k, 3) arrays,
the exact timed judge's verdicts, and every bad motion refused with a message naming its entry."""
import json
import math
import os
import subprocess
from fractions import Fraction

import numpy as np
import pytest

import psoplan

# a circle of radius 1 crossing the straight route (0, 0) -> (10, 0) upwards at speed 1: the
# robot at top speed would meet it around t = 5.5
CROSSING = {"circle": (5, -6, 1), "motion": [[0, 0, 0], [12, 0, 12]]}
BOX = "POLYGON((2 2, 3 2, 3 3, 2 3, 2 2))"
NAN, INF = float("nan"), float("inf")


def crossing_world(**options):
    args = dict(robot_radius=0.5, moving=[CROSSING], robot_speed=1)
    args.update(options)
    return psoplan.World([BOX], **args)


# ---- building moving worlds ----

def test_a_moving_world_has_its_movers_and_speed():
    world = crossing_world()
    assert (len(world), world.moving_count, world.robot_speed, world.robot_radius) == (1, 1, 1.0, 0.5)
    assert "1 moving" in repr(world) and "robot_speed=1.0" in repr(world)
    static = psoplan.World([BOX], robot_radius=0.5)
    assert (static.moving_count, static.robot_speed) == (0, None)
    assert "moving" not in repr(static) and "robot_speed" not in repr(static)


def test_a_speed_of_0_is_refused_not_taken_for_none():
    # None is "no speed"; 0 is a speed out of range, on a static world as on a moving one
    assert psoplan.World([BOX], robot_radius=0.5, robot_speed=None).robot_speed is None
    assert psoplan.World([BOX], robot_radius=0.5, robot_speed=2).robot_speed == 2.0
    for moving in ([], [CROSSING]):
        with pytest.raises(psoplan.InputError, match=r"^World: robot speed must be a finite number in \[1e-100, 1e150\], "
                                                     r"not 0 \(see docs/formats\.md, Speeds and times\)$"):
            psoplan.World([BOX], robot_radius=0.5, moving=moving, robot_speed=0)


def test_every_shape_form_moves():
    shapely = pytest.importorskip("shapely.geometry")
    motion = [[0, 0, 0], [12, 0, 12]]
    forms = [{"wkt": "POLYGON((4 -7, 6 -7, 6 -5, 4 -5, 4 -7))", "motion": motion},
             {"circle": [5, -6, 1], "motion": np.array(motion, dtype=float)},
             {"circle": psoplan.Circle(5, -6, 1), "motion": motion},
             {"shape": shapely.Point(5, -6).buffer(1), "motion": motion},
             {"shape": (5, -6, 1), "motion": motion, "name": "cart"}]
    for form in forms:
        world = psoplan.World([], robot_radius=0.5, moving=[form], robot_speed=1)
        assert world.moving_count == 1
        # the straight route at top speed meets the mover, whatever its form
        check = world.validate([[0, 0, 0], [10, 0, 10]])
        assert check.kind == "moving_obstacle", (form, check)
        assert f"({form.get('name', 'moving[0]')})" in check.violation


# ---- planning among movers ----

@pytest.mark.parametrize("planner", ["sipp", "pso"])
def test_plans_are_timed_valid_and_no_earlier_than_the_static_bound(planner):
    world = crossing_world()
    plan = world.plan((0, 0), (10, 0), planner=planner)
    assert plan.ok and plan.valid
    assert plan.path.dtype == np.float64 and plan.path.ndim == 2 and plan.path.shape[1] == 3
    assert tuple(plan.path[0]) == (0, 0, 0) and tuple(plan.path[-1][:2]) == (10, 0)
    assert (np.diff(plan.path[:, 2]) >= 0).all()
    assert plan.arrival_time == plan.path[-1, 2]
    assert plan.static_lower_bound == pytest.approx(10)
    assert plan.arrival_time >= plan.static_lower_bound
    assert plan.arrival_time > 10  # the straight line at top speed collides: it waits or turns
    assert f"arrival_time={plan.arrival_time!r}" in repr(plan)
    check = world.validate(plan.path)
    assert check.valid and check.kind is None and check.arrival_time == plan.arrival_time
    assert plan.linestring().coords[-1] == (10, 0)  # (x, y) only
    again = world.plan((0, 0), (10, 0), planner=planner)
    assert np.array_equal(again.path, plan.path)  # same seed, same timed path


@pytest.mark.parametrize("planner", ["sipp", "pso"])
def test_a_time_limit_holds_along_a_long_motion_and_gives_no_unproven_path(planner):
    # a box with 20,000 keys swinging across the route: one edge's unsafe times read them all
    keys = [[0.01 * k, 0, 3 * math.sin(0.05 * k)] for k in range(20000)]
    world = psoplan.World([], robot_radius=0.25, robot_speed=1, bounds=(-1, -6, 21, 6),
                          moving=[{"wkt": "POLYGON((9.5 -0.5, 10.5 -0.5, 10.5 0.5, 9.5 0.5, 9.5 -0.5))",
                                   "motion": keys}])
    plan = world.plan((0, 0), (20, 0), planner=planner, time_limit_ms=5)
    assert plan.status == "timeout" and "time limit" in plan.reason
    assert not plan.valid and len(plan.path) == 0


def test_curves_among_movers_say_why_there_is_none():
    plan = crossing_world().plan((0, 0), (10, 0), planner="sipp", curves=True)
    assert plan.ok and plan.curve is None
    assert plan.curve_note == "a timed path among moving obstacles has no curve"


def test_pso_arrives_no_later_than_its_sipp_guide():
    # sipp is the earliest arrival over the static corner graph's routes with waits; pso starts
    # from its timing and leaves the graph when that is faster
    world = crossing_world()
    assert world.plan((0, 0), (10, 0)).arrival_time <= world.plan((0, 0), (10, 0), planner="sipp").arrival_time


@pytest.mark.parametrize("planner", ["visibility", "paper"])
def test_static_planners_are_refused_on_a_moving_world(planner):
    with pytest.raises(psoplan.InputError, match=rf"^planner '{planner}' does not plan among moving obstacles: "
                                                 r"use pso or sipp$"):
        crossing_world().plan((0, 0), (10, 0), planner=planner)


def test_a_start_covered_by_a_mover_at_t_0_is_bad_input():
    with pytest.raises(psoplan.InputError, match=r"^start: at t = 0 closer than the robot radius to moving obstacle 0"):
        crossing_world().plan((5, -6), (10, 0), planner="sipp")


def test_static_worlds_plan_as_before():
    plan = psoplan.World([BOX], robot_radius=0.5, robot_speed=2).plan((0, 0), (5, 5), planner="visibility")
    assert plan.path.shape[1] == 2 and plan.arrival_time is None and plan.static_lower_bound is None
    none = psoplan.World(["POLYGON((-1 -1, 1 -1, 1 1, -1 1, -1 -1))"], robot_radius=0.5)
    nothing = none.plan((3, 0), (9, 0), planner="visibility", seed=1)
    assert nothing.path.shape == (2, 2) and nothing.arrival_time is None


# ---- the timed judge ----

def test_a_path_straight_through_the_mover_names_it_and_the_time_interval():
    check = crossing_world().validate([[0, 0, 0], [10, 0, 10]])
    assert not check and check.kind == "moving_obstacle"
    # the disk centre (t, 0) and the mover's (5, t - 6) are closer than 1.5 while
    # (t - 5)^2 + (t - 6)^2 < 2.25: t in 5.5 -+ sqrt(14) / 4
    low, high = 5.5 - math.sqrt(14) / 4, 5.5 + math.sqrt(14) / 4
    t_from, t_to = check.time_interval
    assert t_from <= low < t_from + 1e-9 and t_to - 1e-9 < high <= t_to
    assert check.piece_interval == (Fraction(0), Fraction(10))
    assert check.shortfall == Fraction(7, 4)  # 1.5^2 - (closest distance sqrt(0.5))^2
    assert check.violation.startswith("segment 0 comes closer than r to moving obstacle 0 (moving[0]) between t = 4.56")
    v = check.report["violation"]
    assert (v["kind"], v["segment"], v["obstacle"], v["obstacle_name"]) == ("moving_obstacle", 0, 0, "moving[0]")
    assert check.report["valid"] is False


def test_waiting_for_the_mover_is_valid():
    # wait at the start until the mover has passed (it clears the route's band by t = 7.5 + ...)
    check = crossing_world().validate([[0, 0, 0], [0, 0, 4], [10, 0, 14]])
    assert check.valid and check.kind is None and check.time_interval is None and check.arrival_time == 14
    assert check.length == 10


def test_too_fast_says_which_segment_and_when():
    check = crossing_world().validate([[0, 0, 0], [0, 0, 4], [10, 0, 13]])
    assert check.kind == "too_fast" and check.time_interval == (4, 13) and check.piece_interval is None
    assert check.violation == ("segment 1 (t = 4 to 13) covers 10 in 9 s: faster than the robot speed 1 (it needs 10 s; "
                               "|dp|^2 - v^2 dt^2 = 19 > 0)")
    assert check.report["violation"]["segment"] == 1


def test_one_ulp_too_fast_is_invalid_and_exactly_at_speed_is_valid():
    world = psoplan.World([], robot_radius=0.5, moving=[{"circle": (50, 50, 1), "motion": [[0, 0, 0]]}],
                          robot_speed=1)
    assert world.validate([[0, 0, 0], [3, 4, 5]]).valid
    assert world.validate([[0, 0, 0], [3, 4, np.nextafter(5, 0)]]).kind == "too_fast"


def test_bad_timing():
    world = crossing_world()
    late = world.validate([[0, 0, 1], [0, 0, 4], [10, 0, 14]])
    assert late.kind == "bad_timing" and late.violation == "the path begins at t = 1: a timed path begins at t = 0"
    back = world.validate([[0, 0, 0], [0, 0, 4], [0, 0, 3], [10, 0, 14]])
    assert back.kind == "bad_timing" and back.violation.startswith("point 2: t = 3 comes before")


def test_an_untimed_path_on_a_moving_world_says_how_to_time_it():
    world = crossing_world()
    for untimed in ([[0, 0], [10, 0]], np.array([[0.0, 0.0], [10.0, 0.0]]), "LINESTRING(0 0, 10 0)"):
        with pytest.raises(psoplan.InputError, match=r"^path: the world has moving obstacles: a path there needs its "
                                                     r"times, a \(k, 3\) array of \(x, y, t\) with t from 0"):
            world.validate(untimed)


def test_a_timed_path_on_a_static_world():
    no_speed = psoplan.World([BOX], robot_radius=0.5)
    fast = [[0, 0, 0], [10, 0, 0.001]]
    assert no_speed.validate(fast).valid  # no robot speed: the speed is not checked
    assert no_speed.validate([[0, 0, 0], [10, 0, 5], [10, 0, 4]]).kind == "bad_timing"  # the times are
    assert no_speed.validate([[2.5, 1.5, 0], [2.5, 3.5, 1]]).kind == "obstacle"
    with_speed = psoplan.World([BOX], robot_radius=0.5, robot_speed=2)
    assert with_speed.validate(fast).kind == "too_fast"
    assert with_speed.validate([[0, 0, 0], [10, 0, 5]]).valid


def test_timed_start_and_goal_and_bad_numbers():
    world = crossing_world()
    assert world.validate([[0, 0, 0], [0, 0, 4], [10, 0, 14]], start=(0, 0), goal=(10, 0)).valid
    assert world.validate([[0, 0, 0], [0, 0, 4], [10, 0, 14]], goal=(9, 0)).kind == "goal_mismatch"
    for bad in (NAN, INF, 1e301):  # (times within 1e300: docs/formats.md, Speeds and times)
        with pytest.raises(psoplan.InputError, match=r"^path: point 1: time is not a finite number"):
            world.validate([[0, 0, 0], [10, 0, bad]])
        with pytest.raises(psoplan.InputError, match=r"^path: point 1: "):
            world.validate([[0, 0, 0], [bad, 0, 20]])
    with pytest.raises(psoplan.InputError, match=r"^path: a path needs at least 2 points, found 1"):
        world.validate([[0, 0, 0]])
    with pytest.raises(psoplan.InputError, match=r"^path: expected an array of shape \(k, 2\), or \(k, 3\)"):
        world.validate([[0, 0, 0, 0], [1, 1, 1, 1]])


def test_the_figure_takes_a_timed_path():
    world = crossing_world()
    assert world.svg(world.plan((0, 0), (10, 0), planner="sipp").path).startswith("<?xml")


# ---- bad moving worlds ----

@pytest.mark.parametrize("options,message", [
    ({"robot_speed": None}, r"^World: a world with moving obstacles needs the robot's speed \(robot_speed > 0\)"),
    ({"robot_radius": 0}, r"^World: a world with moving obstacles needs a robot radius > 0"),
    ({"robot_speed": 0}, r"^World: robot speed must be a finite number in \[1e-100, 1e150\], not 0 "),
    ({"robot_speed": -1}, r"^World: robot speed must be a finite number in \[1e-100, 1e150\], not -1 "),
    ({"robot_speed": NAN}, r"^World: robot speed must be a finite number in \[1e-100, 1e150\], not nan "),
    ({"robot_speed": INF}, r"^World: robot speed must be a finite number in \[1e-100, 1e150\], not inf "),
    ({"robot_speed": 1e151}, r"^World: robot speed must be a finite number in \[1e-100, 1e150\], not 1e\+151 "),
    ({"robot_speed": 1e-308}, r"^World: robot speed must be a finite number in \[1e-100, 1e150\], not 1e-308 "),
    ({"robot_speed": 10 ** 400}, r"^robot_speed: an integer of 401 digits is larger in magnitude than 1e150"),
])
def test_bad_world_options_are_input_errors(options, message):
    with pytest.raises(psoplan.InputError, match=message):
        crossing_world(**options)


SQUARE_AT_1 = "POLYGON((0 0, 1 0, 1 1, 0 1, 0 0))"


@pytest.mark.parametrize("motion,message", [
    ([[0, 0, 0], [0, 1, 1]], r"^moving\[1\]\.motion\[1\]: time 0 is not after 0"),
    ([[2, 0, 0], [3, 1, 1], [1, 0, 0]], r"^moving\[1\]\.motion\[2\]: time 1 is not after 3"),
    ([], r"^moving\[1\]\.motion: needs at least one \[t, dx, dy\]"),
    ([[0, 0, 0], [1, NAN, 0]], r"^moving\[1\]\.motion\[1\]: not a finite number of magnitude at most 1e150"),
    ([[INF, 0, 0]], r"^moving\[1\]\.motion\[0\]: not a finite number"),
    ([[0, 0, -1e200]], r"^moving\[1\]\.motion\[0\]: not a finite number"),
    ([[0, 0, 10 ** 400]], r"^moving\[1\]\.motion\[0\]\[2\]: an integer of 401 digits"),
    ([[0, 0]], r"^moving\[1\]\.motion\[0\]: expected \[t, dx, dy\], found 2 values"),
])
def test_bad_motions_name_the_entry(motion, message):
    with pytest.raises(psoplan.InputError, match=message):
        crossing_world(moving=[CROSSING, {"wkt": SQUARE_AT_1, "motion": motion}])


@pytest.mark.parametrize("entry,error,message", [
    ({"motion": [[0, 0, 0]]}, psoplan.InputError, r'^moving\[0\]: expected one shape, "wkt", "circle" or "shape", '
                                                  r"found none"),
    ({"wkt": SQUARE_AT_1, "circle": (1, 1, 1), "motion": [[0, 0, 0]]}, psoplan.InputError,
     r'found "wkt" and "circle"'),
    ({"circle": (1, 1, 1)}, psoplan.InputError, r'^moving\[0\]: no "motion"'),
    ({"circle": (1, 1, 1), "motion": [[0, 0, 0]], "speed": 1}, psoplan.InputError, r"^moving\[0\]: unknown key 'speed'"),
    ({"circle": (1, 1), "motion": [[0, 0, 0]]}, psoplan.InputError, r"^moving\[0\]\.circle: expected \(x, y, R\), "
                                                                     r"found 2 values"),
    ({"circle": (1, 1, -1), "motion": [[0, 0, 0]]}, psoplan.InputError, r"^moving\[0\]: circle: needs .* R > 0"),
    ({"circle": (1, 1, NAN), "motion": [[0, 0, 0]]}, psoplan.InputError, r"^moving\[0\]: circle: needs a finite"),
    ({"wkt": "POLYGON((0 0, 1 0, 1 1))", "motion": [[0, 0, 0]]}, psoplan.InputError, r"^moving\[0\]: "),
    ({"wkt": 5, "motion": [[0, 0, 0]]}, TypeError, r"^moving\[0\]\.wkt: expected a string"),
    ({"circle": (1, 1, 1), "motion": "0 0 0"}, TypeError, r"^moving\[0\]\.motion: expected a list of \[t, dx, dy\]"),
    ({"circle": (1, 1, 1), "motion": [[0, 0, "1"]]}, TypeError, r"^moving\[0\]\.motion\[0\]\[2\]: expected a number"),
    ({"circle": (1, 1, 1), "motion": [0]}, TypeError, r"^moving\[0\]\.motion\[0\]: expected \[t, dx, dy\]"),
    ({"circle": (1, 1, 1), "motion": [[0, 0, 0]], "name": 3}, TypeError, r"^moving\[0\]\.name: expected a string"),
    ((SQUARE_AT_1, [[0, 0, 0]]), TypeError, r"^moving\[0\]: expected a dict"),
])
def test_bad_moving_entries(entry, error, message):
    with pytest.raises(error, match=message):
        crossing_world(moving=[entry])


def test_moving_must_be_a_list():
    with pytest.raises(TypeError, match=r"^moving: expected a list of moving obstacles, found one dict"):
        crossing_world(moving=CROSSING)
    with pytest.raises(TypeError, match=r"^moving: expected a list of moving obstacles, found int"):
        crossing_world(moving=5)


def test_a_mover_that_stands_still_is_still_a_mover():
    # one key: the obstacle stands at its offset for ever (the library's rule), here on the route
    world = crossing_world(moving=[{"circle": (5, 0, 1), "motion": [[0, 0, 3]]}])
    assert world.validate([[0, 0, 0], [10, 0, 10]]).valid  # moved 3 up, out of the way
    assert not psoplan.World([], robot_radius=0.5, robot_speed=1,
                             moving=[{"circle": (5, 0, 1), "motion": [[0, 0, 0]]}]).validate([[0, 0, 0], [10, 0, 10]])


def test_planners_list_sipp_and_what_takes_moving_obstacles():
    takes = {p["name"]: p["capabilities"]["takes_moving_obstacles"] for p in psoplan.planners()}
    assert takes == {"pso": True, "visibility": False, "paper": False, "sipp": True}


# ---- moving scenarios from files ----

CLI = os.environ.get("PSOPLAN_CLI", "psoplan")
DATA = os.environ.get("PSOPLAN_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
MOVING = os.path.join(DATA, "moving_crossing.json")


def test_a_moving_scenario_loads_and_plans_timed():
    scenario = psoplan.load_scenario(MOVING)
    world = scenario.world
    assert (len(world), world.moving_count, world.robot_speed) == (1, 2, 1.0)
    for planner in ("sipp", "pso"):
        plan = scenario.plan(planner=planner)
        assert plan.ok and plan.path.shape[1] == 3 and plan.path[0, 2] == 0
        assert plan.arrival_time >= plan.static_lower_bound
        # the report is the CLI's: [x, y, t] waypoints, the arrival time and the static bound
        assert plan.report["waypoints"] == plan.path.tolist()
        assert (plan.report["arrival_time"], plan.report["static_lower_bound"]) == (plan.arrival_time,
                                                                                   plan.static_lower_bound)
        check = world.validate(plan.path)
        assert check.valid and check.report["timed"] is True and check.report["arrival_time"] == plan.arrival_time


@pytest.mark.parametrize("planner", ["sipp", "pso"])
def test_moving_plans_equal_the_cli_bit_for_bit(tmp_path, planner):
    plan = psoplan.load_scenario(MOVING).plan(planner=planner, seed=3)
    out = tmp_path / f"moving_{planner}.wkt"
    r = subprocess.run([CLI, "plan", MOVING, "--planner", planner, "--seed", "3", "--wkt", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    text = out.read_text()
    assert text.startswith("LINESTRING M (")
    inner = text[text.index("(") + 1:text.rindex(")")]
    assert [[float(v) for v in p.split()] for p in inner.split(",")] == plan.path.tolist()
    # and the text itself is a timed path validate reads, with the same verdict
    assert psoplan.load_scenario(MOVING).world.validate(text).valid


def test_linestring_m_text_is_a_timed_path():
    world = crossing_world()
    assert world.validate("LINESTRING M (0 0 0, 0 0 4, 10 0 14)").valid
    assert world.validate("LINESTRING M (0 0 0, 10 0 10)").kind == "moving_obstacle"
    assert psoplan.World([]).validate("LINESTRING M (0 0 0, 10 0 1)").valid  # no speed: unchecked
    with pytest.raises(psoplan.InputError, match=r"^path: time 'nan' is not a finite number"):
        world.validate("LINESTRING M (0 0 0, 10 0 nan)")
    with pytest.raises(psoplan.InputError, match=r"or WKT LINESTRING M \(x y t, \.\.\.\)$"):
        world.validate("LINESTRING (0 0, 10 0)")


def _without_speed(tmp_path):
    with open(MOVING, encoding="utf-8") as f:
        scenario = json.load(f)
    del scenario["robot_speed"]
    path = tmp_path / "moving_without_speed.json"
    path.write_text(json.dumps(scenario))
    return str(path)


def test_a_moving_scenario_without_speed_says_how_to_give_one(tmp_path):
    path = _without_speed(tmp_path)
    with pytest.raises(psoplan.InputError, match=r"robot_speed: missing \(obstacles\[1\] moves: give the robot's top "
                                                 r"speed in the scenario or with psoplan.load_scenario\(path, "
                                                 r"robot_speed=V\)\)$"):
        psoplan.load_scenario(path)
    assert psoplan.load_scenario(path, robot_speed=2).world.robot_speed == 2
    assert psoplan.load_scenario(MOVING, robot_speed=3).world.robot_speed == 3  # in place of the file's
    for bad in (0, -1, NAN, INF, 1e151, 1e-308, 5e-324):
        with pytest.raises(psoplan.InputError, match=r"robot_speed: must be a finite number in \[1e-100, 1e150\]"):
            psoplan.load_scenario(path, robot_speed=bad)
    with pytest.raises(TypeError, match=r"^robot_speed: expected a number"):
        psoplan.load_scenario(path, robot_speed="2")


def test_batch_plans_moving_scenarios(tmp_path):
    summary = psoplan.batch([MOVING, _without_speed(tmp_path)], str(tmp_path / "out"), planner="sipp", jobs=1)
    assert (summary.ok, summary.bad_input) == (1, 1)
    good, bad = summary.results()
    assert good["arrival_time"] >= good["static_lower_bound"] and len(good["waypoints"][0]) == 3
    assert (tmp_path / "out" / good["wkt"]).read_text().startswith("LINESTRING M (")
    assert bad["message"].endswith("robot_speed: missing (obstacles[1] moves: give the robot's top speed in the "
                                   "scenario or with robot_speed V)")
    again = psoplan.batch(_without_speed(tmp_path), str(tmp_path / "fast"), planner="sipp", robot_speed=2)
    assert again.ok == 1 and again.results()[0]["robot_speed"] == 2


# ---- figures of moving scenes (issue 32, item 19): the CLI's, bit for bit ----

def _render(tmp_path, flags, path_wkt):
    path_file = tmp_path / "route.wkt"
    path_file.write_text(path_wkt)
    out = tmp_path / "figure.svg"
    r = subprocess.run([CLI, "render", MOVING, "--path", f"{path_file}:path", *flags, str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return out.read_text()


def _plan_wkt(plan):
    return "LINESTRING M (" + ", ".join(" ".join(repr(float(v)) for v in p) for p in plan.path) + ")\n"


def test_moving_figures_are_the_clis_and_titled_by_the_scenario(tmp_path):
    scenario = psoplan.load_scenario(MOVING)
    plan = scenario.plan(planner="sipp")
    wkt = _plan_wkt(plan)
    animation = scenario.animation_svg(plan.path)
    assert "<animateTransform" in animation and "moving_crossing" in animation
    assert animation == _render(tmp_path, ["--animation-svg"], wkt)
    assert scenario.instants_svg(plan.path, instants=3) == _render(tmp_path, ["--instants", "3", "--instants-svg"], wkt)
    at = scenario.svg(plan.path, time=2.5)
    assert "moving_crossing at t = 2.5 s" in at
    assert at == _render(tmp_path, ["--time", "2.5", "--svg"], wkt)
    # a title given replaces the name, as --title does; WKT LINESTRING M is a timed path too
    assert "my scene" in scenario.animation_svg(wkt, title="my scene")
    # the world alone: the obstacles move without the robot
    assert "<animateTransform" in scenario.world.animation_svg()


def test_moving_figures_refuse_what_they_cannot_draw():
    world = crossing_world()
    with pytest.raises(psoplan.InputError, match=r"^path: the robot's path needs its times"):
        world.animation_svg([[0, 0], [10, 0]])
    with pytest.raises(psoplan.InputError, match=r"^animation_svg: nothing moves"):
        psoplan.World([BOX], robot_radius=0.5).animation_svg()
    with pytest.raises(psoplan.InputError, match=r"^instants: 0 is not a count from 1 to 20"):
        world.instants_svg(instants=0)
    with pytest.raises(TypeError, match=r"^instants: expected an integer"):
        world.instants_svg(instants=2.5)
    with pytest.raises(psoplan.InputError, match=r"^time: "):
        world.svg(time=-1)
    with pytest.raises(TypeError, match=r"^time: expected a number"):
        world.svg(time="1")
    with pytest.raises(psoplan.InputError, match=r"^show_grid: "):
        world.svg([[0, 0, 0], [10, 0, 14]], show_grid=True, time=1)


# ---- numbers where numbers go, names where names go ----

@pytest.mark.parametrize("path", [
    [["0", "0", "0"], ["10", "0", "12"]],
    [[0, 0, 0], [10, "0", 12]],
    [[0, 0], [True, 0]],
    np.array([["0", "0"], ["10", "0"]]),
    type("GeoLine", (), {"__geo_interface__": {"type": "LineString", "coordinates": [["0", "0"], ["10", "0"]]}})(),
])
def test_strings_where_path_numbers_go_are_type_errors(path):
    world = crossing_world()
    for call in (world.validate, world.svg, world.animation_svg, lambda p: world.svg(p, time=1)):
        with pytest.raises(TypeError, match=r"^path\[\d\]\[\d\]: expected a number, found (str|bool)"):
            call(path)


def test_a_movers_name_is_used_in_verdicts_and_must_be_a_nonempty_string():
    world = psoplan.World([], robot_radius=0.5, moving=[dict(CROSSING, name="cart")], robot_speed=1)
    check = world.validate([[0, 0, 0], [10, 0, 10]])
    assert not check.valid and "moving obstacle 0 (cart)" in check.violation
    with pytest.raises(psoplan.InputError, match=r'^moving\[0\]\.name: expected a non-empty string, found ""'):
        psoplan.World([], robot_radius=0.5, moving=[dict(CROSSING, name="")], robot_speed=1)


def test_batch_takes_movers_for_every_csv_row(tmp_path):
    (tmp_path / "walls.wkt").write_text("POLYGON((4 7, 5 7, 5 8, 4 8, 4 7))\n")
    (tmp_path / "movers.json").write_text(json.dumps(
        {"robot_speed": 1, "obstacles": [{"circle": [5, 5, 0.5], "motion": [[0, 0, -5], [10, 0, 5]], "name": "cart"}]}))
    (tmp_path / "q.csv").write_text("start_x,start_y,goal_x,goal_y,radius\n0,5,10,5,0.25\n")
    summary = psoplan.batch(str(tmp_path / "q.csv"), str(tmp_path / "out"), planner="sipp", jobs=1,
                            obstacles=str(tmp_path / "walls.wkt"), movers=str(tmp_path / "movers.json"))
    assert summary.ok == 1 and summary.results()[0]["arrival_time"] > 10  # it waits for the cart
    with pytest.raises(psoplan.InputError, match=r"^movers .*: adds moving obstacles to queries CSV rows"):
        psoplan.batch([str(tmp_path / "q.csv"), MOVING], str(tmp_path / "o2"), obstacles=str(tmp_path / "walls.wkt"),
                      movers=str(tmp_path / "movers.json"))
    # a speed given for every row is checked there too (it would otherwise yield to the file's);
    # 0 as well (0.3 took it for "none" and used the movers file's speed)
    for speed in (-1, 0):
        bad = psoplan.batch(str(tmp_path / "q.csv"), str(tmp_path / f"o3_{speed}"), planner="sipp", robot_speed=speed,
                            obstacles=str(tmp_path / "walls.wkt"), movers=str(tmp_path / "movers.json"))
        assert bad.bad_input == 1 and bad.results()[0]["message"].endswith(
            f"q.csv:1: robot_speed {speed}: must be a finite number > 0 (at most 1e150)")


def test_a_scenarios_figures_carry_its_name_not_its_file_name(tmp_path):
    with open(MOVING, encoding="utf-8") as f:
        scene = json.load(f)
    scene["name"] = "Crossing at noon"
    path = tmp_path / "file_stem.json"
    path.write_text(json.dumps(scene))
    scenario = psoplan.load_scenario(str(path))
    for figure in (scenario.svg(), scenario.svg(time=1), scenario.animation_svg(), scenario.instants_svg()):
        assert "Crossing at noon" in figure and "file_stem" not in figure


# ---- after arrival (issue 34) ----

# a circle that crosses the goal (10, 0) between t = 18 and t = 22, after the straight line arrives
LATE = {"circle": (10, 10, 0.5), "motion": [[10, 0, 0], [30, 0, -20]], "name": "cart"}


def test_a_robot_stays_at_its_goal_unless_the_world_says_leave():
    stays = psoplan.World([], robot_radius=0.5, moving=[LATE], robot_speed=1)
    leaves = psoplan.World([], robot_radius=0.5, moving=[LATE], robot_speed=1, after_arrival="leave")
    assert (stays.after_arrival, leaves.after_arrival) == ("stay", "leave")
    straight = [[0, 0, 0], [10, 0, 10]]
    held = stays.validate(straight)
    assert not held.valid
    assert held.violation.startswith("staying at the goal after arriving, the robot comes closer than r to moving "
                                     "obstacle 0 (cart) between t = 1")
    assert held.report["violation"]["at_goal"] is True
    assert leaves.validate(straight).valid
    plan = stays.plan((0, 0), (10, 0), planner="sipp")
    assert plan.ok and stays.validate(plan.path).valid and plan.report["after_arrival"] == "stay"
    assert leaves.plan((0, 0), (10, 0), planner="sipp").report["arrival_time"] == pytest.approx(10)
    with pytest.raises(psoplan.InputError, match=r'^World: after_arrival must be "stay" or "leave", not "park"$'):
        psoplan.World([], robot_radius=0.5, moving=[LATE], robot_speed=1, after_arrival="park")
