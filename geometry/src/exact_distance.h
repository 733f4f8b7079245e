#pragma once
// Internal: the exact squared distances between segments (either possibly a point) that every
// judge decides by, and the certified double bounds that spare most of them (exact_distance.cpp).
// The polyline judge, the curve judge and the C-space's piece tests share them, so that planners
// and validate() agree to the last bit. point_segment_bounds_fast is declared in path_validator.h.
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <limits>

#include "psoplan/geometry/predicates.h"
#include "psoplan/geometry/primitives.h"
#include "rational.h"

namespace psoplan::detail {

// Exact squared distance between segments ab and cd, either possibly a single point.
rational::Q squared_distance(Point a, Point b, Point c, Point d);

// squared_distance(a, b, c, d) for segments that do not meet (either possibly a point): the
// least of the four end-to-segment distances, computed exactly only for the ends whose
// certified lower bound does not exceed another's upper (usually one of the four).
rational::Q squared_distance_apart(Point a, Point b, Point c, Point d);

// A lower bound on the squared distance between segments ab and cd that do not meet, from
// point_segment_bounds_fast (looser than the intervals: a filter that skips what is certainly
// far, before the intervals' tighter bounds); 0 when it says nothing.
double segment_lower_fast(Point a, Point b, Point c, Point d);

// A certified lower bound on the squared distance between the bounding boxes of ab and cd.
// Plain doubles, rounded to nearest: five operations each off by at most half an ulp, so
// shrinking the result by 2^-50 (and a hair for underflow) leaves it below the exact value.
// (It runs for every segment and obstacle: interval arithmetic here was a third of a batch.
// Inline, as when the judges' loops were in its file.)
inline double box_distance_lower_bound(Point a, Point b, Point c, Point d) {
  auto gap = [](double lo1, double hi1, double lo2, double hi2) { return std::max({0.0, lo2 - hi1, lo1 - hi2}); };
  const double gx = gap(std::min(a.x, b.x), std::max(a.x, b.x), std::min(c.x, d.x), std::max(c.x, d.x));
  const double gy = gap(std::min(a.y, b.y), std::max(a.y, b.y), std::min(c.y, d.y), std::max(c.y, d.y));
  return std::max(0.0, (gx * gx + gy * gy) * (1 - 0x1p-50) - 0x1p-1000);
}

// Do the closed segments ab and cd (either possibly a point) share a point? Exact. (Inline: it
// runs for every edge a judge's box test lets through.)
inline bool segments_meet(Point a, Point b, Point c, Point d) {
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

// Squared distance from p to segment cd: at least the distance to cd's line, at most the
// distance to either end, and equal to the line's when p's foot certainly lies on cd.
// IT: CGAL::Interval_nt<> (each operation sets the rounding mode), or Interval_nt<false> inside
// one CGAL::Protect_FPU_rounding (the C-space's hot tests).
template <class IT = CGAL::Interval_nt<>>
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
template <class IT = CGAL::Interval_nt<>>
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

}  // namespace psoplan::detail
