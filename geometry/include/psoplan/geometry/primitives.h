#pragma once
// Plain value types shared by every psoplan library. Coordinates are IEEE doubles: every
// geometric decision made on them is exact (the doubles are taken as the rationals they are).
#include <cmath>
#include <vector>

namespace psoplan {

struct Point {
  double x = 0;
  double y = 0;
};
inline bool operator==(Point a, Point b) { return a.x == b.x && a.y == b.y; }
inline bool operator!=(Point a, Point b) { return !(a == b); }

// A ring is stored open: the closing vertex is not repeated.
using Ring = std::vector<Point>;

// After normalise_polygon(): outer ring counter-clockwise, holes clockwise.
struct Polygon {
  Ring outer;
  std::vector<Ring> holes;
};

struct Circle {
  Point center;
  double radius = 0;
};

// One item of a scenario's obstacle list: a (multi)polygon or a circle.
struct Obstacle {
  enum class Kind { polygons, circle };
  Kind kind = Kind::polygons;
  std::vector<Polygon> polygons;  // kind == polygons
  Circle circle;                  // kind == circle
};

struct Box {
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
};

// Is p in the closed box?
inline bool inside_closed(const Box& b, Point p) {
  return b.xmin <= p.x && p.x <= b.xmax && b.ymin <= p.y && p.y <= b.ymax;
}

// Grows b to hold p, or another box.
inline void extend(Box& b, Point p) {
  b.xmin = p.x < b.xmin ? p.x : b.xmin;
  b.ymin = p.y < b.ymin ? p.y : b.ymin;
  b.xmax = p.x > b.xmax ? p.x : b.xmax;
  b.ymax = p.y > b.ymax ? p.y : b.ymax;
}
inline void extend(Box& b, const Box& other) {
  extend(b, Point{other.xmin, other.ymin});
  extend(b, Point{other.xmax, other.ymax});
}
// ... or an obstacle (a circle's box, a polygon's outer ring: holes lie inside it).
inline void extend(Box& b, const Obstacle& o) {
  if (o.kind == Obstacle::Kind::circle) {
    const Circle& c = o.circle;
    extend(b, Box{c.center.x - c.radius, c.center.y - c.radius, c.center.x + c.radius, c.center.y + c.radius});
  }
  for (const Polygon& p : o.polygons)
    for (Point q : p.outer) extend(b, q);
}
// Is p inside the closed bounding box of segment ab? For p collinear with ab: is p on ab?
inline bool within_segment_box(Point a, Point b, Point p) {
  return (a.x < b.x ? a.x : b.x) <= p.x && p.x <= (a.x < b.x ? b.x : a.x) &&
         (a.y < b.y ? a.y : b.y) <= p.y && p.y <= (a.y < b.y ? b.y : a.y);
}
// The bounding box of a non-empty list of points.
inline Box bounding_box(const std::vector<Point>& points) {
  Box b{points[0].x, points[0].y, points[0].x, points[0].y};
  for (Point p : points) extend(b, p);
  return b;
}

// A path of straight pieces and circular arcs, as WKT's COMPOUNDCURVE holds one: a vertex with
// `arc_middle` set is the middle point of a circular arc through its two neighbours (a
// CIRCULARSTRING's three points, the arc running from the previous vertex through this one to
// the next); every other consecutive pair is joined by a straight segment. The first and last
// vertices, and two vertices in a row, are never middles. The arc is the exact circle through
// the three double points.
struct CurveVertex {
  Point p;
  bool arc_middle = false;
};
using CurvedPath = std::vector<CurveVertex>;

inline bool has_arc(const CurvedPath& path) {
  for (const CurveVertex& v : path)
    if (v.arc_middle) return true;
  return false;
}
// The vertices alone: for a curve without arcs, its polyline.
inline std::vector<Point> curve_points(const CurvedPath& path) {
  std::vector<Point> points;
  points.reserve(path.size());
  for (const CurveVertex& v : path) points.push_back(v.p);
  return points;
}
// A region bounded by curve rings, as WKT's CURVEPOLYGON holds one. Rings are closed (first
// vertex == last vertex); the outer ring runs counter-clockwise, holes clockwise.
struct CurvePolygon {
  CurvedPath outer;
  std::vector<CurvedPath> holes;
};

// Euclidean lengths, rounded to double: for costs and reports, never for a validity decision.
inline double distance(Point a, Point b) { return std::hypot(b.x - a.x, b.y - a.y); }
inline double path_length(const std::vector<Point>& path) {
  double l = 0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) l += distance(path[i], path[i + 1]);
  return l;
}

// The largest coordinate or radius magnitude psoplan accepts. Squared distances of such values
// (and the doubles' interval filters on them) stay far from overflow.
inline constexpr double kMaxCoordinate = 1e150;
inline bool acceptable_magnitude(double v) { return v == v && v >= -kMaxCoordinate && v <= kMaxCoordinate; }

}  // namespace psoplan
