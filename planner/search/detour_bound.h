#pragma once
// A lower bound for the tangent search's regions (disk_route.cpp). Internal to the planner
// library.
#include <algorithm>
#include <cmath>

#include "psoplan/geometry/primitives.h"

namespace psoplan {

// The least of |p - a| + |p - b| over the points p of box q (to within rounding), or |a - b|
// (no more than it) when a or b lies in q. That sum is convex, least on the segment ab; with
// neither end in q, ab meets q only by crossing its boundary, so the least over q is on an
// edge. Along an edge's line the sum is convex too, least where ab crosses the line (b mirrored
// when both lie on one side): clamped to the edge, that is the least over the edge.
inline double least_through(Point a, Point b, const Box& q) {
  const double direct = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y));
  if (inside_closed(q, a) || inside_closed(q, b)) return direct;
  double least = INFINITY;
  // an edge on the line across = line, along in [lo, hi]; a point given as (across, along)
  auto edge = [&](double a_across, double a_along, double b_across, double b_along, double line, double lo,
                  double hi) {
    const double da = a_across - line;
    double db = b_across - line;
    if ((da > 0 && db > 0) || (da < 0 && db < 0)) db = -db;
    if (da == db) return false;  // both on the line: leave it to |a - b|
    const double along = std::clamp(a_along + da / (da - db) * (b_along - a_along), lo, hi);
    const double ea = a_along - along, eb = b_along - along;
    least = std::min(least, std::sqrt(da * da + ea * ea) + std::sqrt(db * db + eb * eb));
    return true;
  };
  if (!edge(a.x, a.y, b.x, b.y, q.xmin, q.ymin, q.ymax) || !edge(a.x, a.y, b.x, b.y, q.xmax, q.ymin, q.ymax) ||
      !edge(a.y, a.x, b.y, b.x, q.ymin, q.xmin, q.xmax) || !edge(a.y, a.x, b.y, b.x, q.ymax, q.xmin, q.xmax))
    return direct;
  return least;
}

}  // namespace psoplan
