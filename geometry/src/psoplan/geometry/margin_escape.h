#pragma once
// Starts and goals in the K-gon's margin. The C-space grows obstacles by a K-gon that reaches up
// to r (1/cos(pi/K) - 1) beyond the robot disk, so a start that keeps distance >= r from every
// obstacle (valid: a robot parked against a wall at exactly r) can still be blocked in the
// C-space, and no planner could leave it. escape_point finds a point q near p that is free in
// the C-space such that the segment p-q is valid for the true disk, decided by the exact
// validator; a plan from q, with p put in front, is then valid as a whole.
#include <optional>

#include "psoplan/geometry/configuration_space.h"
#include "psoplan/geometry/path_validator.h"

namespace psoplan {

// `truth`: the true obstacles, radius and bounds (its start and goal are not used). Tries
// distances from the K-gon's margin up to about 5 r, 32 directions each, those towards
// `toward` first. Nothing when p is free already, or when no such q is found.
std::optional<Point> escape_point(const ConfigurationSpace& cspace, const ValidationProblem& truth,
                                  Point p, Point toward);

}  // namespace psoplan
