#pragma once
#include <vector>

#include "psoplan/geometry/primitives.h"

namespace psoplan::detail {

// A convex k-gon with double vertices (counter-clockwise, relative to the centre) that contains
// the closed disk of radius a + b, the sum taken exactly. Each edge's line is certified in
// rational arithmetic to stay at distance >= a + b from the centre. Radius 0 gives {(0,0)}.
std::vector<Point> disk_polygon(double a, double b, int sides);
// disk_polygon's plain-double filter: is the line through a and b certainly at distance >= R
// from the origin, with the origin on its left (cross(a, b) > 0), for every R <= r_up? False
// when that is not certain.
bool edge_clears_disk_fast(Point a, Point b, double r_up);
// The other way round: a k-gon inside that disk (every vertex certified at distance <= a + b).
std::vector<Point> inscribed_disk_polygon(double a, double b, int sides);

}  // namespace psoplan::detail
