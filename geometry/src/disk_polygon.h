#pragma once
#include <vector>

#include "psoplan/geometry/primitives.h"

namespace psoplan::detail {

// A convex k-gon with double vertices (counter-clockwise, relative to the centre) that contains
// the closed disk of radius a + b, the sum taken exactly. Each edge's line is certified in
// rational arithmetic to stay at distance >= a + b from the centre. Radius 0 gives {(0,0)}.
std::vector<Point> disk_polygon(double a, double b, int sides);
// The other way round: a k-gon inside that disk (every vertex certified at distance <= a + b).
std::vector<Point> inscribed_disk_polygon(double a, double b, int sides);

}  // namespace psoplan::detail
