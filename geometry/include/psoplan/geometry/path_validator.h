#pragma once
// Exact validation of a polyline against the TRUE disk robot, independent of the C-space:
// squared distances compared with r^2 in rational arithmetic. Touching at exactly r is valid.
// Internal (not installed): programs call validate() in solve.h.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "psoplan/geometry/primitives.h"
#include "psoplan/geometry/validation.h"

namespace psoplan {

struct ValidationProblem {
  const std::vector<Obstacle>* obstacles = nullptr;
  double robot_radius = 0;
  std::optional<Box> bounds;
  Point start, goal;
};

ValidationResult validate_path(const ValidationProblem& problem, const std::vector<Point>& path);

// The first obstacle whose surface is closer than r to p, if any (exact).
std::optional<std::size_t> obstacle_too_close(const std::vector<Obstacle>& obstacles,
                                              double robot_radius, Point p);

}  // namespace psoplan
