// The start overrun by a moving obstacle (trapped_start.h), in exact rationals: the obstacle at
// a key time is the shape as written translated by the key's offset, so the start is moved back
// by that offset instead (exact: a difference of doubles).
#include "psoplan/geometry/trapped_start.h"

#include <CGAL/squared_distance_2.h>

#include "rational.h"

namespace psoplan {
namespace {

using rational::Q;
using rational::QPoint;
using rational::QSegment;

// Is p inside the ring (crossing number; a point on an edge may go either way: the callers'
// tests hold for it both ways)?
bool inside_ring(const Ring& ring, const QPoint& p) {
  bool inside = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const QPoint a = rational::qpoint(ring[i]), b = rational::qpoint(ring[j]);
    if ((a.y() > p.y()) == (b.y() > p.y())) continue;
    // the edge crosses p's horizontal line: to the right of p?
    const Q x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
    if (x > p.x()) inside = !inside;
  }
  return inside;
}

Q least_edge_squared(const Polygon& polygon, const QPoint& p) {
  std::optional<Q> least;
  auto ring_edges = [&](const Ring& ring) {
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      const Q d = CGAL::squared_distance(p, QSegment(rational::qpoint(ring[j]), rational::qpoint(ring[i])));
      if (!least || d < *least) least = d;
    }
  };
  ring_edges(polygon.outer);
  for (const Ring& h : polygon.holes) ring_edges(h);
  return *least;
}

// Is every point within rho of p closer than r to the shape? Through the triangle inequality:
// closer than r - rho to p (p outside), or p inside at more than rho - r from the boundary.
bool disk_overrun(const Obstacle& shape, const QPoint& p, const Q& rho, const Q& r) {
  const Q slack = r - rho;  // > 0: p itself closer than this is enough
  if (shape.kind == Obstacle::Kind::circle) {
    const Q reach = Q(shape.circle.radius) + slack;
    return reach > 0 && CGAL::squared_distance(p, rational::qpoint(shape.circle.center)) < reach * reach;
  }
  for (const Polygon& polygon : shape.polygons) {
    if (polygon.outer.empty()) continue;
    const Q d2 = least_edge_squared(polygon, p);
    bool inside = inside_ring(polygon.outer, p);
    for (const Ring& h : polygon.holes) inside = inside && !inside_ring(h, p);
    if (inside ? (slack > 0 || d2 > slack * slack) : (slack > 0 && d2 < slack * slack)) return true;
  }
  return false;
}

}  // namespace

std::optional<double> start_overrun(const MovingObstacle& m, double r, double v, Point start, Point goal) {
  const QPoint s = rational::qpoint(start);
  const Q goal_distance2 = CGAL::squared_distance(s, rational::qpoint(goal));
  for (const MotionKey& k : m.motion) {
    if (!(k.t > 0)) continue;
    const Q rho = Q(v) * Q(k.t);
    if (!(goal_distance2 > rho * rho)) return std::nullopt;  // the goal is in reach by then (and later)
    const QPoint back(s.x() - Q(k.dx), s.y() - Q(k.dy));
    if (disk_overrun(m.shape, back, rho, Q(r))) return k.t;
  }
  return std::nullopt;
}

}  // namespace psoplan
