#!/usr/bin/env python3
"""Converts the AA-SIPP(m) example (../shared/benchmarks/aa-sipp-m) to psoplan scenarios.

Usage: aa_sipp_m.py INSTANCE_DIR OUT_DIR

For agent i (planned one after another, in file order) it writes
  OUT_DIR/agent_i.json        the scenario: the blocked cells as rectangles (runs of blocked cells
                              merged), bounds = the grid's outer box, the three moving disks and
                              agents 0 .. i-1 as logged in all_in_one_noturn_log.xml as moving
                              circles; the agent's radius, speed (movespeed), start and goal
  OUT_DIR/agent_i.noturn.wkt  agent i's trajectory in that log, LINESTRING M (x y t, ...)
  OUT_DIR/agent_i.turn.json   the same scenario with agents 0 .. i-1 as logged in
                              task_example_log.xml (the run that pays for turns)
  OUT_DIR/agent_i.turn.wkt    agent i's trajectory in that log
and OUT_DIR/agents.tsv: id, radius, speed, start, goal and both logs' arrival times (durations).

Reading of the README: cell (x, y) is the square [x - 0.5, x + 0.5] x [y - 0.5, y + 0.5], y
downwards (kept as is: a reflection changes no distance); a moving disk or agent follows its
sections one after another from t = 0 (start = goal: a wait) and then stays where it ended;
radius `size` (default 0.4 for agents, the <defaultparameters> of the obstacles), speed
`movespeed` (default 0.25). Agents' radii and speeds are taken from the task, not from the
logs' float-printed copies (0.40000001). Standard library only.
"""
import json
import os
import sys
import xml.etree.ElementTree as ET


def read_grid(root):
    """The rows of the grid, row y a list of 0/1 by x."""
    grid = root.find("./map/grid")
    rows = [[int(v) for v in row.text.split()] for row in grid.findall("row")]
    width, height = int(grid.get("width")), int(grid.get("height"))
    if len(rows) != height or any(len(r) != width for r in rows):
        raise SystemExit("map: the grid is not %d x %d" % (width, height))
    return rows


def blocked_rectangles(rows):
    """Blocked cells as rectangles (x0, y0, x1, y1) of cell indices, inclusive: the runs of each
    row, a run extended downwards while the next row has the same run."""
    done, open_runs = [], {}
    for y, row in enumerate(rows):
        runs, x = [], 0
        while x < len(row):
            if row[x]:
                x0 = x
                while x < len(row) and row[x]:
                    x += 1
                runs.append((x0, x - 1))
            else:
                x += 1
        next_open = {}
        for run in runs:
            next_open[run] = open_runs.pop(run, y)  # the row where the rectangle began
        done += [(x0, y0, x1, y - 1) for (x0, x1), y0 in open_runs.items()]
        open_runs = next_open
    done += [(x0, y0, x1, len(rows) - 1) for (x0, x1), y0 in open_runs.items()]
    return sorted(done, key=lambda r: (r[1], r[0]))


def check_cover(rows, rects):
    """The rectangles cover the blocked cells exactly, each once."""
    cells = [(x, y) for x0, y0, x1, y1 in rects for y in range(y0, y1 + 1) for x in range(x0, x1 + 1)]
    blocked = {(x, y) for y, row in enumerate(rows) for x, v in enumerate(row) if v}
    if len(cells) != len(set(cells)) or set(cells) != blocked:
        raise SystemExit("map: the rectangles do not cover the blocked cells exactly (a bug)")


def cell_box_wkt(rect):
    x0, y0, x1, y1 = rect
    a, b, c, d = x0 - 0.5, y0 - 0.5, x1 + 0.5, y1 + 0.5
    return "POLYGON((%r %r, %r %r, %r %r, %r %r, %r %r))" % (a, b, c, b, c, d, a, d, a, b)


def timed_points(sections):
    """The sections as timed points (x, y, t) from t = 0, each section's goal at the running sum of
    the durations (in doubles)."""
    first = sections[0]
    points = [(float(first.get("start.x")), float(first.get("start.y")), 0.0)]
    for s in sections:
        if (float(s.get("start.x")), float(s.get("start.y"))) != points[-1][:2]:
            raise SystemExit("section %s does not start where the one before it ends" % s.get("id"))
        points.append((float(s.get("goal.x")), float(s.get("goal.y")), points[-1][2] + float(s.get("duration"))))
    return points


def moving_circle(points, radius):
    """A circle at the first point, with motion keys [t, dx, dy] relative to it; one key per
    distinct time (a section of duration 0 adds none)."""
    x0, y0, _ = points[0]
    keys = []
    for x, y, t in points:
        if keys and t <= keys[-1][0]:
            continue
        keys.append([t, x - x0, y - y0])
    return {"circle": [x0, y0, radius], "motion": keys}


def linestring_m(points):
    return "LINESTRING M (" + ", ".join("%.17g %.17g %.17g" % p for p in points) + ")\n"


def agents_of(task_root):
    agents = task_root.find("agents")
    default = agents.find("defaultparameters")
    out = []
    for a in agents.findall("agent"):
        get = lambda k, d=None: a.get(k, default.get(k, d))
        out.append({"id": int(a.get("id")), "radius": float(get("size", "0.4")), "speed": float(get("movespeed", "0.25")),
                    "start": [float(a.get("start.x")), float(a.get("start.y"))],
                    "goal": [float(a.get("goal.x")), float(a.get("goal.y"))]})
    return out


def obstacle_circles(root):
    dyn = root.find("dynamicobstacles")
    default = dyn.find("defaultparameters")
    default_size = default.get("size", "0.4") if default is not None else "0.4"
    return [moving_circle(timed_points(o.findall("section")), float(o.get("size", default_size)))
            for o in dyn.findall("obstacle")]


def logged_paths(log_root):
    """Per agent id: (its timed points, the log's duration)."""
    out = {}
    for a in log_root.find("log").findall("agent"):
        path = a.find("path")
        if path.get("pathfound") != "true":
            continue
        out[int(a.get("id"))] = (timed_points(path.findall("section")), float(path.get("duration")))
    return out


def scenario(name, agent, statics, bounds, movers):
    return {"name": name, "start": agent["start"], "goal": agent["goal"], "robot_radius": agent["radius"],
            "robot_speed": agent["speed"], "bounds": bounds, "obstacles": statics + movers}


def write(path, text):
    with open(path, "w") as f:
        f.write(text)


def main(argv):
    if len(argv) != 3:
        raise SystemExit(__doc__.split("\n\n")[1])
    src, out = argv[1], argv[2]
    os.makedirs(out, exist_ok=True)
    parse = lambda name: ET.parse(os.path.join(src, name)).getroot()
    noturn_root = parse("all_in_one_noturn.xml")
    rows = read_grid(noturn_root)
    rects = blocked_rectangles(rows)
    check_cover(rows, rects)
    statics = [cell_box_wkt(r) for r in rects]
    bounds = [-0.5, -0.5, len(rows[0]) - 0.5, len(rows) - 0.5]
    disks = obstacle_circles(noturn_root)
    agents = agents_of(noturn_root)
    logs = {"noturn": logged_paths(parse("all_in_one_noturn_log.xml")), "turn": logged_paths(parse("task_example_log.xml"))}
    table = ["id\tradius\tspeed\tstart\tgoal\tnoturn_duration\tturn_duration"]
    for i, agent in enumerate(agents):
        for kind, suffix in (("noturn", ""), ("turn", ".turn")):
            earlier = [moving_circle(logs[kind][a["id"]][0], a["radius"]) for a in agents[:i] if a["id"] in logs[kind]]
            doc = scenario("aa-sipp-m agent %d%s" % (i, suffix), agent, statics, bounds, disks + earlier)
            write(os.path.join(out, "agent_%d%s.json" % (i, suffix)), json.dumps(doc, indent=1) + "\n")
            if agent["id"] in logs[kind]:
                write(os.path.join(out, "agent_%d.%s.wkt" % (i, kind)), linestring_m(logs[kind][agent["id"]][0]))
        dur = lambda kind: "%r" % logs[kind][agent["id"]][1] if agent["id"] in logs[kind] else "-"
        table.append("%d\t%r\t%r\t%r %r\t%r %r\t%s\t%s" % (i, agent["radius"], agent["speed"], *agent["start"],
                                                          *agent["goal"], dur("noturn"), dur("turn")))
    write(os.path.join(out, "agents.tsv"), "\n".join(table) + "\n")
    print("%s: %d agents, %d blocked cells as %d rectangles, %d moving disks" %
          (out, len(agents), sum(map(sum, rows)), len(statics), len(disks)))


if __name__ == "__main__":
    main(sys.argv)
