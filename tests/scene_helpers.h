#pragma once
// Small obstacle builders shared by the tests.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "psoplan/geometry/polygon_validity.h"
#include "psoplan/geometry/primitives.h"

namespace psoplan::test {

// A normalised polygon obstacle; the test fails if the rings are not a valid polygon.
inline Obstacle polygon_obstacle(Ring outer, std::vector<Ring> holes = {}) {
  Obstacle o;
  Polygon p{std::move(outer), std::move(holes)};
  REQUIRE(normalise_polygon(p).empty());
  o.polygons.push_back(p);
  return o;
}

inline Obstacle square_obstacle(double x0, double y0, double x1, double y1) {
  return polygon_obstacle({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

inline Obstacle circle_obstacle(double x, double y, double radius) {
  Obstacle o;
  o.kind = Obstacle::Kind::circle;
  o.circle = {{x, y}, radius};
  return o;
}

}  // namespace psoplan::test
