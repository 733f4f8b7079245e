// The one heavy translation unit: Minkowski sums and Boolean set operations in Epeck.
#include "cspace_union.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/minkowski_sum_2.h>

#include <list>

#include "convex_cells.h"
#include "disk_polygon.h"

namespace psoplan::detail {
namespace {
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using EPolygon = CGAL::Polygon_2<Epeck>;
using EPolygonWithHoles = CGAL::Polygon_with_holes_2<Epeck>;

Epeck::Point_2 exact(Point p) { return Epeck::Point_2(p.x, p.y); }

EPolygon ring_polygon(const Ring& ring) {
  EPolygon p;
  for (Point q : ring) p.push_back(exact(q));
  return p;
}

// The convex hull of {c + k}: a translated k-gon or a grown convex piece, exactly.
EPolygon sum_hull(const std::vector<Point>& piece, const std::vector<Point>& kgon) {
  std::vector<Epeck::Point_2> sums, hull;
  for (Point v : piece)
    for (Point k : kgon)
      sums.emplace_back(Epeck::FT(v.x) + Epeck::FT(k.x), Epeck::FT(v.y) + Epeck::FT(k.y));
  CGAL::convex_hull_2(sums.begin(), sums.end(), std::back_inserter(hull));
  return EPolygon(hull.begin(), hull.end());
}

EPolygonWithHoles grown_polygon(const Polygon& polygon, const EPolygon& kgon) {
  EPolygonWithHoles pwh(ring_polygon(polygon.outer));
  for (const Ring& h : polygon.holes) pwh.add_hole(ring_polygon(h));
  if (kgon.size() < 3) return pwh;  // point robot: the obstacle itself
  return CGAL::minkowski_sum_2(pwh, kgon);
}

CGAL::Polygon_set_2<Epeck> minkowski_union(const std::vector<Obstacle>& obstacles, double r,
                                           int sides) {
  const std::vector<Point> k = disk_polygon(r, 0, sides);
  const EPolygon kgon = k.size() >= 3 ? ring_polygon(k) : EPolygon();
  std::list<EPolygonWithHoles> grown;
  for (const Obstacle& o : obstacles) {
    if (o.kind == Obstacle::Kind::circle) {
      EPolygon c = sum_hull({o.circle.center}, disk_polygon(o.circle.radius, r, sides));
      if (c.size() >= 3) grown.emplace_back(c);
      continue;
    }
    for (const Polygon& p : o.polygons) grown.push_back(grown_polygon(p, kgon));
  }
  CGAL::Polygon_set_2<Epeck> set;
  set.join(grown.begin(), grown.end());
  return set;
}

Ring rounded(const EPolygon& p) {
  Ring ring;
  for (auto v = p.vertices_begin(); v != p.vertices_end(); ++v)
    ring.push_back({CGAL::to_double(v->x()), CGAL::to_double(v->y())});
  return ring;
}

}  // namespace

std::vector<Polygon> cspace_union(const std::vector<Obstacle>& obstacles, double robot_radius,
                                  int disk_sides) {
  std::list<EPolygonWithHoles> parts;
  minkowski_union(obstacles, robot_radius, disk_sides).polygons_with_holes(std::back_inserter(parts));
  std::vector<Polygon> out;
  for (const auto& pwh : parts) {
    Polygon p;
    p.outer = rounded(pwh.outer_boundary());
    for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) p.holes.push_back(rounded(*h));
    out.push_back(p);
  }
  return out;
}

bool pieces_match_minkowski_sum(const std::vector<Obstacle>& obstacles, double robot_radius,
                                int disk_sides) {
  const std::vector<Point> kgon = disk_polygon(robot_radius, 0, disk_sides);
  std::list<EPolygon> pieces;
  for (const Obstacle& o : obstacles) {
    if (o.kind == Obstacle::Kind::circle) {
      pieces.push_back(sum_hull({o.circle.center},
                                disk_polygon(o.circle.radius, robot_radius, disk_sides)));
      continue;
    }
    for (const Polygon& p : o.polygons)
      for (const Piece& piece : convex_pieces(p)) pieces.push_back(sum_hull(piece, kgon));
  }
  CGAL::Polygon_set_2<Epeck> from_pieces;
  from_pieces.join(pieces.begin(), pieces.end());
  CGAL::Polygon_set_2<Epeck> difference = minkowski_union(obstacles, robot_radius, disk_sides);
  difference.symmetric_difference(from_pieces);
  return difference.is_empty();
}

}  // namespace psoplan::detail
