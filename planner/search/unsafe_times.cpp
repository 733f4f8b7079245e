#include "unsafe_times.h"

#include "psoplan/geometry/box_grid.h"
#include "psoplan/geometry/departures.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

namespace psoplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A feature of a piece near the edge costs a golden-section search and exact certificates: as
// much as many pieces skipped by their boxes (one unit each), so it counts for more between
// polls (a door's panel near the robot takes about 0.5 ms a feature).
constexpr unsigned kFeatureWork = 64;

struct Vec {
  double x, y;
};
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y}; }
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y}; }
Vec operator*(double k, Vec a) { return {k * a.x, k * a.y}; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y; }
double cross(Vec a, Vec b) { return a.x * b.y - a.y * b.x; }
double norm(Vec a) { return std::hypot(a.x, a.y); }
Vec vec(Point p) { return {p.x, p.y}; }

double point_segment(Vec p, Vec a, Vec b) {
  const Vec ab = b - a;
  const double l2 = dot(ab, ab);
  double u = l2 > 0 ? dot(p - a, ab) / l2 : 0;
  u = std::clamp(u, 0.0, 1.0);
  return norm(p - (a + u * ab));
}

bool segments_cross(Vec a, Vec b, Vec c, Vec d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

double segment_segment(Vec a, Vec b, Vec c, Vec d) {
  if (segments_cross(a, b, c, d)) return 0;
  return std::min({point_segment(a, c, d), point_segment(b, c, d), point_segment(c, a, b), point_segment(d, a, b)});
}

bool inside_ring(const Ring& ring, Vec p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Point a = ring[i], b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

bool inside(const Obstacle& o, Vec p) {
  for (const Polygon& poly : o.polygons) {
    if (!inside_ring(poly.outer, p)) continue;
    bool in_hole = false;
    for (const Ring& h : poly.holes) in_hole = in_hole || inside_ring(h, p);
    if (!in_hole) return true;
  }
  return false;
}

// One piece of the motion: [ka, kb] (either end may be infinite), the offset linear in it,
// computed from its value at `base` (ka, or a time near the robot: near_window).
struct MotionPiece {
  double ka, kb;
  Vec at_ka, velocity;
  MotionSpan span;  // the same exactly, from the keys (for the certificates)
  double base = ka;
  Vec at_base = at_ka;
  Vec offset(double t) const { return at_base + ((std::isfinite(base) ? t - base : 0) * velocity); }
};

// Piece i of a motion with n keys: i = 0 before the first key, 0 < i < n between keys i - 1 and
// i, i = n after the last.
MotionPiece piece_of(const Motion& m, std::size_t i) {
  if (i == 0) {
    const Point first{m.front().dx, m.front().dy};
    return {-kInf, m.front().t, vec(first), {0, 0}, {-kInf, m.front().t, first, first}};
  }
  if (i == m.size()) {
    const Point last{m.back().dx, m.back().dy};
    return {m.back().t, kInf, vec(last), {0, 0}, {m.back().t, kInf, last, last}};
  }
  const double dt = m[i].t - m[i - 1].t;
  const Point p{m[i - 1].dx, m[i - 1].dy}, q{m[i].dx, m[i].dy};
  return {m[i - 1].t, m[i].t, vec(p), {(q.x - p.x) / dt, (q.y - p.y) / dt}, {m[i - 1].t, m[i].t, p, q}};
}

// The pieces [ka, kb] that meet [from, to], in time order: found by binary search on the keys,
// so that a short segment of a long motion costs the pieces it meets, not the motion's length.
// Piece i ends at key i (kept when that key is at or after `from`) and begins at key i - 1
// (kept when that key is at or before `to`).
template <class Visit>
void for_pieces_within(const Motion& m, double from, double to, Visit&& visit) {
  auto by_time = [](const MotionKey& k, double t) { return k.t < t; };
  const std::size_t first = static_cast<std::size_t>(std::lower_bound(m.begin(), m.end(), from, by_time) - m.begin());
  const std::size_t last = static_cast<std::size_t>(
      std::upper_bound(m.begin(), m.end(), to, [](double t, const MotionKey& k) { return t < k.t; }) - m.begin());
  for (std::size_t i = first; i <= last; ++i) visit(piece_of(m, i));
}

// The robot on the edge seen from the obstacle during one motion piece, as a function of tau.
struct EdgeView {
  Vec a, velocity;  // the robot at a + velocity * s, s in [0, duration]
  double duration;
  MotionPiece piece;

  // the relative segment at departure tau (the part of the edge that falls in the piece)
  std::pair<Vec, Vec> relative(double tau) const {
    const double s0 = std::max(0.0, piece.ka - tau), s1 = std::min(duration, piece.kb - tau);
    auto at = [&](double s) { return a + (s * velocity) - piece.offset(tau + s); };
    return {at(std::min(s0, s1)), at(s1)};
  }
};

// The interval of tau in [lo, hi] where the convex function g is below `threshold`, if any.
std::optional<TimeInterval> below(const std::function<double(double)>& g, double lo, double hi, double threshold) {
  double a = lo, b = hi;
  const double phi = (std::sqrt(5.0) - 1) / 2;
  for (int i = 0; i < 90 && b - a > 0; ++i) {  // golden section: the minimum
    const double m1 = b - phi * (b - a), m2 = a + phi * (b - a);
    if (g(m1) <= g(m2)) b = m2;
    else a = m1;
  }
  const double best = (a + b) / 2;
  if (!(g(best) < threshold) && !(g(lo) < threshold) && !(g(hi) < threshold)) return std::nullopt;
  const double at = g(lo) < threshold ? lo : g(hi) < threshold ? hi : best;
  auto edge = [&](double safe, double unsafe) {  // bisection to the boundary, on the unsafe side's outside
    for (int i = 0; i < 70; ++i) {
      const double m = (safe + unsafe) / 2;
      (g(m) < threshold ? unsafe : safe) = m;
    }
    return safe;
  };
  const double from = g(lo) < threshold ? lo : edge(lo, at);
  const double to = g(hi) < threshold ? hi : edge(hi, at);
  return TimeInterval{from, to};
}

// The magnitude of the numbers that do not move: r, the edge's ends, the shape as written.
double static_scale(const MovingObstacle& m, Point a, Point b, double r) {
  Box box{a.x, a.y, a.x, a.y};
  extend(box, b);
  extend(box, m.shape);
  double s = r;
  for (double v : {box.xmin, box.xmax, box.ymin, box.ymax}) s = std::max(s, std::fabs(v));
  return s;
}

double largest_key_offset(const Motion& motion) {
  double s = 0;
  for (const MotionKey& k : motion) s = std::max({s, std::fabs(k.dx), std::fabs(k.dy)});
  return s;
}

Box shape_box(const Obstacle& o) {
  Box box{kInf, kInf, -kInf, -kInf};
  extend(box, o);
  return box;
}

// The offset at t in [ka, kb] of a finite piece, interpolated from the key nearer t: its
// rounding is that of the offsets and the motion between that key and t, which local_scale
// counts (a key far from t in time does not enter).
Vec nearer_key_offset(const MotionPiece& piece, double t) {
  const Vec from_kb = vec(piece.span.at_kb) + ((t - piece.kb) * piece.velocity);
  return t - piece.ka <= piece.kb - t ? piece.at_ka + ((t - piece.ka) * piece.velocity) : from_kb;
}

// The times t of [lo, hi] at which lo_bound <= at + (t - t0) * v <= hi_bound (one axis of a
// linear motion), widened by far more than their rounding; nullopt when none.
std::optional<TimeInterval> axis_window(double at, double t0, double v, double lo_bound, double hi_bound, double lo,
                                        double hi) {
  if (v == 0) return lo_bound <= at && at <= hi_bound ? std::optional<TimeInterval>({lo, hi}) : std::nullopt;
  double t1 = t0 + (lo_bound - at) / v, t2 = t0 + (hi_bound - at) / v;
  if (t1 > t2) std::swap(t1, t2);
  const double slack = 1e-9 * (std::fabs(t0) + std::fabs(t1) + std::fabs(t2) +
                               (std::fabs(lo_bound) + std::fabs(hi_bound) + std::fabs(at)) / std::fabs(v));
  const double from = std::max(lo, t1 - slack), to = std::min(hi, t2 + slack);
  return from <= to ? std::optional<TimeInterval>({from, to}) : std::nullopt;
}

// Where a finite piece's obstacle comes near the edge ab: the times of [ka, kb] at which its
// box comes within `reach` of ab's box (per axis: a linear condition), nullopt when never.
// Outside, the robot on the edge is farther than reach from it: no departure there meets it.
std::optional<TimeInterval> near_window(const MovingObstacle& m, const MotionPiece& piece, Point a, Point b,
                                        double reach) {
  const Box s = shape_box(m.shape);
  const double ex0 = std::min(a.x, b.x) - reach, ex1 = std::max(a.x, b.x) + reach;
  const double ey0 = std::min(a.y, b.y) - reach, ey1 = std::max(a.y, b.y) + reach;
  const std::optional<TimeInterval> x =
      axis_window(piece.at_ka.x, piece.ka, piece.velocity.x, ex0 - s.xmax, ex1 - s.xmin, piece.ka, piece.kb);
  if (!x) return std::nullopt;
  return axis_window(piece.at_ka.y, piece.ka, piece.velocity.y, ey0 - s.ymax, ey1 - s.ymin, x->lo, x->hi);
}

// The departures in [lo, hi] at which the robot meets one feature, certified: the rounded
// interval (widened by the margin) when no departure in [lo, hi] outside it meets the feature,
// decided exactly (departures.h); the whole range when that cannot be shown. By convexity the
// exact set is one interval, so this contains it.
void certified(const ObstacleFeature& f, const EdgeView& view, const Departure& d, double r, double lo, double hi,
               std::optional<TimeInterval> rounded, TimeSet& out) {
  const MotionSpan& span = view.piece.span;
  if (!rounded) {
    if (!departures_clear(f, span, d, r, lo, hi)) out.push_back({lo, hi});
    return;
  }
  const double widen = kUnsafeMargin * (1 + std::fabs(rounded->hi));
  const double il = std::max(lo, rounded->lo - widen), ih = std::min(hi, rounded->hi + widen);
  const bool shown = (il <= lo || departures_clear(f, span, d, r, lo, il)) &&
                     (ih >= hi || departures_clear(f, span, d, r, ih, hi));
  out.push_back(shown ? TimeInterval{il, ih} : TimeInterval{lo, hi});
}

void add_feature_intervals(const MovingObstacle& m, const EdgeView& view, const Departure& dep, double r, double lo,
                           double hi, double threshold, TimeSet& out, StopPoll* poll) {
  const Obstacle& o = m.shape;
  if (o.kind == Obstacle::Kind::circle) {
    if (poll) poll->tick(kFeatureWork);
    const Vec c = vec(o.circle.center);
    auto g = [&](double tau) {
      auto [p, q] = view.relative(tau);
      return point_segment(c, p, q) - o.circle.radius;
    };
    const ObstacleFeature f{o.circle.center, o.circle.center, o.circle.radius};
    certified(f, view, dep, r, lo, hi, below(g, lo, hi, threshold), out);
    return;
  }
  auto ring_edges = [&](const Ring& ring) {
    for (std::size_t k = 0; k < ring.size(); ++k) {
      if (poll) poll->tick(kFeatureWork);
      const Vec c = vec(ring[k]), d = vec(ring[(k + 1) % ring.size()]);
      auto g = [&](double tau) {
        auto [p, q] = view.relative(tau);
        return segment_segment(p, q, c, d);
      };
      certified({ring[k], ring[(k + 1) % ring.size()], 0}, view, dep, r, lo, hi, below(g, lo, hi, threshold), out);
    }
  };
  for (const Polygon& poly : o.polygons) {
    ring_edges(poly.outer);
    for (const Ring& h : poly.holes) ring_edges(h);
  }
}

// A polygon's interior: the gaps of [lo, hi] between the boundary's certified intervals in which
// the robot is inside (it cannot cross the boundary within a gap, so one point decides each,
// exactly).
void add_interior(const MovingObstacle& m, const EdgeView& view, const Departure& dep, double lo, double hi,
                  TimeSet& edges) {
  if (m.shape.kind == Obstacle::Kind::circle) return;
  const TimeSet near = merged(edges);
  double from = lo;
  auto test_gap = [&](double a, double b) {
    const double mid = std::isfinite(b) ? (a + b) / 2 : a + 1;
    if (a < b && departure_starts_inside(m.shape, view.piece.span, dep, mid)) edges.push_back({a, b});
  };
  for (const TimeInterval& i : near) {
    if (i.lo > from) test_gap(from, std::min(i.lo, hi));
    from = std::max(from, i.hi);
  }
  if (from < hi) test_gap(from, hi);
}

// The least distance from segment pq (the robot seen from the obstacle) to the obstacle.
double relative_distance(const Obstacle& o, Vec p, Vec q) {
  if (o.kind == Obstacle::Kind::circle) return std::max(0.0, point_segment(vec(o.circle.center), p, q) - o.circle.radius);
  double least = kInf;
  auto ring_edges = [&](const Ring& ring) {
    for (std::size_t k = 0; k < ring.size(); ++k)
      least = std::min(least, segment_segment(p, q, vec(ring[k]), vec(ring[(k + 1) % ring.size()])));
  };
  for (const Polygon& poly : o.polygons) {
    ring_edges(poly.outer);
    for (const Ring& h : poly.holes) ring_edges(h);
  }
  return least > 0 && inside(o, p) ? 0 : least;
}

// The distance from segment pq to the box [xlo, xhi] x [ylo, yhi] (0 when they meet).
double segment_box_distance(Vec p, Vec q, double xlo, double ylo, double xhi, double yhi) {
  auto within = [&](Vec v) { return xlo <= v.x && v.x <= xhi && ylo <= v.y && v.y <= yhi; };
  if (within(p) || within(q)) return 0;
  const Vec c[4] = {{xlo, ylo}, {xhi, ylo}, {xhi, yhi}, {xlo, yhi}};
  double least = kInf;
  for (int i = 0; i < 4; ++i) least = std::min(least, segment_segment(p, q, c[i], c[(i + 1) % 4]));
  return least;
}

// The box the shape sweeps over piece i (between its offsets at the piece's ends).
Box swept_box(const Box& shape, const MotionPiece& piece) {
  const Vec o1 = piece.at_ka, o2 = std::isfinite(piece.kb) && std::isfinite(piece.ka) ? piece.offset(piece.kb) : o1;
  return {shape.xmin + std::min(o1.x, o2.x), shape.ymin + std::min(o1.y, o2.y), shape.xmax + std::max(o1.x, o2.x),
          shape.ymax + std::max(o1.y, o2.y)};
}

// Are the obstacle's positions during the piece (its shape's box swept over the offsets at the
// piece's ends: the offset is linear in between) farther than `reach` from the box of ab?
bool piece_apart(const MovingObstacle& m, const MotionPiece& piece, Point a, Point b, double reach) {
  const Box s = swept_box(shape_box(m.shape), piece);
  const double gx = std::max({0.0, s.xmin - std::max(a.x, b.x), std::min(a.x, b.x) - s.xmax});
  const double gy = std::max({0.0, s.ymin - std::max(a.y, b.y), std::min(a.y, b.y) - s.ymax});
  if (gx > reach || gy > reach) return true;
  // a slanted edge's box is large: the segment itself against the swept box (its rounding, a
  // few ulps of the coordinates, is far below reach - r)
  return segment_box_distance(vec(a), vec(b), s.xmin, s.ymin, s.xmax, s.ymax) > reach;
}

}  // namespace

double timed_segment_distance(const MovingObstacle& m, TimedPoint a, TimedPoint b, double reach, StopPoll* poll) {
  const double duration = b.t - a.t;
  const Vec velocity = duration > 0 ? (1 / duration) * (vec(b.p()) - vec(a.p())) : Vec{0, 0};
  double least = kInf;
  for_pieces_within(m.motion, a.t, b.t, [&](const MotionPiece& piece) {
    if (poll) poll->tick();
    const double from = std::max(a.t, piece.ka), to = std::min(b.t, piece.kb);
    if (from > to || piece_apart(m, piece, a.p(), b.p(), reach)) return;
    auto at = [&](double t) { return vec(a.p()) + ((t - a.t) * velocity) - piece.offset(t); };
    least = std::min(least, relative_distance(m.shape, at(from), at(to)));
  });
  return least;
}

std::optional<bool> clearance_beyond_band(const MovingObstacle& m, double r, TimedPoint a, TimedPoint b,
                                          StopPoll* poll) {
  const double d = timed_segment_distance(m, a, b, 2 * r + 1e-6, poll), band = 1e-7 * (1 + r + d);
  if (d >= r + band) return true;
  if (d < r - band) return false;
  return std::nullopt;
}

TimeSet merged(TimeSet set) {
  std::sort(set.begin(), set.end(), [](const TimeInterval& a, const TimeInterval& b) { return a.lo < b.lo; });
  TimeSet out;
  for (const TimeInterval& i : set) {
    if (!out.empty() && i.lo <= out.back().hi) out.back().hi = std::max(out.back().hi, i.hi);
    else out.push_back(i);
  }
  return out;
}

TimeSet safe_times(const TimeSet& unsafe) {
  TimeSet safe;
  double from = 0;
  for (const TimeInterval& i : merged(unsafe)) {
    if (i.lo > from) safe.push_back({from, i.lo});
    from = std::max(from, i.hi);
  }
  if (from < kInf) safe.push_back({from, kInf});
  return safe;
}

namespace {

// A finite moving piece narrowed to the departures whose edge meets the obstacle's near window
// (near_window, within reach), and re-based there: its offsets then computed from the offset
// at the window's start (nearer_key_offset). False when no departure of [lo, hi] comes near.
bool narrow_to_near(const MovingObstacle& m, MotionPiece& piece, Point a, Point b, double duration, double reach,
                    double& lo, double& hi) {
  if (!std::isfinite(piece.ka) || !std::isfinite(piece.kb) || (piece.velocity.x == 0 && piece.velocity.y == 0))
    return true;
  const std::optional<TimeInterval> near = near_window(m, piece, a, b, reach);
  if (!near) return false;
  lo = std::max(lo, near->lo - duration), hi = std::min(hi, near->hi);
  if (!(lo <= hi)) return false;
  piece.base = near->lo, piece.at_base = nearer_key_offset(piece, near->lo);
  return true;
}

// The magnitude of what the rounded search computes with on the piece's departures [lo, hi]:
// the edge, the shape, the offsets there, the motion over those times (rounding in t moves the
// obstacle by |v| ulp(t)) and from the key its base was taken from (nearer_key_offset), so that
// a key far away in time or space does not widen the margin.
double local_scale(const MovingObstacle& m, const MotionPiece& piece, Point a, Point b, double r, double lo,
                   double hi, double duration) {
  const double speed = std::fabs(piece.velocity.x) + std::fabs(piece.velocity.y);
  const Vec o1 = piece.offset(lo), o2 = piece.offset(hi + duration);
  double s = std::max({static_scale(m, a, b, r), std::fabs(o1.x), std::fabs(o1.y), std::fabs(o2.x), std::fabs(o2.y),
                       speed > 0 ? speed * (std::fabs(lo) + std::fabs(hi) + duration) : 0.0});
  if (std::isfinite(piece.ka) && std::isfinite(piece.kb) && speed > 0) {
    const bool from_ka = piece.base - piece.ka <= piece.kb - piece.base;
    const Point key = from_ka ? piece.span.at_ka : piece.span.at_kb;
    const double since = std::fabs(piece.base - (from_ka ? piece.ka : piece.kb));
    s = std::max({s, std::fabs(key.x), std::fabs(key.y), speed * since});
  }
  return s;
}

}  // namespace

MotionIndex::MotionIndex(const MovingObstacle& m)
    : pieces_(m.motion.size() + 1), largest_offset_(largest_key_offset(m.motion)), nodes_(4 * pieces_) {
  const Box shape = shape_box(m.shape);
  std::vector<Box> swept;
  for (std::size_t i = 0; i < pieces_; ++i) swept.push_back(swept_box(shape, piece_of(m.motion, i)));
  build(0, 0, pieces_, swept);
}

void MotionIndex::build(std::size_t node, std::size_t lo, std::size_t hi, const std::vector<Box>& swept) {
  if (hi - lo == 1) {
    nodes_[node] = swept[lo];
    return;
  }
  const std::size_t mid = (lo + hi) / 2;
  build(2 * node + 1, lo, mid, swept);
  build(2 * node + 2, mid, hi, swept);
  nodes_[node] = nodes_[2 * node + 1];
  extend(nodes_[node], nodes_[2 * node + 2]);
}

void MotionIndex::collect(std::size_t node, std::size_t lo, std::size_t hi, const Box& query,
                          std::vector<std::size_t>& out) const {
  if (!boxes_meet(nodes_[node], query)) return;
  if (hi - lo == 1) return out.push_back(lo);
  const std::size_t mid = (lo + hi) / 2;
  collect(2 * node + 1, lo, mid, query, out);
  collect(2 * node + 2, mid, hi, query, out);
}

std::vector<std::size_t> MotionIndex::near(Point a, Point b, double reach) const {
  const Box query{std::min(a.x, b.x) - reach, std::min(a.y, b.y) - reach, std::max(a.x, b.x) + reach,
                  std::max(a.y, b.y) + reach};
  std::vector<std::size_t> out;
  collect(0, 0, pieces_, query, out);
  return out;
}

namespace {

// The pieces of m whose departures tau >= 0 matter (those that end at or after t = 0), or, with
// an index, those of them that come within reach of the edge too.
template <class Visit>
void for_departure_pieces(const MovingObstacle& m, const MotionIndex* index, Point a, Point b, double reach,
                          Visit&& visit) {
  if (!index) return for_pieces_within(m.motion, 0, kInf, visit);
  for (std::size_t i : index->near(a, b, reach))
    if (i == m.motion.size() || m.motion[i].t >= 0) visit(piece_of(m.motion, i));
}

}  // namespace

TimeSet unsafe_departures(const MovingObstacle& m, double r, Point a, Point b, double duration, StopPoll* poll,
                          const MotionIndex* index, std::size_t* searched) {
  // the quick box filter (piece_apart, the index) is rounded against every offset's size
  const double offsets = index ? index->largest_offset() : largest_key_offset(m.motion);
  const double quick_reach = 2 * (r + kUnsafeMargin * std::max(static_scale(m, a, b, r), offsets));
  // a box within this of the edge's is near: beyond twice r, by the edge's and shape's size
  const double near_reach = 2 * r + static_scale(m, a, b, r);
  const Vec velocity = duration > 0 ? (1 / duration) * (vec(b) - vec(a)) : Vec{0, 0};
  TimeSet out;
  // departures tau >= 0: the pieces that end at or after t = 0
  for_departure_pieces(m, index, a, b, quick_reach, [&](MotionPiece piece) {
    // departures whose edge overlaps the piece: tau in [ka - duration, kb], and tau >= 0; past
    // the last key the obstacle stands still, so one unit past it decides every later tau
    double lo = std::max(0.0, piece.ka - duration), hi = piece.kb;
    const bool open_end = !std::isfinite(hi);
    if (open_end) hi = std::max(lo, piece.ka) + 1;
    if (!(lo <= hi) || piece_apart(m, piece, a, b, quick_reach) ||
        !narrow_to_near(m, piece, a, b, duration, near_reach, lo, hi)) {
      if (poll) poll->tick();
      return;
    }
    if (searched) ++*searched;
    const double threshold = r + kUnsafeMargin * local_scale(m, piece, a, b, r, lo, hi, duration);
    TimeSet here;
    const EdgeView view{vec(a), velocity, duration, piece};
    const Departure dep{a, b, duration};
    add_feature_intervals(m, view, dep, r, lo, hi, threshold, here, poll);
    add_interior(m, view, dep, lo, hi, here);
    for (TimeInterval& i : here) {
      if (open_end && i.hi >= hi) i.hi = kInf;  // the obstacle stands still after its last key
      out.push_back(i);
    }
  });
  return merged(out);
}

}  // namespace psoplan
