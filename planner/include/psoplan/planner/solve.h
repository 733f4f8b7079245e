#pragma once
// The one entry point: solve(world, query, options) checks the endpoints, leaves a start or
// goal that touches an obstacle at exactly r through the K-gon's margin, plans, validates the
// path exactly against the true disk, and optionally measures it against the optimum.
// validate(world, query, path) judges any path, planned here or elsewhere.
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "psoplan/geometry/validation.h"
#include "psoplan/geometry/world.h"
#include "psoplan/planner/parameters.h"
#include "psoplan/planner/plan_trace.h"

namespace psoplan {

struct Query {
  Point start, goal;
};

// The longest time limit (about 31 years): beyond it a steady clock's deadline could overflow.
inline constexpr double kMaxTimeLimitMs = 1e12;

struct SolveOptions {
  std::string planner = "pso";  // a name from planner_infos()
  ParameterValues parameters;   // by name; the ones left out take the planner's defaults
  std::uint64_t seed = 1;       // every random choice flows from it
  // Wall-clock limit on planning, in ms (0, kMaxTimeLimitMs]: status timeout when reached.
  std::optional<double> time_limit_ms;
  bool compare_optimal = false;  // also run visibility: optimal_length and gap
  // Keep the true-disk route's curve (Solution::curve), judged exactly as a curve first.
  bool curves = false;
  // When set, the plan records its grid lines and convergence series into it, and with
  // trace->record_swarm its swarm's snapshots (plan_trace.h); null: nothing is recorded.
  PlanTrace* trace = nullptr;
};

enum class SolveStatus {
  ok,             // path is exactly valid for the true disk
  no_path,        // proven: no path exists (no_path_proof: start and goal in different free regions)
  not_found,      // the planner ended without a path, and no proof that none exists (reason says why)
  bad_input,      // an endpoint that is not a finite point within 1e150, outside the bounds or
                  // closer than r; an unknown planner or parameter, a value out of its range
  timeout,        // the time limit was reached; path is what the planner had (it may be partial)
  internal_error  // a planned path failed exact validation: a bug, never reported as valid
};
const char* to_string(SolveStatus status);  // "ok", "no_path", ...

using CostTerms = std::vector<std::pair<std::string, double>>;

// Certified bounds on an exact length: lower <= exact <= upper.
struct LengthBounds {
  double lower = 0, upper = 0;
};

struct Solution {
  SolveStatus status = SolveStatus::bad_input;
  std::string reason;       // why, when not ok (the JSON report's "reason", Python's Plan.reason)
  std::vector<Point> path;  // ok: start ... goal (on a moving world: timed_path's points)
  // A world with moving obstacles: the plan as a timed path (x, y, t) from t = 0, judged by the
  // exact timed test; its arrival time, and the static lower bound beside it: the shortest
  // static path's length (the visibility optimum, or the K-gon polyline's with --cspace kgon)
  // over the robot speed, which no plan can beat.
  TimedPath timed_path;
  std::optional<double> arrival_time;
  std::optional<double> static_lower_bound;
  std::optional<ValidationResult> validation;  // when the path runs from start to goal
  // The visibility optimum (compare_optimal, or the plan itself): the true-disk route's length
  // (tangent segments and arcs: the midpoint of optimal_bounds), or with --cspace kgon the
  // K-gon C-space's shortest polyline.
  std::optional<double> optimal_length;
  std::optional<LengthBounds> optimal_bounds;
  // false when the visibility result is not proven the shortest (a passage exactly 2r wide is
  // near, which its search can miss; or its route search found nothing and the path is the
  // corners' fallback polyline): then optimal_length is that path's, and gap may be too small;
  // optimal_unproven_reason says why (the JSON report's "optimal_unproven_reason")
  bool optimal_proven = true;
  std::string optimal_unproven_reason;
  // With SolveOptions::curves: the true-disk route with its arcs, exactly valid as a curve (its
  // arcs the circles through three rounded points), when the plan is that route (visibility,
  // or pso when the swarm kept its guide); else empty, and curve_note says why.
  CurvedPath curve;
  std::string curve_note;
  std::string planner;                   // its name
  ParameterList parameters;              // every parameter as used
  std::uint64_t seed = 0;
  long long evaluations = 0;  // fitness evaluations (segment tests for visibility)
  double plan_ms = 0;         // planning, without building the C-space
  CostTerms cost_terms;       // the objective's terms for the path (pso)

  // no_path: the proof, a closed polygon (its last point joins the first) every point of which is
  // closer than r to an obstacle or outside the bounds, round the start and not the goal or the
  // other way round (winding numbers decided exactly), and the obstacles it runs through.
  struct NoPathProof {
    std::vector<Point> curve;
    std::vector<std::size_t> obstacles;  // indices in the world's obstacle list, ascending
    bool bounds = false;                 // it runs outside the bounds too
  };
  std::optional<NoPathProof> no_path_proof;

  bool ok() const { return status == SolveStatus::ok; }
  // length / optimal_length - 1, when both are known.
  std::optional<double> gap() const;
};

// Thread-safe: any number of threads may solve on one World at once (its C-space and corner
// graph are built once and shared). Input faults (NaN, inf, a number beyond 1e150 or out of its
// range, an endpoint in an obstacle) come back as status bad_input, never thrown.
Solution solve(const World& world, const Query& query, const SolveOptions& options = {});
// What solve() would refuse in the options whatever the query ("" when nothing): an unknown
// planner, a parameter it does not take or out of range, a time limit out of range. For callers
// that check once before many queries (a batch).
std::string solve_options_fault(const SolveOptions& options);

// The exact verdict on `path` for the true disk: starts at query.start, ends at query.goal,
// keeps the disk inside the bounds and at distance >= r from every obstacle. Throws
// InputError (psoplan/geometry/errors.h) for a path of fewer than 2 points (path_size_fault)
// and when an endpoint or a vertex is not a finite point within 1e150: that is bad input, not a
// verdict.
ValidationResult validate(const World& world, const Query& query, const std::vector<Point>& path);
// The same for a curve of straight pieces and circular arcs, judged exactly:
// Violation::segment counts the curve's pieces.
ValidationResult validate(const World& world, const Query& query, const CurvedPath& path);
// The exact timed verdict (a world with moving obstacles): t starts at 0 and never decreases,
// no segment is faster than the world's robot_speed (|dp|^2 <= v^2 dt^2), the points as above,
// and the disk at distance >= r from every moving obstacle from t = 0 to the last point (the
// path and the motions split at all their breakpoints, each piece judged in the obstacle's
// frame, in rationals). On a static world the timing and the points are judged, and the speed
// when robot_speed is given. Throws InputError for a path of fewer than 2 points, a point as
// above or a time that is not finite or beyond kMaxTime = 1e300 (motion.h).
// The polyline and curve overloads throw InputError on a world with moving obstacles (a path
// there needs its times).
ValidationResult validate(const World& world, const Query& query, const TimedPath& path);
// "path: a path needs at least 2 points, found 1", or "" for 2 or more: what every validate
// (C++, Python, the CLI's readers) says of a shorter path.
std::string path_size_fault(std::size_t points);
// The violation's message with its obstacle named as the world names it (a static or a moving
// one; a too_fast violation's `also` after it).
std::string violation_message(const World& world, const Violation& violation);
// A brace list of points, validate(world, query, {{0, 0}, {3, 3}}), could make either path
// type; it stays a polyline (an initializer_list parameter wins the overload).
inline ValidationResult validate(const World& world, const Query& query, std::initializer_list<Point> path) {
  return validate(world, query, std::vector<Point>(path));
}

}  // namespace psoplan
