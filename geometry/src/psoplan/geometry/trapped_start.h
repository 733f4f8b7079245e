#pragma once
// Internal: an exact proof that no plan exists among moving obstacles because the robot cannot
// get away from its start: by some time t a moving obstacle comes closer than r to every point
// the robot could have reached by then (the disk of radius v t round the start), and the goal
// lies beyond that disk (so the robot cannot have arrived and left the floor first).
#include <optional>

#include "psoplan/geometry/motion.h"

namespace psoplan {

// The first key time t > 0 of m's motion at which that holds for a robot of radius r and top
// speed v (decided in rationals), or nullopt. A key time only: a sufficient test, not the
// earliest such time.
std::optional<double> start_overrun(const MovingObstacle& m, double r, double v, Point start, Point goal);

}  // namespace psoplan
