// Rounded distances for objective terms and for where to look, never for what to decide (the
// decisions are the C-space's exact tests).
#pragma once

#include <algorithm>

#include "psoplan/geometry/primitives.h"

namespace psoplan::rounded {

inline double cross(Point o, Point a, Point b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Squared distance from p to segment ab.
inline double point_segment2(Point p, Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0;
  const double ex = p.x - a.x - t * dx, ey = p.y - a.y - t * dy;
  return ex * ex + ey * ey;
}

// Squared distance between segments ab and cd (0 when they cross).
inline double segment_segment2(Point a, Point b, Point c, Point d) {
  if (cross(a, b, c) * cross(a, b, d) < 0 && cross(c, d, a) * cross(c, d, b) < 0) return 0;
  return std::min({point_segment2(a, c, d), point_segment2(b, c, d), point_segment2(c, a, b), point_segment2(d, a, b)});
}

}  // namespace psoplan::rounded
