"""Every number Python passes is checked by the library: NaN, inf or beyond 1e150 is an
InputError, never a signal that kills the interpreter, never an answer (issue 22, items 1-3)."""
import math
import random

import pytest

import psoplan

SQUARE = "POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))"
NAN, INF = float("nan"), float("inf")
BAD = [NAN, INF, -INF, 1e200, 1e151, -1e151, 1e300]


@pytest.mark.parametrize("planner", ["pso", "visibility", "paper"])
@pytest.mark.parametrize("bounds", [None, (-1, -1, 6, 6)])
@pytest.mark.parametrize("bad", BAD)
def test_plan_refuses_a_bad_start_or_goal(planner, bounds, bad):
    world = psoplan.World([SQUARE], robot_radius=0.2, bounds=bounds)
    with pytest.raises(psoplan.InputError, match=r"^start: .* is not a point of finite coordinates"):
        world.plan((bad, 0), (5, 5), planner=planner)
    with pytest.raises(psoplan.InputError, match=r"^goal: "):
        world.plan((0, 0), (5, bad), planner=planner)


def test_one_limit_1e150_in_the_library():
    world = psoplan.World([SQUARE], robot_radius=0.2)
    assert world.plan((1e150, 0), (5, 5), planner="visibility").status == "ok"
    for x in (1e200, 1e151):  # once no_path and ok: both are beyond the limit
        with pytest.raises(psoplan.InputError):
            world.plan((x, 0), (5, 5))


def test_validate_refuses_bad_numbers_instead_of_judging_them():
    world = psoplan.World([SQUARE], robot_radius=0.2)
    with pytest.raises(psoplan.InputError, match=r"^start: \(nan, 0\)"):
        world.validate([(0, 0), (5, 5)], start=(NAN, 0))
    with pytest.raises(psoplan.InputError):
        world.validate([(0, 0), (5, 5)], goal=(5, INF))
    with pytest.raises(psoplan.InputError):
        world.validate([(0, 0), (NAN, 1), (5, 5)])
    assert not world.validate([(0, 0), (5, 5)]).valid  # fine numbers: a verdict


@pytest.mark.parametrize("value", BAD + [-1.0])
def test_world_refuses_a_bad_radius_or_bounds(value):
    with pytest.raises(psoplan.InputError):
        psoplan.World([SQUARE], robot_radius=value)
    with pytest.raises(psoplan.InputError):
        psoplan.World([SQUARE], robot_radius=0.1, bounds=(-1, -1, value, 6))
    with pytest.raises(psoplan.InputError):
        psoplan.World([(0, 0, value)], robot_radius=0.1)


def test_random_numbers_never_kill_the_interpreter():
    rng = random.Random(22)
    special = BAD + [-0.0, 0.0, 5e-324, -5e-324, 2.2e-308, 1e150, -1e150, 1.0]

    def number():
        u = rng.random()
        if u < 0.4:
            return rng.choice(special)
        if u < 0.8:
            return rng.uniform(-6, 6)
        return rng.choice((1, -1)) * 10 ** rng.uniform(-320, 300)

    def fine(v):
        return math.isfinite(v) and abs(v) <= 1e150

    world = psoplan.World([SQUARE, (4, 4, 0.5)], robot_radius=0.2)
    for _ in range(150):
        start, goal = (number(), number()), (number(), number())
        planner = rng.choice(["pso", "visibility", "paper"])
        options = {"particles": 6, "iterations": 4} if planner != "visibility" else {}
        try:
            plan = world.plan(start, goal, planner=planner, **options)
        except psoplan.InputError:
            continue
        assert all(map(fine, start + goal)), (start, goal)
        assert plan.status in ("ok", "no_path", "not_found", "timeout")
        if plan.ok:
            assert world.validate(plan.path, start=start, goal=goal).valid
    for _ in range(150):
        path = [(number(), number()) for _ in range(rng.randint(2, 4))]
        try:
            check = world.validate(path)
        except psoplan.InputError:
            assert not all(fine(c) for p in path for c in p), path
            continue
        assert all(fine(c) for p in path for c in p), path
        assert check.valid in (True, False)


def test_planner_keywords_one_exception_per_kind():
    world = psoplan.World([SQUARE], robot_radius=0.2)
    for name, value in (("particles", 10 ** 30), ("waypoints", 10 ** 20), ("w_max", 10 ** 400), ("particles", 0)):
        with pytest.raises(psoplan.InputError, match=rf"^{name}: .* is outside "):
            world.plan((0, 0), (5, 5), **{name: value})
    for name, value in (("tighten", 1), ("particles", 2.5), ("particles", "5"), ("c1", "1"), ("c1", True)):
        with pytest.raises(TypeError, match=rf"^{name}: expected "):
            world.plan((0, 0), (5, 5), **{name: value})
    assert world.plan((0, 0), (5, 5), c1=10 ** 30, iterations=3).status == "ok"  # a big int is a number


def test_integers_beyond_a_double_are_bad_input_not_overflow():
    huge = 10 ** 400
    with pytest.raises(psoplan.InputError, match="^robot_radius: "):
        psoplan.World([SQUARE], robot_radius=huge)
    with pytest.raises(psoplan.InputError):
        psoplan.World([SQUARE], robot_radius=0.1, disk_sides=10 ** 30)
    with pytest.raises(psoplan.InputError):
        psoplan.World([(0, 0, huge)], robot_radius=0.1)
    world = psoplan.World([SQUARE], robot_radius=0.2)
    with pytest.raises(psoplan.InputError, match=r"^start\[0\]: "):
        world.plan((huge, 0), (5, 5))
    with pytest.raises(psoplan.InputError, match="^time_limit_ms: "):
        world.plan((0, 0), (5, 5), time_limit_ms=huge)
    with pytest.raises(psoplan.InputError, match=r"^time_limit_ms: nan is not a time limit \(expected a number of ms in \(0, 1e12\]\)"):
        world.plan((0, 0), (5, 5), time_limit_ms=NAN)
    with pytest.raises(psoplan.InputError, match=r"^path\[1\]\[0\]: an integer of 401 digits is larger in magnitude"):
        world.validate([(0, 0), (huge, 0)])
    with pytest.raises(psoplan.InputError, match=r"^path: point 1: \(nan, 0\) is not a point"):
        world.validate([(0, 0), (NAN, 0), (5, 5)])


# ---- speeds and times (issue 32, item 8) ----

MOVER = {"circle": [0, 1e60, 1e58], "motion": [[0, 0, 0], [1, 1e58, 0]]}  # never in the way


@pytest.mark.parametrize("speed", [1e-308, 5e-324, 2e-307, 1e-300, 1e-101])
def test_a_speed_below_1e_100_is_an_input_error_not_a_signal(speed, tmp_path):
    # 1e-308 was accepted, and plan() then killed the interpreter with SIGFPE
    with pytest.raises(psoplan.InputError, match=r"^World: robot speed must be a finite number in \[1e-100, 1e150\], "
                                                 r"not " + repr(speed)):
        psoplan.World([], robot_radius=1e58, moving=[MOVER], robot_speed=speed)
    scene = tmp_path / "slow.json"
    scene.write_text('{"start": [0, 0], "goal": [10, 0], "robot_radius": 0.25, "robot_speed": %r, "obstacles": '
                     '[{"circle": [5, 5, 1], "motion": [[0, 0, 0], [1, 0, 1]]}]}' % speed)
    with pytest.raises(psoplan.InputError, match=r"slow.json: robot_speed: must be a finite number in \[1e-100, 1e150\]"):
        psoplan.load_scenario(str(scene))


@pytest.mark.parametrize("planner", ["sipp", "pso"])
def test_at_the_slowest_speed_python_validates_the_plan_it_returned(planner):
    # 1e60 at 1e-100 takes 1e160 s: validate refused such times (beyond 1e150) after plan made them
    world = psoplan.World([], robot_radius=1e58, moving=[MOVER], robot_speed=1e-100)
    plan = world.plan((0, 0), (1e60, 0), planner=planner)
    assert plan.ok and plan.valid and 1e160 <= plan.arrival_time <= 1e300
    assert plan.gap is None and plan.optimal_length is None  # (issue 32, item 14: only with compare_optimal)
    check = world.validate(plan.path)
    assert check.valid and check.arrival_time == plan.arrival_time
    with pytest.raises(psoplan.InputError, match=r"time is not a finite number of magnitude at most 1e300"):
        world.validate([[0, 0, 0], [1e60, 0, 1e301]])
