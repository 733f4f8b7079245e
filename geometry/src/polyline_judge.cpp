// The polyline judge: decides a polyline's validity against the true disk in rational
// arithmetic (GMP), independent of the k-gon C-space. Double intervals only skip edges that are
// certainly farther than the current minimum; every distance that decides anything is computed
// exactly (exact_distance.h). Here: the obstacles' spatial index, a segment's distance to a
// polygon, the Judge that keeps the minima, the bounds and the violations' details, and
// validate_path. Apart from the curve judge (curve_judge.cpp), which only borrows the Judge for
// its straight pieces (polyline_judge.h), and from the C-space's piece tests (piece_clearance.cpp).
#include "polyline_judge.h"

#include <CGAL/Interval_nt.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/intersections.h>
#include <gmp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "exact_distance.h"
#include "rational.h"
#include "psoplan/geometry/box_grid.h"
#include "psoplan/geometry/predicates.h"

namespace psoplan {
namespace {
using namespace rational;
using namespace detail;         // the distances (exact_distance.h) and the Judge (polyline_judge.h)
using detail::strictly_inside;  // beside the indexed overload below, which would hide it
using I = CGAL::Interval_nt<>;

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

}  // namespace

bool detail::strictly_inside(const Polygon& polygon, Point p) {
  if (ring_side(polygon.outer, p) != 1) return false;
  for (const Ring& h : polygon.holes)
    if (ring_side(h, p) != -1) return false;
  return true;
}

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

}  // namespace

namespace detail {

Judge::Judge(const std::vector<Obstacle>& o, double radius, const JudgeIndex* judge_index)
    : obstacles(o), r(radius), minimum(o.size()), entered(o.size(), false) {
  if (judge_index && judge_index->impl().obstacles == &o) index = &judge_index->impl();
  prune.resize(o.size());
  required_upper.assign(o.size(), NAN);
  if (index) boxes = &index->boxes;
  else own_boxes = judge_boxes(o);
}

// Can ab's box test against obstacle i pass at its pruning bound? (The bound, for the tests after it.)
bool Judge::box_may_pass(std::size_t i, Point a, Point b, double& prune) {
  prune = prune_above(i);
  const Box& box = (*boxes)[i];
  return !(box_distance_lower_bound(a, b, {box.xmin, box.ymin}, {box.xmax, box.ymax}) > prune);
}

// Polygon k of obstacle i's edge index, if it has one.
const PolygonIndex* Judge::polygon_index_of(std::size_t i, std::size_t k) const {
  return index ? index->polygons[i][k].get() : nullptr;
}

InsideCache* Judge::side_cache(const PolygonIndex* polygon) { return polygon ? &side_of(polygon) : nullptr; }

InsideCache& Judge::side_of(const PolygonIndex* polygon) {
  for (auto& [p, cache] : sides)
    if (p == polygon) return cache;
  return sides.emplace_back(polygon, InsideCache{}).second;
}

double Judge::required_up(std::size_t i) {
  if (std::isnan(required_upper[i])) required_upper[i] = CGAL::to_interval(required(i)).second;
  return required_upper[i];
}

// Above this squared distance to obstacle i nothing can change the verdict or the report.
// Kept per obstacle until the clearance bound moves: it is asked for every segment and
// obstacle, and the interval square costs more than the box test it feeds.
double Judge::prune_above(std::size_t i) {
  Prune& p = prune[i];
  if (p.clearance != clearance_upper || p.minimum != minimum[i].upper) {
    const I reach = I(clearance_upper) + I(circle_radius(i));
    const double global = std::isfinite(clearance_upper) ? CGAL::square(reach).sup() : clearance_upper;
    p = {clearance_upper, minimum[i].upper, std::min(minimum[i].upper, std::max(required_up(i), global))};
    if (verdict_only) p.value = std::min(p.value, required_up(i));
  }
  return p.value;
}

void Judge::offer(std::size_t i, const Q& d) {
  minimum[i].offer(d);
  const I c = CGAL::sqrt(I(minimum[i].upper)) - I(circle_radius(i));
  clearance_upper = std::min(clearance_upper, c.sup());
}

bool Judge::check(std::size_t i, Point a, Point b) {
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
void Judge::for_each_near_obstacle(Point a, Point b, F f) {
  for_each_obstacle_within(std::max(r, clearance_upper), a, b, f);
}
// The same for every obstacle whose (R +) `within` may reach ab's box.
template <class F>
void Judge::for_each_obstacle_within(double within, Point a, Point b, F f) {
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

// check() without exact arithmetic: what ab's distances to obstacle i may set is kept (the
// pairs check() would compute exactly, and their upper bounds lower the same pruning bounds),
// or false when an interval cannot show a pair clear of (r + R) (then check() must decide).
bool Judge::defer(std::size_t i, Point a, Point b) {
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
void Judge::seed_clearance(Point p) {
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

bool Judge::keep(std::size_t i, double lower, double upper, Point a, Point b, Point c, Point d) {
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
void Judge::settle(ValidationResult& result) {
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

double Judge::clearance(std::size_t i) const {
  const Obstacle& o = obstacles[i];
  if (entered[i]) return 0;
  double d = std::sqrt(CGAL::to_double(*minimum[i].value));
  return is_circle(i) ? d - o.circle.radius : d;
}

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

}  // namespace detail

namespace {

std::optional<Violation> bounds_violation(const Box& b, double r, const std::vector<Point>& path) {
  for (std::size_t i = 0; i < path.size(); ++i)
    if (auto s = point_bounds_shortfall(b, r, path[i])) return bounds_fault(i, decimal(*s), fraction(*s));
  return std::nullopt;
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

}  // namespace

namespace detail {

void take_segment_violation(std::optional<Violation>& first, const Judge& judge, std::size_t s, std::size_t i,
                            Point a, Point b, bool curve) {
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

}  // namespace detail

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
