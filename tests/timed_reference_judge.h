#pragma once
// A second exact judge of timed paths (issue 24), written only for the tests and apart from
// timed_validator.cpp: no CGAL, no relative segment handed to a distance routine. On each piece
// between the path's and the motion's breakpoints, the squared distance from the robot's centre
// to each feature of the obstacle is written as a function of t: to a vertex or a circle's
// centre a quadratic A t^2 + B t + C (minimum at the parabola's vertex or an end); to an edge's
// line, while the centre's projection falls inside the edge (an interval of t, the projection
// being linear in t), cross(t)^2 / |e|^2 with cross linear in t. Plus a crossing-count test at
// the piece's start for a centre inside a polygon. Every decision in GMP rationals (gmpxx); only
// the first time of contact, used to order two obstacles met on one segment, is a 256-bit
// float (mpf) for the comparison in the tests.
#include <gmpxx.h>

#include <algorithm>
#include <optional>
#include <vector>

#include "psoplan/geometry/motion.h"
#include "reference_check.h"

namespace psoplan::test {

// a0 + a1 t
struct Linear {
  mpq_class a0, a1;
  mpq_class at(const mpq_class& t) const { return a0 + a1 * t; }
};

// A t^2 + B t + C
struct Quadratic {
  mpq_class A, B, C;
  mpq_class at(const mpq_class& t) const { return (A * t + B) * t + C; }
};

// The line through (t0, v0) and (t1, v1), t0 < t1.
inline Linear through(const mpq_class& t0, const mpq_class& v0, const mpq_class& t1, const mpq_class& v1) {
  const mpq_class slope = (v1 - v0) / (t1 - t0);
  return {v0 - slope * t0, slope};
}

inline Quadratic square_sum(const Linear& x, const Linear& y) {
  return {x.a1 * x.a1 + y.a1 * y.a1, 2 * (x.a0 * x.a1 + y.a0 * y.a1), x.a0 * x.a0 + y.a0 * y.a0};
}

// The least value of q on [t0, t1].
inline mpq_class least_on(const Quadratic& q, const mpq_class& t0, const mpq_class& t1) {
  mpq_class m = std::min(q.at(t0), q.at(t1));
  if (q.A > 0) {
    const mpq_class vertex = -q.B / (2 * q.A);
    if (t0 < vertex && vertex < t1) m = std::min(m, q.at(vertex));
  }
  return m;
}

// The first t in [t0, t1] with q(t) < bound, given that there is one (256-bit float).
inline mpf_class first_below(const Quadratic& q, const mpq_class& bound, const mpq_class& t0) {
  if (q.at(t0) < bound) return mpf_class(t0, 256);
  const mpq_class c = q.C - bound;
  if (q.A == 0) return mpf_class(mpq_class(-c / q.B), 256);  // linear: its one root
  const mpf_class disc(q.B * q.B - 4 * q.A * c, 256);
  return (mpf_class(mpq_class(-q.B), 256) - sqrt(disc)) / mpf_class(mpq_class(2 * q.A), 256);
}

// What one piece [t0, t1] shows: the least squared distance (to the region: 0 inside) and,
// when that is below the bound, the first time it is.
struct PieceContact {
  bool closer = false;
  mpf_class first{0, 256};
};

inline void meet(PieceContact& c, const mpf_class& t) {
  if (!c.closer || t < c.first) c.first = t;
  c.closer = true;
}

// The robot's centre minus the obstacle's offset, as linear functions of t on the piece.
struct Relative {
  Linear x, y;
};

inline void vertex_contact(PieceContact& c, const Relative& d, const RationalPoint& v, const mpq_class& bound,
                           const mpq_class& t0, const mpq_class& t1) {
  const Quadratic q = square_sum({d.x.a0 - v.x, d.x.a1}, {d.y.a0 - v.y, d.y.a1});
  if (least_on(q, t0, t1) < bound) meet(c, first_below(q, bound, t0));
}

// The edge u -> w: the times at which the projection falls inside it, and on them the squared
// distance to its line.
inline void edge_contact(PieceContact& c, const Relative& d, const RationalPoint& u, const RationalPoint& w,
                         const mpq_class& bound, mpq_class t0, mpq_class t1) {
  const mpq_class ex = w.x - u.x, ey = w.y - u.y, len2 = ex * ex + ey * ey;
  // projection s(t) = ((d - u) . e) / |e|^2 in [0, 1]  <=>  0 <= dot(t) <= len2
  const Linear dot{(d.x.a0 - u.x) * ex + (d.y.a0 - u.y) * ey, d.x.a1 * ex + d.y.a1 * ey};
  if (dot.a1 == 0) {
    if (dot.a0 < 0 || dot.a0 > len2) return;
  } else {
    mpq_class lo = -dot.a0 / dot.a1, hi = (len2 - dot.a0) / dot.a1;
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo), t1 = std::min(t1, hi);
    if (t0 > t1) return;
  }
  // squared distance to the line: cross(t)^2 / len2 < bound  <=>  cross^2 < bound * len2
  const Linear cross{ex * (d.y.a0 - u.y) - ey * (d.x.a0 - u.x), ex * d.y.a1 - ey * d.x.a1};
  const Quadratic q{cross.a1 * cross.a1, 2 * cross.a0 * cross.a1, cross.a0 * cross.a0};
  if (least_on(q, t0, t1) < bound * len2) meet(c, first_below(q, bound * len2, t0));
}

inline bool inside_shape(const Obstacle& o, const RationalPoint& p) {
  for (const Polygon& poly : o.polygons) {
    bool in = inside_ring(poly.outer, p);
    for (const Ring& h : poly.holes) in = in && !inside_ring(h, p);
    if (in) return true;
  }
  return false;
}

inline PieceContact piece_contact(const Obstacle& o, const Relative& d, double r, const mpq_class& t0,
                                  const mpq_class& t1) {
  PieceContact c;
  if (o.kind == Obstacle::Kind::circle) {
    const mpq_class reach = mpq_class(o.circle.radius) + mpq_class(r);
    vertex_contact(c, d, rational(o.circle.center), reach * reach, t0, t1);
    return c;
  }
  const mpq_class r2 = mpq_class(r) * mpq_class(r);
  if (inside_shape(o, {d.x.at(t0), d.y.at(t0)})) meet(c, mpf_class(t0, 256));
  auto ring_contact = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const RationalPoint u = rational(ring[i]), w = rational(ring[(i + 1) % ring.size()]);
      vertex_contact(c, d, u, r2, t0, t1);
      edge_contact(c, d, u, w, r2, t0, t1);
    }
  };
  for (const Polygon& poly : o.polygons) {
    ring_contact(poly.outer);
    for (const Ring& h : poly.holes) ring_contact(h);
  }
  return c;
}

// The obstacle's offset on [t0, t1], which lies within one of its motion's pieces.
inline Relative relative_on(const TimedPoint& a, const TimedPoint& b, const Motion& m, const mpq_class& t0,
                            const mpq_class& t1) {
  Linear rx{mpq_class(a.x), 0}, ry{mpq_class(a.y), 0};
  if (a.t < b.t) {
    rx = through(mpq_class(a.t), mpq_class(a.x), mpq_class(b.t), mpq_class(b.x));
    ry = through(mpq_class(a.t), mpq_class(a.y), mpq_class(b.t), mpq_class(b.y));
  }
  Linear ox{mpq_class(m.front().dx), 0}, oy{mpq_class(m.front().dy), 0};
  if (t0 >= mpq_class(m.back().t)) ox = {mpq_class(m.back().dx), 0}, oy = {mpq_class(m.back().dy), 0};
  for (std::size_t k = 0; k + 1 < m.size(); ++k)
    if (mpq_class(m[k].t) <= t0 && t1 <= mpq_class(m[k + 1].t)) {
      ox = through(mpq_class(m[k].t), mpq_class(m[k].dx), mpq_class(m[k + 1].t), mpq_class(m[k + 1].dx));
      oy = through(mpq_class(m[k].t), mpq_class(m[k].dy), mpq_class(m[k + 1].t), mpq_class(m[k + 1].dy));
    }
  return {{rx.a0 - ox.a0, rx.a1 - ox.a1}, {ry.a0 - oy.a0, ry.a1 - oy.a1}};
}

// The first time in segment a -> b at which the robot is closer than r to the moving obstacle.
inline std::optional<double> first_contact(const MovingObstacle& o, double r, const TimedPoint& a,
                                           const TimedPoint& b) {
  std::vector<mpq_class> cuts{mpq_class(a.t)};
  for (const MotionKey& k : o.motion)
    if (a.t < k.t && k.t < b.t) cuts.push_back(mpq_class(k.t));
  cuts.push_back(mpq_class(b.t));
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const PieceContact c = piece_contact(o.shape, relative_on(a, b, o.motion, cuts[k], cuts[k + 1]), r, cuts[k],
                                         cuts[k + 1]);
    if (c.closer) return c.first.get_d();
  }
  return std::nullopt;
}

struct TimedReferenceVerdict {
  enum class Kind { valid, too_fast, static_obstacle, moving_obstacle };
  Kind kind = Kind::valid;
  std::size_t segment = 0;
  // moving_obstacle: every moving obstacle met on that segment, with its first time of contact
  std::vector<std::pair<std::size_t, double>> met;
};

// The verdict on a path that starts at t = 0 with times that never decrease, its ends the
// query's; no bounds. Within a segment: speed, then the static obstacles, then the moving ones.
inline TimedReferenceVerdict timed_reference_check(const std::vector<Obstacle>& statics,
                                                   const std::vector<MovingObstacle>& moving, double r, double v,
                                                   const TimedPath& path) {
  TimedReferenceVerdict verdict;
  using Kind = TimedReferenceVerdict::Kind;
  for (std::size_t s = 0; s < std::max<std::size_t>(path.size(), 2) - 1; ++s) {
    const TimedPoint a = path[s], b = path.size() < 2 ? path[s] : path[s + 1];
    verdict.segment = s;
    const mpq_class dx = mpq_class(b.x) - mpq_class(a.x), dy = mpq_class(b.y) - mpq_class(a.y);
    const mpq_class dt = mpq_class(b.t) - mpq_class(a.t), speed = mpq_class(v);
    if (dx * dx + dy * dy > speed * speed * dt * dt) return verdict.kind = Kind::too_fast, verdict;
    for (const Obstacle& o : statics) {
      const mpq_class reach = mpq_class(r) + (o.kind == Obstacle::Kind::circle ? mpq_class(o.circle.radius) : 0);
      if (squared_distance_to(o, a.p(), b.p()) < reach * reach) return verdict.kind = Kind::static_obstacle, verdict;
    }
    for (std::size_t j = 0; j < moving.size(); ++j)
      if (std::optional<double> t = first_contact(moving[j], r, a, b)) verdict.met.push_back({j, *t});
    if (!verdict.met.empty()) return verdict.kind = Kind::moving_obstacle, verdict;
  }
  verdict.kind = Kind::valid;
  return verdict;
}

// What follows arrival, AfterArrival::stay (the default since issue 34): the robot stays at its
// goal, as AA-SIPP(m)'s agents and every fleet's robots do, unless a scenario says
// "after_arrival": "leave". Judged here, independently of hold_at_goal, by holding the
// path's last point until one second after the last motion key of any mover (nothing moves after
// that, so a robot clear then stays clear): the path with that wait appended.
inline TimedPath held_at_goal(TimedPath path, const std::vector<MovingObstacle>& moving) {
  if (path.empty()) return path;
  double last_key = path.back().t;
  for (const MovingObstacle& o : moving) last_key = std::max(last_key, o.motion.back().t);
  if (last_key + 1 > path.back().t) path.push_back({path.back().x, path.back().y, last_key + 1});
  return path;
}

// timed_reference_check under the stay-at-goal convention (held_at_goal).
inline TimedReferenceVerdict timed_reference_check_staying(const std::vector<Obstacle>& statics,
                                                           const std::vector<MovingObstacle>& moving, double r,
                                                           double v, const TimedPath& path) {
  return timed_reference_check(statics, moving, r, v, held_at_goal(path, moving));
}

}  // namespace psoplan::test
