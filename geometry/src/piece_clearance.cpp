// The C-space's exact disk tests (detail:: in path_validator.h): is a segment at least r from a
// convex piece of an obstacle, or from a circle grown by r? Apart from the judges because the
// planners ask them, for every candidate near an obstacle, with none of the judges' state; they
// share the judges' distances (exact_distance.h), so that planners and validate() agree.
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "exact_distance.h"
#include "psoplan/geometry/box_grid.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/predicates.h"
#include "rational.h"

namespace psoplan::detail {
using rational::Q;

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
