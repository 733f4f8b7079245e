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

}  // namespace psoplan
