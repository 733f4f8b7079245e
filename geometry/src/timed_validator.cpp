// The timed judge: a robot moving at constant velocity along a segment, seen from an obstacle
// that translates at constant velocity, moves along a segment; so, piece by piece between the
// path's and the motion's breakpoints, the static exact test applies in the obstacle's frame.
// The pieces' ends are rational (not doubles), so the distances are computed here, in GMP
// rationals, from the obstacle as written; interval boxes only skip obstacles that are certainly
// farther than r.
#include "psoplan/geometry/timed_validator.h"

#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/squared_distance_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "contact_times.h"
#include "psoplan/geometry/number_text.h"
#include "finite_guard.h"
#include "rational.h"

namespace psoplan {
namespace {
using namespace rational;
using I = CGAL::Interval_nt<>;

// The obstacle as written, in rationals, and the box of its shape (a box that certainly holds
// it over a time window follows from the keys' offsets: swept).
struct ExactMover {
  const MovingObstacle* source = nullptr;
  std::vector<std::vector<QPoint>> rings;  // outer rings and holes
  QPoint center;
  Q reach2;  // circle: (R + r)^2
  Box shape;  // the shape's box as written (a circle's: its centre, grown by `radius`)
  I radius;

  ExactMover(const MovingObstacle& m, double r) : source(&m) {
    const Obstacle& o = m.shape;
    if (o.kind == Obstacle::Kind::circle) {
      center = qpoint(o.circle.center);
      const Q reach = Q(o.circle.radius) + Q(r);
      reach2 = reach * reach;
      shape = {o.circle.center.x, o.circle.center.y, o.circle.center.x, o.circle.center.y};
    } else {
      shape = {o.polygons[0].outer[0].x, o.polygons[0].outer[0].y, o.polygons[0].outer[0].x, o.polygons[0].outer[0].y};
      for (std::size_t k = 0; k < o.polygons.size(); ++k) {
        add_ring(o.polygons[k].outer);
        for (const Ring& h : o.polygons[k].holes) add_ring(h);
        for (Point q : o.polygons[k].outer) extend(shape, q);
      }
    }
    radius = o.kind == Obstacle::Kind::circle ? I(o.circle.radius) : I(0);
  }

  // A box that certainly holds the obstacle at every time of [t0, t1]: the shape's box moved by
  // the offsets of the keys from the last at or before t0 to the first at or after t1 (found by
  // binary search; before the first key and after the last the offset is that key's, and between
  // two keys a convex combination of theirs).
  std::array<I, 4> swept(double t0, double t1) const {
    const Motion& m = source->motion;
    const auto from = std::upper_bound(m.begin(), m.end(), t0, [](double t, const MotionKey& k) { return t < k.t; });
    const auto to = std::lower_bound(m.begin(), m.end(), t1, [](const MotionKey& k, double t) { return k.t < t; });
    const auto first = from == m.begin() ? m.begin() : from - 1, last = to == m.end() ? m.end() - 1 : to;
    double dxl = first->dx, dxh = dxl, dyl = first->dy, dyh = dyl;
    for (auto k = first; k <= last; ++k)
      dxl = std::min(dxl, k->dx), dxh = std::max(dxh, k->dx), dyl = std::min(dyl, k->dy), dyh = std::max(dyh, k->dy);
    return {I(shape.xmin) + I(dxl) - radius, I(shape.xmax) + I(dxh) + radius, I(shape.ymin) + I(dyl) - radius,
            I(shape.ymax) + I(dyh) + radius};
  }
  void add_ring(const Ring& ring) {
    std::vector<QPoint> q;
    for (Point p : ring) q.push_back(qpoint(p));
    rings.push_back(std::move(q));
  }

  // Certainly at distance >= r from the robot on the segment box [a, b] during [a.t, b.t]?
  bool certainly_clear(TimedPoint a, TimedPoint b, double r) const {
    const auto [xlo, xhi, ylo, yhi] = swept(a.t, b.t);
    auto gap = [](I lo1, I hi1, I lo2, I hi2) { return CGAL::max(CGAL::max(I(0), lo2 - hi1), lo1 - hi2); };
    const I gx = gap(I(std::min(a.x, b.x)), I(std::max(a.x, b.x)), xlo, xhi);
    const I gy = gap(I(std::min(a.y, b.y)), I(std::max(a.y, b.y)), ylo, yhi);
    return (gx * gx + gy * gy).inf() >= (I(r) * I(r)).sup();
  }

  // r^2 (or (R + r)^2) minus the squared distance from segment ab (a == b: a point) to the
  // obstacle as written, when that is positive: the disk comes closer than r.
  std::optional<Q> shortfall(const QPoint& a, const QPoint& b, const Q& r2) const {
    auto distance2 = [&](const QSegment& e) {
      return a == b ? CGAL::squared_distance(a, e) : CGAL::squared_distance(QSegment(a, b), e);
    };
    if (source->shape.kind == Obstacle::Kind::circle) {
      const Q d = a == b ? CGAL::squared_distance(a, center) : CGAL::squared_distance(center, QSegment(a, b));
      if (d < reach2) return reach2 - d;
      return std::nullopt;
    }
    std::optional<Q> least;
    for (const std::vector<QPoint>& ring : rings)
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const Q d = distance2(QSegment(ring[i], ring[(i + 1) % ring.size()]));
        if (!least || d < *least) least = d;
      }
    if (*least < r2) return r2 - *least;
    // not touching the boundary: all inside (at distance 0) or all outside, as a is (a point on
    // a ring is at distance 0, which the distance test has decided already)
    if (inside_shape(source->shape, a)) return r2;
    return std::nullopt;
  }
};

// The offset of a motion at rational time t: between the first key at or after t (found by
// binary search, compared exactly) and the one before.
QVector offset_at(const Motion& m, const Q& t) {
  if (t <= Q(m.front().t)) return QVector(Q(m.front().dx), Q(m.front().dy));
  if (t >= Q(m.back().t)) return QVector(Q(m.back().dx), Q(m.back().dy));
  const std::size_t i = static_cast<std::size_t>(
      std::partition_point(m.begin() + 1, m.end(), [&](const MotionKey& k) { return Q(k.t) < t; }) - m.begin());
  const Q u = (t - Q(m[i - 1].t)) / (Q(m[i].t) - Q(m[i - 1].t));
  return QVector(Q(m[i - 1].dx) + u * (Q(m[i].dx) - Q(m[i - 1].dx)), Q(m[i - 1].dy) + u * (Q(m[i].dy) - Q(m[i - 1].dy)));
}

// One path segment a -> b seen from one mover.
struct SegmentView {
  const ExactMover& mover;
  TimedPoint a, b;
  Q r2;

  QPoint robot_at(const Q& t) const {
    if (a.t == b.t) return qpoint(a.p());
    const Q u = (t - Q(a.t)) / (Q(b.t) - Q(a.t));
    return QPoint(Q(a.x) + u * (Q(b.x) - Q(a.x)), Q(a.y) + u * (Q(b.y) - Q(a.y)));
  }
  QPoint relative_at(const Q& t) const { return robot_at(t) - offset_at(mover.source->motion, t); }
  // [from, to] lies within one piece: the relative motion is a segment.
  std::optional<Q> shortfall(const Q& from, const Q& to) const {
    return mover.shortfall(relative_at(from), relative_at(to), r2);
  }
  // The breakpoints: a.t, the motion's key times strictly inside (found by binary search), b.t.
  std::vector<Q> pieces() const {
    std::vector<Q> cuts{Q(a.t)};
    const Motion& m = mover.source->motion;
    auto k = std::upper_bound(m.begin(), m.end(), a.t, [](double t, const MotionKey& key) { return t < key.t; });
    for (; k != m.end() && k->t < b.t; ++k) cuts.push_back(Q(k->t));
    if (b.t > a.t) cuts.push_back(Q(b.t));
    return cuts;
  }
};

struct PieceViolation {
  Q from, to, shortfall;
};

// An exact piece test (rationals) costs as much as many cheap steps: it counts for more between
// polls of the stop rule.
constexpr unsigned kExactPieceWork = 32;

std::optional<PieceViolation> first_violating_piece(const SegmentView& view, StopPoll* poll = nullptr) {
  const std::vector<Q> cuts = view.pieces();
  if (cuts.size() == 1) {
    if (auto s = view.shortfall(cuts[0], cuts[0])) return PieceViolation{cuts[0], cuts[0], *s};
    return std::nullopt;
  }
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    if (poll) poll->tick(kExactPieceWork);
    if (auto s = view.shortfall(cuts[k], cuts[k + 1])) return PieceViolation{cuts[k], cuts[k + 1], *s};
  }
  return std::nullopt;
}

// Bisection on the exact piece test: the first and last times of the piece at which the disk
// is closer than r lie in [from, to] (each end within 2^-60 of the piece's length).
std::pair<double, double> violating_times(const SegmentView& view, const PieceViolation& p) {
  Q lo = p.from, hi = p.to;
  for (int i = 0; i < 60 && lo < hi; ++i) {
    const Q mid = (lo + hi) / 2;
    (view.shortfall(lo, mid) ? hi : lo) = mid;
  }
  const double from = CGAL::to_interval(lo).first;
  lo = p.from, hi = p.to;
  for (int i = 0; i < 60 && lo < hi; ++i) {
    const Q mid = (lo + hi) / 2;
    (view.shortfall(mid, hi) ? lo : hi) = mid;
  }
  return {from, CGAL::to_interval(hi).second};
}

std::optional<Violation> timing_violation(const TimedPath& path) {
  if (path.empty()) return std::nullopt;
  Violation v;
  v.kind = Violation::Kind::bad_timing;
  char b[160];
  if (path[0].t != 0) {
    std::snprintf(b, sizeof b, "the path begins at t = %.17g: a timed path begins at t = 0", path[0].t);
    v.fault = b;
    return v;
  }
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    if (path[i + 1].t < path[i].t) {
      std::snprintf(b, sizeof b, "point %zu: t = %.17g comes before the previous point's %.17g (t never decreases)",
                    i + 1, path[i + 1].t, path[i].t);
      v.segment = i + 1;  // the point whose time is wrong
      v.fault = b;
      return v;
    }
  return std::nullopt;
}

// |b - a|^2 - v^2 (b.t - a.t)^2: positive when the segment is too fast.
Q speed_excess(TimedPoint a, TimedPoint b, double v) {
  const Q dx = Q(b.x) - Q(a.x), dy = Q(b.y) - Q(a.y), dt = Q(b.t) - Q(a.t), speed = Q(v);
  return dx * dx + dy * dy - speed * speed * dt * dt;
}

// The duration b - a: its shortest digits when the doubles' difference is exact, else the exact
// difference to 25 digits (11.2 - 1.2 is 9.99999999999999933..., which the difference rounds to 10).
std::string exact_duration(double a, double b) {
  const Q exact = Q(b) - Q(a);
  return Q(b - a) == exact ? shortest_text(b - a) : decimal(exact);
}

// A rational as its shortest digits when it is a double, else to 25 digits and exactly.
std::string exact_text(const Q& q) {
  const double nearest = CGAL::to_double(q);
  return Q(nearest) == q ? shortest_text(nearest) : decimal(q) + " (exactly " + fraction(q) + ")";
}

std::optional<Violation> speed_violation(std::size_t s, TimedPoint a, TimedPoint b, double v) {
  const Q excess = speed_excess(a, b, v);
  if (excess <= 0) return std::nullopt;
  Violation f;
  f.kind = Violation::Kind::too_fast;
  f.segment = s;
  f.time_from = a.t, f.time_to = b.t;
  f.shortfall = decimal(excess);
  f.shortfall_exact = fraction(excess);
  const double d = distance(a.p(), b.p());
  f.fault = "(t = " + shortest_text(a.t) + " to " + shortest_text(b.t) + ") covers " + shortest_text(d) + " in " +
            exact_duration(a.t, b.t) + " s: faster than the robot speed " + shortest_text(v) + " (it needs " +
            shortest_text(d / v) + " s; |dp|^2 - v^2 dt^2 = " + exact_text(excess) + " > 0)";
  return f;
}

// The earliest violation of segment s (a -> b) among the movers, if any.
std::optional<Violation> mover_violation(const std::vector<ExactMover>& movers, std::size_t s, TimedPoint a,
                                         TimedPoint b, double r, const Q& r2, StopPoll* poll) {
  std::optional<Violation> first;
  for (std::size_t j = 0; j < movers.size(); ++j) {
    if (movers[j].certainly_clear(a, b, r)) continue;
    const SegmentView view{movers[j], a, b, r2};
    const std::optional<PieceViolation> p = first_violating_piece(view, poll);
    if (!p) continue;
    const auto [from, to] = violating_times(view, *p);
    if (first && first->time_from <= from) continue;
    Violation v;
    v.kind = Violation::Kind::moving_obstacle;
    v.segment = s;
    v.obstacle = j;
    v.time_from = from, v.time_to = to;
    v.piece_exact = "[" + fraction(p->from) + ", " + fraction(p->to) + "]";
    const auto [exact_from, exact_to] = exact_contact_times(movers[j].source->shape, r, view.relative_at(p->from),
                                                            view.relative_at(p->to), p->from, p->to);
    v.time_exact = {exact_from, exact_to};
    v.shortfall = decimal(p->shortfall);
    v.shortfall_exact = fraction(p->shortfall);
    first = v;
  }
  return first;
}

void require_finite_path(const TimedPath& path) {
  for (const TimedPoint& q : path) require_finite(q.p(), "path point"), require_finite(q.t, "path time");
}

// The judge; `poll` (optional) ticks per exact piece test and throws Stopped when its rule says
// stop.
ValidationResult judge_timed_path(const TimedValidationProblem& problem, const TimedPath& path, StopPoll* poll) {
  require_finite_path(path);
  if (problem.robot_speed) require_finite(*problem.robot_speed, "robot speed");
  ValidationResult result = validate_path(problem.statics, timed_points(path));
  result.timed = true;
  result.arrival_time = arrival_time(path);
  std::optional<Violation> statics = result.violation;
  result.valid = false;
  if (auto t = timing_violation(path)) {
    result.violation = t;
    return result;
  }
  using Kind = Violation::Kind;
  if (statics && (statics->kind == Kind::start_mismatch || statics->kind == Kind::goal_mismatch)) return result;

  const double r = problem.statics.robot_radius;
  std::vector<ExactMover> movers;
  for (const MovingObstacle& m : *problem.moving) movers.emplace_back(m, r);
  const Q r2 = Q(r) * Q(r);
  const std::size_t segments = path.size() < 2 ? path.size() : path.size() - 1;
  for (std::size_t s = 0; s < segments; ++s) {
    const TimedPoint a = path[s], b = path.size() < 2 ? path[s] : path[s + 1];
    std::optional<Violation> fast;
    if (problem.robot_speed) fast = speed_violation(s, a, b, *problem.robot_speed);
    if (!fast && statics && statics->segment == s) {
      result.violation = statics;
      return result;
    }
    std::optional<Violation> hit = mover_violation(movers, s, a, b, r, r2, poll);
    if (fast && hit) fast->also.push_back(std::move(*hit));  // too fast and in a mover's way: both are said
    if (fast || hit) {
      result.violation = fast ? std::move(fast) : std::move(hit);
      return result;
    }
  }
  if (statics) {  // a bounds fault at the last vertex, beyond the segments counted above
    result.violation = statics;
    return result;
  }
  if (problem.after_arrival == AfterArrival::stay && !path.empty()) {
    const auto [a, b] = hold_at_goal(path, *problem.moving);
    if (std::optional<Violation> hit = mover_violation(movers, segments, a, b, r, r2, poll)) {
      hit->at_goal = true;
      result.violation = std::move(hit);
      return result;
    }
  }
  result.valid = true;
  return result;
}

}  // namespace

ValidationResult validate_timed_path(const TimedValidationProblem& problem, const TimedPath& path) {
  return judge_timed_path(problem, path, nullptr);
}

std::optional<ValidationResult> validate_timed_path_until(const TimedValidationProblem& problem, const TimedPath& path,
                                                          const Stop& stop) {
  StopPoll poll(stop);
  try {
    return judge_timed_path(problem, path, &poll);
  } catch (const Stopped&) {
    return std::nullopt;
  }
}

std::pair<TimedPoint, TimedPoint> hold_at_goal(const TimedPath& path, const std::vector<MovingObstacle>& moving) {
  TimedPoint until = path.back();
  for (const MovingObstacle& m : moving) until.t = std::max(until.t, motion_end(m.motion));
  return {path.back(), until};
}

bool within_speed(TimedPoint a, TimedPoint b, double v) { return speed_excess(a, b, v) <= 0; }

TimedPoint arrival_at(TimedPoint from, Point to, double speed, double v) {
  require_finite(from.p(), "path point"), require_finite(from.t, "path time"), require_finite(v, "robot speed");
  TimedPoint next{to.x, to.y, from.t + distance(from.p(), to) / speed};
  for (;; next.t = std::nextafter(next.t, std::numeric_limits<double>::infinity())) {
    require_finite(next.t, "arrival time");
    if (within_speed(from, next, v)) return next;
  }
}

bool timed_segment_clears(const MovingObstacle& obstacle, double r, TimedPoint a, TimedPoint b, StopPoll* poll) {
  require_finite(a.p(), "path point"), require_finite(a.t, "path time");
  require_finite(b.p(), "path point"), require_finite(b.t, "path time");
  const ExactMover mover(obstacle, r);
  if (mover.certainly_clear(a, b, r)) return true;
  return !first_violating_piece(SegmentView{mover, a, b, Q(r) * Q(r)}, poll);
}

}  // namespace psoplan
