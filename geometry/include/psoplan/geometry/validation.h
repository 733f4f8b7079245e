#pragma once
// The exact validator's verdict on a path (see solve.h: validate).
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "psoplan/geometry/primitives.h"

namespace psoplan {

struct Violation {
  // bad_arc: a curve's arc that is no arc (repeated or collinear points), or a curve that
  // cannot be judged (see validate_curve); `fault` says which.
  // A timed path (a world with moving obstacles) also: bad_timing (its first t is not 0, or t
  // decreases: `segment` is then the index of the point whose time is wrong, 0 for the first), too_fast (segment `segment` covers more than the robot speed times
  // its duration) and moving_obstacle (segment `segment` comes closer than r to moving obstacle
  // `obstacle`, an index in World::moving_obstacles(), during [time_from, time_to]).
  enum class Kind { start_mismatch, goal_mismatch, out_of_bounds, obstacle, bad_arc, bad_timing, too_fast, moving_obstacle };
  Kind kind = Kind::obstacle;
  std::size_t segment = 0;   // index of the offending segment (vertex index for bounds)
  std::size_t obstacle = 0;  // index in the obstacle list (kind == obstacle)
  std::string shortfall;     // r^2 (or (R+r)^2) minus the squared distance, as a decimal
  // The same exactly: a fraction p/q; for an arc's distance it may be irrational, then
  // written "p/q + p/q*sqrt(p/q)" (or " - ").
  std::string shortfall_exact;
  // A curve's verdict (validate_curve): `segment` counts the curve's pieces (each straight
  // segment and each arc is one, bounds included), and `arc` says the piece is an arc.
  bool curve = false;
  bool arc = false;
  std::string fault;         // bad_arc: what is wrong
  Point path_end, expected;  // start/goal mismatch: the path's end point and the one it must equal
  // moving_obstacle: the times of the first piece of the segment (between the path's and the
  // motion's breakpoints) in which the disk comes closer than r: [time_from, time_to] holds
  // them, its ends rounded outward from exact bisection (to about 1e-15 of the piece);
  // `piece_exact` is that piece's exact time interval "[p/q, p/q]", the one the exact test
  // judged. too_fast: [time_from, time_to] is the segment's time interval.
  double time_from = 0, time_to = 0;
  std::string piece_exact;
  // moving_obstacle: the same two times exactly, each a fraction "p/q" or "p/q - sqrt(p/q)" /
  // "p/q + sqrt(p/q)" (the roots of a feature's quadratic distance; among features, the earliest
  // and latest chosen by exact comparison)
  std::pair<std::string, std::string> time_exact;
  // kind == obstacle, a straight segment: it enters the obstacle itself (its open interior),
  // not only the band r around it (decided exactly). `entry` is where it first does, the exact
  // point rounded to double (for a circle an irrational point, computed to 256 bits first);
  // `starts_inside`: the segment begins in the interior, and `entry` is its first point.
  // (Arcs are not tested for crossing: for them `crosses` stays false.)
  bool crosses = false, starts_inside = false;
  Point entry;
  // too_fast: the same segment's earliest moving_obstacle violation, when it has one too (a path
  // both too fast and in a mover's way is told both; message() and violation_message say it)
  std::vector<Violation> also;
  // moving_obstacle: the robot is hit while it stays at its goal after arriving (AfterArrival::stay):
  // `segment` is then the number of the path's segments, the hold from the arrival to the last key.
  bool at_goal = false;
  // `obstacle_name` (optional) names the obstacle, e.g. "obstacle 3 (file.wkt:4)".
  std::string message(const std::string& obstacle_name = "") const;
};

struct ValidationResult {
  bool valid = false;
  std::optional<Violation> violation;  // the first one found, in segment order
  double length = 0;                   // Euclidean length, rounded to double
  double clearance = 0;  // min distance from the path to any obstacle's surface (rounded)
  bool has_clearance = false;  // false when there are no obstacles (static ones: moving ones are not measured)
  bool timed = false;          // a timed path was judged (then arrival_time is its last t)
  double arrival_time = 0;
};

}  // namespace psoplan
