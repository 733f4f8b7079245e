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

namespace detail {
// The C-space's exact disk tests (configuration_space.cpp), made with the judge's arithmetic so
// that planners and validate() agree. Is segment ab (a == b: a point) at distance >= r from the
// closed convex polygon `piece` (counter-clockwise; r > 0)? From the circle grown by r?
bool segment_clears_piece(const std::vector<Point>& piece, double r, Point a, Point b);
bool segment_clears_circle(const Circle& circle, double r, Point a, Point b);
}  // namespace detail

}  // namespace psoplan
