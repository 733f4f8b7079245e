#pragma once
// A second exact judge, written only for the tests: GMP rationals (gmpxx) directly, no CGAL,
// no psoplan predicates, no filters or pruning. Slow and plain on purpose.
#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "psoplan/geometry/primitives.h"

namespace psoplan::test {

struct RationalPoint {
  mpq_class x, y;
};

inline RationalPoint rational(Point p) { return {mpq_class(p.x), mpq_class(p.y)}; }

inline int orient(const RationalPoint& a, const RationalPoint& b, const RationalPoint& c) {
  return sgn(mpq_class((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)));
}

inline bool between(const RationalPoint& a, const RationalPoint& b, const RationalPoint& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

inline bool segments_intersect(const RationalPoint& a, const RationalPoint& b, const RationalPoint& c,
                               const RationalPoint& d) {
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && between(a, b, c)) || (o2 == 0 && between(a, b, d)) || (o3 == 0 && between(c, d, a)) ||
         (o4 == 0 && between(c, d, b));
}

inline mpq_class squared_point_segment(const RationalPoint& p, const RationalPoint& a, const RationalPoint& b) {
  const mpq_class dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  mpq_class t = 0;
  if (l2 != 0) t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2;
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  const mpq_class ex = a.x + t * dx - p.x, ey = a.y + t * dy - p.y;
  return ex * ex + ey * ey;
}

inline mpq_class squared_segment_segment(const RationalPoint& a, const RationalPoint& b, const RationalPoint& c,
                                         const RationalPoint& d) {
  if (segments_intersect(a, b, c, d)) return 0;
  return std::min({squared_point_segment(a, c, d), squared_point_segment(b, c, d), squared_point_segment(c, a, b),
                   squared_point_segment(d, a, b)});
}

// p strictly inside the ring (crossing count; a point on the ring is not inside).
inline bool inside_ring(const Ring& ring, const RationalPoint& p) {
  bool in = false;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const RationalPoint u = rational(ring[i]), v = rational(ring[(i + 1) % ring.size()]);
    if (orient(u, v, p) == 0 && between(u, v, p)) return false;
    if ((u.y > p.y) != (v.y > p.y)) {
      const mpq_class x = u.x + (p.y - u.y) * (v.x - u.x) / (v.y - u.y);
      if (x > p.x) in = !in;
    }
  }
  return in;
}

// Exact squared distance from segment ab to the closed region of an obstacle (a circle: to its
// centre; compare with (r + R)^2).
inline mpq_class squared_distance_to(const Obstacle& o, Point a, Point b) {
  const RationalPoint qa = rational(a), qb = rational(b);
  if (o.kind == Obstacle::Kind::circle) return squared_point_segment(rational(o.circle.center), qa, qb);
  mpq_class best = -1;
  for (const Polygon& p : o.polygons) {
    bool inside = inside_ring(p.outer, qa);
    for (const Ring& h : p.holes) inside = inside && !inside_ring(h, qa) ;
    if (inside) return 0;
    auto ring_edges = [&](const Ring& ring) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        mpq_class d = squared_segment_segment(qa, qb, rational(ring[i]), rational(ring[(i + 1) % ring.size()]));
        if (best < 0 || d < best) best = d;
      }
    };
    ring_edges(p.outer);
    for (const Ring& h : p.holes) ring_edges(h);
  }
  return best;
}

struct ReferenceVerdict {
  bool valid = true;
  double clearance = INFINITY;
};

// A disk of radius r > 0 along the path, no bounds.
inline ReferenceVerdict reference_check(const std::vector<Obstacle>& obstacles, double r,
                                        const std::vector<Point>& path) {
  ReferenceVerdict v;
  for (const Obstacle& o : obstacles) {
    const double R = o.kind == Obstacle::Kind::circle ? o.circle.radius : 0;
    const mpq_class reach = mpq_class(r) + mpq_class(R), required = reach * reach;
    for (std::size_t s = 0; s + 1 < path.size(); ++s) {
      const mpq_class d = squared_distance_to(o, path[s], path[s + 1]);
      if (d < required) v.valid = false;
      v.clearance = std::min(v.clearance, std::sqrt(d.get_d()) - R);
    }
  }
  return v;
}

}  // namespace psoplan::test
