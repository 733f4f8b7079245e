#pragma once
// Small obstacle builders shared by the tests.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <variant>
#include <vector>

#include "psoplan/geometry/polygon_validity.h"
#include "psoplan/geometry/primitives.h"
#include "psoplan/planner/parameters.h"
#include "psoplan/planner/random.h"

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

// Seeded random obstacles with centres in [lo, hi]^2 and sizes h in [h_min, h_max], in turn a
// circle, a convex quadrilateral and an axis-aligned L (concave: several cells, corners shared
// by cells, edges a path can run along exactly).
inline std::vector<Obstacle> random_obstacles(Random& rnd, int count, double lo, double hi, double h_min,
                                              double h_max) {
  std::vector<Obstacle> obs;
  for (int i = 0; i < count; ++i) {
    const double x = rnd.uniform(lo, hi), y = rnd.uniform(lo, hi), h = rnd.uniform(h_min, h_max);
    if (i % 3 == 0)
      obs.push_back(circle_obstacle(x, y, h));
    else if (i % 3 == 1)
      obs.push_back(polygon_obstacle({{x - h, y - h / 2}, {x + h, y - h}, {x + h / 2, y + h}, {x - h, y + h / 3}}));
    else
      obs.push_back(polygon_obstacle({{x - h, y - h}, {x + h, y - h}, {x + h, y + h}, {x, y + h}, {x, y}, {x - h, y}}));
  }
  return obs;
}

// A registered planner's parameters for a test: its defaults, unless the swarm's budget
// (particles x iterations x waypoints) passes 1e5 evaluations, as the paper's 5e6 does: then
// 40 particles, 20 iterations and 20 waypoints, so a test can run it on many scenes. Any planner
// registered later takes these too (the tests that loop over the registry).
inline ParameterValues quick_parameters(const PlannerInfo& planner) {
  const char* budget[] = {"particles", "iterations", "waypoints"};
  const std::int64_t quick[] = {40, 20, 20};
  double evaluations = 1;
  for (const char* name : budget)
    if (const ParameterSpec* spec = planner.find(name)) evaluations *= std::get<std::int64_t>(spec->default_value);
  ParameterValues values;
  if (evaluations <= 1e5) return values;
  for (int k = 0; k < 3; ++k)
    if (planner.find(budget[k])) values[budget[k]] = quick[k];
  return values;
}

}  // namespace psoplan::test
