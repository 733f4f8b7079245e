#pragma once
// Exact predicates on double points.
#include <cmath>

#include "psoplan/geometry/primitives.h"

namespace psoplan {

// Sign of the orientation of (a, b, c) in exact arithmetic (CGAL's exact kernel).
int orientation_exact(Point a, Point b, Point c);

// The same sign, exactly: a floating-point filter (Shewchuk's orient2d bound: the rounded
// determinant's sign is certain when its magnitude exceeds (3 + 16 eps) eps times the sum of the
// products' magnitudes) with the exact computation when the filter is unsure or near underflow.
// Coordinates are at most 1e150 in magnitude, so nothing overflows.
inline int orientation(Point a, Point b, Point c) {
  const double l = (b.x - a.x) * (c.y - a.y), r = (b.y - a.y) * (c.x - a.x);
  const double det = l - r, sum = std::abs(l) + std::abs(r);
  constexpr double kBound = (3.0 + 16.0 * 0x1p-53) * 0x1p-53;
  if (sum > 1e-250 && std::abs(det) > kBound * sum) return det > 0 ? 1 : -1;
  return orientation_exact(a, b, c);
}

// Does the line through a and b certainly pass beside box q (all four corners strictly on one
// side of it)? A plain-double filter: each corner's cross product is computed with an error
// below 2^-50 of the sum of its terms' magnitudes (u = 2^-53: the differences and products
// round once each, the difference of products once more: about 4 u), so a value beyond 2^-48
// of that sum, plus 2^-1000 for underflow, has its sign for certain. Otherwise false (not
// certain).
inline bool line_passes_beside(const Box& q, Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double mx = 0x1p-48 * std::abs(dy), my = 0x1p-48 * std::abs(dx);
  int below = 0, above = 0;
  for (Point p : {Point{q.xmin, q.ymin}, Point{q.xmax, q.ymin}, Point{q.xmin, q.ymax}, Point{q.xmax, q.ymax}}) {
    const double cross = dx * (p.y - a.y) - dy * (p.x - a.x);
    const double margin = my * (std::abs(p.y) + std::abs(a.y)) + mx * (std::abs(p.x) + std::abs(a.x)) + 0x1p-1000;
    below += cross < -margin;
    above += cross > margin;
  }
  return below == 4 || above == 4;
}

}  // namespace psoplan
