#pragma once
// Obstacles that move on known courses, and timed paths (issue 24). An obstacle's motion is a
// list of keys (t, dx, dy): the obstacle as written, translated by (dx, dy) at time t (seconds,
// strictly increasing), linear in between, holding its first offset before the first time and
// its last after the last. No rotation. A timed path is a list of (x, y, t): t starts at 0 and
// never decreases; between two points the robot moves straight at constant velocity (two points
// at one place: it waits).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "psoplan/geometry/primitives.h"

namespace psoplan {

struct MotionKey {
  double t = 0, dx = 0, dy = 0;
};
using Motion = std::vector<MotionKey>;

struct MovingObstacle {
  Obstacle shape;     // as written (normalised, like a static obstacle)
  Motion motion;      // at least one key
  std::string name;   // how messages name it, e.g. "obstacles[4]" (may be empty)
};

// What a robot does after it arrives, among moving obstacles. stay: it stays at its goal for
// ever (the MAPF convention, AA-SIPP(m)'s and a fleet's: a robot parked at its goal is there
// for the others), so a plan is judged until every mover's last key, after which nothing moves;
// leave: it leaves the floor at its arrival, and nothing after that time is judged.
enum class AfterArrival { stay, leave };
// "stay" / "leave", and back (nullopt for any other word).
const char* after_arrival_name(AfterArrival a);
std::optional<AfterArrival> after_arrival_from(const std::string& word);

struct TimedPoint {
  double x = 0, y = 0, t = 0;
  Point p() const { return {x, y}; }
};
using TimedPath = std::vector<TimedPoint>;

// The numbers of time (docs/formats.md, "Speeds and times"), derived from the coordinate limit
// kMaxCoordinate = 1e150. Every point a planner visits (an endpoint, a grown obstacle's corner)
// lies within 3e150 of the origin, so one segment is shorter than 1e151; at a speed of at least
// kMinSpeed = 1e-100 it lasts less than 1e251 s. A motion's keys are input numbers (at most
// 1e150), and after the last key nothing moves; so sipp's arrival is below 1e150 + m * 1e251 for
// m segments, and pso's (waits each at most twice its guide's arrival, speeds at least v / 4)
// below 4 (n + 1)(m + 1) * 1e251: below kMaxTime = 1e300 for any n, m under 1e20. So every time
// a planner can produce is one validate accepts, and no time or duration overflows a double
// (a speed of 1e-308 would make 10 / v infinite).
inline constexpr double kMinSpeed = 1e-100;
inline constexpr double kMaxSpeed = kMaxCoordinate;
inline constexpr double kMaxTime = 1e300;
// A speed in [kMinSpeed, kMaxSpeed] (NaN is not).
inline bool acceptable_speed(double v) { return v >= kMinSpeed && v <= kMaxSpeed; }
// A path time in [-kMaxTime, kMaxTime] (the sign is the timing check's to judge: t starts at 0).
inline bool acceptable_time(double t) { return t >= -kMaxTime && t <= kMaxTime; }
// What is wrong with a robot speed, or "": "must be a finite number in [1e-100, 1e150], not 1e-308 (...)".
std::string speed_fault(double v);

// What is wrong with a motion, or "": no keys, a time or offset not finite or beyond 1e150,
// times not strictly increasing. Names the key: "motion[2]: time 1 is not after 3".
std::string motion_fault(const Motion& motion);

// The offset at time t, rounded to double (figures and planners' guesses; exact decisions take
// the keys as rationals, see timed_validator).
Point offset_at(const Motion& motion, double t);
// The shape translated by an offset (rounded to double: for figures).
Obstacle translated(const Obstacle& shape, Point offset);
// The last key's time (0 for a motion of one key): after it the obstacle stands still.
inline double motion_end(const Motion& motion) { return motion.empty() ? 0 : motion.back().t; }

// The points alone, and the path's arrival time (its last t; 0 when empty).
std::vector<Point> timed_points(const TimedPath& path);
inline double arrival_time(const TimedPath& path) { return path.empty() ? 0 : path.back().t; }
// Where the robot is at time t, rounded to double (figures): on the segment whose times hold t,
// at its first point before that point's time and at its last after arriving. The times must
// not decrease; (0, 0) for an empty path.
Point position_at(const TimedPath& path, double t);

}  // namespace psoplan
