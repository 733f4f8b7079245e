// The exact squared distances the judges decide by, and their certified double filters (see
// exact_distance.h). Apart from the judges because three of them share these kernels: the
// polyline judge, the curve judge's straight pieces and the C-space's piece tests.
#include "exact_distance.h"

#include <CGAL/squared_distance_2.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>
#include <utility>

#include "psoplan/geometry/path_validator.h"

namespace psoplan::detail {
namespace {
using namespace rational;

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

}  // namespace

Q squared_distance(Point a, Point b, Point c, Point d) {
  if (a == b && c == d) return CGAL::squared_distance(qpoint(a), qpoint(c));
  if (a == b) return CGAL::squared_distance(qpoint(a), QSegment(qpoint(c), qpoint(d)));
  if (c == d) return CGAL::squared_distance(qpoint(c), QSegment(qpoint(a), qpoint(b)));
  return CGAL::squared_distance(QSegment(qpoint(a), qpoint(b)), QSegment(qpoint(c), qpoint(d)));
}

Q squared_distance_apart(Point a, Point b, Point c, Point d) {
  if (c == d) return point_segment_squared(c, a, b);
  if (a == b) return point_segment_squared(a, c, d);
  const std::tuple<Point, Point, Point> ends[4] = {{a, c, d}, {b, c, d}, {c, a, b}, {d, a, b}};
  double lower[4], upper[4], least_upper = INFINITY;
  bool bounded = true;
  for (int k = 0; k < 4; ++k) {
    bounded = bounded && point_segment_bounds_fast(std::get<0>(ends[k]), std::get<1>(ends[k]), std::get<2>(ends[k]),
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

// point_segment_bounds (exact_distance.h) in plain doubles, 3-4 times faster than intervals. Why
// it is certified: each rounded operation is off by at most one ulp (in any rounding mode: it
// also runs inside the interval code's upward mode), so each computed quantity is within 8 ulps
// of the sum of its terms' magnitudes (2^-49 of it) of its exact value; every bound is widened by
// 2^-48 of that sum, which also covers the rounding of the widening, and by 2^-1000 for underflow
// (a subnormal result is off by 2^-1074 at most). With the differences at most 2^200 nothing
// overflows, and with cd at least 2^-200 long the division by its squared length does not magnify
// the 2^-1000. Outside those ranges: false (the intervals decide).
bool point_segment_bounds_fast(Point p, Point c, Point d, double& lower, double& upper) {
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

double segment_lower_fast(Point a, Point b, Point c, Point d) {
  double lower = INFINITY, lo, hi;
  for (const auto& [p, u, v] : {std::tuple{a, c, d}, std::tuple{b, c, d}, std::tuple{c, a, b}, std::tuple{d, a, b}}) {
    if (!point_segment_bounds_fast(p, u, v, lo, hi)) return 0;
    lower = std::min(lower, lo);
  }
  return lower;
}

}  // namespace psoplan::detail
