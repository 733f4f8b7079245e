#pragma once
// Exact validation of a timed path (x, y, t) among static and moving obstacles, against the
// TRUE disk: the static obstacles and the bounds as validate_path judges the path's points; the
// speed |dp|^2 <= v^2 dt^2 in rationals; and for every moving obstacle, the path and the motion
// split at all their breakpoints: on each piece both move at constant velocity, so the robot
// seen from the obstacle moves along a segment (with rational ends), judged against the
// obstacle as written at distance >= r, in rational arithmetic. Internal: programs call
// validate() in solve.h.
#include <cstddef>
#include <optional>
#include <vector>

#include "psoplan/geometry/motion.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/stop.h"

namespace psoplan {

struct TimedValidationProblem {
  ValidationProblem statics;  // the static obstacles, r (> 0), the bounds, start and goal
  const std::vector<MovingObstacle>* moving = nullptr;
  std::optional<double> robot_speed = std::nullopt;  // v > 0; nullopt on a static world without a speed: no speed test
  AfterArrival after_arrival = AfterArrival::stay;   // stay: the goal is held until every mover's last key
};

// The first violation in segment order (within a segment: timing, speed, the static obstacles
// and bounds, then the moving obstacle met first); with AfterArrival::stay, after the segments,
// the hold at the goal (hold_at_goal). Coordinates and times must be finite
// (callers check them: validate() throws InputError).
ValidationResult validate_timed_path(const TimedValidationProblem& problem, const TimedPath& path);
// The same judge, asking `stop` every few exact piece tests: nullopt when it said
// stop before the verdict (a long motion makes many pieces: solve() holds a time limit so).
std::optional<ValidationResult> validate_timed_path_until(const TimedValidationProblem& problem, const TimedPath& path,
                                                          const Stop& stop);

// Is the robot, moving straight from a to b (a.t <= b.t, the speed not checked), at distance
// >= r from `obstacle` throughout [a.t, b.t]? Exact. For planners: the same test the judge makes.
// `poll` (optional) ticks per exact piece test (throws Stopped when its rule says stop).
bool timed_segment_clears(const MovingObstacle& obstacle, double r, TimedPoint a, TimedPoint b,
                          StopPoll* poll = nullptr);

// The robot staying at the path's last point from its arrival until every mover's last key
// (after which nothing moves): a wait segment, the judge's last with AfterArrival::stay (when
// the movers end before the arrival, a wait of length 0 at the arrival).
std::pair<TimedPoint, TimedPoint> hold_at_goal(const TimedPath& path, const std::vector<MovingObstacle>& moving);

// Is |b - a|^2 <= v^2 (b.t - a.t)^2, exactly (the judge's speed test)?
bool within_speed(TimedPoint a, TimedPoint b, double v);
// `to` reached from `from` moving at `speed` (<= v): at from.t + |to - from| / speed, rounded up
// until within_speed(from, it, v) holds, so that a planner's timed path passes the judge's test.
TimedPoint arrival_at(TimedPoint from, Point to, double speed, double v);

}  // namespace psoplan
