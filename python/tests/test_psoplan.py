"""The Python module against the CLI and against itself: same paths, same verdicts, same errors."""
import json
import os
import subprocess
import threading
from fractions import Fraction

import numpy as np
import pytest

import psoplan

CLI = os.environ.get("PSOPLAN_CLI", "psoplan")
DATA = os.environ.get("PSOPLAN_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
SQUARE = "POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))"


def cli(*args, cwd=None):
    return subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, cwd=cwd)


def read_wkt_points(path):
    text = open(path).read().strip()
    inner = text[text.index("(") + 1:text.rindex(")")]
    return [tuple(float(v) for v in p.split()) for p in inner.split(",")]


# ---- the same paths as the CLI, bit for bit ----

@pytest.mark.parametrize("env", ["env1", "env2", "env3", "env4"])
@pytest.mark.parametrize("planner,seed,extra", [("pso", 1, {}), ("pso", 9, {}), ("visibility", 1, {}),
                                                 ("paper", 2, {"particles": 40, "iterations": 20, "waypoints": 20})])
def test_paths_equal_the_cli(tmp_path, env, planner, seed, extra):
    scenario = os.path.join(DATA, env + ".json")
    plan = psoplan.load_scenario(scenario).plan(planner=planner, seed=seed, **extra)
    flags = [f"--{k.replace('_', '-')}={v}" for k, v in extra.items()]
    out = tmp_path / "p.wkt"
    seed_flags = [] if planner == "visibility" else ["--seed", seed]
    r = cli("plan", scenario, "--planner", planner, *seed_flags, *flags, "--wkt", out, "--json", tmp_path / "r.json")
    assert r.returncode == {"ok": 0, "no_path": 1, "not_found": 6}[plan.status], r.stderr  # the paper's may fail
    if plan.status != "ok":
        assert plan.reason in r.stderr
        return
    assert np.array_equal(plan.path, np.array(read_wkt_points(out)))  # every bit: %.17g reads back
    report = json.load(open(tmp_path / "r.json"))
    assert plan.length == report["length"] and plan.clearance == report["clearance"]
    assert plan.report["parameters"] == report["parameters"]


# ---- verdicts equal to `psoplan validate`, at exactly r and one ulp closer ----

def scenario_file(tmp_path):
    s = {"start": [0, 0], "goal": [3, 3], "robot_radius": 0.25, "obstacles": [SQUARE]}
    path = tmp_path / "s.json"
    path.write_text(json.dumps(s))
    return path


@pytest.mark.parametrize("x,valid", [(0.75, True), (np.nextafter(0.75, 0), True), (np.nextafter(0.75, 1), False)])
def test_verdicts_equal_the_cli_at_exactly_r(tmp_path, x, valid):
    world = psoplan.World([SQUARE], robot_radius=0.25)
    path = np.array([(0, 0), (x, 0), (0.75, 2.25), (2.25, 2.25), (3, 3)])
    check = world.validate(path, start=(0, 0), goal=(3, 3))
    wkt = tmp_path / "p.wkt"
    wkt.write_text("LINESTRING(" + ", ".join(f"{a!r} {b!r}" for a, b in path) + ")\n")
    r = cli("validate", scenario_file(tmp_path), wkt)
    assert check.valid is valid
    assert r.returncode == (0 if valid else 1), r.stderr
    if valid:
        assert check.clearance == pytest.approx(0.25, abs=1e-15) and check.violation is None
    else:
        assert check.violation in r.stderr  # the same first violation, word for word
        assert isinstance(check.shortfall, Fraction) and check.shortfall > 0
    # the three input forms agree
    assert world.validate(path.tolist(), (0, 0), (3, 3)).valid is valid
    assert world.validate(wkt.read_text(), (0, 0), (3, 3)).valid is valid


def test_validate_checks_the_endpoints():
    world = psoplan.World([SQUARE], robot_radius=0.25)
    path = [(0, 0), (0.75, 0), (0.75, 2.25), (2.25, 2.25), (3, 3)]
    assert world.validate(path).valid  # no endpoints given: the path's own
    check = world.validate(path, start=(0, 0), goal=(3, 3.001))
    assert not check.valid and "not at the goal" in check.violation


# ---- Shapely round trips ----

def test_shapely_round_trips():
    shapely = pytest.importorskip("shapely.geometry")
    poly = shapely.Polygon([(1, 1), (2, 1), (2, 2), (1, 2)], holes=[[(1.25, 1.25), (1.75, 1.25), (1.75, 1.75)]])
    multi = shapely.MultiPolygon([shapely.Polygon([(4, 0), (5, 0), (5, 1)]), shapely.Polygon([(4, 3), (5, 3), (5, 4)])])
    from_shapely = psoplan.World([poly, multi, psoplan.Circle(7, 2, 0.5)], robot_radius=0.1)
    from_wkt = psoplan.World([poly.wkt, multi.wkt, (7, 2, 0.5)], robot_radius=0.1)
    assert len(from_shapely) == 3
    a, b = from_shapely.plan((0, 0), (9, 2)), from_wkt.plan((0, 0), (9, 2))
    assert a.status == "ok" and np.array_equal(a.path, b.path)
    line = a.linestring()
    assert isinstance(line, shapely.LineString)
    assert np.array_equal(np.asarray(line.coords), a.path)
    assert from_shapely.validate(line).valid  # a LineString goes back in as it came out
    assert not line.intersects(poly)
    # exact doubles survive: a coordinate that %.6g would round
    fine = shapely.Polygon([(1, 1), (2.000000000000001, 1), (2, 2)])
    assert psoplan.World([fine]).validate([(0, 0), (3, 0)]).valid


# ---- bad input ----

def test_bad_input_raises_input_error_with_the_cli_message(tmp_path):
    with pytest.raises(psoplan.InputError, match=r"obstacles\[1\]: ring is not closed"):
        psoplan.World([SQUARE, "POLYGON((1 1, 2 1, 2 2))"])
    assert issubclass(psoplan.InputError, ValueError)
    with pytest.raises(psoplan.InputError, match="radius"):
        psoplan.World([SQUARE], robot_radius=-1)
    with pytest.raises(psoplan.InputError, match=r"obstacles\[0\]: geometry type LineString"):
        shapely = pytest.importorskip("shapely.geometry")
        psoplan.World([shapely.LineString([(0, 0), (1, 1)])])
    world = psoplan.World([SQUARE], robot_radius=0.25)
    with pytest.raises(psoplan.InputError, match=r"start: \(1.5, 1.5\) is closer than the robot radius"):
        world.plan((1.5, 1.5), (3, 3))
    with pytest.raises(TypeError, match="partcles"):
        world.plan((0, 0), (3, 3), partcles=5)
    with pytest.raises(TypeError, match="clearance_weight"):
        world.plan((0, 0), (3, 3), planner="paper", clearance_weight=1.0)
    with pytest.raises(psoplan.InputError, match=r"particles: 0 is outside \[1, 1000000\]"):
        world.plan((0, 0), (3, 3), particles=0)
    with pytest.raises(psoplan.InputError, match="unknown planner rrt"):
        world.plan((0, 0), (3, 3), planner="rrt")
    with pytest.raises(psoplan.InputError, match="seed"):
        world.plan((0, 0), (3, 3), seed=-1)
    bad = tmp_path / "bad.wkt"
    bad.write_text("POLYGON((1 1, 2 1, 2 2))\n")
    r = cli("plan", bad, "--start", "0,0", "--goal", "3,3", "--radius", "0.1")
    with pytest.raises(psoplan.InputError) as e:
        psoplan.World.from_file(str(bad), robot_radius=0.1)
    assert str(e.value) in r.stderr  # the CLI's one-line message
    with pytest.raises(psoplan.InputError, match="obstacles: missing"):
        p = tmp_path / "noobs.json"
        p.write_text('{"start": [0, 0], "goal": [1, 1], "robot_radius": 0.1}')
        psoplan.load_scenario(str(p))


def test_ignored_input_is_a_warning(tmp_path):
    with pytest.warns(psoplan.InputWarning, match="z coordinates ignored"):
        world = psoplan.World(["POLYGON Z ((1 1 5, 2 1 5, 2 2 5, 1 2 5, 1 1 5))"], robot_radius=0.1)
    assert not world.validate([(0, 1.5), (3, 1.5)]).valid  # the wall is there, in 2-D
    p = tmp_path / "z.wkt"
    p.write_text("POLYGON Z ((1 1 5, 2 1 5, 2 2 5, 1 2 5, 1 1 5))\n")
    with pytest.warns(psoplan.InputWarning, match="z.wkt: z coordinates ignored"):
        psoplan.World.from_file(str(p), robot_radius=0.1)
    s = tmp_path / "s.json"
    s.write_text('{"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1, "obstacles": [], "bound": [0, 0, 5, 5]}')
    with pytest.warns(psoplan.InputWarning, match='did you mean "bounds"'):
        psoplan.load_scenario(str(s))


def test_the_module_prints_nothing(capfd):
    world = psoplan.World([SQUARE], robot_radius=0.25)
    world.plan((0, 0), (3, 3), compare_optimal=True)
    world.validate([(0, 0), (3, 3)])
    out, err = capfd.readouterr()
    assert out == "" and err == ""


# ---- statuses and the report ----

def test_an_optimum_not_proven_says_so():
    # a point robot and two squares touching at a corner: the door there (of width 0) is one the
    # grown circles close and no contact line makes exact; the route goes round, unproven
    world = psoplan.World(["POLYGON((0 0, 1 0, 1 1, 0 1, 0 0))", "POLYGON((1 -1, 2 -1, 2 0, 1 0, 1 -1))",
                           psoplan.Circle(10, 10, 1)], robot_radius=0)
    plan = world.plan((0.2, -1), (1.5, 0.8), planner="visibility")
    assert plan.ok and plan.valid and plan.optimal_length is not None
    assert plan.optimal_proven is False and "2r wide" in plan.optimal_unproven_reason
    proven = psoplan.World([SQUARE], robot_radius=0.25).plan((0, 0), (3, 3), planner="visibility")
    assert proven.optimal_proven is True and proven.optimal_unproven_reason is None


def test_statuses_and_report():
    wall = psoplan.World(["POLYGON((2 -3, 2.5 -3, 2.5 3, 2 3, 2 -3))"], robot_radius=0.1, bounds=(-1, -2, 5, 2))
    none = wall.plan((0, 0), (4, 0))
    assert none.status == "no_path" and none.reason and len(none.path) == 0
    world = psoplan.World([SQUARE], robot_radius=0.25)
    cut = world.plan((0, 0), (3, 3), planner="paper", time_limit_ms=1)
    assert cut.status == "timeout" and "time limit" in cut.reason
    ok = world.plan((0, 0), (3, 3), compare_optimal=True)
    assert ok.ok and ok.valid and 0 <= ok.gap <= 1e-9 and ok.optimal_length == pytest.approx(ok.length)
    assert ok.report["status"] == "ok" and ok.report["start"] == [0, 0]
    assert isinstance(ok.report["parameters"]["particles"], int) and ok.report["parameters"]["tighten"] is True
    assert ok.convergence.dtype == np.float64 and len(ok.convergence) > 0
    names = [p["name"] for p in psoplan.planners()]
    assert names == ["pso", "visibility", "paper", "sipp"]
    paper = psoplan.planners()[2]
    assert {p["name"]: p["default"] for p in paper["parameters"]}["particles"] == 500


def test_planner_capabilities_say_what_each_plan_holds():
    world = psoplan.World([SQUARE], robot_radius=0.25)
    optimum = [p["name"] for p in psoplan.planners() if p["capabilities"]["returns_optimum"]]
    assert optimum == ["visibility"]
    for p in psoplan.planners():
        can = p["capabilities"]
        assert set(can) == {"runs_swarm", "has_convergence", "convergence_is_path_cost", "convergence_note",
                            "returns_optimum", "honours_time_limit", "takes_moving_obstacles"}
        small = {k: v for k, v in {"particles": 30, "iterations": 10, "waypoints": 10}.items()
                 if k in {q["name"] for q in p["parameters"]}}
        plan = world.plan((0, 0), (3, 3), planner=p["name"], compare_optimal=True, **small)
        assert plan.ok and (len(plan.convergence) > 0) == can["has_convergence"]
        # every plan asks for its trace's series: the array and the report's are one
        assert ("convergence" in plan.report) == can["has_convergence"]
        assert [None if np.isnan(c) else c for c in plan.convergence] == plan.report.get("convergence", [])
        if can["returns_optimum"]:
            assert plan.gap <= 1e-9
        assert can["takes_moving_obstacles"] == (p["name"] in ("pso", "sipp"))


def test_svg_and_cspace():
    world = psoplan.World([SQUARE], robot_radius=0.25, bounds=(-1, -1, 4, 4))
    plan = world.plan((0, 0), (3, 3))
    svg = world.svg(plan.path, show_grid=True, title="t")
    assert svg.startswith("<?xml") and "<polyline" in svg and ">t<" in svg
    assert world.cspace_wkt().startswith("MULTISURFACE(CURVEPOLYGON(")  # the true disk's
    assert world.kgon_cspace_wkt().startswith("MULTIPOLYGON(((")


def test_prepared_worlds_load_the_same_cspace_and_refuse_another_world(tmp_path):
    made = psoplan.World([SQUARE, psoplan.Circle(3, 3, 0.5)], robot_radius=0.25, bounds=(-1, -1, 5, 5))
    made.write_prepared(str(tmp_path / "w.world"))
    # the CLI's prepare writes the same bytes for the same world
    (tmp_path / "obs.wkt").write_text(SQUARE + "\n")
    assert cli("prepare", tmp_path / "obs.wkt", "--radius", 0.25, "-o", tmp_path / "cli.world").returncode == 0
    same = psoplan.World([SQUARE], robot_radius=0.25)
    same.load_prepared(str(tmp_path / "cli.world"))
    assert np.array_equal(same.plan((0, 0), (3, 3)).path, psoplan.World([SQUARE], robot_radius=0.25).plan((0, 0), (3, 3)).path)
    loaded = psoplan.World([SQUARE, psoplan.Circle(3, 3, 0.5)], robot_radius=0.25, bounds=(-1, -1, 5, 5))
    loaded.load_prepared(str(tmp_path / "w.world"))
    assert np.array_equal(loaded.plan((0, 0), (4, 4)).path, made.plan((0, 0), (4, 4)).path)
    other = psoplan.World([SQUARE, psoplan.Circle(3, 3, 0.5)], robot_radius=0.3, bounds=(-1, -1, 5, 5))
    with pytest.raises(psoplan.InputError, match="w.world: world: made for radius 0.25, this world's is 0.3"):
        other.load_prepared(str(tmp_path / "w.world"))


# ---- threads: the same answers as one thread, on one shared World ----

def test_threads_give_the_same_answers_as_one_thread():
    rng = np.random.default_rng(5)
    obstacles = [psoplan.Circle(x, y, 0.3) for x in range(1, 10, 2) for y in range(1, 10, 2)]
    world = psoplan.World(obstacles, robot_radius=0.1, bounds=(0, 0, 10, 10))
    queries = [((float(a), float(b)), (float(c), float(d)))
               for a, b, c, d in rng.choice(np.arange(0.5, 10, 2.0), size=(40, 4))]
    alone = [world.plan(s, g, seed=3).path for s, g in queries]
    together = [None] * len(queries)

    def work(k):
        for i in range(k, len(queries), 4):
            s, g = queries[i]
            together[i] = world.plan(s, g, seed=3).path

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(a, b) for a, b in zip(alone, together))
    assert all(len(a) >= 2 for a in alone)


def test_the_true_disk_fits_a_door_exactly_2r_wide():
    walls = ["POLYGON((3 0.5, 3.2 0.5, 3.2 6, 3 6, 3 0.5))", "POLYGON((3 -6, 3.2 -6, 3.2 -0.5, 3 -0.5, 3 -6))"]
    disk = psoplan.World(walls, robot_radius=0.5, bounds=(-1, -6, 7, 6))
    kgon = psoplan.World(walls, robot_radius=0.5, bounds=(-1, -6, 7, 6), cspace="kgon")
    assert (disk.cspace, kgon.cspace) == ("disk", "kgon")
    through = disk.plan((0, 0), (6, 0), planner="visibility")
    assert through.ok and through.length == 6
    # the 32-gon closes the door: not found (never no_path: a path exists)
    assert kgon.plan((0, 0), (6, 0), planner="visibility").status == "not_found"
    with pytest.raises(psoplan.InputError, match="cspace"):
        psoplan.World(walls, robot_radius=0.5, cspace="polygon")
