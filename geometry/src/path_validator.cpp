// The judge: decides validity against the true disk in rational arithmetic (GMP), independent of
// the k-gon C-space. Double intervals only skip edges that are certainly farther than the
// current minimum; every distance that decides anything is computed exactly.
#include "psoplan/geometry/path_validator.h"

#include "psoplan/geometry/number_text.h"

#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/intersections.h>
#include <CGAL/squared_distance_2.h>
#include <gmp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>
#include <tuple>

#include <CGAL/Polygon_2_algorithms.h>

#include "arc.h"
#include "epick.h"
#include "rational.h"
#include "psoplan/geometry/box_grid.h"
#include "psoplan/geometry/predicates.h"

namespace psoplan {
namespace {
using namespace rational;
using I = CGAL::Interval_nt<>;

// Exact squared distance between segments ab and cd, either possibly a single point.
Q squared_distance(Point a, Point b, Point c, Point d) {
  if (a == b && c == d) return CGAL::squared_distance(qpoint(a), qpoint(c));
  if (a == b) return CGAL::squared_distance(qpoint(a), QSegment(qpoint(c), qpoint(d)));
  if (c == d) return CGAL::squared_distance(qpoint(c), QSegment(qpoint(a), qpoint(b)));
  return CGAL::squared_distance(QSegment(qpoint(a), qpoint(b)), QSegment(qpoint(c), qpoint(d)));
}

// The exact squared distance from p to segment cd, in rationals: the nearer end, or the line's.
Q point_segment_squared(Point p, Point c, Point d) {
  const Q px(p.x), py(p.y), cx(c.x), cy(c.y);
  const Q wx = px - cx, wy = py - cy;
  if (c == d) return wx * wx + wy * wy;
  const Q ex = Q(d.x) - cx, ey = Q(d.y) - cy;
  const Q dot = wx * ex + wy * ey;
  if (dot <= 0) return wx * wx + wy * wy;
  const Q len2 = ex * ex + ey * ey;
  if (dot >= len2) {
    const Q vx = px - Q(d.x), vy = py - Q(d.y);
    return vx * vx + vy * vy;
  }
  const Q cross = wx * ey - wy * ex;
  return cross * cross / len2;
}

// squared_distance(a, b, c, d) for segments that do not meet (either possibly a point): the
// least of the four end-to-segment distances, computed exactly only for the ends whose
// certified lower bound does not exceed another's upper (usually one of the four).
Q squared_distance_apart(Point a, Point b, Point c, Point d) {
  if (c == d) return point_segment_squared(c, a, b);
  if (a == b) return point_segment_squared(a, c, d);
  const std::tuple<Point, Point, Point> ends[4] = {{a, c, d}, {b, c, d}, {c, a, b}, {d, a, b}};
  double lower[4], upper[4], least_upper = INFINITY;
  bool bounded = true;
  for (int k = 0; k < 4; ++k) {
    bounded = bounded && detail::point_segment_bounds_fast(std::get<0>(ends[k]), std::get<1>(ends[k]), std::get<2>(ends[k]),
                                                      lower[k], upper[k]);
    if (bounded) least_upper = std::min(least_upper, upper[k]);
  }
  std::optional<Q> best;
  for (int k = 0; k < 4; ++k) {
    if (bounded && lower[k] > least_upper) continue;  // certainly not the least
    Q e = point_segment_squared(std::get<0>(ends[k]), std::get<1>(ends[k]), std::get<2>(ends[k]));
    if (!best || e < *best) best = std::move(e);
  }
  return *best;
}

// A certified lower bound on the squared distance between the bounding boxes of ab and cd.
// Plain doubles, rounded to nearest: five operations each off by at most half an ulp, so
// shrinking the result by 2^-50 (and a hair for underflow) leaves it below the exact value.
// (It runs for every segment and obstacle: interval arithmetic here was a third of a batch.)
double box_distance_lower_bound(Point a, Point b, Point c, Point d) {
  auto gap = [](double lo1, double hi1, double lo2, double hi2) { return std::max({0.0, lo2 - hi1, lo1 - hi2}); };
  const double gx = gap(std::min(a.x, b.x), std::max(a.x, b.x), std::min(c.x, d.x), std::max(c.x, d.x));
  const double gy = gap(std::min(a.y, b.y), std::max(a.y, b.y), std::min(c.y, d.y), std::max(c.y, d.y));
  return std::max(0.0, (gx * gx + gy * gy) * (1 - 0x1p-50) - 0x1p-1000);
}

// Do the closed segments ab and cd (either possibly a point) share a point? Exact.
bool segments_meet(Point a, Point b, Point c, Point d) {
  // disjoint boxes first: comparisons of the coordinates themselves, exact
  if (std::max(a.x, b.x) < std::min(c.x, d.x) || std::max(c.x, d.x) < std::min(a.x, b.x) ||
      std::max(a.y, b.y) < std::min(c.y, d.y) || std::max(c.y, d.y) < std::min(a.y, b.y))
    return false;
  if (a == b && c == d) return a == c;
  if (a == b) return orientation(c, d, a) == 0 && within_segment_box(c, d, a);
  if (c == d) return orientation(a, b, c) == 0 && within_segment_box(a, b, c);
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && within_segment_box(a, b, c)) || (o2 == 0 && within_segment_box(a, b, d)) ||
         (o3 == 0 && within_segment_box(c, d, a)) || (o4 == 0 && within_segment_box(c, d, b));
}

// Certified bounds on an exact squared distance, from interval arithmetic.
struct DistanceBounds {
  double lower, upper;
};

}  // namespace

// point_segment_bounds below in plain doubles, 3-4 times faster than intervals. Why it is
// certified: each rounded operation is off by at most one ulp (in any rounding mode: it also
// runs inside the interval code's upward mode), so each computed quantity is within 8 ulps of
// the sum of its terms' magnitudes (2^-49 of it) of its exact value; every bound is widened by
// 2^-48 of that sum, which also covers the rounding of the widening, and by 2^-1000 for
// underflow (a subnormal result is off by 2^-1074 at most). With the differences at most 2^200
// nothing overflows, and with cd at least 2^-200 long the division by its squared length does
// not magnify the 2^-1000. Outside those ranges: false (the intervals decide).
bool detail::point_segment_bounds_fast(Point p, Point c, Point d, double& lower, double& upper) {
  constexpr double kRel = 0x1p-48, kAbs = 0x1p-1000, kMost = 0x1p200;
  const double wx = p.x - c.x, wy = p.y - c.y, vx = p.x - d.x, vy = p.y - d.y;
  const double ex = d.x - c.x, ey = d.y - c.y;
  if (!(std::max({std::abs(wx), std::abs(wy), std::abs(vx), std::abs(vy), std::abs(ex), std::abs(ey)}) <= kMost))
    return false;
  const double to_c = wx * wx + wy * wy, to_d = vx * vx + vy * vy;  // sums of positive terms
  const double c_lo = to_c * (1 - kRel) - kAbs, c_hi = to_c * (1 + kRel) + kAbs;
  const double d_lo = to_d * (1 - kRel) - kAbs, d_hi = to_d * (1 + kRel) + kAbs;
  auto at_end = [&](double lo, double hi) { lower = std::max(0.0, lo), upper = hi; return true; };
  if (c == d) return at_end(c_lo, c_hi);
  const double len2 = ex * ex + ey * ey;
  if (!(len2 >= 0x1p-400)) return false;
  const double dot = wx * ex + wy * ey, dot_terms = std::abs(wx * ex) + std::abs(wy * ey);
  const double dot_err = kRel * dot_terms + kAbs;
  if (dot + dot_err < 0) return at_end(c_lo, c_hi);  // the foot certainly before c
  const double rest = len2 - dot, rest_err = 2 * kRel * (len2 + dot_terms) + kAbs;  // len2 - dot
  if (rest + rest_err < 0) return at_end(d_lo, d_hi);  // certainly beyond d
  const double cross = wx * ey - wy * ex;
  const double cross_err = kRel * (std::abs(wx * ey) + std::abs(wy * ex)) + kAbs;
  const double cross_lo = std::max(0.0, std::abs(cross) - cross_err), cross_hi = std::abs(cross) + cross_err;
  const double len2_lo = len2 * (1 - kRel), len2_hi = len2 * (1 + kRel);
  lower = std::max(0.0, ((cross_lo * cross_lo) * (1 - kRel) - kAbs) / len2_hi * (1 - kRel));
  upper = std::min(c_hi, d_hi);
  if (dot - dot_err >= 0 && rest - rest_err >= 0)  // the foot certainly on cd: the line's distance
    upper = std::min(upper, (cross_hi * cross_hi) * (1 + kRel) / len2_lo * (1 + kRel) + kAbs);
  return true;
}

namespace {

// A lower bound on the squared distance between segments ab and cd that do not meet, from
// point_segment_bounds_fast (looser than the intervals: a filter that skips what is certainly
// far, before the intervals' tighter bounds); 0 when it says nothing.
double segment_lower_fast(Point a, Point b, Point c, Point d) {
  double lower = INFINITY, lo, hi;
  for (const auto& [p, u, v] : {std::tuple{a, c, d}, std::tuple{b, c, d}, std::tuple{c, a, b}, std::tuple{d, a, b}}) {
    if (!detail::point_segment_bounds_fast(p, u, v, lo, hi)) return 0;
    lower = std::min(lower, lo);
  }
  return lower;
}

// Squared distance from p to segment cd: at least the distance to cd's line, at most the
// distance to either end, and equal to the line's when p's foot certainly lies on cd.
// IT: CGAL::Interval_nt<> (each operation sets the rounding mode), or Interval_nt<false> inside
// one CGAL::Protect_FPU_rounding (the C-space's hot tests).
template <class IT = I>
DistanceBounds point_segment_bounds(Point p, Point c, Point d) {
  using I = IT;
  const I wx = I(p.x) - I(c.x), wy = I(p.y) - I(c.y);
  const I to_c = CGAL::square(wx) + CGAL::square(wy);
  const I to_d = CGAL::square(I(p.x) - I(d.x)) + CGAL::square(I(p.y) - I(d.y));
  DistanceBounds b{0, std::min(to_c.sup(), to_d.sup())};
  if (c == d) return {to_c.inf(), to_c.sup()};
  const I ex = I(d.x) - I(c.x), ey = I(d.y) - I(c.y);
  const I len2 = CGAL::square(ex) + CGAL::square(ey);
  if (!(len2.inf() > 0)) return b;  // underflow: keep the trivial bounds
  const I dot = wx * ex + wy * ey;
  // the foot certainly beyond an end: that end is the nearest point
  if (dot.sup() < 0) return {to_c.inf(), to_c.sup()};
  if ((len2 - dot).sup() < 0) return {to_d.inf(), to_d.sup()};
  const I line = CGAL::square(wx * ey - wy * ex) / len2;
  b.lower = std::max(0.0, line.inf());
  if (dot.inf() >= 0 && (len2 - dot).inf() >= 0) b.upper = std::min(b.upper, line.sup());
  return b;
}

// Bounds on the squared distance between segments ab and cd that do not meet: the minimum of
// the four end-to-segment distances.
template <class IT = I>
DistanceBounds segment_bounds(Point a, Point b, Point c, Point d) {
  DistanceBounds out{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  auto take = [&](DistanceBounds x) {
    out.lower = std::min(out.lower, x.lower);
    out.upper = std::min(out.upper, x.upper);
  };
  take(point_segment_bounds<IT>(a, c, d));
  take(point_segment_bounds<IT>(b, c, d));
  take(point_segment_bounds<IT>(c, a, b));
  take(point_segment_bounds<IT>(d, a, b));
  return out;
}

// Which side of a ring p lies on: 1 inside, 0 on it, -1 outside. Exact (crossing count with
// exact orientations; no allocation, as this runs for every segment and polygon).
int ring_side(const Ring& ring, Point p) {
  bool inside = false;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point u = ring[i], v = ring[(i + 1) % ring.size()];
    const bool in_box = within_segment_box(u, v, p);
    const bool straddles = (u.y > p.y) != (v.y > p.y);
    if (!in_box && !straddles) continue;
    const int o = orientation(u, v, p);
    if (o == 0 && in_box) return 0;
    if (straddles && (v.y > u.y ? o > 0 : o < 0)) inside = !inside;  // crosses right of p
  }
  return inside ? 1 : -1;
}

bool strictly_inside(const Polygon& polygon, Point p) {
  if (ring_side(polygon.outer, p) != 1) return false;
  for (const Ring& h : polygon.holes)
    if (ring_side(h, p) != -1) return false;
  return true;
}

}  // namespace

// The judge's spatial index (see JudgeIndex in path_validator.h): it only chooses which
// obstacles and edges the exact tests look at, and every one it leaves out is one the loop over
// all of them would have skipped by its box test (see the reach bounds below).
struct PolygonIndex {
  struct Edge {
    Point c, d;
    std::uint32_t ring;  // 0 the outer ring, k the k-th hole
  };
  std::vector<Edge> edges;
  BoxGrid grid;
};

struct JudgeIndex::Impl {
  const std::vector<Obstacle>* obstacles = nullptr;
  std::vector<Box> boxes;  // the judge's box of each obstacle (judge_boxes)
  BoxGrid reach;  // each obstacle's box grown by its circle radius
  std::vector<std::vector<std::unique_ptr<PolygonIndex>>> polygons;  // per obstacle, per polygon (or none)
};

namespace {

// Each obstacle's box as the judge tests it: a circle's centre, a polygon obstacle's outer rings.
std::vector<Box> judge_boxes(const std::vector<Obstacle>& obstacles) {
  std::vector<Box> boxes;
  for (const Obstacle& o : obstacles) {
    if (o.kind == Obstacle::Kind::circle) {
      const Point c = o.circle.center;
      boxes.push_back({c.x, c.y, c.x, c.y});
    } else if (o.polygons.empty()) {  // (the readers never make one)
      boxes.push_back({INFINITY, INFINITY, INFINITY, INFINITY});
    } else {
      Box b = bounding_box(o.polygons.front().outer);
      for (const Polygon& p : o.polygons) extend(b, bounding_box(p.outer));
      boxes.push_back(b);
    }
  }
  return boxes;
}

// Polygons with fewer edges are looped over whole: their boxes already prune well.
constexpr std::size_t kIndexedEdges = 32;

std::unique_ptr<PolygonIndex> polygon_index(const Polygon& polygon) {
  auto index = std::make_unique<PolygonIndex>();
  std::vector<Box> boxes;
  auto add_ring = [&](const Ring& ring, std::uint32_t k) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point c = ring[i], d = ring[(i + 1) % ring.size()];
      index->edges.push_back({c, d, k});
      boxes.push_back(segment_box(c, d));
    }
  };
  add_ring(polygon.outer, 0);
  for (std::size_t h = 0; h < polygon.holes.size(); ++h) add_ring(polygon.holes[h], static_cast<std::uint32_t>(h + 1));
  if (index->edges.size() < kIndexedEdges) return nullptr;
  index->grid = BoxGrid(boxes);
  return index;
}

// The per-axis distance within which a box test `box_distance_lower_bound(...) <= prune` can
// pass: that bound is the squared gap shrunk by (1 - 2^-50) less 2^-1000, each gap off by an
// ulp at most, so the true gap is below sqrt(prune) (1 + 2^-48) + 2^-500.
double reach_for(double prune) { return widened(std::sqrt(prune)); }

template <class F>
void for_each_edge(const Polygon& polygon, F f) {
  auto ring_edges = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) f(ring[i], ring[(i + 1) % ring.size()]);
  };
  ring_edges(polygon.outer);
  for (const Ring& h : polygon.holes) ring_edges(h);
}

// Where segment ab (a != b) first enters the polygon's open interior, as the exact parameter t
// in [0, 1) along ab, or nothing when it never does. Split ab at every boundary contact and test
// each piece's midpoint exactly: the first piece inside begins at the entry. (It runs for every
// violation, also the margin escape's many short probes: the exact kernel only where ab meets
// an edge, and the rings converted once.)
std::optional<Q> interior_entry(const Polygon& polygon, Point a, Point b) {
  const QPoint qa = qpoint(a), qb = qpoint(b);
  const K::Vector_2 ab = qb - qa;
  const Q len2 = ab.squared_length();
  std::vector<Q> cuts{Q(0), Q(1)};
  auto param = [&](const QPoint& p) { return ((p - qa) * ab) / len2; };
  for_each_edge(polygon, [&](Point c, Point d) {
    if (!segments_meet(a, b, c, d)) return;
    auto hit = CGAL::intersection(QSegment(qa, qb), QSegment(qpoint(c), qpoint(d)));
    if (!hit) return;
    if (const QPoint* p = boost::get<QPoint>(&*hit)) cuts.push_back(param(*p));
    if (const QSegment* s = boost::get<QSegment>(&*hit)) {
      cuts.push_back(param(s->source()));
      cuts.push_back(param(s->target()));
    }
  });
  if (cuts.size() == 2) return strictly_inside(polygon, a) ? std::optional<Q>(Q(0)) : std::nullopt;  // all in or out
  std::sort(cuts.begin(), cuts.end());
  auto exact_ring = [](const Ring& ring) {
    std::vector<QPoint> pts;
    for (Point q : ring) pts.push_back(qpoint(q));
    return pts;
  };
  const std::vector<QPoint> outer = exact_ring(polygon.outer);
  std::vector<std::vector<QPoint>> holes;
  for (const Ring& h : polygon.holes) holes.push_back(exact_ring(h));
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (cuts[i] == cuts[i + 1]) continue;
    // The midpoint is rational, not a double: test it with the exact kernel.
    const QPoint m = qa + ab * ((cuts[i] + cuts[i + 1]) / 2);
    bool in = CGAL::bounded_side_2(outer.begin(), outer.end(), m, K()) == CGAL::ON_BOUNDED_SIDE;
    for (const std::vector<QPoint>& h : holes)
      in = in && CGAL::bounded_side_2(h.begin(), h.end(), m, K()) == CGAL::ON_UNBOUNDED_SIDE;
    if (in) return cuts[i];
  }
  return std::nullopt;
}

// For a point robot: does segment ab (touching the boundary) enter the polygon's interior?
bool enters_interior(const Polygon& polygon, Point a, Point b) { return interior_entry(polygon, a, b).has_value(); }

// Running exact minimum squared distance from the path to one obstacle.
struct ObstacleMinimum {
  bool known = false;
  std::optional<Q> value;  // (set when known: an unset one allocates nothing)
  double upper = std::numeric_limits<double>::infinity();
  void offer(const Q& d) {
    if (known && !(d < *value)) return;
    known = true;
    value = d;
    upper = CGAL::to_interval(d).second;
  }
};

// strictly_inside through the index: ring_side's crossings come only from edges whose y range
// holds p.y and that reach p.x or beyond (an edge wholly left of p crosses left of it), so the
// edges in the box [p.x, inf] x [p.y, p.y] decide each ring as ring_side over all would.
bool strictly_inside(const Polygon& polygon, const PolygonIndex* index, Point p) {
  if (!index) return strictly_inside(polygon, p);
  static thread_local std::vector<signed char> side __attribute__((tls_model("initial-exec")));  // per ring: 1 in, 0 on, -1 out
  side.assign(polygon.holes.size() + 1, -1);
  index->grid.query({p.x, p.y, INFINITY, p.y}, [&](std::uint32_t e) {
    const PolygonIndex::Edge& edge = index->edges[e];
    signed char& s = side[edge.ring];
    const Point u = edge.c, v = edge.d;
    const bool in_box = within_segment_box(u, v, p);
    const bool straddles = (u.y > p.y) != (v.y > p.y);
    if (s == 0 || (!in_box && !straddles)) return;
    const int o = orientation(u, v, p);
    if (o == 0 && in_box) s = 0;
    else if (straddles && (v.y > u.y ? o > 0 : o < 0)) s = -s;
  });
  if (side[0] != 1) return false;
  return std::all_of(side.begin() + 1, side.end(), [](signed char s) { return s == -1; });
}

// The polygon's edges that may pass the box test against ab at `prune_above`: all of them, or
// through the index those within reach_for(prune_above) of ab's box.
template <class F>
void for_each_near_edge(const Polygon& polygon, const PolygonIndex* index, Point a, Point b, double prune_above,
                        F f) {
  if (!index || !std::isfinite(prune_above)) return for_each_edge(polygon, f);
  index->grid.query(grown_box(a, b, reach_for(prune_above)), [&](std::uint32_t e) {
    f(index->edges[e].c, index->edges[e].d);
  });
}

// Which side of a polygon a path's point is on, carried along the path: a segment that does not
// meet the polygon's (closed) boundary has both ends on the same side, so the next segment,
// starting where it ended, needs no ring test (on a map's frame, the costliest part of a test).
struct InsideCache {
  bool known = false;
  Point at;
  bool inside = false;
};

// An edge of a polygon near ab, with certified bounds on its squared distance to ab.
struct NearEdge {
  double lower, upper;
  Point c, d;
};

enum class Contact { none, meets, inside };

// The interval phase of segment_polygon_distance: whether ab meets the polygon's boundary or
// lies inside it, else its edges whose lower bound does not exceed `bound` (on return: the
// smallest upper bound, or prune_above), one of which is the nearest. The answer does not
// depend on the order edges come in (a minimum, and an "any meets").
Contact near_edges(const Polygon& polygon, const PolygonIndex* index, Point a, Point b, double prune_above,
                   InsideCache* side, std::vector<NearEdge>& kept, double& bound) {
  kept.clear();
  // the exact orientations of segments_meet first, in the default rounding mode; then the
  // bounds of the edges left, under one rounding-mode switch
  bool meets = false;
  for_each_near_edge(polygon, index, a, b, prune_above, [&](Point c, Point d) {
    if (meets || box_distance_lower_bound(a, b, c, d) > prune_above) return;
    meets = segments_meet(a, b, c, d);
    kept.push_back({0, 0, c, d});
  });
  if (meets) {
    if (side) side->known = false;
    return Contact::meets;
  }
  bound = prune_above;
  // The plain-double filter first, in the default rounding mode: an edge certainly farther
  // than prune_above is left out (it cannot set the minimum, and it clears r: see defer).
  std::size_t n = 0;
  for (const NearEdge& e : kept)
    if (!(segment_lower_fast(a, b, e.c, e.d) > bound)) kept[n++] = e;
  kept.resize(n);
  if (n) {  // the intervals' tighter bounds for the rest (most pieces have none left)
    using IU = CGAL::Interval_nt<false>;
    CGAL::Protect_FPU_rounding<true> upward;
    n = 0;
    for (const NearEdge& e : kept) {
      const DistanceBounds b2 = segment_bounds<IU>(a, b, e.c, e.d);
      if (b2.lower > bound) continue;
      bound = std::min(bound, b2.upper);
      kept[n++] = {b2.lower, b2.upper, e.c, e.d};
    }
    kept.resize(n);
  }
  // no boundary contact: all inside or all out, and b on a's side
  const bool inside = side && side->known && side->at == a ? side->inside : strictly_inside(polygon, index, a);
  if (side) *side = {true, b, inside};
  return inside ? Contact::inside : Contact::none;
}

std::vector<NearEdge>& near_edge_scratch() {
  static thread_local std::vector<NearEdge> kept __attribute__((tls_model("initial-exec")));  // see for_cells_near
  return kept;
}

// Exact min squared distance from ab to a closed polygon region (0 if ab meets it), or nothing
// when every edge's certified lower bound exceeds prune_above (it cannot lower the minimum).
// Interval bounds first (near_edges); the exact distance only for edges whose lower bound does
// not exceed the smallest upper bound (one of them is the minimum).
std::optional<Q> segment_polygon_distance(const Polygon& polygon, const PolygonIndex* index, Point a, Point b,
                                          double prune_above, InsideCache* side = nullptr) {
  std::vector<NearEdge>& kept = near_edge_scratch();
  double bound = prune_above;
  if (near_edges(polygon, index, a, b, prune_above, side, kept, bound) != Contact::none) return Q(0);
  std::optional<Q> best;
  for (const NearEdge& e : kept) {
    if (e.lower > bound) continue;
    Q d2 = squared_distance_apart(a, b, e.c, e.d);  // (near_edges found no edge meeting ab)
    if (!best || d2 < *best) best = d2;
  }
  return best;
}

// A point robot may touch a polygon; it is invalid only if it enters the open interior.
bool enters(const Polygon& p, Point a, Point b) {
  return strictly_inside(p, a) || strictly_inside(p, b) || (a != b && enters_interior(p, a, b));
}

void take_clearance(ValidationResult& result, double c);

// Per obstacle, `minimum` is exact where it matters: for the obstacle that sets the clearance
// and for any violation. Elsewhere pruning may leave it above the true minimum, so it must not
// be reported per obstacle.
struct Judge {
  const std::vector<Obstacle>& obstacles;
  double r;
  std::vector<ObstacleMinimum> minimum;
  std::vector<bool> entered;  // point robot only: the path enters this obstacle's interior
  std::vector<Box> own_boxes;  // each obstacle's box (judge_boxes), when there is no index
  const std::vector<Box>* boxes = &own_boxes;
  std::vector<double> required_upper;  // certified upper bounds of required(i), NaN until asked
  struct Prune {
    double clearance = NAN, minimum = NAN, value = 0;  // prune_above(i) for these bounds
  };
  std::vector<Prune> prune;
  // Certified upper bound on the smallest clearance found so far. A segment-obstacle pair
  // whose lower bound exceeds both what obstacle i requires and this cannot decide a
  // violation, nor the reported clearance: it is skipped without exact arithmetic.
  double clearance_upper = std::numeric_limits<double>::infinity();
  const JudgeIndex::Impl* index = nullptr;  // made for these obstacles, or none
  std::vector<std::pair<const PolygonIndex*, InsideCache>> sides;  // of the indexed polygons met so far
  // Only the verdict is asked (obstacle_too_close): nothing beyond what obstacle i requires can
  // change it, so the pruning bound is at most that, however far the clearance is.
  bool verdict_only = false;

  Judge(const std::vector<Obstacle>& o, double radius, const JudgeIndex* judge_index = nullptr)
      : obstacles(o), r(radius), minimum(o.size()), entered(o.size(), false) {
    if (judge_index && judge_index->impl().obstacles == &o) index = &judge_index->impl();
    prune.resize(o.size());
    required_upper.assign(o.size(), NAN);
    if (index) boxes = &index->boxes;
    else own_boxes = judge_boxes(o);
  }

  // Can ab's box test against obstacle i pass at its pruning bound? (The bound, for the tests after it.)
  bool box_may_pass(std::size_t i, Point a, Point b, double& prune) {
    prune = prune_above(i);
    const Box& box = (*boxes)[i];
    return !(box_distance_lower_bound(a, b, {box.xmin, box.ymin}, {box.xmax, box.ymax}) > prune);
  }

  // Polygon k of obstacle i's edge index, if it has one.
  const PolygonIndex* polygon_index_of(std::size_t i, std::size_t k) const {
    return index ? index->polygons[i][k].get() : nullptr;
  }

  InsideCache* side_cache(const PolygonIndex* polygon) { return polygon ? &side_of(polygon) : nullptr; }

  InsideCache& side_of(const PolygonIndex* polygon) {
    for (auto& [p, cache] : sides)
      if (p == polygon) return cache;
    return sides.emplace_back(polygon, InsideCache{}).second;
  }

  double required_up(std::size_t i) {
    if (std::isnan(required_upper[i])) required_upper[i] = CGAL::to_interval(required(i)).second;
    return required_upper[i];
  }

  bool is_circle(std::size_t i) const { return obstacles[i].kind == Obstacle::Kind::circle; }
  double circle_radius(std::size_t i) const { return is_circle(i) ? obstacles[i].circle.radius : 0; }

  Q required(std::size_t i) const {
    Q reach = Q(r) + Q(circle_radius(i));
    return reach * reach;
  }

  // Above this squared distance to obstacle i nothing can change the verdict or the report.
  // Kept per obstacle until the clearance bound moves: it is asked for every segment and
  // obstacle, and the interval square costs more than the box test it feeds.
  double prune_above(std::size_t i) {
    Prune& p = prune[i];
    if (p.clearance != clearance_upper || p.minimum != minimum[i].upper) {
      const I reach = I(clearance_upper) + I(circle_radius(i));
      const double global = std::isfinite(clearance_upper) ? CGAL::square(reach).sup() : clearance_upper;
      p = {clearance_upper, minimum[i].upper, std::min(minimum[i].upper, std::max(required_up(i), global))};
      if (verdict_only) p.value = std::min(p.value, required_up(i));
    }
    return p.value;
  }

  void offer(std::size_t i, const Q& d) {
    minimum[i].offer(d);
    const I c = CGAL::sqrt(I(minimum[i].upper)) - I(circle_radius(i));
    clearance_upper = std::min(clearance_upper, c.sup());
  }

  // Checks ab against obstacle i, updating its minimum; returns true on a violation.
  bool check(std::size_t i, Point a, Point b) {
    const Obstacle& o = obstacles[i];
    double prune;
    if (!box_may_pass(i, a, b, prune)) return false;
    if (is_circle(i)) {
      if (point_segment_bounds(o.circle.center, a, b).lower > prune) return false;
      Q d = squared_distance(a, b, o.circle.center, o.circle.center);
      offer(i, d);
      return d < required(i);
    }
    std::optional<Q> best;
    bool in = false;
    for (std::size_t k = 0; k < o.polygons.size(); ++k) {
      const Polygon& p = o.polygons[k];
      const PolygonIndex* pi = polygon_index_of(i, k);
      std::optional<Q> d = segment_polygon_distance(p, pi, a, b, prune, side_cache(pi));
      if (!d) continue;
      if (r == 0 && *d == 0) in = in || enters(p, a, b);
      if (!best || *d < *best) best = d;
    }
    if (!best) return false;  // pruned: no closer than a minimum already checked
    offer(i, *best);
    entered[i] = entered[i] || in;
    return r == 0 ? in : *best < required(i);
  }

  // f(i), in ascending i, for every obstacle whose box test against ab may pass: all of them,
  // or through the index those whose reach box (grown by the circle radius R) lies within
  // max(r, clearance_upper) of ab's box. Why that is enough: prune_above(i) is at most
  // (max(r, clearance_upper) + R)^2 rounded up, so a pass means a per-axis gap to obstacle i's
  // box below (max(r, clearance_upper) + R)(1 + 2^-48) + 2^-500 (see reach_for).
  template <class F>
  void for_each_near_obstacle(Point a, Point b, F f) {
    for_each_obstacle_within(std::max(r, clearance_upper), a, b, f);
  }
  // The same for every obstacle whose (R +) `within` may reach ab's box.
  template <class F>
  void for_each_obstacle_within(double within, Point a, Point b, F f) {
    if (!index || !std::isfinite(within)) {
      for (std::size_t i = 0; i < obstacles.size(); ++i) f(i);
      return;
    }
    static thread_local std::vector<std::uint32_t> near __attribute__((tls_model("initial-exec")));
    near.clear();
    index->reach.query(grown_box(a, b, widened(within)), [&](std::uint32_t i) { near.push_back(i); });
    std::sort(near.begin(), near.end());  // the order of the loop over all: the same verdicts
    for (std::uint32_t i : near) f(i);
  }

  // ---- The certified-clear judgement (validate_path's first try): intervals only ----
  // A pair of ab and a feature of obstacle i (c == d: a circle's centre) whose exact distance
  // may set i's minimum, kept with its certified lower bound.
  struct Deferred {
    std::uint32_t obstacle;
    double lower;
    Point a, b, c, d;
  };
  std::vector<Deferred> deferred;

  // check() without exact arithmetic: what ab's distances to obstacle i may set is kept (the
  // pairs check() would compute exactly, and their upper bounds lower the same pruning bounds),
  // or false when an interval cannot show a pair clear of (r + R) (then check() must decide).
  bool defer(std::size_t i, Point a, Point b) {
    const Obstacle& o = obstacles[i];
    double prune;
    if (!box_may_pass(i, a, b, prune)) return true;
    if (is_circle(i)) {
      const DistanceBounds d = point_segment_bounds(o.circle.center, a, b);
      return d.lower > prune || keep(i, d.lower, d.upper, a, b, o.circle.center, o.circle.center);
    }
    for (std::size_t k = 0; k < o.polygons.size(); ++k) {
      const PolygonIndex* pi = polygon_index_of(i, k);
      std::vector<NearEdge>& kept = near_edge_scratch();
      double bound = prune;
      if (near_edges(o.polygons[k], pi, a, b, prune, side_cache(pi), kept, bound) != Contact::none)
        return false;
      // (an edge left out has a lower bound above one kept's upper: if that one clears r, so does it)
      for (const NearEdge& e : kept)
        if (e.lower <= bound && !keep(i, e.lower, e.upper, a, b, e.c, e.d)) return false;
    }
    return true;
  }

  // A certified upper bound on the path's clearance from one of its points p: p's distance to
  // the nearest vertex (or circle) of the obstacles whose boxes p's grid cell holds (p's
  // clearance is at most that, and the path's at most p's). It seeds clearance_upper, so the
  // first segment is pruned like the others; without it, that one looks at every edge of the map.
  void seed_clearance(Point p) {
    if (!index) return;
    auto squared = [&](Point q) { return CGAL::square(I(p.x) - I(q.x)) + CGAL::square(I(p.y) - I(q.y)); };
    index->reach.query({p.x, p.y, p.x, p.y}, [&](std::uint32_t i) {
      const Obstacle& o = obstacles[i];
      I nearest(INFINITY);
      if (o.kind == Obstacle::Kind::circle) nearest = CGAL::sqrt(squared(o.circle.center)) - I(o.circle.radius);
      for (const Polygon& polygon : o.polygons)
        for (Point v : polygon.outer) nearest = CGAL::min(nearest, CGAL::sqrt(squared(v)));
      clearance_upper = std::min(clearance_upper, std::max(0.0, nearest.sup()));
    });
  }

  bool keep(std::size_t i, double lower, double upper, Point a, Point b, Point c, Point d) {
    if (!(lower > required_up(i))) return false;  // not shown clear: the exact judge decides
    deferred.push_back({static_cast<std::uint32_t>(i), lower, a, b, c, d});
    if (upper < minimum[i].upper) {
      minimum[i].upper = upper;
      clearance_upper = std::min(clearance_upper, (CGAL::sqrt(I(upper)) - I(circle_radius(i))).sup());
    }
    return true;
  }

  // The clearance from the deferred pairs: exact minima for the obstacles whose clearance may
  // be the smallest, with a wide slack (2^-30) for the rounding of the reported doubles. The
  // others' certified clearances exceed it: they cannot lower what is reported.
  void settle(ValidationResult& result) {
    std::vector<double> lowest(obstacles.size(), INFINITY);
    for (const Deferred& d : deferred) lowest[d.obstacle] = std::min(lowest[d.obstacle], d.lower);
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      if (!std::isfinite(lowest[i])) continue;
      const double low = (CGAL::sqrt(I(lowest[i])) - I(circle_radius(i))).inf();
      const double slack = (std::abs(clearance_upper) + circle_radius(i) + 1) * 0x1p-30;
      if (low > clearance_upper + slack) continue;
      for (const Deferred& d : deferred)
        if (d.obstacle == i && d.lower <= minimum[i].upper) minimum[i].offer(squared_distance_apart(d.a, d.b, d.c, d.d));
      take_clearance(result, clearance(i));
    }
  }

  double clearance(std::size_t i) const {
    const Obstacle& o = obstacles[i];
    if (entered[i]) return 0;
    double d = std::sqrt(CGAL::to_double(*minimum[i].value));
    return is_circle(i) ? d - o.circle.radius : d;
  }
};

// How far the disk at p leaves the box on its first short side (positive), if it does.
std::optional<Q> point_bounds_shortfall(const Box& b, double r, Point p) {
  // A filter first: a rounded difference is within 2^-53 relative of the exact one (and keeps
  // its sign), so one at least r (1 + 2^-50) proves the exact one at least r.
  const double enough = r * (1 + 0x1p-50);
  if (p.x - b.xmin >= enough && b.xmax - p.x >= enough && p.y - b.ymin >= enough && b.ymax - p.y >= enough)
    return std::nullopt;
  const Q qr(r), x(p.x), y(p.y);
  const Q shortfalls[4] = {Q(b.xmin) + qr - x, x + qr - Q(b.xmax), Q(b.ymin) + qr - y, y + qr - Q(b.ymax)};
  for (const Q& s : shortfalls)
    if (s > 0) return s;
  return std::nullopt;
}

Violation bounds_fault(std::size_t at, const std::string& decimal_value, const std::string& exact_value) {
  Violation v;
  v.kind = Violation::Kind::out_of_bounds;
  v.segment = at;
  v.shortfall = decimal_value;
  v.shortfall_exact = exact_value;
  return v;
}

std::optional<Violation> bounds_violation(const Box& b, double r, const std::vector<Point>& path) {
  for (std::size_t i = 0; i < path.size(); ++i)
    if (auto s = point_bounds_shortfall(b, r, path[i])) return bounds_fault(i, decimal(*s), fraction(*s));
  return std::nullopt;
}

// "ends at (3, 2.999), not at the goal (3, 3), 0.001 away": both points, to the last bit.
std::string endpoint_mismatch(Point at, Point expected, const char* verb, const char* what) {
  char b[256];
  std::snprintf(b, sizeof b, "%s at (%.17g, %.17g), not at the %s (%.17g, %.17g), %.17g away", verb, at.x,
                at.y, what, expected.x, expected.y, std::hypot(at.x - expected.x, at.y - expected.y));
  return b;
}

// a + t (b - a), rounded to double.
Point point_at(Point a, Point b, const Q& t) {
  const QPoint p = qpoint(a) + (qpoint(b) - qpoint(a)) * t;
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
}

// The smaller root t of |a + t (b - a) - c|^2 = R^2 when ab enters the open disk (c, R) but
// begins outside it: t = 2C / (-B + sqrt(B^2 - 4AC)) (the form without cancellation, as B < 0
// and C >= 0), irrational in general, so the point is computed to 256 bits and then rounded.
Point circle_entry(Point a, Point b, const Circle& circle) {
  const QPoint qa = qpoint(a), c = qpoint(circle.center);
  const K::Vector_2 ab = qpoint(b) - qa, ca = qa - c;
  const Q A = ab.squared_length(), B = 2 * (ca * ab), C = ca.squared_length() - Q(circle.radius) * Q(circle.radius);
  const Q discriminant = B * B - 4 * A * C;
  mpf_t t, root, x;
  for (mpf_ptr f : {t, root, x}) mpf_init2(f, 256);
  mpf_set_q(root, discriminant.mpq());
  mpf_sqrt(root, root);
  mpf_set_q(x, Q(-B).mpq());
  mpf_add(root, root, x);
  mpf_set_q(t, Q(2 * C).mpq());
  mpf_div(t, t, root);
  auto coordinate = [&](double from, double to) {
    mpf_set_q(x, (Q(to) - Q(from)).mpq());
    mpf_mul(x, x, t);
    mpf_set_q(root, Q(from).mpq());
    mpf_add(x, x, root);
    return mpf_get_d(x);
  };
  const Point p{coordinate(a.x, b.x), coordinate(a.y, b.y)};
  for (mpf_ptr f : {t, root, x}) mpf_clear(f);
  return p;
}

// Does ab enter obstacle i itself (its open interior), and where first? Exact; only asked for
// a violation, so its cost does not matter.
void find_crossing(const Obstacle& o, Point a, Point b, Violation& v) {
  if (o.kind == Obstacle::Kind::circle) {
    const Q reach2 = Q(o.circle.radius) * Q(o.circle.radius);
    if (!(squared_distance(a, b, o.circle.center, o.circle.center) < reach2)) return;
    v.crosses = true;
    v.starts_inside = squared_distance(a, a, o.circle.center, o.circle.center) < reach2;
    v.entry = v.starts_inside ? a : circle_entry(a, b, o.circle);
    return;
  }
  std::optional<Q> first;
  for (const Polygon& p : o.polygons) {
    if (strictly_inside(p, a)) {
      v.crosses = v.starts_inside = true;
      v.entry = a;
      return;
    }
    if (a == b) continue;
    std::optional<Q> t = interior_entry(p, a, b);
    if (t && (!first || *t < *first)) first = t;
  }
  if (!first) return;
  v.crosses = true;
  v.entry = point_at(a, b, *first);
}

// Segment s (ab) came closer than r to obstacle i: the judge's minimum for i is that segment's.
Violation segment_violation(const Judge& judge, std::size_t s, std::size_t i, Point a, Point b) {
  Violation v;
  v.segment = s;
  v.obstacle = i;
  // For a point robot inside a polygon the distance is 0 and the shortfall is 0 as well.
  Q shortfall = judge.required(i) - *judge.minimum[i].value;
  v.shortfall = decimal(shortfall);
  v.shortfall_exact = fraction(shortfall);
  find_crossing(judge.obstacles[i], a, b, v);
  return v;
}

// Segment (or curve piece) s came closer than r to obstacle i: the first such violation is
// kept, except that when it only grazed an obstacle and the same segment crosses a later one,
// the crossing is what the message must say.
void take_segment_violation(std::optional<Violation>& first, const Judge& judge, std::size_t s, std::size_t i,
                            Point a, Point b, bool curve = false) {
  if (first) {
    const bool grazed = first->kind == Violation::Kind::obstacle && first->segment == s && !first->crosses;
    if (!grazed) return;
    Violation later = segment_violation(judge, s, i, a, b);
    if (!later.crosses) return;
    first = later;
  } else {
    first = segment_violation(judge, s, i, a, b);
  }
  first->curve = curve;
}

void take_clearance(ValidationResult& result, double c) {
  if (!result.has_clearance || c < result.clearance) result.clearance = c;
  result.has_clearance = true;
}

// The first of: the path does not begin at the start, does not end at the goal. `last` is
// the index reported for the end (its vertex, or a curve's piece).
std::optional<Violation> endpoint_violation(const ValidationProblem& problem, const Point* front,
                                            const Point* back, std::size_t last) {
  Violation v;
  if (!front || *front != problem.start) {
    v.kind = Violation::Kind::start_mismatch;
    if (front) v.path_end = *front;
    v.expected = problem.start;
    return v;
  }
  if (!back || *back != problem.goal) {
    v.kind = Violation::Kind::goal_mismatch;
    v.segment = last;
    if (back) v.path_end = *back;
    v.expected = problem.goal;
    return v;
  }
  return std::nullopt;
}

// "(2.5, 1)": a point rounded for reading (12 significant digits).
std::string rounded_point(Point p) {
  char b[64];
  std::snprintf(b, sizeof b, "(%.12g, %.12g)", p.x, p.y);
  return b;
}

// "segment 3" in a polyline; "piece 3 (arc)" in a curve, whose pieces are counted instead.
std::string piece_name(const Violation& v, const char* polyline_word) {
  if (!v.curve) return polyline_word + (" " + std::to_string(v.segment));
  return "piece " + std::to_string(v.segment) + (v.arc ? " (arc)" : " (segment)");
}

}  // namespace

std::string Violation::message(const std::string& obstacle_name) const {
  switch (kind) {
    case Kind::start_mismatch: return "the path " + endpoint_mismatch(path_end, expected, "begins", "start");
    case Kind::goal_mismatch: return "the path " + endpoint_mismatch(path_end, expected, "ends", "goal");
    case Kind::out_of_bounds: return piece_name(*this, "vertex") + " puts the disk outside the bounds by " + shortfall;
    case Kind::obstacle: {
      const std::string name = obstacle_name.empty() ? "obstacle " + std::to_string(obstacle) : obstacle_name;
      if (crosses)
        return piece_name(*this, "segment") + " crosses " + name +
               (starts_inside ? ", starting inside it at " : ", entering it at ") + rounded_point(entry);
      return piece_name(*this, "segment") + " comes closer than r to " + name + ": squared-distance shortfall " +
             shortfall;
    }
    case Kind::bad_arc: return "piece " + std::to_string(segment) + ": " + fault;
    case Kind::bad_timing: return fault;
    case Kind::too_fast: {
      std::string m = "segment " + std::to_string(segment) + " " + fault;
      for (const Violation& v : also) m += "; also " + v.message();
      return m;
    }
    case Kind::moving_obstacle: {
      const std::string name = obstacle_name.empty() ? "moving obstacle " + std::to_string(obstacle) : obstacle_name;
      // the interval's ends as they are (rounded outward): 12 digits could round them inward
      return "segment " + std::to_string(segment) + " comes closer than r to " + name + " between t = " +
             shortest_text(time_from) + " and t = " + shortest_text(time_to) + ": squared-distance shortfall " +
             shortfall;
    }
  }
  return "";
}

// A path every segment of which the intervals show clear of every obstacle by more than r
// (with an index: a planner's path usually is): the verdict valid, and the clearance from exact
// distances for the few pairs that can set it (Judge::settle). nullopt for any other path: the
// exact loop below then judges it, violations and all.
std::optional<ValidationResult> certified_clear(const ValidationProblem& problem, const std::vector<Point>& path) {
  Judge judge(*problem.obstacles, problem.robot_radius, problem.index);
  if (!judge.index) return std::nullopt;
  if (!path.empty()) judge.seed_clearance(path.front());
  const std::size_t segments = path.size() < 2 ? path.size() : path.size() - 1;
  bool clear = true;
  for (std::size_t s = 0; clear && s < segments; ++s) {
    const Point a = path[s], b = path.size() < 2 ? path[s] : path[s + 1];
    judge.for_each_near_obstacle(a, b, [&](std::size_t i) { clear = clear && judge.defer(i, a, b); });
  }
  if (!clear) return std::nullopt;
  ValidationResult result;
  result.valid = true;
  judge.settle(result);
  return result;
}

ValidationResult validate_path(const ValidationProblem& problem, const std::vector<Point>& path) {
  ValidationResult result;
  result.length = path_length(path);
  std::optional<Violation> first;
  if (path.empty()) first = endpoint_violation(problem, nullptr, nullptr, 0);
  else first = endpoint_violation(problem, &path.front(), &path.back(), path.size() - 1);
  if (problem.bounds && !first) first = bounds_violation(*problem.bounds, problem.robot_radius, path);

  const std::vector<Obstacle>& obstacles = *problem.obstacles;
  if (!first && problem.robot_radius > 0)
    if (std::optional<ValidationResult> clear = certified_clear(problem, path)) {
      clear->length = result.length;
      return *clear;
    }
  Judge judge(obstacles, problem.robot_radius, problem.index);
  const std::size_t segments = path.size() < 2 ? path.size() : path.size() - 1;
  for (std::size_t s = 0; s < segments; ++s) {
    Point a = path[s], b = path.size() < 2 ? path[s] : path[s + 1];
    judge.for_each_near_obstacle(a, b, [&](std::size_t i) {
      if (judge.check(i, a, b)) take_segment_violation(first, judge, s, i, a, b);
    });
  }
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (judge.minimum[i].known) take_clearance(result, judge.clearance(i));
  result.violation = first;
  result.valid = !first;
  return result;
}

std::optional<std::size_t> obstacle_too_close(const std::vector<Obstacle>& obstacles, double robot_radius, Point p,
                                              const JudgeIndex* index) {
  // check() finds every distance below R + r (prune_above(i) >= its required(i) while i has
  // no minimum yet), so the obstacles within r of p (grown by R) are all that can be too close
  Judge judge(obstacles, robot_radius, index);
  judge.verdict_only = true;
  std::optional<std::size_t> first;
  judge.for_each_obstacle_within(robot_radius, p, p, [&](std::size_t i) {
    if (!first && judge.check(i, p, p)) first = i;
  });
  return first;
}

// ---- Curves: straight pieces go through the Judge as segments; arcs are judged here with
// the exact arc distances of arc.h.
namespace {

struct Piece {
  Point a, b;                    // its ends, in the curve's order
  std::optional<arc::Arc> arc;   // set for an arc
};

Violation bad_piece(std::size_t piece, std::string fault) {
  Violation v;
  v.kind = Violation::Kind::bad_arc;
  v.curve = true;
  v.arc = true;
  v.segment = piece;
  v.fault = std::move(fault);
  return v;
}

// The arc of path[i - 1], path[i], path[i + 1] (path[i] its middle), or the reason there is none.
std::optional<Violation> arc_piece(const CurvedPath& path, std::size_t i, double r, std::vector<Piece>& pieces) {
  const std::size_t n = pieces.size();
  if (i + 1 >= path.size()) return bad_piece(n, "the curve ends at an arc's middle point");
  if (path[i + 1].arc_middle) return bad_piece(n, "two arc middles in a row");
  std::string fault;
  std::optional<arc::Arc> arc = arc::make_arc(path[i - 1].p, path[i].p, path[i + 1].p, fault);
  if (!arc) return bad_piece(n, fault);
  // A point robot may touch a polygon but not enter it; deciding that along an arc (its
  // contacts with edges are irrational points) is not implemented.
  if (r == 0) return bad_piece(n, "an arc is judged only for a robot radius > 0");
  pieces.push_back({path[i - 1].p, path[i + 1].p, arc});
  return std::nullopt;
}

// Splits the curve into pieces (a single vertex: one point piece, as validate_path does);
// the first structural fault, if any, instead.
std::optional<Violation> split_pieces(const CurvedPath& path, double r, std::vector<Piece>& pieces) {
  if (!path.empty() && path.front().arc_middle) return bad_piece(0, "the curve begins with an arc's middle point");
  if (path.size() == 1) pieces.push_back({path[0].p, path[0].p, std::nullopt});
  for (std::size_t i = 0; i + 1 < path.size();) {
    if (path[i + 1].arc_middle) {
      if (auto fault = arc_piece(path, i + 1, r, pieces)) return fault;
      i += 2;
    } else {
      pieces.push_back({path[i].p, path[i + 1].p, std::nullopt});
      i += 1;
    }
  }
  return std::nullopt;
}

double curve_length(const std::vector<Piece>& pieces) {
  double l = 0;
  for (const Piece& p : pieces) l += p.arc ? arc::length(*p.arc) : distance(p.a, p.b);
  return l;
}

Violation curve_bounds_fault(std::size_t piece, bool is_arc, const arc::Surd& s) {
  Violation v = bounds_fault(piece, s.decimal(), s.exact());
  v.curve = true;
  v.arc = is_arc;
  return v;
}

// Piece k answers for its end vertex (piece 0 for the start too) and, for an arc, for its
// extreme points within its span.
std::optional<Violation> curve_bounds_violation(const Box& box, double r, const std::vector<Piece>& pieces) {
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Piece& p = pieces[k];
    const bool is_arc = p.arc.has_value();
    if (k == 0)
      if (auto s = point_bounds_shortfall(box, r, p.a)) return curve_bounds_fault(k, is_arc, arc::Surd(*s));
    if (is_arc)
      if (auto s = arc::bounds_shortfall(*p.arc, box, r)) return curve_bounds_fault(k, is_arc, *s);
    if (auto s = point_bounds_shortfall(box, r, p.b)) return curve_bounds_fault(k, is_arc, arc::Surd(*s));
  }
  return std::nullopt;
}

// Exact minimum squared distance from the arc to a closed polygon region (0 if it meets it),
// or nothing when every edge's certified lower bound exceeds prune_above.
std::optional<arc::Surd> arc_polygon_distance(const Polygon& polygon, const arc::Arc& arc, const Box& arc_box,
                                              double prune_above) {
  std::optional<arc::Surd> best;
  double bound = prune_above;
  const Point lo{arc_box.xmin, arc_box.ymin}, hi{arc_box.xmax, arc_box.ymax};
  for_each_edge(polygon, [&](Point c, Point d) {
    if (box_distance_lower_bound(lo, hi, c, d) > bound) return;
    arc::Surd e = arc::segment_squared_distance(arc, c, d);
    if (best && arc::compare(e, *best) >= 0) return;
    bound = std::min(bound, e.interval().second);
    best = std::move(e);
  });
  // no edge met: the arc is wholly inside or wholly outside
  if (strictly_inside(polygon, arc.start)) return arc::Surd(Q(0));
  return best;
}

// Per obstacle, the exact minimum over the curve's arcs (exact where it matters, as the
// Judge's minimum is), beside the Judge's over its straight pieces.
struct ArcJudge {
  Judge& judge;
  std::vector<std::optional<arc::Surd>> minimum;
  std::vector<double> upper;

  explicit ArcJudge(Judge& j)
      : judge(j), minimum(j.obstacles.size()), upper(j.obstacles.size(), std::numeric_limits<double>::infinity()) {}

  void offer(std::size_t i, const arc::Surd& d) {
    if (minimum[i] && arc::compare(d, *minimum[i]) >= 0) return;
    minimum[i] = d;
    upper[i] = d.interval().second;
    const I c = CGAL::sqrt(I(upper[i])) - I(judge.circle_radius(i));
    if (std::isfinite(upper[i])) judge.clearance_upper = std::min(judge.clearance_upper, c.sup());
  }

  // The arc's exact distance to obstacle i, or nothing when it cannot matter.
  std::optional<arc::Surd> distance(std::size_t i, const arc::Arc& arc, const Box& arc_box) const {
    const double prune = std::min(judge.prune_above(i), upper[i]);
    const Box& box = (*judge.boxes)[i];
    const Point lo{arc_box.xmin, arc_box.ymin}, hi{arc_box.xmax, arc_box.ymax};
    if (box_distance_lower_bound(lo, hi, {box.xmin, box.ymin}, {box.xmax, box.ymax}) > prune) return std::nullopt;
    const Obstacle& o = judge.obstacles[i];
    if (judge.is_circle(i)) return arc::point_squared_distance(arc, arc::qpoint(o.circle.center));
    std::optional<arc::Surd> best;
    for (const Polygon& p : o.polygons) {
      std::optional<arc::Surd> d = arc_polygon_distance(p, arc, arc_box, prune);
      if (d && (!best || arc::compare(*d, *best) < 0)) best = std::move(d);
    }
    return best;
  }

  // Checks the arc against obstacle i; returns the squared-distance shortfall on a violation.
  std::optional<arc::Surd> check(std::size_t i, const arc::Arc& arc, const Box& arc_box) {
    std::optional<arc::Surd> d = distance(i, arc, arc_box);
    if (!d) return std::nullopt;
    offer(i, *d);
    const arc::Surd shortfall(judge.required(i) - d->a, -d->b, d->d);
    if (shortfall.sign() > 0) return shortfall;
    return std::nullopt;
  }

  // The smaller of the arcs' and the straight pieces' clearance to obstacle i, if any.
  std::optional<double> clearance(std::size_t i) const {
    std::optional<double> c;
    if (judge.minimum[i].known) c = judge.clearance(i);
    if (minimum[i]) {
      const double d = std::sqrt(std::max(0.0, minimum[i]->to_double())) - judge.circle_radius(i);
      if (!c || d < *c) c = d;
    }
    return c;
  }
};

Violation arc_violation(std::size_t piece, std::size_t i, const arc::Surd& shortfall) {
  Violation v;
  v.curve = true;
  v.arc = true;
  v.segment = piece;
  v.obstacle = i;
  v.shortfall = shortfall.decimal();
  v.shortfall_exact = shortfall.exact();
  return v;
}

// The first obstacle violation in piece order; every piece is still measured for the clearance.
std::optional<Violation> curve_obstacle_violation(ArcJudge& arcs, const std::vector<Piece>& pieces) {
  std::optional<Violation> first;
  Judge& judge = arcs.judge;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Piece& p = pieces[k];
    const Box arc_box = p.arc ? arc::outer_box(*p.arc) : Box{};
    for (std::size_t i = 0; i < judge.obstacles.size(); ++i) {
      if (!p.arc) {
        if (judge.check(i, p.a, p.b)) take_segment_violation(first, judge, k, i, p.a, p.b, true);
      } else if (auto shortfall = arcs.check(i, *p.arc, arc_box); shortfall && !first) {
        first = arc_violation(k, i, *shortfall);
      }
    }
  }
  return first;
}

}  // namespace

std::string curve_fault(const CurvedPath& path) {
  std::vector<Piece> pieces;
  const std::optional<Violation> fault = split_pieces(path, 1, pieces);  // any radius > 0
  return fault ? fault->message() : "";
}

ValidationResult validate_curve(const ValidationProblem& problem, const CurvedPath& path) {
  ValidationResult result;
  std::vector<Piece> pieces;
  if (auto fault = split_pieces(path, problem.robot_radius, pieces)) {
    result.violation = fault;
    return result;
  }
  result.length = curve_length(pieces);
  std::optional<Violation> first;
  if (path.empty()) first = endpoint_violation(problem, nullptr, nullptr, 0);
  else first = endpoint_violation(problem, &path.front().p, &path.back().p, pieces.size() - 1);
  if (first) first->curve = true;
  if (problem.bounds && !first) first = curve_bounds_violation(*problem.bounds, problem.robot_radius, pieces);

  Judge judge(*problem.obstacles, problem.robot_radius);
  ArcJudge arcs(judge);
  std::optional<Violation> obstacle = curve_obstacle_violation(arcs, pieces);
  if (!first) first = obstacle;
  for (std::size_t i = 0; i < problem.obstacles->size(); ++i)
    if (std::optional<double> c = arcs.clearance(i)) take_clearance(result, *c);
  result.violation = first;
  result.valid = !first;
  return result;
}

JudgeIndex::JudgeIndex(const std::vector<Obstacle>& obstacles) : impl_(std::make_unique<Impl>()) {
  impl_->obstacles = &obstacles;
  impl_->boxes = judge_boxes(obstacles);
  std::vector<Box> reach = impl_->boxes;  // a polygon obstacle's as the judge tests it
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& o = obstacles[i];
    impl_->polygons.emplace_back();
    for (const Polygon& p : o.polygons) impl_->polygons.back().push_back(polygon_index(p));
    if (o.kind == Obstacle::Kind::circle)  // the centre grown by R, widened and rounded outwards: see for_each_near_obstacle
      reach[i] = grown_box(o.circle.center, o.circle.center, widened(o.circle.radius));
  }
  impl_->reach = BoxGrid(reach);
}

JudgeIndex::~JudgeIndex() = default;

}  // namespace psoplan

namespace psoplan::detail {

// The C-space's exact disk tests run for every candidate near an obstacle: the exact
// orientations first (crossing: blocked), then interval bounds under one rounding-mode switch,
// then rational arithmetic only for an edge the bounds leave undecided.
bool segment_clears_piece(const std::vector<Point>& piece, double r, Point a, Point b) {
  const std::size_t n = piece.size();
  bool inside = n >= 3;
  for (std::size_t i = 0; i < n; ++i) {
    const Point c = piece[i], d = piece[(i + 1) % n];
    if (segments_meet(a, b, c, d)) return false;
    inside = inside && orientation(c, d, a) > 0;
  }
  if (inside) return false;  // wholly inside: no edge met
  // every edge certainly farther than r by the plain-double filter (r^2 rounded up past any
  // rounding, and past underflow: 2^-1000): clear, without the intervals' rounding-mode switch
  // (rr_up is at least the intervals' rr.sup(): the edges before `first` are skipped below too)
  const double rr_up = r * r * (1 + 0x1p-50) + 0x1p-1000;
  std::size_t first = 0;
  while (first < n && segment_lower_fast(a, b, piece[first], piece[(first + 1) % n]) >= rr_up) ++first;
  if (first == n) return true;
  enum { clear, blocked, undecided } verdict = clear;
  {
    using IU = CGAL::Interval_nt<false>;
    CGAL::Protect_FPU_rounding<true> upward;
    const IU rr = IU(r) * IU(r);
    for (std::size_t i = first; i < n && verdict != blocked; ++i) {
      if (i > first && segment_lower_fast(a, b, piece[i], piece[(i + 1) % n]) >= rr.sup()) continue;
      const DistanceBounds e = segment_bounds<IU>(a, b, piece[i], piece[(i + 1) % n]);
      if (e.lower >= rr.sup()) continue;
      verdict = e.upper < rr.inf() ? blocked : undecided;
    }
  }
  if (verdict != undecided) return verdict == clear;
  const Q required = Q(r) * Q(r);
  for (std::size_t i = 0; i < n; ++i)
    if (squared_distance_apart(a, b, piece[i], piece[(i + 1) % n]) < required) return false;  // (none meets ab)
  return true;
}

PieceEdges::PieceEdges(const std::vector<Point>& vertices) : piece(&vertices) {
  std::vector<Box> boxes;
  const std::size_t n = vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    boxes.push_back(segment_box(vertices[i], vertices[(i + 1) % n]));
  }
  grid = BoxGrid(boxes);
  turn.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point c = vertices[i], d = vertices[(i + 1) % n];
    const double angle = std::atan2(d.y - c.y, d.x - c.x);
    turn[i] = i == 0 ? angle : turn[i - 1] + std::remainder(angle - turn[i - 1], 2 * M_PI);
    if (i > 0 && turn[i] < turn[i - 1]) turn[i] = turn[i - 1];  // (a rounding below: kept ascending)
  }
}

namespace {

// Exact (intervals; false when they cannot tell): do a and b both lie at distance >= r beyond
// the line of edge cd, on the side away from the piece? The piece is convex and on the edge's
// left (counter-clockwise: the premise of strictly_inside_convex too), so it lies in the closed
// half-plane left of the line, and the segment ab in the convex set of points at least r to
// the right: every point of ab is then at least r from the piece.
bool beyond_edge_line(Point c, Point d, double r, Point a, Point b) {
  using IU = CGAL::Interval_nt<false>;
  const IU dx = IU(d.x) - IU(c.x), dy = IU(d.y) - IU(c.y);
  const IU need = IU(r) * IU(r) * (dx * dx + dy * dy);
  for (Point p : {a, b}) {
    const IU side = dx * (IU(p.y) - IU(c.y)) - dy * (IU(p.x) - IU(c.x));
    if (!(side.sup() < 0) || !(CGAL::square(side).inf() >= need.sup())) return false;
  }
  return true;
}

// Is vertex v certainly nearer than r to ab (certified bounds; false: not known)?
bool vertex_within(Point v, double r, Point a, Point b) {
  double lower, upper;
  const double rr_down = r * r * (1 - 0x1p-50);  // below r^2 whatever the rounding (r^2 not tiny)
  return rr_down > 0x1p-900 && point_segment_bounds_fast(v, a, b, lower, upper) && upper < rr_down;
}

enum class EdgeVerdict { clear, blocked, unknown };

// Certificates either way in O(log n), from the edges whose direction is ab's (either way round;
// the piece's supporting lines parallel to ab): clear when one's line separates ab from the
// piece by r, blocked when one of their vertices (material) lies certainly within r of ab.
EdgeVerdict edge_verdict(const PieceEdges& edges, double r, Point a, Point b) {
  const std::vector<Point>& piece = *edges.piece;
  const std::size_t n = piece.size();
  if (a == b || edges.turn.size() != n) return EdgeVerdict::unknown;
  std::size_t tries[4];
  std::size_t m = 0;
  for (Point t : {Point{b.x - a.x, b.y - a.y}, Point{a.x - b.x, a.y - b.y}}) {
    // (in the default rounding mode: libm's atan2 is only promised there)
    const double first = edges.turn[0];
    const double angle = first + std::fmod(std::fmod(std::atan2(t.y, t.x) - first, 2 * M_PI) + 2 * M_PI, 2 * M_PI);
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(edges.turn.begin(), edges.turn.end(), angle) -
                                                   edges.turn.begin());
    tries[m++] = (k + n - 1) % n;
    tries[m++] = k % n;
  }
  {
    CGAL::Protect_FPU_rounding<true> upward;
    for (std::size_t i : tries)
      if (beyond_edge_line(piece[i], piece[(i + 1) % n], r, a, b)) return EdgeVerdict::clear;
  }
  for (std::size_t i : tries)
    if (vertex_within(piece[i], r, a, b) || vertex_within(piece[(i + 1) % n], r, a, b)) return EdgeVerdict::blocked;
  return EdgeVerdict::unknown;
}

// A certificate that ab comes nearer than r to the piece, in O(log n): an end, or the rounded
// midpoint when certainly within r of ab, strictly inside it. False says nothing. (A swarm's
// segments cross the piece: the edge grid would hand over every edge in their boxes.)
bool inside_near(const PieceEdges& edges, double r, Point a, Point b) {
  const std::vector<Point>& piece = *edges.piece;
  if (strictly_inside_convex(piece, a) || strictly_inside_convex(piece, b)) return true;
  const Point mid{a.x / 2 + b.x / 2, a.y / 2 + b.y / 2};
  return vertex_within(mid, r, a, b) && strictly_inside_convex(piece, mid);
}

}  // namespace

bool has_vertex(const PieceEdges& edges, Point p) {
  bool found = false;
  edges.grid.query(Box{p.x, p.y, p.x, p.y}, [&](std::uint32_t i) { found = found || (*edges.piece)[i] == p; });
  return found;
}

bool strictly_inside_convex(const std::vector<Point>& v, Point p) {
  const std::size_t n = v.size();
  // inside the fan's outer edges, then the wedge (v0, v_i, v_i+1) by bisection: orientation
  // (v0, v_i, p) > 0 holds for a prefix of i = 1 .. n-1 (the vertices turn round v0 in order)
  if (orientation(v[0], v[1], p) <= 0 || orientation(v[n - 1], v[0], p) <= 0) return false;
  std::size_t lo = 1, hi = n - 1;  // orientation(v0, v_lo, p) > 0 >= orientation(v0, v_hi, p)
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    (orientation(v[0], v[mid], p) > 0 ? lo : hi) = mid;
  }
  return orientation(v[lo], v[hi], p) > 0;
}

bool segment_clears_piece(const PieceEdges& edges, double r, Point a, Point b) {
  const std::vector<Point>& piece = *edges.piece;
  const std::size_t n = piece.size();
  if (!(r > 0) || n < 3) return segment_clears_piece(piece, r, a, b);  // inside needs distance > 0
  // a segment along the piece (a tangent between neighbouring vertices' circles) has a near
  // edge for each r / (edge length): a million-vertex piece would test hundreds per segment
  if (const EdgeVerdict v = edge_verdict(edges, r, a, b); v != EdgeVerdict::unknown) return v == EdgeVerdict::clear;
  if (inside_near(edges, r, a, b)) return false;
  // the edges whose boxes come within r of ab on both axes (an edge nearer than r does): along
  // a corridor, as a long slanted segment's box holds a large share of a ring's edges
  thread_local std::vector<std::uint32_t> hits;
  hits.clear();
  edges.grid.query_near_segment(a, b, r * (1 + 0x1p-40), [&](std::uint32_t i) { hits.push_back(i); });
  auto edge = [&](std::uint32_t i) { return std::pair{piece[i], piece[(i + 1) % n]}; };
  for (std::uint32_t i : hits)
    if (const auto [c, d] = edge(i); segments_meet(a, b, c, d)) return false;
  // as the plain loop: the double filter, then intervals, then rationals, on the near edges
  enum { clear, blocked, undecided } verdict = clear;
  if (!hits.empty()) {
    using IU = CGAL::Interval_nt<false>;
    CGAL::Protect_FPU_rounding<true> upward;
    const IU rr = IU(r) * IU(r);
    for (std::size_t k = 0; k < hits.size() && verdict != blocked; ++k) {
      const auto [c, d] = edge(hits[k]);
      if (segment_lower_fast(a, b, c, d) >= rr.sup()) continue;
      const DistanceBounds e = segment_bounds<IU>(a, b, c, d);
      if (e.lower >= rr.sup()) continue;
      verdict = e.upper < rr.inf() ? blocked : undecided;
    }
  }
  if (verdict == blocked) return false;
  if (verdict == undecided) {
    const Q required = Q(r) * Q(r);
    for (std::uint32_t i : hits)
      if (const auto [c, d] = edge(i); squared_distance_apart(a, b, c, d) < required) return false;
  }
  // every edge at distance >= r > 0: ab is wholly inside or wholly outside
  return !strictly_inside_convex(piece, a);
}

bool segment_clears_circle(const Circle& circle, double r, Point a, Point b) {
  DistanceBounds e;
  double lower, upper;
  {
    using IU = CGAL::Interval_nt<false>;
    CGAL::Protect_FPU_rounding<true> upward;
    const IU reach = IU(r) + IU(circle.radius), required = reach * reach;
    e = point_segment_bounds<IU>(circle.center, a, b);
    lower = required.inf();
    upper = required.sup();
  }
  if (e.lower >= upper) return true;
  if (e.upper < lower) return false;
  const Q reach = Q(r) + Q(circle.radius);
  return !(squared_distance(a, b, circle.center, circle.center) < reach * reach);
}

}  // namespace psoplan::detail
