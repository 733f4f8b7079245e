"""What a new user met in Python (issue 22): z values dropped without a warning, time limits in
seconds, the K-gon C-space under the true disk's name, a point robot from a file, CLI flags in
messages, raw exceptions, a bare ImportError in the wrong interpreter, attributes help() did not
list."""
import errno
import os
import pydoc
import subprocess
import sys
import warnings

import numpy as np
import pytest

import psoplan

CLI = os.environ.get("PSOPLAN_CLI", "psoplan")
DATA = os.environ.get("PSOPLAN_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
SQUARE = "POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))"
DOOR = os.path.join(DATA, "door.wkt")


def cli(*args):
    return subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)


def run_python(code):
    """`python -c code` on the psoplan this test imports."""
    package_parent = os.path.dirname(os.path.dirname(os.path.abspath(psoplan.__file__)))
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([package_parent, os.environ.get("PYTHONPATH", "")]))
    return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)


def no_warnings():
    """A context in which any warning fails the test."""
    context = warnings.catch_warnings()
    context.__enter__()
    warnings.simplefilter("error")
    return context


# ---- item 5: z values dropped are an InputWarning, from Shapely as from WKT ----

def test_shapely_z_values_are_a_warning():
    shapely = pytest.importorskip("shapely.geometry")
    with pytest.warns(psoplan.InputWarning, match=r"obstacles\[0\]: z coordinates ignored"):
        world = psoplan.World([shapely.Polygon([(0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)])], robot_radius=0.1)
    assert not world.validate([(-1, 0.5), (2, 0.5)]).valid  # the square is there, in 2-D
    multi = shapely.MultiPolygon([shapely.Polygon([(4, 0, 2), (5, 0, 2), (5, 1, 2)])])
    with pytest.warns(psoplan.InputWarning, match=r"obstacles\[0\]: z coordinates ignored"):
        psoplan.World([multi])
    with pytest.warns(psoplan.InputWarning, match="path: z coordinates ignored"):
        check = world.validate(shapely.LineString([(-1, 3, 7), (2, 3, 7)]))
    assert check.valid and check.length == 3
    with pytest.warns(psoplan.InputWarning, match="path: z coordinates ignored"):
        world.validate("LINESTRING Z (-1 3 7, 2 3 7)")
    with pytest.warns(psoplan.InputWarning, match="path: z coordinates ignored"):
        world.svg(shapely.LineString([(-1, 3, 7), (2, 3, 7)]))
    context = no_warnings()  # and 2-D input warns of nothing
    try:
        psoplan.World([shapely.Polygon([(0, 0), (1, 0), (1, 1)])]).validate(shapely.LineString([(-1, 3), (2, 3)]))
    finally:
        context.__exit__(None, None, None)


# ---- item 9: time limits in milliseconds ----

def test_time_limits_are_milliseconds():
    world = psoplan.World([SQUARE], robot_radius=0.25)
    cut = world.plan((0, 0), (3, 3), planner="paper", time_limit_ms=1)
    assert cut.status == "timeout" and "time limit" in cut.reason
    with pytest.raises(TypeError, match="time_limit_ms, in milliseconds"):
        world.plan((0, 0), (3, 3), time_limit=50)
    with pytest.raises(TypeError, match="time_limit_ms, in milliseconds"):
        psoplan.load_scenario(os.path.join(DATA, "env1.json")).plan(time_limit=50)
    for bad in (0, -5, float("nan"), float("inf"), 1e13):
        with pytest.raises(psoplan.InputError, match=r"time_limit_ms: .* is not a time limit \(expected a number of ms in \(0, 1e12\]\)"):
            world.plan((0, 0), (3, 3), time_limit_ms=bad)
    with pytest.raises(TypeError, match="time_limit_ms: expected a number, found str"):
        world.plan((0, 0), (3, 3), time_limit_ms="50")
    # the CLI refuses the same values
    for bad in ("0", "-5", "nan"):
        assert cli("plan", os.path.join(DATA, "env1.json"), "--time-limit", bad).returncode == 2


# ---- item 10: the true disk's C-space, the K-gon's by its name, curves ----

def test_cspace_wkt_is_the_true_disks_as_the_cli_writes_it(tmp_path):
    world = psoplan.World.from_file(DOOR, robot_radius=0.45)
    assert world.cspace_wkt().startswith("MULTISURFACE(CURVEPOLYGON(")
    assert world.kgon_cspace_wkt().startswith("MULTIPOLYGON(((")
    r = cli("plan", DOOR, "--radius", 0.45, "--start", "0,3", "--goal", "6,-3", "--cspace-wkt", tmp_path / "disk.wkt",
            "--kgon-cspace-wkt", tmp_path / "kgon.wkt")
    assert r.returncode == 0, r.stderr
    assert world.cspace_wkt() == (tmp_path / "disk.wkt").read_text()
    assert world.kgon_cspace_wkt() == (tmp_path / "kgon.wkt").read_text()
    kgon = psoplan.World.from_file(DOOR, robot_radius=0.45, cspace="kgon")
    assert kgon.cspace_wkt() == kgon.kgon_cspace_wkt() == world.kgon_cspace_wkt()


def test_curves_as_the_cli_writes_them_and_validated_as_curves(tmp_path):
    world = psoplan.World.from_file(DOOR, robot_radius=0.45)
    plan = world.plan((0, 3), (6, -3), planner="visibility", curves=True)
    assert plan.ok and plan.curve.startswith("COMPOUNDCURVE(") and "CIRCULARSTRING(" in plan.curve
    assert plan.curve_note is None
    r = cli("plan", DOOR, "--radius", 0.45, "--start", "0,3", "--goal", "6,-3", "--planner", "visibility", "--curves",
            "--wkt", tmp_path / "curve.wkt")
    assert r.returncode == 0, r.stderr
    assert plan.curve == (tmp_path / "curve.wkt").read_text()
    # the path itself does not change with curves
    assert np.array_equal(plan.path, world.plan((0, 3), (6, -3), planner="visibility").path)
    check = world.validate(plan.curve, start=(0, 3), goal=(6, -3))
    assert check.valid and check.length < plan.length  # the arcs are shorter than the polyline around them
    assert world.plan((0, 3), (6, -3), planner="visibility").curve is None  # only when asked for
    assert "<path" in world.svg(plan.curve)  # drawn with its arcs
    # a CIRCULARSTRING through the door post: invalid, and judged as an arc
    through = world.validate("CIRCULARSTRING(0 3, 3.1 0.9, 6 3)")
    assert not through.valid and "obstacle" in through.violation
    assert world.validate("CIRCULARSTRING(0 0, 1.5 -0.2, 2 0)").valid
    with pytest.raises(psoplan.InputError, match="path: "):
        world.validate("CIRCULARSTRING(0 0, 1 0, 2 0)")  # collinear: no arc
    # no curve: curve_note says why, as the CLI's warning does
    swarm = psoplan.World([SQUARE], robot_radius=0.25).plan((0, 0), (3, 3), planner="paper", curves=True, seed=2,
                                                           particles=40, iterations=20, waypoints=20)
    if swarm.ok:
        assert swarm.curve is None and swarm.curve_note


# ---- item 11: a file's world needs the radius ----

def test_from_file_requires_the_robot_radius(tmp_path):
    with pytest.raises(TypeError, match="robot_radius is required: an obstacle file holds no robot radius"):
        psoplan.World.from_file(DOOR)
    with pytest.raises(TypeError, match="a scenario file, with its radius, is read by psoplan.load_scenario"):
        psoplan.World.from_file(os.path.join(DATA, "env1.json"))
    assert psoplan.World.from_file(DOOR, robot_radius=0.45).robot_radius == 0.45
    assert psoplan.World.from_file(DOOR, 0.25).robot_radius == 0.25
    assert cli("plan", DOOR, "--start", "0,0", "--goal", "6,0").returncode == 2  # as the CLI wants --radius


# ---- item 12: the messages speak Python ----

def test_messages_say_the_python_way(tmp_path):
    with pytest.raises(psoplan.InputError) as e:
        psoplan.load_scenario(DOOR)
    assert "--" not in str(e.value) and "start: missing" in str(e.value) and "World.from_file" in str(e.value)
    r = cli("plan", DOOR, "--radius", 0.45, "--goal", "6,0")
    assert "with --start X,Y" in r.stderr  # the CLI's message stays the CLI's
    no_radius = tmp_path / "s.json"
    no_radius.write_text('{"start": [0, 0], "goal": [1, 1], "obstacles": []}')
    with pytest.raises(psoplan.InputError, match="robot_radius: missing") as e:
        psoplan.load_scenario(str(no_radius))
    assert "--radius" not in str(e.value)
    env1 = os.path.join(DATA, "env1.json")
    with pytest.raises(psoplan.InputError, match=r"a scenario file, not an obstacle file: read it with psoplan.load_scenario"):
        psoplan.World.from_file(env1, robot_radius=0.2)
    disk = psoplan.World([SQUARE], robot_radius=0.25)
    disk.write_prepared(str(tmp_path / "disk.world"))
    kgon = psoplan.World([SQUARE], robot_radius=0.25, cspace="kgon")
    with pytest.raises(psoplan.InputError, match="disk.world: world: made for cspace disk, this world's is kgon"):
        kgon.load_prepared(str(tmp_path / "disk.world"))
    (tmp_path / "sq.wkt").write_text(SQUARE + "\n")
    r = cli("plan", tmp_path / "sq.wkt", "--radius", 0.25, "--start", "0,0", "--goal", "3,3", "--cspace", "kgon",
            "--world", tmp_path / "disk.world")
    assert "made for --cspace disk" in r.stderr  # the CLI's message stays the CLI's
    with pytest.raises(TypeError, match="obstacles: expected a list of obstacles, found one str"):
        psoplan.World(SQUARE)
    with pytest.raises(TypeError, match="obstacles: expected a list of obstacles, found int"):
        psoplan.World(5)
    with pytest.raises(TypeError, match=r"obstacles\[0\]: expected WKT text, .* found int"):
        psoplan.World([5])


# ---- item 13: one documented exception per kind of fault ----

def test_one_exception_per_kind_of_fault(tmp_path, monkeypatch, capfd):
    world = psoplan.World([SQUARE], robot_radius=0.25)
    with pytest.raises(TypeError, match="robot_radius: expected a number, found str 'abc'"):
        psoplan.World([SQUARE], robot_radius="abc")
    with pytest.raises(TypeError, match=r"bounds\[2\]: expected a number"):
        psoplan.World([SQUARE], bounds=(0, 0, "5", 5))
    with pytest.raises(TypeError, match=r"start\[0\]: expected a number"):
        world.plan(("a", 0), (3, 3))
    with pytest.raises(TypeError, match="compare_optimal: expected True or False, found str"):
        world.plan((0, 0), (3, 3), compare_optimal="no")
    with pytest.raises(TypeError, match="disk_sides: expected an integer"):
        psoplan.World([SQUARE], disk_sides=32.5)
    with pytest.raises(TypeError, match=r"obstacles\[0\]\[2\]: expected a number"):
        psoplan.World([(1, 1, "r")])
    none = psoplan.World(["POLYGON((2 -3, 2.5 -3, 2.5 3, 2 3, 2 -3))"], robot_radius=0.1,
                         bounds=(-1, -2, 5, 2)).plan((0, 0), (4, 0))
    assert none.status == "no_path"
    with pytest.raises(psoplan.InputError, match="linestring: the plan has no path"):
        none.linestring()
    shapely = pytest.importorskip("shapely.geometry")
    with pytest.raises(psoplan.InputError, match="path: a path needs at least 2 points, found 0"):
        world.validate(shapely.LineString())
    with pytest.raises(psoplan.InputError, match="path: a path needs at least 2 points, found 0"):
        world.validate(np.zeros((0, 2)))
    with pytest.raises(psoplan.InputError, match=r"obstacles\[0\]: empty Polygon"):
        psoplan.World([shapely.Polygon()])
    with pytest.raises(psoplan.InputError, match=r"obstacles\[1\]: empty MultiPolygon"):
        psoplan.World([SQUARE, shapely.MultiPolygon()])
    with pytest.raises(FileNotFoundError) as e:
        world.write_prepared(str(tmp_path / "missing" / "w.world"))
    assert e.value.errno == errno.ENOENT and e.value.filename == str(tmp_path / "missing" / "w.world")
    assert not (tmp_path / "missing").exists()
    with pytest.raises(FileNotFoundError):
        world.write_svg(str(tmp_path / "missing" / "f.svg"))  # as it was: the same kind as write_prepared
    with pytest.raises(IsADirectoryError):
        world.write_prepared(str(tmp_path))
    monkeypatch.chdir(tmp_path)  # "-" is a file, not stdout: the module prints nothing
    capfd.readouterr()
    world.write_prepared("-")
    assert (tmp_path / "-").stat().st_size > 0 and capfd.readouterr().out == ""
    with pytest.raises(FileNotFoundError):
        psoplan.World.from_file(str(tmp_path / "none.wkt"), robot_radius=0.1)
    with pytest.raises(FileNotFoundError):
        psoplan.load_scenario(str(tmp_path / "none.json"))
    with pytest.raises(FileNotFoundError):
        world.load_prepared(str(tmp_path / "none.world"))
    with pytest.raises(IsADirectoryError):
        psoplan.load_scenario(str(tmp_path))
    # and the table is documented
    for kind in ("psoplan.InputError", "TypeError", "FileNotFoundError", "RuntimeError", "psoplan.InputWarning"):
        assert kind in psoplan.__doc__


# ---- item 14: the wrong interpreter, or one without NumPy, says what to do ----

def test_import_without_numpy_names_the_interpreter_psoplan_was_built_for():
    code = "import sys; sys.modules['numpy'] = None; import psoplan"  # as a Python without NumPy imports it
    r = run_python(code)
    assert r.returncode != 0
    last = r.stderr.strip().splitlines()[-1]
    assert last.startswith("ModuleNotFoundError: psoplan: this Python") and "has no NumPy" in last
    assert "pip install numpy" in last
    from psoplan import _build_info
    assert os.path.isabs(_build_info.python) and _build_info.python_version[0] == "3"
    # another interpreter: it names the one psoplan was built for
    fake = "import sys; sys.modules['numpy'] = None; sys.executable = '/opt/other/python3'; import psoplan"
    last = run_python(fake).stderr.strip().splitlines()[-1]
    assert f"psoplan was built for {_build_info.python}" in last and f"run your program with {_build_info.python}" in last


# ---- item 19: help() lists the attributes; useful reprs ----

@pytest.mark.parametrize("cls,names", [
    (psoplan.Plan, ["status", "path", "length", "clearance", "valid", "time_ms", "reason", "optimal_length", "gap",
                    "optimal_proven", "optimal_unproven_reason", "no_path_proof", "curve", "curve_note", "convergence",
                    "report"]),
    (psoplan.Check, ["valid", "length", "clearance", "violation", "shortfall"]),
    (psoplan.Scenario, ["world", "start", "goal", "name", "warnings"]),
    (psoplan.World, ["robot_radius", "bounds", "disk_sides", "cspace", "source"]),
])
def test_help_lists_the_attributes(cls, names):
    text = pydoc.render_doc(cls, renderer=pydoc.plaintext)
    for name in names:
        assert f"\n |  {name}\n |      " in text, name  # listed, with its documentation


def test_reprs_say_what_the_object_is():
    scenario = psoplan.load_scenario(os.path.join(DATA, "env1.json"))
    text = repr(scenario)
    assert text.startswith("Scenario('env1', start=(0.0, 0.0), goal=(3.5, 9.0), world=World(9 obstacles from ")
    assert "env1.json', robot_radius=0.2, bounds=(-1.0, -1.0, 10.0, 10.0), disk_sides=32, cspace='disk')" in text
    plan = scenario.plan(seed=3)
    assert repr(plan).startswith(f"Plan(status='ok', length={plan.length!r}, clearance={plan.clearance!r}, "
                                 f"points={len(plan.path)}, planner='pso', seed=3")
    wall = psoplan.World(["POLYGON((2 -3, 2.5 -3, 2.5 3, 2 3, 2 -3))"], robot_radius=0.1, bounds=(-1, -2, 5, 2))
    assert "reason=" in repr(wall.plan((0, 0), (4, 0)))
    assert repr(psoplan.World([SQUARE])) == ("World(1 obstacle from 'python', robot_radius=0.0, bounds=None, "
                                             "disk_sides=32, cspace='disk')")
