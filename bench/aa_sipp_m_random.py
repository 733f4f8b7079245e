#!/usr/bin/env python3
"""AA-SIPP(m) and psoplan on new random instances (issue 34's target table). Standard library only.

Usage: aa_sipp_m_random.py --aasipp BIN --psoplan BIN --out DIR [--baseline BIN] [--seed S]
                           [--instances N] [--agents A] [--obstacles D] [--after-arrival-stay]

In one run: generates the instances from the seed (deterministic), runs AA-SIPP(m) on each, converts
every agent it planned (and every agent it could not plan) to a psoplan scenario as
bench/aa_sipp_m.py does for the shipped example, plans it with `psoplan plan --planner sipp` and
`--planner pso --seed 1` (and the same with BASELINE, the two binaries alternating), judges every
plan again with `psoplan validate`, judges AA-SIPP(m)'s own trajectories, checks that each robot can
stay at its goal after arriving, and prints the tables (markdown) on stdout.

The instances (four families; grid and rooms share their map and agents between the variants
without and with dynamic obstacles, so the two variants of an instance differ only by the
obstacles):
  grid   32 x 32, each cell blocked with probability 0.2; starts, goals and obstacle cells are taken
         from the largest 4-connected free region
  rooms  32 x 32, 4 x 4 rooms (7 or 8 cells wide) separated by walls one cell thick, every wall
         between two neighbouring rooms with one door 2 or 3 cells wide at a random place; no start,
         goal or obstacle rest place in a doorway
  +dyn   the same with D dynamic obstacles: radius in [0.25, 0.5], speed in [0.5, 1], a course of
         3-8 straight runs along a row or column of free cells (2-10 cells, up to the first wall),
         a wait of 0-3 time units between runs with probability 1/3; it starts and rests (for ever,
         as AA-SIPP(m) and psoplan both read its last place) on a cell that is no start or goal
Agents: A per instance, radius uniform in [0.25, 0.5] (two decimals), speed 1, start and goal on
distinct free cells (all 2A distinct, so no two disks overlap: cells are >= 1 apart and r <= 0.5).

AA-SIPP(m)'s settings: any angle, connectedness 2 (the example's), planforturns false (turning
free, as for psoplan), startsafeinterval 0 (so agent i avoids exactly the obstacles and agents
0..i-1, as its psoplan scenario does), prioritization fifo, rescheduling no, time limit 30 s.
Without rescheduling AA-SIPP(m) stops at the first agent it cannot plan and then logs no trajectory
at all; this bench then drops that agent (it counts as not solved by AA-SIPP(m)) and runs
AA-SIPP(m) again on the rest (deterministic: the agents before it get the same trajectories), so
that every agent is planned among the earlier agents that AA-SIPP(m) solved.
"""
import argparse
import json
import math
import os
import random
import re
import statistics
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from aa_sipp_m import blocked_rectangles, cell_box_wkt, check_cover, linestring_m, moving_circle, timed_points  # noqa: E402

W = H = 32
FAMILIES = [("grid", False), ("grid", True), ("rooms", False), ("rooms", True)]
REL_TOL = 1e-6  # arrival <= AA-SIPP(m)'s * (1 + REL_TOL) counts as no later (AA-SIPP(m) prints floats)
RELAX = 1e-6    # speed relaxed by this (relative) for AA-SIPP(m)'s rounded durations


def family_name(kind, dyn):
    return kind + ("+dyn" if dyn else "")


# ---------------------------------------------------------------------------------------------
# instances

def grid_map(rng):
    rows = [[1 if rng.random() < 0.2 else 0 for _ in range(W)] for _ in range(H)]
    return rows, set()


def rooms_map(rng):
    walls = [7, 15, 23]  # wall rows / columns; rooms 0-6, 8-14, 16-22, 24-31
    spans = [(0, 6), (8, 14), (16, 22), (24, 31)]
    rows = [[1 if (x in walls or y in walls) else 0 for x in range(W)] for y in range(H)]
    doors = set()
    for wall in walls:  # each wall: a door between each pair of rooms it separates, per span
        for a, b in spans:
            width = rng.choice([2, 3])
            p = rng.randint(a, b - width + 1)
            for q in range(p, p + width):
                rows[q][wall] = 0       # vertical wall at column `wall`, rows p..p+width-1
                doors.add((wall, q))
            width = rng.choice([2, 3])
            p = rng.randint(a, b - width + 1)
            for q in range(p, p + width):
                rows[wall][q] = 0       # horizontal wall at row `wall`
                doors.add((q, wall))
    return rows, doors


def largest_region(rows):
    seen, best = set(), []
    for y in range(H):
        for x in range(W):
            if rows[y][x] or (x, y) in seen:
                continue
            region, stack = [], [(x, y)]
            seen.add((x, y))
            while stack:
                cx, cy = stack.pop()
                region.append((cx, cy))
                for nx, ny in ((cx + 1, cy), (cx - 1, cy), (cx, cy + 1), (cx, cy - 1)):
                    if 0 <= nx < W and 0 <= ny < H and not rows[ny][nx] and (nx, ny) not in seen:
                        seen.add((nx, ny))
                        stack.append((nx, ny))
            if len(region) > len(best):
                best = region
    return sorted(best)


def obstacle_course(rng, rows, start, rest_ok):
    """Timed points (x, y, t) of one obstacle (constant speed, as AA-SIPP(m) needs: it reads one
    speed per obstacle), or None."""
    speed = round(rng.uniform(0.5, 1.0), 2)
    pts = [(start[0], start[1], 0.0)]
    x, y = start
    for _ in range(rng.randint(3, 8)):
        if pts[-1][2] > 0 and rng.random() < 1 / 3:
            wait = round(rng.uniform(0.5, 3.0), 2)
            pts.append((x, y, pts[-1][2] + wait))
        dx, dy = rng.choice([(1, 0), (-1, 0), (0, 1), (0, -1)])
        n, want = 0, rng.randint(2, 10)
        while n < want and 0 <= x + (n + 1) * dx < W and 0 <= y + (n + 1) * dy < H and not rows[y + (n + 1) * dy][x + (n + 1) * dx]:
            n += 1
        if n == 0:
            continue
        x, y = x + n * dx, y + n * dy
        pts.append((x, y, pts[-1][2] + n / speed))
    while len(pts) > 1 and not rest_ok((pts[-1][0], pts[-1][1])):  # rest on an allowed cell
        pts.pop()
    while len(pts) > 1 and pts[-1][:2] == pts[-2][:2]:  # no trailing wait
        pts.pop()
    if len(pts) < 2:
        return None
    return pts


def make_instance(seed, kind, k, n_agents, n_obstacles):
    rng = random.Random("%s/%s/%d" % (seed, kind, k))
    rows, doors = (grid_map if kind == "grid" else rooms_map)(rng)
    region = largest_region(rows)
    pool = [c for c in region if c not in doors]
    cells = rng.sample(pool, 2 * n_agents)
    agents = [{"radius": round(rng.uniform(0.25, 0.5), 2), "speed": 1.0, "start": cells[2 * i], "goal": cells[2 * i + 1]}
              for i in range(n_agents)]
    used = set(cells)
    obstacles = []
    orng = random.Random("%s/%s/%d/obstacles" % (seed, kind, k))
    free_for_start = [c for c in pool if c not in used]
    tries = 0
    while len(obstacles) < n_obstacles and tries < 100 * n_obstacles:
        tries += 1
        start = orng.choice(free_for_start)
        if any(o["points"][0][:2] == start for o in obstacles):
            continue
        pts = obstacle_course(orng, rows, start, lambda c: c not in used and c not in doors)
        if pts:
            obstacles.append({"radius": round(orng.uniform(0.25, 0.5), 2), "points": pts})
    return {"rows": rows, "agents": agents, "obstacles": obstacles}


# ---------------------------------------------------------------------------------------------
# AA-SIPP(m)'s files

def xml_map(rows):
    body = "\n".join("      <row>" + " ".join(map(str, r)) + " </row>" for r in rows)
    return ('<?xml version="1.0" ?>\n<root>\n  <map>\n    <grid width="%d" height="%d">\n%s\n    </grid>\n  </map>\n</root>\n'
            % (len(rows[0]), len(rows), body))


def xml_task(agents):
    lines = ['<?xml version="1.0" ?>', "<root>", '  <agents number="%d">' % len(agents),
             '    <defaultparameters size="0.5" movespeed="1" rotationspeed="1"/>']
    for a in agents:
        lines.append('    <agent id="%d" start.x="%d" start.y="%d" goal.x="%d" goal.y="%d" size="%r" movespeed="%r"/>'
                     % (a["id"], a["start"][0], a["start"][1], a["goal"][0], a["goal"][1], a["radius"], a["speed"]))
    return "\n".join(lines + ["  </agents>", "</root>", ""])


XML_CONFIG = """<?xml version="1.0" ?>
<root>
  <algorithm>
    <allowanyangle>true</allowanyangle>
    <connectedness>2</connectedness>
    <rescheduling>no</rescheduling>
    <startsafeinterval>0</startsafeinterval>
    <prioritization>fifo</prioritization>
    <timelimit>30</timelimit>
    <planforturns>false</planforturns>
    <waitbeforemove>0</waitbeforemove>
    <inflatecollisionintervals>0</inflatecollisionintervals>
  </algorithm>
  <options>
    <loglevel>1</loglevel>
    <logpath />
    <logfilename />
  </options>
</root>
"""


def xml_obstacles(obstacles):
    lines = ['<?xml version="1.0" ?>', "<root>", "  <dynamicobstacles>", '    <defaultparameters size="0.5"/>']
    for i, o in enumerate(obstacles):
        lines.append('    <obstacle id="%d" size="%r">' % (i, o["radius"]))
        p = o["points"]
        for s in range(1, len(p)):
            lines.append('      <section id="%d" start.x="%d" start.y="%d" goal.x="%d" goal.y="%d" duration="%.17g"/>'
                         % (s - 1, p[s - 1][0], p[s - 1][1], p[s][0], p[s][1], p[s][2] - p[s - 1][2]))
        lines.append("    </obstacle>")
    return "\n".join(lines + ["  </dynamicobstacles>", "</root>", ""])


def write(path, text):
    with open(path, "w") as f:
        f.write(text)


def run_aasipp(aasipp, folder, agents, with_obstacles):
    """Runs AA-SIPP(m) on `agents` (a list with ids); returns (log root or None, failed agent id or
    None, stdout, exit status)."""
    write(os.path.join(folder, "task.xml"), xml_task(agents))
    log = os.path.join(folder, "task_log.xml")
    if os.path.exists(log):
        os.remove(log)
    cmd = [aasipp, "task.xml", "map.xml", "config.xml"] + (["obstacles.xml"] if with_obstacles else [])
    t0 = time.perf_counter()
    p = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, timeout=120)
    wall = time.perf_counter() - t0
    failed = None
    m = re.search(r"Path for agent (\d+) not found!", p.stdout)
    if m:
        failed = int(m.group(1))
    root = ET.parse(log).getroot() if os.path.exists(log) else None
    return root, failed, p.stdout, p.returncode


def logged_agents(root):
    """Per agent id: (timed points, duration, runtime s) for the agents with a path."""
    out = {}
    for a in root.find("log").findall("agent"):
        path = a.find("path")
        if path is None or path.get("pathfound") != "true":
            continue
        out[int(a.get("id"))] = (timed_points(path.findall("section")), float(path.get("duration")), float(path.get("runtime")))
    return out


# ---------------------------------------------------------------------------------------------
# psoplan

def verdict(psoplan, scenario, wkt, jpath, extra=()):
    """(valid, kind, message) of `psoplan validate`."""
    if os.path.exists(jpath):
        os.remove(jpath)
    subprocess.run([psoplan, "validate", scenario, wkt, "--json", jpath] + list(extra),
                   capture_output=True, text=True, timeout=600)
    try:
        d = json.load(open(jpath))
    except (OSError, ValueError):
        return False, "no_verdict", "validate wrote no verdict"
    if d.get("valid"):
        return True, "", ""
    v = d.get("violation") or {}
    return False, v.get("kind", "?"), v.get("message", "")


def hold_wkt(wkt_text, goal, t_end):
    """The timed path with a last point (goal, t_end) appended: it stays at its goal until every
    mover has stopped."""
    body = wkt_text.strip()
    assert body.endswith(")")
    return body[:-1] + ", %.17g %.17g %.17g)\n" % (goal[0], goal[1], t_end)


def last_point_time(wkt_text):
    inner = wkt_text.strip()
    inner = inner[inner.index("(") + 1:-1]
    return float(inner.split(",")[-1].split()[2])


def plan(psoplan, scenario, planner, prefix):
    rep, wkt = prefix + ".json", prefix + ".wkt"
    for f in (rep, wkt):
        if os.path.exists(f):
            os.remove(f)
    try:
        p = subprocess.run([psoplan, "plan", scenario, "--planner", planner, "--seed", "1", "--json", rep, "--wkt", wkt],
                           capture_output=True, text=True, timeout=600)
        err = p.stderr.strip().splitlines()[-1] if p.stderr.strip() else ""
    except subprocess.TimeoutExpired:
        return {"status": "killed_600s", "wkt": None}
    try:
        d = json.load(open(rep))
    except (OSError, ValueError):
        return {"status": "no_report", "error": err, "wkt": None}
    arrival = d.get("arrival_time")
    if arrival is None and d.get("length") is not None:  # no mover: an untimed path at full speed
        arrival = d["length"] / json.load(open(scenario))["robot_speed"]
    return {"status": d.get("status"), "arrival": arrival, "time_ms": d.get("time_ms"),
            "cspace_ms": d.get("cspace_ms"), "wkt": wkt if os.path.exists(wkt) and os.path.getsize(wkt) else None}


def judge_plan(psoplan, scenario, wkt, goal, t_end, prefix, extra=()):
    """Re-judges a timed path, then the same held at its goal until t_end."""
    ok, kind, msg = verdict(psoplan, scenario, wkt, prefix + ".judge.json", extra)
    r = {"valid": ok, "kind": kind, "message": msg, "hold": None}
    text = open(wkt).read()
    if ok:
        if " M " in text and t_end > last_point_time(text):
            hw = prefix + ".hold.wkt"
            write(hw, hold_wkt(text, goal, t_end))
            hok, hkind, hmsg = verdict(psoplan, scenario, hw, prefix + ".hold.judge.json", extra)
            r["hold"] = {"valid": hok, "kind": hkind, "message": hmsg, "t_end": t_end}
        else:
            r["hold"] = {"valid": True, "kind": "", "message": "no mover moves after the arrival", "t_end": t_end}
    return r


# ---------------------------------------------------------------------------------------------
# the bench

def run_instance(args, binaries, kind, dyn, k, inst, records, log):
    fam = family_name(kind, dyn)
    folder = os.path.join(args.out, fam, "inst_%02d" % k)
    os.makedirs(folder, exist_ok=True)
    rows = inst["rows"]
    write(os.path.join(folder, "map.xml"), xml_map(rows))
    write(os.path.join(folder, "config.xml"), XML_CONFIG)
    obstacles = inst["obstacles"] if dyn else []
    if dyn:
        write(os.path.join(folder, "obstacles.xml"), xml_obstacles(obstacles))
    agents = [dict(a, id=i) for i, a in enumerate(inst["agents"])]
    json.dump({"seed": args.seed, "family": fam, "instance": k, "agents": agents, "obstacles": obstacles, "rows": rows},
              open(os.path.join(folder, "instance.json"), "w"))

    # AA-SIPP(m), dropping the agents it cannot plan
    remaining, failed, runs = list(agents), [], 0
    while True:
        runs += 1
        root, bad, stdout, rc = run_aasipp(args.aasipp, folder, remaining, dyn)
        if bad is None:
            if root is None:
                raise SystemExit("%s: AA-SIPP(m) wrote no log (exit %s):\n%s" % (folder, rc, stdout))
            break
        failed.append(bad)
        remaining = [a for a in remaining if a["id"] != bad]
        if not remaining:
            root = None
            break
    logged = logged_agents(root) if root is not None else {}
    write(os.path.join(folder, "aasipp_stdout.txt"), stdout)
    conflicts = [l for l in stdout.splitlines() if l and l[0].isdigit()]  # its own CheckConflicts report

    rects = blocked_rectangles(rows)
    check_cover(rows, rects)
    statics = [cell_box_wkt(r) for r in rects]
    bounds = [-0.5, -0.5, W - 0.5, H - 0.5]
    obstacle_movers = [moving_circle(o["points"], o["radius"]) for o in obstacles]
    log("%s %d: %d agents, AA-SIPP(m) solved %d (%d run(s)), failed %s%s" % (
        fam, k, len(agents), len(logged), runs, failed or "none", ", its own conflict check: %d" % len(conflicts) if conflicts else ""))

    for a in agents:
        i = a["id"]
        earlier = [b for b in agents[:i] if b["id"] in logged]
        movers = obstacle_movers + [moving_circle(logged[b["id"]][0], b["radius"]) for b in earlier]
        t_end = max((m["motion"][-1][0] for m in movers), default=0.0)
        doc = {"name": "%s inst %d agent %d" % (fam, k, i), "start": list(map(float, a["start"])), "goal": list(map(float, a["goal"])),
               "robot_radius": a["radius"], "robot_speed": a["speed"], "bounds": bounds, "obstacles": statics + movers}
        if args.after_arrival_stay:
            doc["after_arrival"] = "stay"
        scen = os.path.join(folder, "agent_%02d.json" % i)
        write(scen, json.dumps(doc) + "\n")
        rec = {"family": fam, "instance": k, "agent": i, "radius": a["radius"], "scenario": scen, "t_end": t_end,
               "aa_solved": i in logged, "plans": {}}
        if i in logged:
            pts, dur, runtime = logged[i]
            aw = os.path.join(folder, "agent_%02d.aasipp.wkt" % i)
            write(aw, linestring_m(pts))
            rec.update(aa_arrival=dur, aa_ms=runtime * 1000.0, aa_wkt=aw)
            j = judge_plan(args.psoplan, scen, aw, a["goal"], t_end, aw[:-4], ())
            rec["aa_judge"] = j
            if not j["valid"]:
                relaxed = ["--speed", repr(a["speed"] * (1 + RELAX))]
                rec["aa_judge_relaxed"] = judge_plan(args.psoplan, scen, aw, a["goal"], t_end, aw[:-4] + ".relaxed", relaxed)
        # psoplan (and the baseline), alternating which binary runs first
        order = list(binaries.items())
        if i % 2:
            order.reverse()
        for planner in ("sipp", "pso"):
            for label, binary in order:
                name = planner if label == "psoplan" else "%s:%s" % (label, planner)
                prefix = os.path.join(folder, "agent_%02d.%s.%s" % (i, label, planner))
                r = plan(binary, scen, planner, prefix)
                if r["status"] == "ok" and r["wkt"]:
                    r["judge"] = judge_plan(args.psoplan, scen, r["wkt"], a["goal"], t_end, prefix)
                rec["plans"][name] = r
        records.append(rec)


def pct(xs, q):
    xs = sorted(xs)
    if not xs:
        return float("nan")
    pos = (len(xs) - 1) * q
    lo = int(math.floor(pos))
    hi = min(lo + 1, len(xs) - 1)
    return xs[lo] + (xs[hi] - xs[lo]) * (pos - lo)


def fmt(x, spec="%.2f"):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else spec % x


def kinds(counter):
    return ", ".join("%s %d" % kv for kv in sorted(counter.items())) if counter else ""


def aa_valid(rec):
    """AA-SIPP(m)'s trajectory: valid as logged or with the speed relaxed by 1e-6."""
    j = rec.get("aa_judge")
    if j is None:
        return False
    return j["valid"] or rec.get("aa_judge_relaxed", {}).get("valid", False)


def table(records, planners, out):
    p = lambda s="": out.write(s + "\n")
    fams = [family_name(*f) for f in FAMILIES]
    p("| family | planner | agents | solved by AA-SIPP(m) | solved by planner (of those) | not found where AA-SIPP(m) solved (its trajectory valid) | solved where AA-SIPP(m) failed | arrival <= AA-SIPP(m)'s | > 5 % later | max arrival ratio | median ms | p90 ms | median time ratio | hit after arrival | plans re-judged invalid | AA-SIPP(m) trajectories invalid: as logged; speed relaxed 1e-6 |")
    p("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for fam in fams + ["all"]:
        recs = [r for r in records if fam == "all" or r["family"] == fam]
        if not recs:
            continue
        aa = [r for r in recs if r["aa_solved"]]
        inv = [r for r in aa if not r["aa_judge"]["valid"]]
        inv_kinds, inv_rel, inv_rel_kinds, aa_hold = {}, [], {}, 0
        for r in inv:
            inv_kinds[r["aa_judge"]["kind"]] = inv_kinds.get(r["aa_judge"]["kind"], 0) + 1
            rel = r["aa_judge_relaxed"]
            if not rel["valid"]:
                inv_rel.append(r)
                inv_rel_kinds[rel["kind"]] = inv_rel_kinds.get(rel["kind"], 0) + 1
        for r in aa:
            j = r["aa_judge"] if r["aa_judge"]["valid"] else r["aa_judge_relaxed"]
            if j["valid"] and j["hold"] and not j["hold"]["valid"]:
                aa_hold += 1
        aams = [r["aa_ms"] for r in aa]
        p("| %s | AA-SIPP(m) | %d | %d | | | | | | | %s | %s | | %d | | %d (%s); %d%s |" % (
            fam, len(recs), len(aa), fmt(pct(aams, 0.5), "%.3f"), fmt(pct(aams, 0.9), "%.3f"), aa_hold,
            len(inv), kinds(inv_kinds), len(inv_rel), " (%s)" % kinds(inv_rel_kinds) if inv_rel else ""))
        for pl in planners:
            got = [r for r in aa if r["plans"][pl]["status"] == "ok"]
            nf = [r for r in aa if r["plans"][pl]["status"] != "ok"]
            nf_valid = [r for r in nf if aa_valid(r)]
            nf_kinds = {}
            for r in nf:
                nf_kinds[r["plans"][pl]["status"]] = nf_kinds.get(r["plans"][pl]["status"], 0) + 1
            extra = [r for r in recs if not r["aa_solved"] and r["plans"][pl]["status"] == "ok"]
            ratios = [r["plans"][pl]["arrival"] / r["aa_arrival"] for r in got]
            no_later = sum(r["plans"][pl]["arrival"] <= r["aa_arrival"] * (1 + REL_TOL) for r in got)
            later5 = sum(x > 1.05 for x in ratios)
            ms = [r["plans"][pl]["time_ms"] for r in recs if r["plans"][pl].get("time_ms") is not None]
            tr = [r["plans"][pl]["time_ms"] / max(r["aa_ms"], 1e-3) for r in got]
            hit = sum(1 for r in recs if r["plans"][pl].get("judge") and r["plans"][pl]["judge"]["valid"]
                      and not r["plans"][pl]["judge"]["hold"]["valid"])
            rejudged = [r for r in recs if r["plans"][pl].get("judge") and not r["plans"][pl]["judge"]["valid"]]
            p("| %s | %s | %d | %d | %d | %d (%d)%s | %d | %s | %d | %s | %s | %s | %s | %d | %d | |" % (
                fam, pl, len(recs), len(aa), len(got), len(nf), len(nf_valid), " [%s]" % kinds(nf_kinds) if nf else "",
                len(extra), "%.1f %% (%d/%d)" % (100.0 * no_later / len(got), no_later, len(got)) if got else "-",
                later5, fmt(max(ratios, default=float("nan")), "%.4f"), fmt(pct(ms, 0.5)), fmt(pct(ms, 0.9)),
                fmt(pct(tr, 0.5)), hit, len(rejudged)))
    p()
    p("Targets (issue 34), over all families:")
    p()
    p("| planner | every agent AA-SIPP(m) solves solved | held at its goal too | arrival no later on >= 95 % | held at its goal too | never > 5 % later | median time <= 5x AA-SIPP(m)'s | p90 < 100 ms |")
    p("|---|---|---|---|---|---|---|---|")
    aa = [r for r in records if r["aa_solved"]]
    yes = lambda b: "yes" if b else "**no**"
    for pl in planners:
        got = [r for r in aa if r["plans"][pl]["status"] == "ok"]
        held = [r for r in got if held_valid(r["plans"][pl])]
        ratios = [r["plans"][pl]["arrival"] / r["aa_arrival"] for r in got]
        no_later = [r for r in got if r["plans"][pl]["arrival"] <= r["aa_arrival"] * (1 + REL_TOL)]
        no_later_held = [r for r in no_later if held_valid(r["plans"][pl])]
        ms = [r["plans"][pl]["time_ms"] for r in records if r["plans"][pl].get("time_ms") is not None]
        tr = pct([r["plans"][pl]["time_ms"] / max(r["aa_ms"], 1e-3) for r in got], 0.5)
        share = lambda xs: len(xs) / len(aa) if aa else float("nan")
        p("| %s | %s (%d/%d) | %s (%d/%d) | %s (%.1f %%) | %s (%.1f %%) | %s (max ratio %.4f) | %s (%.2fx) | %s (%.1f ms) |" % (
            pl, yes(len(got) == len(aa)), len(got), len(aa), yes(len(held) == len(aa)), len(held), len(aa),
            yes(share(no_later) >= 0.95), 100 * share(no_later), yes(share(no_later_held) >= 0.95), 100 * share(no_later_held),
            yes(all(x <= 1.05 for x in ratios)), max(ratios, default=float("nan")), yes(tr <= 5), tr,
            yes(pct(ms, 0.9) < 100), pct(ms, 0.9)))
    p()
    p("Shares of the agents AA-SIPP(m) solved; 'held at its goal too': only plans that are also valid when the robot stays at "
      "its goal until the last mover stops (AA-SIPP(m)'s convention; psoplan 846baa5 does not plan for it).")


def held_valid(q):
    """A plan that re-judged valid and stays valid when held at its goal."""
    j = q.get("judge")
    return bool(j and j["valid"] and j["hold"] and j["hold"]["valid"])


def worst(records, planners, out, n=10):
    """The agents a planner did not solve where AA-SIPP(m) did, then the n worst ratios, one row per agent."""
    p = lambda s="": out.write(s + "\n")
    ratio = lambda r, pl: r["plans"][pl]["arrival"] / r["aa_arrival"] if r["plans"][pl]["status"] == "ok" else float("inf")
    solved = [r for r in records if r["aa_solved"]]
    lost = [r for r in solved if any(r["plans"][pl]["status"] != "ok" for pl in planners)]
    found = sorted((r for r in solved if r not in lost), key=lambda r: -max(ratio(r, pl) for pl in planners))
    head = "| family | inst | agent | r | AA-SIPP(m) arrival | AA ms | " + " | ".join("%s arrival (ratio), ms" % pl for pl in planners) + " | scenario |"
    for title, rows in (("Not found where AA-SIPP(m) solved (%d agents; the first %d)" % (len(lost), min(n, len(lost))), lost[:n]),
                        ("The %d worst arrival ratios planner / AA-SIPP(m) among the agents every planner solved (the worst over the planners)" % n,
                         found[:n])):
        p(title + ":")
        p()
        p(head)
        p("|---" * (6 + len(planners) + 1) + "|")
        for r in rows:
            cells = []
            for pl in planners:
                q = r["plans"][pl]
                cells.append("%.6f (%.4f), %.1f" % (q["arrival"], ratio(r, pl), q["time_ms"]) if q["status"] == "ok"
                             else "%s, %s" % (q["status"], fmt(q.get("time_ms"), "%.1f")))
            p("| %s | %d | %d | %s | %.6f | %.3f | %s | %s |" % (r["family"], r["instance"], r["agent"], r["radius"], r["aa_arrival"],
                                                              r["aa_ms"], " | ".join(cells), r["scenario"]))
        p()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--aasipp", required=True)
    ap.add_argument("--psoplan", required=True)
    ap.add_argument("--baseline")
    ap.add_argument("--out", required=True)
    ap.add_argument("--seed", default="1")
    ap.add_argument("--instances", type=int, default=10, help="instances per family")
    ap.add_argument("--agents", type=int, default=24, help="agents per instance")
    ap.add_argument("--obstacles", type=int, default=12, help="dynamic obstacles per +dyn instance")
    ap.add_argument("--after-arrival-stay", action="store_true",
                    help='write "after_arrival": "stay" into the scenarios (today\'s psoplan warns and ignores it)')
    ap.add_argument("--table-only", action="store_true", help="print the tables from OUT/records.json")
    args = ap.parse_args()
    for k in ("aasipp", "psoplan", "baseline", "out"):
        if getattr(args, k):
            setattr(args, k, os.path.abspath(getattr(args, k)))
    os.makedirs(args.out, exist_ok=True)
    binaries = {"psoplan": args.psoplan}
    if args.baseline:
        binaries["base"] = args.baseline
    planners = ["sipp", "pso"] + (["base:sipp", "base:pso"] if args.baseline else [])
    rec_path = os.path.join(args.out, "records.json")
    log = lambda s: print(s, file=sys.stderr, flush=True)
    if args.table_only:
        records = json.load(open(rec_path))
    else:
        records = []
        t0 = time.time()
        for kind in ("grid", "rooms"):
            for k in range(args.instances):
                inst = make_instance(args.seed, kind, k, args.agents, args.obstacles)
                for dyn in (False, True):
                    run_instance(args, binaries, kind, dyn, k, inst, records, log)
                    json.dump(records, open(rec_path, "w"), indent=0)
        log("bench: %d agents in %.0f s" % (len(records), time.time() - t0))
    out = sys.stdout
    out.write("Seed %s, %d instances per family, %d agents each (%d dynamic obstacles in +dyn), psoplan %s%s; files in %s\n\n" % (
        args.seed, args.instances, args.agents, args.obstacles, args.psoplan,
        ", baseline %s" % args.baseline if args.baseline else "", args.out))
    table(records, planners, out)
    out.write("\n")
    worst(records, planners, out)
    sys.stderr.flush()
    out.write("Notes: arrival <= AA-SIPP(m)'s with relative tolerance %g (AA-SIPP(m) prints its durations as floats, 8 digits); "
              "AA-SIPP(m)'s ms is its per-agent runtime from the log (the search to the goal, as its logger times it), psoplan's "
              "its report's time_ms (planning; the C-space, cspace_ms, apart: median %s ms); ratios per agent, then the median; "
              "p90 by linear interpolation. 'hit after arrival': a plan valid as planned but invalid when held at its goal until "
              "the last mover's last key (today's judge does not check the hold itself). AA-SIPP(m)'s trajectories are judged "
              "against the same scenario (obstacles and agents 0..i-1 as logged), as logged and, if invalid, with the speed "
              "relaxed by %g; its hold is checked on the judged version.\n" % (
                  REL_TOL, fmt(pct([q["cspace_ms"] for r in records for q in r["plans"].values() if q.get("cspace_ms") is not None], 0.5), "%.2f"), RELAX))


if __name__ == "__main__":
    main()
