#include "waiting_places.h"

#include <algorithm>
#include <cmath>

namespace psoplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Dir {
  double x, y;
};

Dir unit(double x, double y) {
  const double l = std::hypot(x, y);
  return l > 0 ? Dir{x / l, y / l} : Dir{0, 0};
}

// The robot's radius as the places use it (a point robot's places still stand off the corner).
double place_radius(const ConfigurationSpace& cs) { return std::max(cs.options().robot_radius, 1e-12); }

// v moved along d by r / 1000, r / 100, ... r until the exact point test says it is free.
void nudge(const ConfigurationSpace& cs, Point v, Dir d, std::vector<Point>& places) {
  const double r = place_radius(cs);
  for (double s = 1e-3 * r; s <= r; s *= 10)
    if (const Point p{v.x + s * d.x, v.y + s * d.y}; cs.point_free(p)) return places.push_back(p);
}

void ring_pockets(const ConfigurationSpace& cs, const Ring& ring, std::vector<Point>& places) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point a = ring[(i + ring.size() - 1) % ring.size()], v = ring[i], b = ring[(i + 1) % ring.size()];
    const double ux = v.x - a.x, uy = v.y - a.y, wx = b.x - v.x, wy = b.y - v.y;
    const double lu = std::hypot(ux, uy), lw = std::hypot(wx, wy);
    if (!(lu > 0 && lw > 0) || ux * wy - uy * wx >= 0) continue;  // a turn round the obstacle
    // the obstacle lies left of the ring: free space is to the right of both edges
    const Dir d = unit(uy / lu + wy / lw, -ux / lu - wx / lw);
    if (d.x != 0 || d.y != 0) nudge(cs, v, d, places);
  }
}

// Where edge ab of a ring crosses the line x = c (axis 0) or y = c (axis 1) inside [lo, hi] of
// the other axis: the crossing, stepped off along the box's side both ways and inward.
void side_crossings(const ConfigurationSpace& cs, const Ring& ring, int axis, double c, double lo, double hi,
                    Dir inward, std::vector<Point>& places) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point a = ring[i], b = ring[(i + 1) % ring.size()];
    const double ta = axis == 0 ? a.x : a.y, tb = axis == 0 ? b.x : b.y;
    if ((ta - c) * (tb - c) > 0 || ta == tb) continue;
    const double u = (c - ta) / (tb - ta);
    const double along = axis == 0 ? a.y + u * (b.y - a.y) : a.x + u * (b.x - a.x);
    if (!(along >= lo && along <= hi)) continue;
    const Point p = axis == 0 ? Point{c, along} : Point{along, c};
    for (double side : {-1.0, 1.0})
      nudge(cs, p, axis == 0 ? unit(inward.x, side) : unit(side, inward.y), places);
  }
}

void bound_meetings(const ConfigurationSpace& cs, const Box& b, std::vector<Point>& places) {
  for (const Polygon& p : cs.exact_union()) {
    side_crossings(cs, p.outer, 0, b.xmin, b.ymin, b.ymax, {1, 0}, places);
    side_crossings(cs, p.outer, 0, b.xmax, b.ymin, b.ymax, {-1, 0}, places);
    side_crossings(cs, p.outer, 1, b.ymin, b.xmin, b.xmax, {0, 1}, places);
    side_crossings(cs, p.outer, 1, b.ymax, b.xmin, b.xmax, {0, -1}, places);
  }
}

// The keys at which the mover stands: the first (it holds there before) and the last (for
// ever after), and a key where it waits (the same offset as the next); at most `most` of them.
std::vector<std::size_t> pose_keys(const Motion& m, std::size_t most) {
  std::vector<std::size_t> keys{0};
  for (std::size_t i = 1; i + 1 < m.size() && keys.size() + 1 < most; ++i)
    if (m[i + 1].dx == m[i].dx && m[i + 1].dy == m[i].dy) keys.push_back(i);
  if (m.size() > 1) keys.push_back(m.size() - 1);
  return keys;
}

// The grown shape's corners at offset (dx, dy), a hair farther out than r.
void grown_corners(const Obstacle& shape, double r, double dx, double dy, std::vector<Point>& out) {
  const double out_by = r * (1 + 1e-6) + 1e-9;
  if (shape.kind == Obstacle::Kind::circle) {
    const double R = (shape.circle.radius + out_by) / std::cos(kPi / 8);
    for (int k = 0; k < 8; ++k)
      out.push_back({shape.circle.center.x + dx + R * std::cos(k * kPi / 4), shape.circle.center.y + dy + R * std::sin(k * kPi / 4)});
    return;
  }
  for (const Polygon& poly : shape.polygons) {
    const Ring& ring = poly.outer;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point a = ring[(i + ring.size() - 1) % ring.size()], v = ring[i], b = ring[(i + 1) % ring.size()];
      const Dir u = unit(v.x - a.x, v.y - a.y), w = unit(b.x - v.x, b.y - v.y);
      const double turn = u.x * w.y - u.y * w.x;
      // the outer ring runs counter-clockwise (normalised): a convex vertex turns left; its
      // edges' outward normals are (u.y, -u.x) and (w.y, -w.x)
      if (!(turn > 0)) continue;
      const Dir n1{u.y, -u.x}, n2{w.y, -w.x};
      const double k = out_by / (1 + n1.x * n2.x + n1.y * n2.y);
      out.push_back({v.x + dx + k * (n1.x + n2.x), v.y + dy + k * (n1.y + n2.y)});
    }
  }
}

}  // namespace

std::vector<Point> static_waiting_places(const ConfigurationSpace& cs) {
  std::vector<Point> places;
  for (const Polygon& p : cs.exact_union()) {
    ring_pockets(cs, p.outer, places);
    for (const Ring& h : p.holes) ring_pockets(cs, h, places);
  }
  if (const std::optional<Box> b = cs.free_box()) {
    for (Point c : {Point{b->xmin, b->ymin}, Point{b->xmax, b->ymin}, Point{b->xmax, b->ymax}, Point{b->xmin, b->ymax}})
      nudge(cs, c, unit((b->xmin + b->xmax) / 2 - c.x, (b->ymin + b->ymax) / 2 - c.y), places);
    bound_meetings(cs, *b, places);
  }
  return places;
}

std::vector<Point> step_aside_places(const ConfigurationSpace& cs, Point c) {
  std::vector<Point> ring;
  const double r = cs.options().robot_radius;
  for (double d : {2 * r, 4 * r})
    for (int k = 0; k < 8; ++k)
      if (const Point q{c.x + d * std::cos(k * kPi / 4), c.y + d * std::sin(k * kPi / 4)}; cs.point_free(q))
        ring.push_back(q);
  return ring;
}

std::vector<Point> mover_corner_places(const ConfigurationSpace& cs, const MovingObstacle& m, std::size_t max_poses) {
  std::vector<Point> corners, places;
  for (std::size_t k : pose_keys(m.motion, std::max<std::size_t>(max_poses, 2)))
    grown_corners(m.shape, cs.options().robot_radius, m.motion[k].dx, m.motion[k].dy, corners);
  for (Point p : corners)
    if (cs.point_free(p)) places.push_back(p);
  return places;
}

}  // namespace psoplan
