#!/usr/bin/env python3
"""Doors a hair either side of 2r (issue 33): scenes generated here, each planned by psoplan and
checked against an independent reference optimum written here.

The reference is a tangent graph over the grown features (vertex circles of radius r, circles of
R + r) searched by Dijkstra, in floating point, a segment or arc free at clearance >= r - 1e-13
scale. The generator decides exactly (rationals) whether each door is open: the reference is
told, so that its tolerance never opens a door narrower than 2r.

Prints a table by door width and feature pair: scenes, how many psoplan planned, and its
length against the reference (max relative excess), and the claims it made (optimal_proven).
  bench/doors.py [--psoplan build/cli/psoplan] [--planner visibility] [--quick]
"""
import argparse
import heapq
import json
import math
import os
import subprocess
import sys
import tempfile
from fractions import Fraction as F

TOL = 1e-13  # of the scene's scale: the reference's "touching is free"


# ---- geometry (floats) ----------------------------------------------------------------------

def sub(a, b): return (a[0] - b[0], a[1] - b[1])
def dot(a, b): return a[0] * b[0] + a[1] * b[1]
def cross(a, b): return a[0] * b[1] - a[1] * b[0]
def norm(a): return math.hypot(a[0], a[1])


def point_segment(p, a, b):
    d = sub(b, a)
    l2 = dot(d, d)
    t = 0.0 if l2 == 0 else max(0.0, min(1.0, dot(sub(p, a), d) / l2))
    return norm(sub(p, (a[0] + t * d[0], a[1] + t * d[1])))


def segments_cross(a, b, c, d):
    d1, d2 = cross(sub(b, a), sub(c, a)), cross(sub(b, a), sub(d, a))
    d3, d4 = cross(sub(d, c), sub(a, c)), cross(sub(d, c), sub(b, c))
    return d1 * d2 < 0 and d3 * d4 < 0


def segment_segment(a, b, c, d):
    if segments_cross(a, b, c, d):
        return 0.0
    return min(point_segment(a, c, d), point_segment(b, c, d), point_segment(c, a, b), point_segment(d, a, b))


def inside_convex(poly, p):
    n = len(poly)
    return all(cross(sub(poly[(i + 1) % n], poly[i]), sub(p, poly[i])) > 0 for i in range(n))


class Scene:
    def __init__(self, r, polygons, circles, bounds, scale, walls=()):
        self.r, self.polygons, self.circles, self.bounds = r, polygons, circles, bounds
        self.walls = list(walls)  # segments no path may come within r of (a closed door's chord)
        self.tol = TOL * scale

    def clearance_ok(self, a, b):
        r, tol = self.r, self.tol
        for poly in self.polygons:
            if inside_convex(poly, a) or inside_convex(poly, b):
                return False
            n = len(poly)
            for i in range(n):
                if segment_segment(a, b, poly[i], poly[(i + 1) % n]) < r - tol:
                    return False
        for (c, R) in self.circles:
            if point_segment(c, a, b) < R + r - tol:
                return False
        for (w0, w1) in self.walls:
            if segment_segment(a, b, w0, w1) < r - tol:
                return False
        if self.bounds:
            x0, y0, x1, y1 = self.bounds
            for p in (a, b):
                if p[0] < x0 + r - tol or p[0] > x1 - r + tol or p[1] < y0 + r - tol or p[1] > y1 - r + tol:
                    return False
        return True

    def disks(self):
        """The circles a shortest path may turn round: (centre, radius)."""
        out = [(c, R + self.r) for (c, R) in self.circles]
        for poly in self.polygons:
            out += [(v, self.r) for v in poly]
        return out


def tangents(c1, r1, o1, c2, r2, o2):
    """Lines leaving circle 1 (turning o1: +1 counter-clockwise) towards circle 2 (o2): the
    centres on the travel direction's left at o * radius. [(P1, P2)]."""
    d = sub(c2, c1)
    L = norm(d)
    k = o2 * r2 - o1 * r1
    if L == 0 or abs(k) > L * (1 + 1e-15):
        return []
    alpha = math.atan2(d[1], d[0])
    beta = math.acos(max(-1.0, min(1.0, k / L)))
    out = []
    for phi in {alpha + beta, alpha - beta}:
        n = (math.cos(phi), math.sin(phi))
        t = (n[1], -n[0])
        p1 = (c1[0] - o1 * r1 * n[0], c1[1] - o1 * r1 * n[1])
        p2 = (c2[0] - o2 * r2 * n[0], c2[1] - o2 * r2 * n[1])
        if dot(sub(p2, p1), t) >= -1e-12 * (L + 1):
            out.append((p1, p2))
    return out


def reference_length(scene, s, g):
    """The shortest path's length for the disk (None: no path)."""
    disks = scene.disks()
    arrivals, departures = {}, {}  # (disk, o) -> [(angle, point, node)]
    edges = {}
    nodes = ["s", "g"]

    def node_for(point):
        nodes.append(point)
        return len(nodes) - 1

    def add(u, v, w):
        edges.setdefault(u, []).append((v, w))

    ends = [("s", s), ("g", g)]
    if scene.clearance_ok(s, g):
        add("s", "g", norm(sub(g, s)))
    for i, (c, R) in enumerate(disks):
        for o in (1, -1):
            for name, p in ends:
                # s -> disk (arrive), disk -> g (depart)
                if name == "s":
                    for (p1, p2) in tangents(p, 0.0, 1, c, R, o):
                        if scene.clearance_ok(p1, p2):
                            v = node_for(p2)
                            add("s", v, norm(sub(p2, p1)))
                            arrivals.setdefault((i, o), []).append((p2, v))
                else:
                    for (p1, p2) in tangents(c, R, o, p, 0.0, 1):
                        if scene.clearance_ok(p1, p2):
                            u = node_for(p1)
                            add(u, "g", norm(sub(p2, p1)))
                            departures.setdefault((i, o), []).append((p1, u))
            for j, (c2, R2) in enumerate(disks):
                if j == i:
                    continue
                for o2 in (1, -1):
                    for (p1, p2) in tangents(c, R, o, c2, R2, o2):
                        if scene.clearance_ok(p1, p2):
                            u, v = node_for(p1), node_for(p2)
                            add(u, v, norm(sub(p2, p1)))
                            departures.setdefault((i, o), []).append((p1, u))
                            arrivals.setdefault((j, o2), []).append((p2, v))
    # arcs: from each arrival to each departure on the same disk, turning o, if free
    for (i, o), arr in arrivals.items():
        c, R = disks[i]
        for (pa, u) in arr:
            a0 = math.atan2(pa[1] - c[1], pa[0] - c[0])
            for (pd, v) in departures.get((i, o), []):
                a1 = math.atan2(pd[1] - c[1], pd[0] - c[0])
                sweep = (a1 - a0) % (2 * math.pi) if o == 1 else (a0 - a1) % (2 * math.pi)
                if sweep > 2 * math.pi - 1e-12:
                    sweep = 0.0
                if arc_free(scene, c, R, a0, o * sweep, i):
                    add(u, v, R * sweep)
    # Dijkstra
    best = {"s": 0.0}
    heap = [(0.0, 0, "s")]
    count = 1
    while heap:
        d, _, u = heapq.heappop(heap)
        if u == "g":
            return d
        if d > best.get(u, math.inf):
            continue
        for v, w in edges.get(u, []):
            nd = d + w
            if nd < best.get(v, math.inf):
                best[v] = nd
                heapq.heappush(heap, (nd, count, v))
                count += 1
    return None


def arc_free(scene, c, R, a0, sweep, disk):
    # (a crossing of a closed door's chord goes deep within r near the crossing: samples 0.02
    # rad apart find it)
    mid = (c[0] + R * math.cos(a0 + sweep / 2), c[1] + R * math.sin(a0 + sweep / 2))
    if not scene.clearance_ok(mid, mid):
        return False
    steps = max(2, int(abs(sweep) / 0.02) + 1)
    pts = [(c[0] + R * math.cos(a0 + sweep * k / steps), c[1] + R * math.sin(a0 + sweep * k / steps)) for k in range(steps + 1)]
    return all(scene.clearance_ok(p, p) for p in pts)


# ---- the door family ----------------------------------------------------------------------------

DIRECTIONS = {"0": (F(1), F(0)), "3-4-5": (F(3, 5), F(4, 5)), "5-12-13": (F(5, 13), F(12, 13))}


def rounded(p):
    return (float(p[0]), float(p[1]))


def feature(kind, p, u, side, size):
    """A feature whose point nearest the door is p, on the door's `side` (-1: before p along u)."""
    ux, uy = u
    vx, vy = -uy, ux
    back = lambda t: (p[0] + side * t * ux, p[1] + side * t * uy)
    if kind == "vertex":
        b1, b2 = back(size), back(size)
        pts = [p, (b1[0] + size * vx, b1[1] + size * vy), (b2[0] - size * vx, b2[1] - size * vy)]
    elif kind == "edge":
        b = back(size)
        pts = [(p[0] + size * vx, p[1] + size * vy), (p[0] - size * vx, p[1] - size * vy),
               (b[0] - size * vx, b[1] - size * vy), (b[0] + size * vx, b[1] + size * vy)]
    elif kind == "circle":
        return ("circle", (p[0] + side * size * ux, p[1] + side * size * uy), size)
    else:
        raise ValueError(kind)
    pts = [rounded(q) for q in pts]
    if cross(sub(pts[1], pts[0]), sub(pts[2], pts[0])) < 0:
        pts.reverse()
    return ("polygon", pts)


def exact_gap_open(fa, fb, r):
    """Is the door at least 2r wide, decided in rationals (circles: squared comparisons)?"""
    def pieces(f):
        if f[0] == "circle":
            return [("c", tuple(F(x) for x in f[1]), F(f[2]))]
        pts = [tuple(F(x) for x in q) for q in f[1]]
        return [("s", pts[i], pts[(i + 1) % len(pts)]) for i in range(len(pts))]

    def seg_point2(p, a, b):
        d = (b[0] - a[0], b[1] - a[1])
        w = (p[0] - a[0], p[1] - a[1])
        l2 = d[0] ** 2 + d[1] ** 2
        t = min(F(1), max(F(0), (w[0] * d[0] + w[1] * d[1]) / l2))
        q = (a[0] + t * d[0] - p[0], a[1] + t * d[1] - p[1])
        return q[0] ** 2 + q[1] ** 2

    two_r = 2 * F(r)
    for a in pieces(fa):
        for b in pieces(fb):
            if a[0] == "c" and b[0] == "c":
                d2 = (a[1][0] - b[1][0]) ** 2 + (a[1][1] - b[1][1]) ** 2
                if d2 < (a[2] + b[2] + two_r) ** 2:
                    return False
            elif a[0] == "c" or b[0] == "c":
                c, s = (a, b) if a[0] == "c" else (b, a)
                if seg_point2(c[1], s[1], s[2]) < (c[2] + two_r) ** 2:
                    return False
            else:
                d2 = min(seg_point2(a[1], b[1], b[2]), seg_point2(a[2], b[1], b[2]),
                         seg_point2(b[1], a[1], a[2]), seg_point2(b[2], a[1], a[2]))
                if d2 < two_r ** 2:
                    return False
    return True


def scenes(quick):
    r = 0.625  # 2r = 1.25: Pythagorean offsets of it are exact doubles
    scale = 10.0
    widths = [("2r", 0), ("2r-1e-12s", -1e-12 * scale), ("2r+1e-12s", 1e-12 * scale), ("2r-1e-9s", -1e-9 * scale),
              ("2r+1e-9s", 1e-9 * scale), ("2r-1e-6", -1e-6), ("2r+1e-6", 1e-6), ("2r-1e-3", -1e-3), ("2r+1e-3", 1e-3)]
    pairs = [("vertex", "vertex"), ("vertex", "edge"), ("vertex", "circle"), ("edge", "circle"), ("circle", "circle"),
             ("edge", "edge")]
    angles = [5, 30, 60] if not quick else [30]
    tilts = list(DIRECTIONS) if not quick else ["3-4-5"]
    for wname, delta in widths:
        for (ka, kb) in pairs:
            for tilt in tilts:
                u = DIRECTIONS[tilt]
                uf = (float(u[0]), float(u[1]))
                half = (F(2 * r) + F(delta)) / 2
                pa = rounded((-half * u[0], -half * u[1]))
                pb = rounded((half * u[0], half * u[1]))
                fa = feature(ka, pa, uf, -1, 2.0)
                fb = feature(kb, pb, uf, 1, 2.0)
                for detour in (True, False):
                  # no detour: a wall from each feature's back out past the bounds
                  walls = [] if detour else [wall(pa, uf, -1), wall(pb, uf, 1)]
                  bounds = None if detour else (-15.0, -15.0, 15.0, 15.0)
                  for angle in angles:
                    th = math.radians(angle)
                    v = (-uf[1], uf[0])
                    direction = (math.cos(th) * v[0] + math.sin(th) * uf[0], math.cos(th) * v[1] + math.sin(th) * uf[1])
                    D = 6.0
                    s = (-D * direction[0], -D * direction[1])
                    g = (D * direction[0], D * direction[1])
                    yield {"width": wname, "pair": f"{ka}-{kb}", "tilt": tilt, "angle": angle, "r": r, "scale": scale,
                           "features": [fa, fb] + walls, "bounds": bounds, "detour": detour, "start": s, "goal": g,
                           "open": exact_gap_open(fa, fb, r)}


def wall(p, u, side):
    """A long bar from 1.5 behind p (inside the feature) out to 60 along side * u, 1 thick."""
    vx, vy = -u[1], u[0]
    a = (p[0] + side * 1.5 * u[0], p[1] + side * 1.5 * u[1])
    b = (p[0] + side * 60 * u[0], p[1] + side * 60 * u[1])
    pts = [rounded((q[0] + k * 0.5 * vx, q[1] + k * 0.5 * vy)) for q, k in ((a, 1), (a, -1), (b, -1), (b, 1))]
    if cross(sub(pts[1], pts[0]), sub(pts[2], pts[0])) < 0:
        pts.reverse()
    return ("polygon", pts)


def scenario_json(sc):
    obstacles = []
    for f in sc["features"]:
        if f[0] == "circle":
            obstacles.append({"circle": [f[1][0], f[1][1], f[2]]})
        else:
            pts = f[1] + [f[1][0]]
            obstacles.append("POLYGON((" + ", ".join(f"{x!r} {y!r}" for x, y in pts) + "))")
    out = {"name": "door", "start": list(sc["start"]), "goal": list(sc["goal"]), "robot_radius": sc["r"],
           "obstacles": obstacles}
    if sc["bounds"]:
        out["bounds"] = list(sc["bounds"])
    return out


def reference_of(sc):
    polys = [f[1] for f in sc["features"] if f[0] == "polygon"]
    circles = [(f[1], f[2]) for f in sc["features"] if f[0] == "circle"]
    # a closed door (decided exactly): its chord is a wall, so that the reference's tolerance
    # never lets a path through
    walls = [] if sc["open"] else [door_chord(sc["features"][:2])]
    scene = Scene(sc["r"], polys, circles, sc["bounds"], sc["scale"], walls)
    return reference_length(scene, sc["start"], sc["goal"])


def door_chord(features):
    """The segment between the two features' nearest points (floats: it only blocks)."""
    def points(f):
        if f[0] == "circle":
            return None
        return f[1]
    best = None
    pa, pb = points(features[0]), points(features[1])
    ca = features[0] if pa is None else None
    cb = features[1] if pb is None else None
    cand_a = pa if pa else [ca[1]]
    cand_b = pb if pb else [cb[1]]
    for p in cand_a:
        for q in cand_b:
            d = norm(sub(p, q))
            if best is None or d < best[0]:
                best = (d, p, q)
    _, p, q = best
    # from circle centres, the chord runs from the circle's surface
    if ca:
        t = ca[2] / norm(sub(q, p)); p = (p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]))
    if cb:
        t = cb[2] / norm(sub(p, q)); q = (q[0] + t * (p[0] - q[0]), q[1] + t * (p[1] - q[1]))
    return (p, q)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--psoplan", default=os.path.join(os.path.dirname(__file__), "..", "build", "cli", "psoplan"))
    ap.add_argument("--planner", default="visibility")
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args()
    rows = {}
    with tempfile.TemporaryDirectory() as tmp:
        for sc in scenes(a.quick):
            path = os.path.join(tmp, "door.json")
            with open(path, "w") as f:
                json.dump(scenario_json(sc), f)
            report = os.path.join(tmp, "report.json")
            subprocess.run([a.psoplan, "plan", path, "--planner", a.planner, "--json", report],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            rep = json.load(open(report)) if os.path.exists(report) else {}
            ref = reference_of(sc)
            key = (sc["width"], sc["pair"], "detour" if sc["detour"] else "only the door")
            row = rows.setdefault(key, {"n": 0, "ok": 0, "worse": 0, "excess": 0.0, "unproven": 0, "no_path": 0})
            row["n"] += 1
            if ref is None:
                row["ref_none"] = row.get("ref_none", 0) + 1
            if rep.get("status") == "ok" and rep.get("valid"):
                row["ok"] += 1
                excess = rep["length"] / ref - 1 if ref else math.inf
                row["excess"] = max(row["excess"], excess)
                row["worse"] += excess > 1e-8
                row["unproven"] += rep.get("optimal_proven") is False
            else:
                row["no_path"] += 1
            os.remove(report) if os.path.exists(report) else None
    print("| width | pair | route | scenes | reference: no path | planned | longer than the reference (> 1e-8) | max excess | flagged unproven | not planned |")
    print("|---|---|---|---:|---:|---:|---:|---:|---:|---:|")
    for (w, p, d), row in rows.items():
        print(f"| {w} | {p} | {d} | {row['n']} | {row.get('ref_none', 0)} | {row['ok']} | {row['worse']} | {row['excess']:.2e} | {row['unproven']} | {row['no_path']} |")


if __name__ == "__main__":
    sys.exit(main())
