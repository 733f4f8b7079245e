#!/usr/bin/env python3
"""Random mover fields and the moving bench's named scenes (issue 34), and the table of
bench/moving_fields.sh's runs. Standard library only; every scene deterministic from its seed.

  bench/moving_fields.py gen DIR [SIZES] [SEEDS]   scenario JSONs into DIR (SIZES "10 50 200 500",
                                                   SEEDS 5), their list on stdout
  bench/moving_fields.py hold SCEN IN.wkt OUT.wkt  the timed path with the hold at the goal appended
                                                   (goal, T_end), T_end the last motion key of all
  bench/moving_fields.py record ...                one run as a JSON line (see moving_fields.sh)
  bench/moving_fields.py table RESULTS.jsonl       the markdown tables

A field: the box [0, 50]^2 (the bounds), robot r = 0.5, v = 1, start near (2, 2), goal near
(48, 48); N movers, circles (R 0.3-1) and axis-parallel boxes (half-sides 0.3-1), each on a
straight course across the box at 0.3-1.0, from a random phase at t = 0 (inside the box or up to
30 before it) to beyond the far edge (out of reach), or for one in five parked: a last key
inside the box, then still. No mover covers the start at t = 0, none parks near start or goal,
and no course passes within R + r + 0.3 of the goal: the robot holds the goal after arriving
(until every mover has stopped), and a course over the goal would make the arrival that
crossing's time rather than a measure of the planning."""
import json
import math
import random
import statistics
import sys

SIDE = 50.0
R_ROBOT = 0.5


def box_wkt(x0, y0, x1, y1):
    return f"POLYGON(({x0} {y0}, {x1} {y0}, {x1} {y1}, {x0} {y1}, {x0} {y0}))"


def seg_dist(p, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    L2 = dx * dx + dy * dy
    u = 0 if L2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / L2))
    return math.hypot(p[0] - a[0] - u * dx, p[1] - a[1] - u * dy)


def edge_point(rnd, edge):
    s = rnd.uniform(0, SIDE)
    return [(s, 0.0), (SIDE, s), (s, SIDE), (0.0, s)][edge]


def course(rnd):
    """A straight course across the box: entry A on one edge, exit B on another."""
    e1 = rnd.randrange(4)
    e2 = (e1 + rnd.randrange(1, 4)) % 4
    return edge_point(rnd, e1), edge_point(rnd, e2)


def mover(rnd, start, goal):
    """One mover as a scenario obstacle, or None when it breaks a rule (the caller draws again)."""
    circle = rnd.random() < 0.5
    if circle:
        R = rnd.uniform(0.3, 1.0)
        hx = hy = R
        reach = R
    else:
        hx, hy = rnd.uniform(0.3, 1.0), rnd.uniform(0.3, 1.0)
        reach = math.hypot(hx, hy)
    a, b = course(rnd)
    D = math.hypot(b[0] - a[0], b[1] - a[1])
    if D < 5:
        return None
    ux, uy = (b[0] - a[0]) / D, (b[1] - a[1]) / D
    s0 = rnd.uniform(-30, D)
    parked = rnd.random() < 0.2
    s1 = rnd.uniform(max(s0, 0) + 3, D - 2) if parked else D + reach + 1
    if s1 <= s0 + 1:
        return None
    speed = rnd.uniform(0.3, 1.0)
    p0 = (round(a[0] + s0 * ux, 6), round(a[1] + s0 * uy, 6))
    d = (round((s1 - s0) * ux, 6), round((s1 - s0) * uy, 6))
    p1 = (p0[0] + d[0], p0[1] + d[1])
    keep = reach + R_ROBOT
    if math.dist(p0, start) <= keep + 0.5 or seg_dist(goal, p0, p1) <= keep + 0.3:
        return None
    if parked and min(math.dist(p1, start), math.dist(p1, goal)) <= keep + 0.5:
        return None
    T = round((s1 - s0) / speed, 6)
    shape = {"circle": [p0[0], p0[1], round(R, 6)]} if circle else {
        "wkt": box_wkt(round(p0[0] - hx, 6), round(p0[1] - hy, 6), round(p0[0] + hx, 6), round(p0[1] + hy, 6))}
    return {**shape, "motion": [[0, 0, 0], [T, d[0], d[1]]]}


def field(n, seed):
    rnd = random.Random(1_000_003 * n + seed)
    start = [round(2 + rnd.uniform(0, 1), 6), round(2 + rnd.uniform(0, 1), 6)]
    goal = [round(48 - rnd.uniform(0, 1), 6), round(48 - rnd.uniform(0, 1), 6)]
    movers = []
    while len(movers) < n:
        m = mover(rnd, start, goal)
        if m:
            movers.append(m)
    return {"name": f"field_{n}_s{seed}", "start": start, "goal": goal, "robot_radius": R_ROBOT, "robot_speed": 1,
            "bounds": [0, 0, SIDE, SIDE], "obstacles": movers}


# ---- the named scenes (bench/moving_bench.cpp's, and two small ones of pedestrians) ----

def scene(name, start, goal, r, obstacles, bounds=None):
    s = {"name": name, "start": start, "goal": goal, "robot_radius": r, "robot_speed": 1, "obstacles": obstacles}
    if bounds:
        s["bounds"] = bounds
    return s


def moving(shape, keys):
    return {**shape, "motion": keys}


def crossing_traffic(seed):
    """moving_bench's four lanes across (0,0) -> (24,0), its phases drawn here (Python's random)."""
    rnd = random.Random(seed)
    obs = [box_wkt(10, 3, 12, 5)]
    for lane in range(4):
        x, sign, phase = 4.5 + 5 * lane, -1 if lane % 2 else 1, round(rnd.uniform(0, 4), 6)
        for k in range(8):
            y0 = round(-sign * (4 + phase + 4 * k), 6)
            shape = {"wkt": box_wkt(x - 0.5, y0 - 0.5, x + 0.5, y0 + 0.5)} if k % 2 else {"circle": [x, y0, 0.6]}
            obs.append(moving(shape, [[0, 0, 0], [60, 0, sign * 90]]))
    return scene(f"crossing_traffic_p{seed}", [0, 0], [24, 0], 0.4, obs)


def sliding_door():
    return scene("sliding_door", [0, 0], [9, 0], 0.4,
                 [box_wkt(4, 1, 5, 10), box_wkt(4, -10, 5, -1), moving({"wkt": box_wkt(4, -1, 5, 1)}, [[6, 0, 0], [8, 0, 3]])])


def corridor_niche():
    walls = [box_wkt(0, 1, 9, 3), box_wkt(11, 1, 20, 3), box_wkt(9, 2.2, 11, 3), box_wkt(0, -3, 20, -1)]
    return scene("corridor_niche", [-2, -2], [22, -2], 0.4,
                 walls + [moving({"wkt": box_wkt(24, -0.9, 25, 0.9)}, [[0, 0, 0], [36.25, -29, 0]])], [-6, -3, 26, 3])


def crossing_pedestrian():
    """(0,0) -> (10,0), r = 0.3: a pedestrian (R 0.3) crossing at x = 5 upwards at 1, on the
    straight path's spot at t = 5, then standing at (5, 5)."""
    return scene("crossing_pedestrian", [0, 0], [10, 0], 0.3, [moving({"circle": [5, -5, 0.3]}, [[0, 0, 0], [10, 0, 10]])])


def three_pedestrians_pillar():
    """(0,0) -> (12,0), r = 0.3, a pillar (R 1) on the straight line at x = 6, and three pedestrians:
    one crossing down at x = 4, one up at x = 8, one coming the other way along y = 1.2."""
    peds = [moving({"circle": [4, 6, 0.3]}, [[0, 0, 0], [10, 0, -12]]),
            moving({"circle": [8, -6, 0.3]}, [[1, 0, 0], [9, 0, 12]]),
            moving({"circle": [14, 1.2, 0.3]}, [[0, 0, 0], [16, -16, 0]])]
    return scene("three_pedestrians_pillar", [0, 0], [12, 0], 0.3, [{"circle": [6, 0, 1]}] + peds)


def named():
    return [crossing_pedestrian(), three_pedestrians_pillar(), sliding_door(), corridor_niche(),
            crossing_traffic(1), crossing_traffic(2)]


def gen(out, sizes, seeds):
    scenes = [(f"named", s) for s in named()] + [(str(n), field(n, k)) for n in sizes for k in range(1, seeds + 1)]
    for group, s in scenes:
        path = f"{out}/{s['name']}.json"
        with open(path, "w") as f:
            json.dump(s, f)
        print(group, path)


# ---- the hold at the goal ----

def t_end(scen):
    return max((o["motion"][-1][0] for o in scen["obstacles"] if isinstance(o, dict) and "motion" in o), default=0)


def hold(scen_path, wkt_in, wkt_out):
    """Appends (goal, T_end) when the path arrives before T_end: the robot stays at its goal."""
    with open(scen_path) as f:
        scen = json.load(f)
    text = open(wkt_in).read().strip()
    assert text.startswith("LINESTRING M (") and text.endswith(")"), text[:40]
    last_t = float(text[:-1].rsplit(",", 1)[-1].split()[-1])
    T = t_end(scen)
    if last_t < T:
        gx, gy = scen["goal"]
        text = text[:-1] + f", {float(gx)!r} {float(gy)!r} {float(T)!r})"
    with open(wkt_out, "w") as f:
        f.write(text + "\n")


# ---- one run, and the tables ----

def record(group, scen, label, planner, rc, report, valid, valid_hold, wall_ms):
    """A run of `psoplan plan` (report: its JSON) or of lattice_reference (its JSON line)."""
    try:
        with open(report) as f:
            text = f.read().strip()
        rep = json.loads(text.splitlines()[-1] if planner == "lattice" else text)
    except (OSError, ValueError, IndexError):
        rep = {}
    if planner == "lattice":
        status, arrival, ms = rep.get("status", "error"), rep.get("arrival"), rep.get("ms")
        extra = {"end": rep.get("end"), "nodes": rep.get("nodes"), "lattice_arrival": rep.get("lattice_arrival")}
    else:
        status, arrival, ms = rep.get("status", "error"), rep.get("arrival_time"), rep.get("time_ms")
        extra = {"lb": rep.get("static_lower_bound")}
        if rep.get("reason"):
            extra["reason"] = rep["reason"]
    print(json.dumps({"group": group, "scene": scen, "binary": label, "planner": planner, "rc": int(rc),
                      "status": status, "arrival": arrival, "ms": ms, "wall_ms": float(wall_ms),
                      "valid": valid == "valid", "valid_hold": valid_hold == "valid", **extra}))


def med(v):
    return statistics.median(v) if v else float("nan")


def pct(v, q):
    if not v:
        return float("nan")
    v = sorted(v)
    return v[min(len(v) - 1, math.ceil(q * len(v)) - 1)]


def fmt(x, d=3):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{d}f}"


def solved(run):
    return run is not None and run["status"] in ("ok", "timeout") and run["arrival"] is not None and run["valid_hold"]


def table(results):
    runs = [json.loads(line) for line in open(results) if line.strip()]
    by = {}
    for r in runs:
        by[(r["scene"], r["binary"], r["planner"])] = r
    scenes = {}
    for r in runs:
        scenes.setdefault(r["group"], [])
        if r["scene"] not in scenes[r["group"]]:
            scenes[r["group"]].append(r["scene"])
    pairs = list(dict.fromkeys((r["binary"], r["planner"]) for r in runs))  # every row kind, in run order
    best = {}
    for s in {r["scene"] for r in runs}:
        arr = [r["arrival"] for r in runs if r["scene"] == s and solved(r)]
        best[s] = min(arr) if arr else None
    lb = {}
    for r in runs:
        if r.get("lb") is not None:
            lb[r["scene"]] = r["lb"]
    order = [g for g in ("10", "50", "200", "500") if g in scenes] + [g for g in scenes if g not in ("10", "50", "200", "500")]
    print("| movers | binary | planner | scenes | plan known | solved (valid with hold) | not solved where a plan is known "
          "| of which ok but fail the hold | median arrival/best | max arrival/best | within 5 % | pso <= sipp (either solved) | pso earlier where sipp > 1.01 best or unsolved "
          "| median ms | p90 ms | max ms |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    growth = []
    for g in order:
        ss = scenes[g]
        known = [s for s in ss if best[s] is not None]
        for label, planner in pairs:
            if True:
                rs = [by.get((s, label, planner)) for s in ss]
                ok = [r for r in rs if solved(r)]
                held_off = sum(1 for r in rs if r and r["status"] in ("ok", "timeout") and r["arrival"] is not None
                               and not r["valid_hold"])
                nf = sum(1 for s, r in zip(ss, rs) if best[s] is not None and not solved(r))
                ratios = [r["arrival"] / best[r["scene"]] for r in ok]
                within = sum(1 for x in ratios if x <= 1.05)
                ms = [r["ms"] for r in rs if r and r["ms"] is not None]
                cmp_, earlier = "-", "-"
                if planner == "pso":
                    le = n_le = 0
                    gain = n_gain = 0
                    for s in known:
                        p, q = by.get((s, label, "pso")), by.get((s, label, "sipp"))
                        pa = p["arrival"] if solved(p) else math.inf
                        qa = q["arrival"] if solved(q) else math.inf
                        if pa < math.inf or qa < math.inf:  # both unsolved compare nothing
                            n_le += 1
                            le += pa <= qa
                        if qa > 1.01 * best[s]:  # unsolved counts as later
                            n_gain += 1
                            gain += pa < qa
                    cmp_, earlier = f"{le}/{n_le}", f"{gain}/{n_gain}"
                print(f"| {g} | {label} | {planner} | {len(ss)} | {len(known)} | {len(ok)} | {nf} | {held_off} | {fmt(med(ratios), 4)} "
                      f"| {fmt(max(ratios) if ratios else None, 4)} | {within}/{len(known)} | {cmp_} | {earlier} "
                      f"| {fmt(med(ms), 1)} | {fmt(pct(ms, 0.9), 1)} | {fmt(max(ms) if ms else None, 1)} |")
                if g in ("10", "50", "200", "500"):
                    growth.append((g, label, planner, f"{len(ok)}/{len(ss)}", med(ratios), med(ms),
                                   med([best[s] for s in known]), med([best[s] / lb[s] for s in known if s in lb])))
    print("\ngrowth with the number of movers (fields only; best = the earliest arrival valid with the hold):\n")
    print("| movers | binary | planner | solved | median best arrival | median best/LB | median arrival/best (solved) "
          "| median ms |")
    print("|---|---|---|---|---|---|---|---|")
    for g, label, planner, n, ratio, ms, b, blb in growth:
        print(f"| {g} | {label} | {planner} | {n} | {fmt(b)} | {fmt(blb, 4)} | {fmt(ratio, 4)} | {fmt(ms, 1)} |")
    print("\nper scene (LB: static_lower_bound, the static optimum / v; arrival; * = not solved with the hold, "
          "its status):\n")
    cols = pairs
    print("| scene | LB | best | " + " | ".join(f"{l} {p}" if p != "lattice" else l for l, p in cols) + " |")
    print("|---|---|---|" + "---|" * len(cols))
    for g in order:
        for s in scenes[g]:
            cells = []
            for c in cols:
                r = by.get((s, *c))
                if r is None:
                    cells.append("")
                elif solved(r):
                    cells.append(fmt(r["arrival"]))
                else:
                    why = r["status"] if not (r["status"] == "ok" and not r["valid_hold"]) else "ok, fails hold"
                    cells.append(f"* {why}" + (f" ({fmt(r['arrival'])})" if r.get("arrival") else ""))
            print(f"| {s} | {fmt(lb.get(s))} | {fmt(best[s])} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    cmd = sys.argv[1] if len(sys.argv) > 1 else ""
    if cmd == "gen":
        sizes = [int(x) for x in (sys.argv[3] if len(sys.argv) > 3 else "10 50 200 500").split()]
        gen(sys.argv[2], sizes, int(sys.argv[4]) if len(sys.argv) > 4 else 5)
    elif cmd == "hold":
        hold(*sys.argv[2:5])
    elif cmd == "record":
        record(*sys.argv[2:11])
    elif cmd == "table":
        table(sys.argv[2])
    else:
        sys.exit(__doc__)
