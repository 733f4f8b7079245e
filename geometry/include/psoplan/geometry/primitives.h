#pragma once
// Plain value types shared by every psoplan library. Coordinates are IEEE doubles: every
// geometric decision made on them is exact (the doubles are taken as the rationals they are).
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

}  // namespace psoplan

namespace psoplan {

// The largest coordinate or radius magnitude psoplan accepts. Squared distances of such values
// (and the doubles' interval filters on them) stay far from overflow.
inline constexpr double kMaxCoordinate = 1e150;
inline bool acceptable_magnitude(double v) { return v == v && v >= -kMaxCoordinate && v <= kMaxCoordinate; }

}  // namespace psoplan
