#!/usr/bin/env python3
"""The door family of issue 33, item 1: doors a hair either side of 2r, generated here, each planned
by `psoplan plan --planner visibility` and checked against a reference optimum written here alone.

The family. A door is the gap between two features, A and B, across the door's axis u (A on the -u
side, B on the +u side); the robot passes along v (u turned +90 degrees). Features: a vertex (the tip
of a thin wedge), an edge (the face of a rectangle, perpendicular to u: the door is between B and the
face's line), a circle, and the bounds (B only: the bounds side x = w/2, which the whole disk must stay
inside of). Widths w: 2r, 2r +- 1e-12 s, 2r +- 1e-9 s (s = 16, the bounds' half-width), 2r +- 1e-6,
2r +- 1e-3, for r = U = 223925/2^18 (0.854) and for a point robot (r = 0: features touching at one
point, overlapping, or a hair apart; two circles touching at one point are the "r = 0 through the
tangency point" case). Tilts: u = (1, 0), (3/5, 4/5), (5/13, 12/13) (bounds pairs: (1, 0) only).
Routes: "V" bends round A through the door, arriving at A at the approach angle from v (4.98, 30.51,
59.49 degrees: rational cosines) and leaving at its mirror image; "S" bends round A, then round B.
Kinds: "detour" (each feature has a finite tail behind it: a longer way round exists) and "only the
door" (the tails run out through the bounds). Every coordinate is an exact double (asserted), and
each door's width is checked in rationals against its label: w - 2r is the multiple of 65 * 2^-48
nearest the label's offset, of its sign (1e-12 s: 1.5932e-11), and the features are exactly that
far apart (or overlap by that much).

The reference. A tangent graph over the grown features (vertex circles of radius r, circles of R + r)
with arcs, searched by Dijkstra in floating point: a piece is free when its clearance is >= r - 1e-13 s
(r = 0: when it enters no obstacle deeper than 1e-13 s). Whether the door is open (w >= 2r) is decided
exactly here; a closed door's axis is a wall no reference piece may touch, so that the tolerance never
opens a door narrower than 2r. Where the route through the door is the shortest path by construction
(V: an open door; S: a door exactly 2r wide) it is written exactly as a WKT curve (the witness), its
length known in closed form: the reference must find that length, and `psoplan validate` must accept
the witness on an open door and refuse it on a closed one.

The check (--check), per scene, with L* the reference's shortest length:
  - L* exists: psoplan returns status ok and a path that `psoplan validate` accepts, of length
    <= L* (1 + 1e-8); a valid path shorter than L* (1 - 1e-9) means the reference is wrong.
  - no L* (a closed door, the only route): psoplan returns no path.
  A "false claim" is a length above L* (1 + 1e-8) on a report that claims the optimum (visibility's
  report claims it unless it says "optimal_proven": false). Exit 0 when no scene fails, else 1.
Without --check: a markdown table by radius, width, feature pair and route kind.
  door_family.py --psoplan PSOPLAN [--check] [--quick] [--jobs 2] [--only TEXT] [--keep DIR]
"""
import argparse
import heapq
import json
import math
import multiprocessing
import os
import subprocess
import sys
import tempfile
import time
from fractions import Fraction as F

SCALE = 16  # the scene's scale: bounds [-16, 16]^2; the labels' "s"
TOL = 1e-13 * SCALE  # the reference's "touching is free"
# The unit of every size and of r: 223925 = 5^2 * 13^2 * 53, so that U / (h c) is an integer for every
# approach denominator h (265, 3445, 65, 13, 5) times tilt denominator c (1, 5, 13) used together:
# every point of the scenes is dyadic, an exact double.
U = F(5 ** 2 * 13 ** 2 * 53, 2 ** 18)
QUANTUM = 65 * F(1, 2 ** 48)  # door offsets w - 2r are multiples of this: points below 16 stay exact
RADII = {"r": U, "r=0": F(0)}
WIDTHS = [("2r", 0.0), ("2r-1e-12s", -1e-12 * SCALE), ("2r+1e-12s", 1e-12 * SCALE), ("2r-1e-9s", -1e-9 * SCALE),
          ("2r+1e-9s", 1e-9 * SCALE), ("2r-1e-6", -1e-6), ("2r+1e-6", 1e-6), ("2r-1e-3", -1e-3), ("2r+1e-3", 1e-3)]
TILTS = {"0": (1, 0, 1), "3-4-5": (3, 4, 5), "5-12-13": (5, 12, 13)}  # u = (a/c, b/c)
# approach angles from the door's normal v, exact: (cos, sin) = (p/h, q/h) (4.98, 30.51, 59.49 degrees),
# and a rational direction between 0 and each (for the witness's arcs round an edge's corners)
ANGLES = {5: ((264, 23, 265), (3444, 83, 3445)), 30: ((56, 33, 65), (12, 5, 13)), 60: ((33, 56, 65), (4, 3, 5))}
V_PAIRS = [("vertex", "vertex"), ("vertex", "edge"), ("edge", "vertex"), ("vertex", "circle"), ("circle", "vertex"),
           ("edge", "circle"), ("circle", "edge"), ("circle", "circle"), ("edge", "edge"),
           ("vertex", "bounds"), ("edge", "bounds"), ("circle", "bounds")]
S_PAIRS = [("vertex", "vertex"), ("vertex", "edge"), ("vertex", "circle"), ("edge", "edge"), ("edge", "circle"),
           ("circle", "circle")]
KINDS = ["detour", "only the door"]
D_APPROACH = 5 * U  # start and goal lie this far from where the route meets the door's features
EXCESS = 1e-8  # psoplan's length may exceed L* by this much (relative)
SHORT = 1e-9  # below L* (1 - SHORT) the reference is wrong
FEATURES = ["vertex", "edge", "circle", "bounds"]

# ---- the family, built exactly ------------------------------------------------------------------


def exact_double(x):
    f = float(x)
    assert F(f) == x, f"not an exact double: {x}"
    return f


def width_offset(value):
    """The offset w - 2r: the multiple of QUANTUM nearest value, of value's sign."""
    d = round(F(value) / QUANTUM) * QUANTUM
    assert (d > 0) == (value > 0) and (d < 0) == (value < 0) and abs(d - F(value)) <= QUANTUM / 2
    return d


class Frame:
    """Local coordinates (alpha along u, beta along v) to the plane, exactly."""

    def __init__(self, tilt):
        a, b, c = TILTS[tilt]
        self.u = (F(a, c), F(b, c))
        self.v = (-self.u[1], self.u[0])

    def at(self, alpha, beta):
        return (alpha * self.u[0] + beta * self.v[0], alpha * self.u[1] + beta * self.v[1])


def feature(kind, side, half, frame):
    """Feature `kind` on `side` (-1: A, +1: B) of the door whose axis points are alpha = side * half,
    exactly: ("polygon", [points]) or ("circle", centre, R)."""
    s = side
    if kind == "vertex":  # a wedge, half-angle atan(1/2), 8U deep
        local = [(s * half, 0), (s * (half + 8 * U), 4 * U), (s * (half + 8 * U), -4 * U)]
        return ("polygon", [frame.at(*p) for p in local])
    if kind == "edge":  # a rectangle whose face (2U long) is perpendicular to u
        local = [(s * half, U), (s * half, -U), (s * (half + 8 * U), -U), (s * (half + 8 * U), U)]
        return ("polygon", [frame.at(*p) for p in local])
    if kind == "circle":
        R = 2 * U
        return ("circle", frame.at(s * (half + R), 0), R)
    raise ValueError(kind)


def tail(side, only_door, frame):
    """A bar behind a feature, along side * u: 3U to 12U (a way round exists) or out through the bounds."""
    far = 30 * U if only_door else 12 * U
    local = [(side * 3 * U, U / 2), (side * 3 * U, -U / 2), (side * far, -U / 2), (side * far, U / 2)]
    return ("polygon", [frame.at(*p) for p in local])


def ccw(pts):
    area = sum(pts[i][0] * pts[(i + 1) % len(pts)][1] - pts[(i + 1) % len(pts)][0] * pts[i][1] for i in range(len(pts)))
    return pts if area > 0 else pts[::-1]


def support(ob, u):
    """(min, max) of p . u over the obstacle, exactly."""
    if ob[0] == "circle":
        c = ob[1][0] * u[0] + ob[1][1] * u[1]
        return (c - ob[2], c + ob[2])
    vals = [p[0] * u[0] + p[1] * u[1] for p in ob[1]]
    return (min(vals), max(vals))


def on_boundary(ob, p):
    if ob[0] == "circle":
        return (p[0] - ob[1][0]) ** 2 + (p[1] - ob[1][1]) ** 2 == ob[2] ** 2
    pts = ob[1]
    for i in range(len(pts)):
        a, b = pts[i], pts[(i + 1) % len(pts)]
        cr = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
        dt = (p[0] - a[0]) * (b[0] - a[0]) + (p[1] - a[1]) * (b[1] - a[1])
        if cr == 0 and 0 <= dt <= (b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2:
            return True
    return False


def strictly_inside(ob, p):
    if ob[0] == "circle":
        return (p[0] - ob[1][0]) ** 2 + (p[1] - ob[1][1]) ** 2 < ob[2] ** 2
    pts = ccw(ob[1])
    return all((pts[(i + 1) % len(pts)][0] - pts[i][0]) * (p[1] - pts[i][1])
               - (pts[(i + 1) % len(pts)][1] - pts[i][1]) * (p[0] - pts[i][0]) > 0 for i in range(len(pts)))


def verify_door(fa, fb, bound_x, frame, half, w):
    """The door's width is exactly w, checked in rationals: A and B are separated along u by exactly w
    (so no two of their points are closer than w when w >= 0), and two points at distance |w| are
    exhibited on their boundaries (the door points); when w < 0, A's door point is strictly inside B
    (or beyond the bounds side)."""
    u = frame.u
    pa, pb = frame.at(-half, 0), frame.at(half, 0)
    a_max = support(fa, u)[1]
    b_min = support(fb, u)[0] if fb is not None else bound_x  # bounds: the side x = bound_x, u = (1, 0)
    assert b_min - a_max == w, (b_min - a_max, w)
    assert on_boundary(fa, pa)
    if fb is not None:
        assert on_boundary(fb, pb)
    else:
        assert u == (1, 0) and pb[0] == bound_x
    assert (pb[0] - pa[0]) ** 2 + (pb[1] - pa[1]) ** 2 == w * w
    if w < 0:
        assert strictly_inside(fb, pa) if fb is not None else pa[0] > bound_x


def turn_of(kind, side, which, half, r):
    """The centre (local) and radius of the route's turn at a feature; an edge's turn is at the corner
    of its face on `which` side (-1 lower, +1 upper)."""
    if kind == "vertex":
        return (side * half, F(0)), r
    if kind == "edge":
        return (side * half, which * U), r
    if kind == "circle":
        return (side * (half + 2 * U), F(0)), 2 * U + r
    raise ValueError(kind)


def route(shape, ka, kb, r, half, angle, frame):
    """Start, goal, and the witness: the route through the door as exact pieces [("line", p, q) |
    ("arc", p, m, q)] (None where psoplan validate cannot judge it) and its length where it is the
    shortest path (else None). V: round A alone, arriving at A at the approach angle from the door's
    normal v and leaving at its mirror image; the shortest path whenever the door is open. S: round A
    (counter-clockwise) then round B (clockwise), leaving parallel to the arrival; the shortest path
    when the door is exactly 2r wide (then it passes the door's one free point tangentially), and not
    a path when the door is narrower. Local coordinates: alpha along u, beta along v."""
    (p, q, h), (p2, q2, h2) = ANGLES[angle]
    cs, sn, cm, sm = F(p, h), F(q, h), F(p2, h2), F(q2, h2)
    theta = math.atan2(q, p)
    w = 2 * half
    d_in = (sn, cs)  # v turned clockwise by the angle
    ca, rho_a = turn_of(ka, -1, -1, half, r)
    # counter-clockwise round A (its centre on the left): the point is centre + rho * right(d)
    t_in = (ca[0] + rho_a * cs, ca[1] - rho_a * sn)
    s = (t_in[0] - D_APPROACH * d_in[0], t_in[1] - D_APPROACH * d_in[1])
    end_a = (ca[0] + rho_a, ca[1])  # where A's turn heads along v
    pieces = [("line", s, t_in), ("arc", t_in, (ca[0] + rho_a * cm, ca[1] - rho_a * sm), end_a)]
    length = 2 * float(D_APPROACH) + theta * float(rho_a)
    if shape == "V":
        d_out = (-sn, cs)
        cb, rho_b = turn_of(ka, -1, 1, half, r)
        start_b = (cb[0] + rho_b, cb[1])
        t_out = (cb[0] + rho_b * cs, cb[1] + rho_b * sn)
        pieces += [("line", end_a, start_b), ("arc", start_b, (cb[0] + rho_b * cm, cb[1] + rho_b * sm), t_out)]
        length += theta * float(rho_b) + (float(2 * U) if ka == "edge" else 0)
        shortest = w >= 2 * r
    else:
        d_out = d_in
        cb, rho_b = turn_of(kb, 1, 1, half, r)
        pinch_a, pinch_b = (-half + r, F(0)), (half - r, F(0))  # A's and B's offsets on the door's axis
        start_b = (cb[0] - rho_b, cb[1])  # clockwise round B (its centre on the right)
        t_out = (cb[0] - rho_b * cs, cb[1] + rho_b * sn)
        pieces += [("line", end_a, pinch_a), ("line", pinch_a, pinch_b), ("line", pinch_b, start_b),
                   ("arc", start_b, (cb[0] - rho_b * cm, cb[1] + rho_b * sm), t_out)]
        length += theta * float(rho_b) + sum(float(U) for k in (ka, kb) if k == "edge")
        shortest = w == 2 * r
        if w > 2 * r:
            pieces = None  # the route crossing the door's gap along u is a path, but no optimum to check
    g = (t_out[0] + D_APPROACH * d_out[0], t_out[1] + D_APPROACH * d_out[1])
    if pieces is not None:
        pieces.append(("line", t_out, g))
        if r == 0:  # no arcs round points; validate does not judge a point robot's arcs round circles
            if "circle" in ((ka,) if shape == "V" else (ka, kb)):
                pieces = None
            else:
                pieces = [("line", pc[1], pc[-1]) for pc in pieces]
    if pieces is not None:
        pieces = [pc for pc in pieces if pc[1] != pc[-1]]  # no pieces of length 0
        pieces = [(pc[0],) + tuple(frame.at(*pt) for pt in pc[1:]) for pc in pieces]
    return frame.at(*s), frame.at(*g), pieces, length if shortest else None


def witness_wkt(pieces):
    def pts(ps):
        return ", ".join(f"{exact_double(x)!r} {exact_double(y)!r}" for x, y in ps)
    if all(pc[0] == "line" for pc in pieces):
        return "LINESTRING(" + pts([pieces[0][1]] + [pc[2] for pc in pieces]) + ")"
    out = []
    for pc in pieces:
        out.append(("(" if pc[0] == "line" else "CIRCULARSTRING(") + pts(pc[1:]) + ")")
    return "COMPOUNDCURVE(" + ", ".join(out) + ")"


def family(quick):
    """Every scene, as a dict of floats (each number checked to be the exact value built)."""
    combos = []
    for shape, pairs in (("V", V_PAIRS), ("S", S_PAIRS)):
        for i, (ka, kb) in enumerate(pairs):
            tilts = ["0"] if kb == "bounds" else list(TILTS)
            for j, tilt in enumerate(tilts):
                for k, angle in enumerate(ANGLES):
                    if quick:  # every pair, one tilt and one angle each, cycling through both
                        if j != i % len(tilts) or k != (i + j + (shape == "S")) % len(ANGLES):
                            continue
                    combos.append((shape, ka, kb, tilt, angle))
    for rname, r in RADII.items():
        for wname, value in WIDTHS:
            w = 2 * r + width_offset(value)
            half = w / 2
            for shape, ka, kb, tilt, angle in combos:
                frame = Frame(tilt)
                fa = feature(ka, -1, half, frame)
                fb = feature(kb, 1, half, frame) if kb != "bounds" else None
                bound_x = half if kb == "bounds" else None
                verify_door(fa, fb, bound_x, frame, half, w)
                s, g, witness, length = route(shape, ka, kb, r, half, angle, frame)
                for kind in KINDS:
                    only = kind == "only the door"
                    obstacles = [fa, tail(-1, only, frame)]
                    if fb is not None:
                        obstacles += [fb, tail(1, only, frame)]
                    # the tails lie behind their features, more than 2r from the other side along u
                    assert support(obstacles[1], frame.u)[1] < half - 2 * r
                    if fb is not None:
                        assert support(obstacles[3], frame.u)[0] > -half + 2 * r
                    bounds = [F(-SCALE), F(-SCALE), bound_x if bound_x is not None else F(SCALE), F(SCALE)]
                    pair = "-".join(sorted((ka, kb), key=FEATURES.index))
                    name = f"{rname}/{wname}/{ka}-{kb}/{shape}/{tilt}/{angle}/{kind}"
                    chord = frame.at(-(abs(half) + U / 4), 0), frame.at(abs(half) + U / 4, 0)
                    yield {"id": name, "radius": rname, "width": wname, "pair": pair, "order": f"{ka}-{kb}",
                           "shape": shape, "tilt": tilt, "angle": angle, "kind": kind, "r": exact_double(r),
                           "w": float(w), "open": w >= 2 * r,
                           "analytic": length,  # the witness's length where it is the shortest path
                           "witness": witness_wkt(witness) if witness else None,
                           "start": tuple(exact_double(x) for x in s), "goal": tuple(exact_double(x) for x in g),
                           "obstacles": [floats(ob) for ob in obstacles],
                           "bounds": [exact_double(x) for x in bounds],
                           "chord": [tuple(float(x) for x in p) for p in chord]}


def floats(ob):
    if ob[0] == "circle":
        return ("circle", (exact_double(ob[1][0]), exact_double(ob[1][1])), exact_double(ob[2]))
    return ("polygon", [(exact_double(x), exact_double(y)) for x, y in ccw(ob[1])])


def scenario_json(sc):
    obstacles = []
    for ob in sc["obstacles"]:
        if ob[0] == "circle":
            obstacles.append({"circle": [ob[1][0], ob[1][1], ob[2]]})
        else:
            pts = ob[1] + [ob[1][0]]
            obstacles.append("POLYGON((" + ", ".join(f"{x!r} {y!r}" for x, y in pts) + "))")
    return {"name": sc["id"].replace("/", "_").replace(" ", "_"), "start": list(sc["start"]), "goal": list(sc["goal"]),
            "robot_radius": sc["r"], "bounds": sc["bounds"], "obstacles": obstacles}


# ---- the reference (floats) -------------------------------------------------------------------------

TWO_PI = 2 * math.pi


def sub(a, b): return (a[0] - b[0], a[1] - b[1])
def dot(a, b): return a[0] * b[0] + a[1] * b[1]
def cross(a, b): return a[0] * b[1] - a[1] * b[0]
def norm(a): return math.hypot(a[0], a[1])


def point_segment(p, a, b):
    d = sub(b, a)
    l2 = dot(d, d)
    t = 0.0 if l2 == 0 else max(0.0, min(1.0, dot(sub(p, a), d) / l2))
    return norm(sub(p, (a[0] + t * d[0], a[1] + t * d[1])))


def segment_segment(a, b, c, d):
    d1, d2 = cross(sub(b, a), sub(c, a)), cross(sub(b, a), sub(d, a))
    d3, d4 = cross(sub(d, c), sub(a, c)), cross(sub(d, c), sub(b, c))
    if d1 * d2 < 0 and d3 * d4 < 0:
        return 0.0
    return min(point_segment(a, c, d), point_segment(b, c, d), point_segment(c, a, b), point_segment(d, a, b))


class Arc:
    """The arc of circle (c, rho) from angle a0, turning o (+1 counter-clockwise), through sweep >= 0."""

    def __init__(self, c, rho, a0, o, sweep):
        self.c, self.rho, self.a0, self.o, self.sweep = c, rho, a0, o, sweep

    def point(self, t):
        phi = self.a0 + self.o * t
        return (self.c[0] + self.rho * math.cos(phi), self.c[1] + self.rho * math.sin(phi))

    def t_of(self, phi):
        """The arc parameter of direction phi (in [0, 2 pi))."""
        return (self.o * (phi - self.a0)) % TWO_PI

    def in_span(self, phi):
        return self.t_of(phi) <= self.sweep

    def ends(self):
        return self.point(0.0), self.point(self.sweep)

    def point_distance(self, q):
        d = sub(q, self.c)
        L = norm(d)
        if L > 0 and self.in_span(math.atan2(d[1], d[0])):
            return abs(L - self.rho)
        p0, p1 = self.ends()
        return min(norm(sub(q, p0)), norm(sub(q, p1)))

    def segment_distance(self, a, b):
        c, rho = self.c, self.rho
        d = sub(b, a)
        l2 = dot(d, d)
        w = sub(a, c)
        if l2 > 0:  # crossings of the segment and the circle, on the arc
            B = dot(w, d)
            C = dot(w, w) - rho * rho
            disc = B * B - l2 * C
            if disc >= 0:
                sq = math.sqrt(disc)
                for s in ((-B - sq) / l2, (-B + sq) / l2):
                    if 0 <= s <= 1:
                        p = (a[0] + s * d[0] - c[0], a[1] + s * d[1] - c[1])
                        if self.in_span(math.atan2(p[1], p[0])):
                            return 0.0
        p0, p1 = self.ends()
        best = min(point_segment(p0, a, b), point_segment(p1, a, b), self.point_distance(a), self.point_distance(b))
        if l2 > 0:
            s = -dot(w, d) / l2
            if 0 < s < 1:
                f = (a[0] + s * d[0] - c[0], a[1] + s * d[1] - c[1])
                L = norm(f)
                if L > 0 and self.in_span(math.atan2(f[1], f[0])):
                    best = min(best, abs(L - rho))
        return best

    def extremes(self):
        """The arc's points furthest in x and y, with its ends."""
        pts = list(self.ends())
        for phi in (0.0, math.pi / 2, math.pi, 3 * math.pi / 2):
            if self.in_span(phi):
                pts.append((self.c[0] + self.rho * math.cos(phi), self.c[1] + self.rho * math.sin(phi)))
        return pts

    def box(self):
        pts = self.extremes()
        return (min(p[0] for p in pts), min(p[1] for p in pts), max(p[0] for p in pts), max(p[1] for p in pts))


def intersect_intervals(a, b):
    out = []
    for (x0, x1) in a:
        for (y0, y1) in b:
            lo, hi = max(x0, y0), min(x1, y1)
            if lo < hi:
                out.append((lo, hi))
    return out


class Polygon:
    def __init__(self, pts):
        self.pts = pts  # counter-clockwise
        n = len(pts)
        self.edges = [(pts[i], pts[(i + 1) % n]) for i in range(n)]
        self.planes = []  # (outward unit normal, offset): inside is n . p < offset
        for a, b in self.edges:
            d = sub(b, a)
            L = norm(d)
            nrm = (d[1] / L, -d[0] / L)
            self.planes.append((nrm, dot(nrm, a)))
        self.box = (min(p[0] for p in pts), min(p[1] for p in pts), max(p[0] for p in pts), max(p[1] for p in pts))

    def inside(self, p, margin=0.0):
        return all(dot(n, p) < off - margin for n, off in self.planes)

    def segment_enters(self, a, b, depth):
        """Does segment ab reach deeper than `depth` into the polygon? (clipped against each side)"""
        t0, t1 = 0.0, 1.0
        for n, off in self.planes:
            f0, f1 = dot(n, a) - (off - depth), dot(n, b) - (off - depth)
            if f0 >= 0 and f1 >= 0:
                return False
            if f0 < 0 and f1 < 0:
                continue
            tc = f0 / (f0 - f1)
            if f0 >= 0:
                t0 = max(t0, tc)
            else:
                t1 = min(t1, tc)
            if t0 >= t1:
                return False
        return t1 > t0

    def arc_enters(self, arc, depth):
        """Does the arc reach deeper than `depth` into the polygon? (angular intervals per side)"""
        allowed = [(0.0, arc.sweep)]
        if arc.rho == 0 or arc.sweep == 0:
            return self.inside(arc.point(0.0), depth)
        for n, off in self.planes:
            # inside this side: rho cos(phi - psi) < off - depth - n . c
            psi = math.atan2(n[1], n[0])
            kappa = (off - depth - dot(n, arc.c)) / arc.rho
            if kappa > 1:
                continue
            if kappa <= -1:
                return False
            beta = math.acos(kappa)
            # (phi - psi) mod 2 pi in (beta, 2 pi - beta), phi = a0 + o t
            h0 = (arc.a0 - psi) % TWO_PI
            ivs = []
            for k in range(-1, 3):
                if arc.o == 1:
                    lo, hi = beta - h0 + TWO_PI * k, TWO_PI - beta - h0 + TWO_PI * k
                else:
                    lo, hi = h0 - (TWO_PI - beta) + TWO_PI * k, h0 - beta + TWO_PI * k
                lo, hi = max(lo, 0.0), min(hi, arc.sweep)
                if lo < hi:
                    ivs.append((lo, hi))
            allowed = intersect_intervals(allowed, ivs)
            if not allowed:
                return False
        return bool(allowed)


def boxes_apart(a, b, margin):
    return a[0] > b[2] + margin or b[0] > a[2] + margin or a[1] > b[3] + margin or b[1] > a[3] + margin


class Reference:
    """Shortest paths for the disk of radius r among convex polygons, circles, walls (segments no
    piece may touch: a closed door's axis) inside bounds (the whole disk inside)."""

    def __init__(self, r, polygons, circles, bounds, walls=(), tol=TOL):
        self.r, self.tol = r, tol
        self.polygons = [Polygon(p) for p in polygons]
        self.circles = list(circles)
        self.walls = list(walls)
        self.bounds = bounds
        self.reach = max(r - tol, 0.0)  # a polygon this close (or nearer) blocks

    def segment_free(self, a, b):
        r, tol = self.r, self.tol
        box = (min(a[0], b[0]), min(a[1], b[1]), max(a[0], b[0]), max(a[1], b[1]))
        for poly in self.polygons:
            if boxes_apart(box, poly.box, r):
                continue
            if r > 0:
                if poly.inside(a) or poly.inside(b):
                    return False
                if any(segment_segment(a, b, e0, e1) < r - tol for e0, e1 in poly.edges):
                    return False
            elif poly.segment_enters(a, b, tol):
                return False
        for (c, R) in self.circles:
            if point_segment(c, a, b) < R + r - tol:
                return False
        for (w0, w1) in self.walls:
            if segment_segment(a, b, w0, w1) < tol:
                return False
        return self.points_in_bounds((a, b))

    def points_in_bounds(self, pts):
        x0, y0, x1, y1 = self.bounds
        m = self.r - self.tol
        return all(x0 + m <= p[0] <= x1 - m and y0 + m <= p[1] <= y1 - m for p in pts)

    def arc_free(self, arc, own=None):
        r, tol = self.r, self.tol
        if arc.sweep == 0 or arc.rho == 0:
            p = arc.point(0.0)
            return self.segment_free(p, p)
        box = arc.box()
        for poly in self.polygons:
            if boxes_apart(box, poly.box, r):
                continue
            if r > 0:
                if poly.inside(arc.point(arc.sweep / 2)):
                    return False
                if any(arc.segment_distance(e0, e1) < r - tol for e0, e1 in poly.edges):
                    return False
            elif poly.arc_enters(arc, tol):
                return False
        for i, (c, R) in enumerate(self.circles):
            if i != own and arc.point_distance(c) < R + r - tol:
                return False
        for (w0, w1) in self.walls:
            if arc.segment_distance(w0, w1) < tol:
                return False
        return self.points_in_bounds(arc.extremes())

    def disks(self):
        """(centre, radius, circle index or None): where a shortest path may turn."""
        out = [(c, R + self.r, i) for i, (c, R) in enumerate(self.circles)]
        x0, y0, x1, y1 = self.bounds
        for k, poly in enumerate(self.polygons):
            for p in poly.pts:
                if not (x0 <= p[0] <= x1 and y0 <= p[1] <= y1):
                    continue  # its circle lies outside the centre's free box
                if any(j != k and q.inside(p, self.r + self.tol) for j, q in enumerate(self.polygons)):
                    continue  # deep inside another obstacle
                out.append((p, self.r, None))
        return out

    def shortest(self, s, g):
        disks = [(s, 0.0, None)] + self.disks() + [(g, 0.0, None)]
        n = len(disks)
        nodes = []  # (disk index, orientation, angle)
        on_disk = {}  # (disk, o) -> [node]
        edges = []  # adjacency lists

        def node(i, o, p):
            c = disks[i][0]
            nodes.append((i, o, math.atan2(p[1] - c[1], p[0] - c[0]) if disks[i][1] > 0 else 0.0))
            edges.append([])
            on_disk.setdefault((i, o), []).append(len(nodes) - 1)
            return len(nodes) - 1

        start = node(0, 1, s)
        goal = node(n - 1, 1, g)
        orient = [(1,) if disks[i][1] == 0 else (1, -1) for i in range(n)]
        for i in range(n - 1):  # the goal departs nowhere
            ci, ri, _ = disks[i]
            for j in range(1, n):  # the start is arrived at from nowhere
                if j == i:
                    continue
                cj, rj, _ = disks[j]
                d = sub(cj, ci)
                L = norm(d)
                if L == 0:
                    continue
                alpha = math.atan2(d[1], d[0])
                for oi in orient[i]:
                    for oj in orient[j]:
                        k = oj * rj - oi * ri
                        if abs(k) > L * (1 + 1e-15):
                            continue
                        phi = alpha + math.acos(max(-1.0, min(1.0, k / L)))
                        nv = (math.cos(phi), math.sin(phi))  # left of travel
                        p1 = (ci[0] - oi * ri * nv[0], ci[1] - oi * ri * nv[1])
                        p2 = (cj[0] - oj * rj * nv[0], cj[1] - oj * rj * nv[1])
                        if not self.segment_free(p1, p2):
                            continue
                        u = start if i == 0 else node(i, oi, p1)
                        v = goal if j == n - 1 else node(j, oj, p2)
                        edges[u].append((v, norm(sub(p2, p1))))
        # arcs: round each disk, from each of its nodes to the next in its turning sense
        for (i, o), members in on_disk.items():
            if i == 0 or i == n - 1 or len(members) < 2:
                continue
            c, rho, own = disks[i]
            members.sort(key=lambda m: o * nodes[m][2])
            for a, b in zip(members, members[1:] + members[:1]):
                a0, a1 = nodes[a][2], nodes[b][2]
                sweep = (o * (a1 - a0)) % TWO_PI if rho > 0 else 0.0
                if self.arc_free(Arc(c, rho, a0, o, sweep), own):
                    edges[a].append((b, rho * sweep))
        best = [math.inf] * len(nodes)
        best[start] = 0.0
        heap = [(0.0, start)]
        while heap:
            d, u = heapq.heappop(heap)
            if u == goal:
                return d
            if d > best[u]:
                continue
            for v, w in edges[u]:
                if d + w < best[v]:
                    best[v] = d + w
                    heapq.heappush(heap, (d + w, v))
        return None


def reference_length(sc, door_open=None):
    door_open = sc["open"] if door_open is None else door_open
    polys = [ob[1] for ob in sc["obstacles"] if ob[0] == "polygon"]
    circles = [(ob[1], ob[2]) for ob in sc["obstacles"] if ob[0] == "circle"]
    walls = [] if door_open else [tuple(sc["chord"])]
    ref = Reference(sc["r"], polys, circles, sc["bounds"], walls)
    for p in (sc["start"], sc["goal"]):  # the generator's start and goal are well clear
        assert ref.segment_free(p, p) and Reference(sc["r"] + 0.05, polys, circles, sc["bounds"]).segment_free(p, p), \
            (sc["id"], p)
    return ref.shortest(sc["start"], sc["goal"])


# ---- running psoplan -----------------------------------------------------------------------------------


def claims_optimum(rep):
    if rep.get("optimal_proven") is False or rep.get("optimal") is False:
        return False
    return rep.get("optimal_proven") is True or rep.get("optimal") is True or "optimal_length" in rep


def validate(psoplan, scenario, wkt):
    """psoplan validate's verdict: (True | False | "error: ...", length)."""
    try:
        v = subprocess.run([psoplan, "validate", scenario, wkt, "--json", "-"], stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, timeout=120)
        verdict = json.loads(v.stdout)
        return verdict.get("valid") is True and v.returncode == 0, verdict.get("length")
    except (ValueError, OSError, subprocess.TimeoutExpired) as e:
        return f"error: {e}", None


def run_scene(job):
    sc, psoplan, planner, door_use = job
    t0 = time.time()
    ref = reference_length(sc)
    ref_closed = reference_length(sc, False) if door_use and sc["open"] and ref is not None else None
    out = {"id": sc["id"], "ref": ref, "ref_closed": ref_closed, "t_ref": time.time() - t0}
    with tempfile.TemporaryDirectory(prefix="doors-") as tmp:
        path = os.path.join(tmp, "door.json")
        with open(path, "w") as f:
            json.dump(scenario_json(sc), f)
        report, wkt = os.path.join(tmp, "report.json"), os.path.join(tmp, "path.wkt")
        for attempt in range(5):  # the binary may be mid-rebuild
            if os.path.exists(psoplan):
                break
            time.sleep(2)
        try:
            p = subprocess.run([psoplan, "plan", path, "--planner", planner, "--json", report, "--wkt", wkt],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=120)
            out["exit"] = p.returncode
        except subprocess.TimeoutExpired:
            out["exit"] = "timeout"
        except OSError as e:  # no binary
            out["exit"] = f"cannot run: {e}"
        rep = {}
        if os.path.exists(report):
            with open(report) as f:
                rep = json.load(f)
        out["status"] = rep.get("status")
        out["length"] = rep.get("length") if rep.get("status") in ("ok", "timeout") else None
        out["proven"] = rep.get("optimal_proven")
        out["claims"] = claims_optimum(rep)
        out["has_path"] = os.path.exists(wkt) and os.path.getsize(wkt) > 0
        out["valid"] = validate(psoplan, path, wkt)[0] is True if out["has_path"] else None
        out["witness_valid"] = None
        if sc["witness"]:  # the route through the door, exactly: valid when the door is open, else not
            wit = os.path.join(tmp, "witness.wkt")
            with open(wit, "w") as f:
                f.write(sc["witness"] + "\n")
            out["witness_valid"], out["witness_length"] = validate(psoplan, path, wit)
    out["time"] = time.time() - t0
    return out


def judge(sc, res):
    """(failures, note): the check of one scene."""
    fails = []
    ref, L = res["ref"], res["length"]
    planned = res["status"] == "ok" and res["has_path"]
    if sc["analytic"] is not None and (ref is None or abs(ref - sc["analytic"]) > 1e-12 * sc["analytic"]):
        fails.append(f"the reference ({ref}) is not the route through the door ({sc['analytic']}): "
                     "the reference is wrong")
    wv = res.get("witness_valid")
    if wv is not None and wv is not sc["open"]:
        fails.append(f"psoplan validate judges the exact route through the door {wv} on a door that is "
                     f"{'open' if sc['open'] else 'closed'}: the family is wrong (or validate)")
    elif wv is True and sc["analytic"] and abs(res["witness_length"] - sc["analytic"]) > 1e-12 * sc["analytic"]:
        fails.append(f"the exact route's length {res['witness_length']} is not {sc['analytic']}")
    if ref is not None:
        if not planned:
            fails.append(f"no path (status {res['status']}, exit {res['exit']})")
        elif not res["valid"]:
            fails.append("its path does not pass psoplan validate")
        elif L > ref * (1 + EXCESS):
            fails.append(f"longer than the reference by {L / ref - 1:.3e}")
        elif L < ref * (1 - SHORT):
            fails.append(f"SHORTER than the reference by {1 - L / ref:.3e}: the reference is wrong")
    elif res["has_path"] or res["status"] == "ok":
        fails.append("a path through a closed door that is the only route"
                     + (" (validate accepts it: the reference is wrong?)" if res["valid"] else " (validate rejects it)"))
    return fails


# ---- main ------------------------------------------------------------------------------------------------


COUNTS = ["n", "ref", "via", "planned", "longer", "unproven", "false", "not_planned", "closed_path", "fail"]


def tally(row, sc, res, fails):
    ref, L = res["ref"], res["length"]
    planned = res["status"] == "ok" and res["has_path"] and res["valid"]
    row["n"] += 1
    row["planned"] += planned
    row["unproven"] += planned and res["proven"] is False
    if ref is not None:
        row["ref"] += 1
        shut = res["ref_closed"]
        row["via"] += sc["open"] and (shut is None or shut > ref * (1 + 1e-9))
        if planned:
            row["excess"] = max(row["excess"], L / ref - 1)
            if L > ref * (1 + EXCESS):
                row["longer"] += 1
                row["false"] += res["claims"]
        else:
            row["not_planned"] += 1
    elif res["has_path"] or res["status"] == "ok":
        row["closed_path"] += 1
    row["fail"] += bool(fails)


def new_row():
    row = dict.fromkeys(COUNTS, 0)
    row["excess"] = -math.inf
    return row


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--psoplan", default=os.path.join(here, "..", "..", "build", "cli", "psoplan"))
    ap.add_argument("--planner", default="visibility")
    ap.add_argument("--check", action="store_true", help="check every scene; exit 1 when one fails")
    ap.add_argument("--quick", action="store_true", help="every width and pair, one tilt and angle each (the suite's)")
    ap.add_argument("--jobs", type=int, default=2, help="processes (default 2)")
    ap.add_argument("--only", help="only the scenes whose id contains this text")
    ap.add_argument("--keep", help="write the failing scenes' scenario JSON (and witness WKT) into this folder")
    ap.add_argument("--list", action="store_true", help="list the scenes' ids and exit")
    ap.add_argument("--open", help="a file of scene ids (one a line, # comments) known to fail, issue 33's open "
                    "defects: --check does not fail on them, but does when one of them passes (take it off)")
    a = ap.parse_args()
    psoplan = os.path.abspath(a.psoplan)
    scenes = [sc for sc in family(a.quick) if not a.only or a.only in sc["id"]]
    if a.list:
        for sc in scenes:
            print(sc["id"], "open" if sc["open"] else "closed", repr(sc["w"]))
        return 0
    t0 = time.time()
    # the table also says how many open doors the reference's route goes through (shorter than shut)
    jobs = [(sc, psoplan, a.planner, not a.check) for sc in scenes]
    if a.jobs > 1:
        with multiprocessing.Pool(a.jobs) as pool:
            results = pool.map(run_scene, jobs, chunksize=4)
    else:
        results = [run_scene(j) for j in jobs]
    elapsed = time.time() - t0
    groups, failures = {}, []
    for sc, res in zip(scenes, results):
        fails = judge(sc, res)
        key = (sc["radius"], sc["width"], sc["pair"]) + (() if a.check else (sc["kind"],))
        tally(groups.setdefault(key, new_row()), sc, res, fails)
        if fails:
            failures.append((sc, res, fails))
    if a.check:
        for (rn, w, p), row in groups.items():
            print(f"{'FAIL' if row['fail'] else 'ok':4} {rn:3} {w:10} {p:14} scenes {row['n']:3}, reference finds "
                  f"{row['ref']:3}, planned {row['planned']:3}, longer {row['longer']:3} (max excess "
                  f"{fmt(row['excess'])}), unproven {row['unproven']:3}, false claims {row['false']:3}, "
                  f"failing {row['fail']:3}")
        for sc, res, fails in failures:
            print(f"FAIL {sc['id']}: {'; '.join(fails)}; width {sc['w']!r} ({'open' if sc['open'] else 'closed'}), "
                  f"pair {sc['order']}, tilt {sc['tilt']}, approach {sc['angle']} deg, route {sc['shape']} "
                  f"({sc['kind']}), psoplan length {res['length']}, L* {res['ref']}, status {res['status']}, "
                  f"optimal_proven {res['proven']}" + (" (claims the optimum)" if res["claims"] else ""))
            if a.keep:
                os.makedirs(a.keep, exist_ok=True)
                name = scenario_json(sc)["name"]
                with open(os.path.join(a.keep, name + ".json"), "w") as f:
                    json.dump(scenario_json(sc), f, indent=1)
                if sc["witness"]:
                    with open(os.path.join(a.keep, name + ".witness.wkt"), "w") as f:
                        f.write(sc["witness"] + "\n")
        nfalse = sum(row["false"] for row in groups.values())
        print(f"{len(scenes)} scenes, {len(failures)} failing, {nfalse} false claims of the optimum "
              f"({psoplan}, {elapsed:.1f} s)")
        if failures:
            print(f"one scene: {sys.argv[0]} --psoplan {psoplan} --check --only 'ID' --keep DIR")
        if not a.open:
            return 1 if failures else 0
        with open(a.open) as f:
            known = {line.split("#")[0].strip() for line in f} - {""}
        failing = {sc["id"] for sc, _, _ in failures}
        ran = {sc["id"] for sc in scenes}
        new_fails = sorted(failing - known)
        passing_now = sorted((known & ran) - failing)
        for i in new_fails:
            print(f"NEW FAILURE (not in {a.open}): {i}")
        for i in passing_now:
            print(f"PASSES NOW (take it off {a.open}): {i}")
        print(f"{len(failing & known)} known open failures ({a.open}), {len(new_fails)} new, {len(passing_now)} passing now")
        return 1 if new_fails or passing_now else 0
    print(f"Door family ({len(scenes)} scenes{', quick' if a.quick else ''}), `{psoplan} plan --planner "
          f"{a.planner}`, {elapsed:.0f} s. L* is the reference's shortest length. Via the door: open doors whose "
          f"L* is below the reference's with the door shut. Longer: psoplan's valid path above L* (1 + {EXCESS:g}); "
          f"false claims: those of them whose report claims the optimum; flagged unproven: planned with "
          f"\"optimal_proven\": false; not planned: no valid path where L* exists; closed: a path where the "
          f"reference finds none (a closed door, the only route); failing: scenes --check fails.\n")
    print("| r | width | pair | route | scenes | reference finds | via the door | psoplan planned | longer than the "
          "reference | max excess | flagged unproven | false claims | not planned | path through a closed door "
          "| failing |")
    print("|" + "---|" * 4 + "---:|" * 11)
    for (rn, w, p, k), row in groups.items():
        cells = [rn, w, p, k] + [row[c] for c in COUNTS[:5]] + [fmt(row["excess"])] + [row[c] for c in COUNTS[5:]]
        print("| " + " | ".join(str(c) for c in cells) + " |")
    print("\nBy width:\n")
    print("| r | width | scenes | reference finds | planned | longer | false claims | not planned | path through a "
          "closed door | failing |")
    print("|---|---|" + "---:|" * 8)
    by_width = {}
    for (rn, w, p, k), row in groups.items():
        t = by_width.setdefault((rn, w), dict.fromkeys(COUNTS, 0))
        for c in COUNTS:
            t[c] += row[c]
    for (rn, w), t in by_width.items():
        cells = [rn, w] + [t[c] for c in ("n", "ref", "planned", "longer", "false", "not_planned", "closed_path",
                                          "fail")]
        print("| " + " | ".join(str(c) for c in cells) + " |")
    return 0


def fmt(x):
    return "-" if x == -math.inf else f"{x:.2e}"


if __name__ == "__main__":
    sys.exit(main())
