#include "psoplan/planner/solve.h"

#include "psoplan/geometry/separation.h"
#include "psoplan/geometry/trapped_start.h"
#include "rational.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "psoplan/geometry/errors.h"
#include "psoplan/geometry/number_text.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/timed_validator.h"
#include "psoplan/geometry/world_index.h"
#include "psoplan/planner/margin_escape_plan.h"
#include "psoplan/planner/planner.h"

namespace psoplan {
namespace {

ValidationProblem truth(const World& world, const Query& q) {
  const WorldOptions& o = world.options();
  return {&world.obstacles(), o.robot_radius, o.bounds, q.start, q.goal, &judge_index_of(world)};
}

Solution refused(Solution s, SolveStatus status, std::string message) {
  s.status = status;
  s.reason = std::move(message);
  return s;
}

// What is wrong with a time limit: it must be a number of ms in (0, kMaxTimeLimitMs].
std::string time_limit_fault(const std::optional<double>& ms) {
  if (!ms || (*ms > 0 && *ms <= kMaxTimeLimitMs)) return "";
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", *ms);
  return std::string("time_limit_ms: ") + b + " is not a time limit (expected a number of ms in (0, 1e12])";
}

// The fault of the first endpoint that is not a finite point within 1e150, or "".
std::string query_coordinate_fault(const Query& q) {
  for (const auto& [what, p] : {std::pair{"start", q.start}, std::pair{"goal", q.goal}})
    if (std::string f = coordinate_fault(p); !f.empty()) return std::string(what) + ": " + f;
  return "";
}

// validate()'s input: the query's endpoints and every vertex must be finite points within 1e150
// (the exact arithmetic squares them); anything else is bad input, not a verdict.
template <class Vertex, class PointOf>
void check_validation_input(const Query& q, const std::vector<Vertex>& path, PointOf point_of) {
  if (std::string f = path_size_fault(path.size()); !f.empty()) throw InputError(f);
  if (std::string f = query_coordinate_fault(q); !f.empty()) throw InputError(f);
  for (std::size_t i = 0; i < path.size(); ++i)
    if (std::string f = coordinate_fault(point_of(path[i])); !f.empty())
      throw InputError("path: point " + std::to_string(i) + ": " + f);
}

TimedValidationProblem timed_truth(const World& world, const Query& q) {
  return {truth(world, q), &world.moving_obstacles(), world.options().robot_speed, world.options().after_arrival};
}

// The time limit struck while the exact judge checked the plan: no verdict, so no path.
Solution unjudged(Solution s) {
  s.status = SolveStatus::timeout;
  s.reason = "the time limit was reached while the exact timed judge checked the plan: no path is reported, as it "
             "is not proven valid";
  s.timed_path.clear();
  s.path.clear();
  s.arrival_time.reset();
  s.validation.reset();
  return s;
}

void refuse_untimed(const World& world) {
  if (world.has_motion())
    throw InputError("the world has moving obstacles: a path there needs its times (x y t, from t = 0; in WKT "
                     "LINESTRING M (x y t, ...))");
}

// Is moving obstacle i closer than r to p at time t? (Exact.)
bool covers(const World& world, std::size_t i, Point p, double t) {
  return !timed_segment_clears(world.moving_obstacles()[i], world.robot_radius(), {p.x, p.y, t}, {p.x, p.y, t});
}

// The first moving obstacle closer than r to p at time t, if any.
std::optional<std::size_t> moving_too_close(const World& world, Point p, double t) {
  for (std::size_t i = 0; i < world.moving_obstacles().size(); ++i)
    if (covers(world, i, p, t)) return i;
  return std::nullopt;
}

// The planner's parameters as used on this world: without the moving-only ones on a static world.
ParameterList parameters_for(const Planner& planner, const std::string& name, const World& world) {
  ParameterList all = planner.parameters(world.robot_radius());
  if (world.has_motion()) return all;
  const PlannerInfo& info = *find_planner_info(name);
  ParameterList kept;
  for (auto& [key, value] : all)
    if (const ParameterSpec* spec = info.find(key); !spec || !spec->moving_only) kept.emplace_back(key, value);
  return kept;
}

// Why a moving world may have no plan, for a no_path reason: a moving obstacle that comes to
// rest (after its last key) closer than r to the goal, which the robot then can never reach
// later (exact). "" when none does.
std::string goal_taken(const World& world, Point goal) {
  for (std::size_t i = 0; i < world.moving_obstacles().size(); ++i) {
    const double rest = motion_end(world.moving_obstacles()[i].motion);
    if (covers(world, i, goal, rest))
      return "; the goal: " + world.describe_moving(i) + " comes to rest closer than the robot radius to it at t = " +
             shortest_text(rest) + " (its last key), so a plan must arrive before";
  }
  return "";
}

// Among moving obstacles: no_path when a mover, at one of its key times t, comes closer than r to
// every point the robot can reach from the start by t, the goal not among them (exact:
// trapped_start.h); else not_found as it was.
Solution prove_start_overrun(const World& world, const Query& query, Solution s) {
  for (std::size_t i = 0; i < world.moving_obstacles().size(); ++i) {
    const std::optional<double> t = start_overrun(world.moving_obstacles()[i], world.robot_radius(),
                                                  *world.options().robot_speed, query.start, query.goal);
    if (!t) continue;
    s.status = SolveStatus::no_path;
    s.reason = "no plan exists: at t = " + shortest_text(*t) + " " + world.describe_moving(i) +
               " comes closer than the robot radius to every point the robot can reach from the start by then "
               "(at top speed), and the goal is farther";
    return s;
  }
  return s;
}

// Among moving obstacles: no_path when a mover comes to rest closer than r to the goal (so covers
// it for good) and the robot stays at its goal after arriving, or it leaves and the mover rests
// there no later than the robot could first get there (the straight line at top speed), exactly;
// else not_found as it was.
Solution prove_goal_taken(const World& world, const Query& query, Solution s) {
  if (!world.has_motion()) return s;
  using rational::Q;
  const Q dx = Q(query.goal.x) - Q(query.start.x), dy = Q(query.goal.y) - Q(query.start.y);
  const Q v(*world.options().robot_speed);  // (a world with motion has one)
  for (std::size_t i = 0; i < world.moving_obstacles().size(); ++i) {
    const double rest = motion_end(world.moving_obstacles()[i].motion);
    if (!covers(world, i, query.goal, rest)) continue;
    // a robot that stays at its goal is there when the mover comes to rest, whenever it arrived
    const bool stays = world.options().after_arrival == AfterArrival::stay;
    if (!stays && dx * dx + dy * dy < v * v * Q(rest) * Q(rest)) continue;
    s.status = SolveStatus::no_path;
    s.reason = "no plan exists: " + world.describe_moving(i) + " comes to rest closer than the robot radius to the goal "
               "at t = " + shortest_text(rest) + " (its last key), " +
               (stays ? std::string("where the robot stays after arriving")
                      : "no later than the robot could first get there (the straight line at top speed)");
    return s;
  }
  return prove_start_overrun(world, query, std::move(s));
}

// A planner that ended without a path: no_path when the static free space separates start and
// goal (a separating curve, exact: separation.h; among moving obstacles the same, as they only
// take room away), else not_found as it was.
Solution prove_no_path(const World& world, const Query& query, Solution s) {
  std::optional<Separation> proof = separating_curve(world.cspace(), query.start, query.goal);
  if (!proof) return prove_goal_taken(world, query, std::move(s));
  s.status = SolveStatus::no_path;
  std::string names;
  for (std::size_t i : proof->obstacles) names += (names.empty() ? "" : ", ") + std::to_string(i);
  s.reason = "no path exists: the start and the goal are in different free regions (a closed curve closer than r to "
             "obstacles " + (names.empty() ? std::string("none") : names) + (proof->bounds ? " and outside the bounds" : "") +
             " runs round one and not the other)";
  s.no_path_proof = Solution::NoPathProof{std::move(proof->curve), std::move(proof->obstacles), proof->bounds};
  return s;
}

// The planner the options name, or the reason there is none.
std::unique_ptr<Planner> make_planner(const SolveOptions& o, std::string& fault) {
  const PlannerRegistration* r = find_planner_registration(o.planner);
  if (!r) {
    fault = unknown_planner_fault(o.planner);
    return nullptr;
  }
  fault = parameter_fault(r->info, o.parameters);
  return fault.empty() ? r->make(o.parameters, o.seed) : nullptr;
}

// The straight line's length rounded down (distance is within an ulp): no path is shorter.
double straight_line_below(Point a, Point b) { return distance(a, b) * (1 - 0x1p-50); }

// A polyline's length rounded down: each of its n pieces' lengths is within an ulp, and their
// sum within n ulps of the sum of those (a relative bound: every term is >= 0).
double polyline_length_below(const std::vector<Point>& path) {
  const double pieces = path.size() > 1 ? double(path.size() - 1) : 0;
  return path_length(path) * (1 - (2 * pieces + 2) * 0x1p-52);
}

// length / speed rounded down (the quotient is rounded to nearest, within half an ulp).
double time_below(double length, double speed) {
  const double t = length / speed;
  return t > 0 ? std::nextafter(t, 0.0) : t;
}

// The optimum a visibility result stands for: the true-disk route's bounds, or the polyline;
// marked unproven when a passage exactly 2r wide is near (docs/exactness.md, Known limits). A
// route not proven the shortest bounds the optimum from above only: its bounds' lower end is
// then the straight line's length (rounded down), which no path beats.
void take_optimum(Solution& s, const PlanResult& best) {
  s.optimal_proven = !best.optimum_unproven;
  s.optimal_unproven_reason = best.unproven_reason;
  if (best.route_length) {
    s.optimal_bounds = best.route_length;
    s.optimal_length = (best.route_length->lower + best.route_length->upper) / 2;
  } else {
    s.optimal_length = path_length(best.path);
  }
  if (s.optimal_bounds && best.optimum_unproven && !best.path.empty())
    s.optimal_bounds->lower = std::min(s.optimal_bounds->lower, straight_line_below(best.path.front(), best.path.back()));
}

// A planner returns a curve only when its path is that route's polyline; it is kept only when
// it passes the judge as a curve.
void keep_curve(Solution& s, const ValidationProblem& judge, bool wanted) {
  if (!wanted || s.curve.empty()) {
    if (wanted) s.curve_note = "the path has no arcs: only the true disk's route has them (visibility, or pso "
                               "when the swarm keeps its guide)";
    s.curve.clear();
    return;
  }
  const ValidationResult v = validate_curve(judge, s.curve);
  if (v.valid) return;
  s.curve_note = "the route's arcs, rounded to three double points each, failed the exact judge: " +
                 v.violation->message();
  s.curve.clear();
}

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// The plan and how long it took (every planner timed here, the same way).
void take_plan(Solution& s, PlanResult&& r, double plan_ms) {
  s.path = std::move(r.path);
  s.evaluations = r.evaluations;
  s.plan_ms = plan_ms;
  s.cost_terms = std::move(r.cost_terms);
  s.curve = std::move(r.curve);
  s.reason = std::move(r.reason);
  s.status = r.status == PlanStatus::ok ? SolveStatus::ok
             : r.status == PlanStatus::timeout ? SolveStatus::timeout : SolveStatus::not_found;
}

// The timed plan and its exact verdict. Every planned time is within kMaxTime (motion.h derives
// why); one beyond would be refused by validate, so it is checked here as the judge's input.
void plan_and_judge_timed(const World& world, const Query& query, const Planner& planner, const PlanProblem& problem,
                          Solution& s) {
  const Clock::time_point t0 = Clock::now();
  PlanResult plan = planner.plan(problem);
  const double plan_ms = ms_since(t0);
  s.timed_path = std::move(plan.timed_path);
  plan.path = timed_points(s.timed_path);
  take_plan(s, std::move(plan), plan_ms);
  if (s.status == SolveStatus::not_found) s.reason += goal_taken(world, query.goal);
  if (s.timed_path.empty() || s.status == SolveStatus::not_found) return;
  for (const TimedPoint& q : s.timed_path)
    if (!acceptable_time(q.t)) throw std::domain_error("a planned time, " + shortest_text(q.t) + ", is beyond 1e300");
  s.arrival_time = arrival_time(s.timed_path);
  // the judge within the limit as well: among long motions it can take longer than the planning
  s.validation = validate_timed_path_until(timed_truth(world, query), s.timed_path, problem.stop);
}

// No plan arrives before this: the static optimum's certified lower length over v, when the
// optimum is proven; else (a passage exactly 2r wide may be near, which the static search can go
// round, or the search found no route, which is not a proof) the straight line's, rounded down.
// None when the time limit struck first.
std::optional<double> static_lower_bound(const PlanResult& best, const Query& query, double speed, bool kgon) {
  if (best.status == PlanStatus::timeout) return std::nullopt;
  double length = straight_line_below(query.start, query.goal);
  // (the K-gon's optimum is no bound: its C-space is larger than the true disk's)
  if (best.status == PlanStatus::ok && !best.optimum_unproven && !kgon)
    length = best.route_length ? best.route_length->lower : polyline_length_below(best.path);
  return time_below(length, speed);
}

// On a world with moving obstacles: a planner that takes them plans a timed path, judged by the
// exact timed test; beside its arrival time, the static lower bound (static_lower_bound above).
Solution solve_timed(const World& world, const Query& query, const SolveOptions& options, const Planner& planner,
                     PlanProblem problem, Solution s) {
  const PlannerInfo& info = *find_planner_info(options.planner);
  if (!info.capabilities.takes_moving_obstacles)
    return refused(s, SolveStatus::bad_input,
                   "planner '" + options.planner + "' does not plan among moving obstacles: use " +
                       planners_that(&PlannerCapabilities::takes_moving_obstacles));
  if (auto i = moving_too_close(world, query.start, 0))
    return refused(s, SolveStatus::bad_input, "start: at t = 0 closer than the robot radius to " + world.describe_moving(*i));
  problem.moving = &world.moving_obstacles();
  problem.robot_speed = world.options().robot_speed;
  problem.after_arrival = world.options().after_arrival;
  const double v = *problem.robot_speed;  // (a world with motion has one)
  // the static optimum, within the limit too (it stands for the lower bound: none when stopped)
  PlanProblem statics = problem;
  statics.moving = nullptr;
  statics.wants_coarse_path = true;
  PlanResult best = plan_with_margin_escape(*optimum_planner_registration()->make({}, 0), statics, truth(world, query));
  if (best.status == PlanStatus::ok) {
    // a timed plan's headline is its arrival against this bound; the length gap only when asked
    if (options.compare_optimal) take_optimum(s, best);
    // (when a passage exactly 2r wide may be near, the route is not proven the shortest: pso may
    // not take a guide that arrives by its time for optimal)
    const double upper = best.route_length ? best.route_length->upper : path_length(best.path);
    if (!best.optimum_unproven) problem.static_time_upper = upper / v;
    problem.static_route = best.coarse_path.empty() ? best.path : best.coarse_path;
  }
  s.static_lower_bound = static_lower_bound(best, query, v, world.cspace_options().cspace == CSpaceModel::kgon);
  try {  // a number the timed code cannot take (finite_guard.h: never expected) is a bug, not a signal
    plan_and_judge_timed(world, query, planner, problem, s);
  } catch (const std::domain_error& e) {
    return refused(s, SolveStatus::internal_error, e.what());
  }
  if (s.status == SolveStatus::not_found) return prove_no_path(world, query, std::move(s));
  if (s.timed_path.empty()) return s;
  if (!s.validation) return unjudged(std::move(s));  // the limit struck while the judge ran
  if (options.curves)
    s.curve_note = "a timed path among moving obstacles has no curve";  // (Python has said so since issue 24)
  if (!s.validation->valid && s.status == SolveStatus::ok)
    return refused(s, SolveStatus::internal_error,
                   "the planned path failed exact timed validation: " + violation_message(world, *s.validation->violation));
  return s;
}

}  // namespace

std::string path_size_fault(std::size_t points) {
  return points >= 2 ? "" : "path: a path needs at least 2 points, found " + std::to_string(points);
}

const char* to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::ok: return "ok";
    case SolveStatus::no_path: return "no_path";
    case SolveStatus::not_found: return "not_found";
    case SolveStatus::bad_input: return "bad_input";
    case SolveStatus::timeout: return "timeout";
    case SolveStatus::internal_error: return "internal_error";
  }
  return "internal_error";
}

std::optional<double> Solution::gap() const {
  if (!validation || !validation->valid || !optimal_length) return std::nullopt;
  return validation->length / *optimal_length - 1;
}

std::string solve_options_fault(const SolveOptions& options) {
  std::string fault;
  if (!make_planner(options, fault)) return fault;
  return time_limit_fault(options.time_limit_ms);
}

Solution solve(const World& world, const Query& query, const SolveOptions& options) {
  if (options.trace) options.trace->clear_recorded();  // (a refused query leaves it empty too)
  Solution s;
  s.planner = options.planner;
  s.seed = options.seed;
  std::string fault;
  const std::unique_ptr<Planner> planner = make_planner(options, fault);
  if (!planner) return refused(s, SolveStatus::bad_input, fault);
  if (fault = time_limit_fault(options.time_limit_ms); !fault.empty()) return refused(s, SolveStatus::bad_input, fault);
  s.parameters = parameters_for(*planner, options.planner, world);
  for (const auto& [what, p] : {std::pair{"start", query.start}, std::pair{"goal", query.goal}}) {
    const std::string f = world.endpoint_fault(p);
    if (!f.empty()) return refused(s, SolveStatus::bad_input, std::string(what) + ": " + f);
  }
  const ValidationProblem judge = truth(world, query);
  PlanProblem problem{query.start, query.goal, &world.cspace()};
  problem.trace = options.trace;
  planner->prepare(world.cspace());  // the world's one-time graphs: outside the time limit
  // sipp's waiting places (sipp's own and pso's guide) are read off the grown obstacles' union:
  // a world's one-time set-up too, made once here rather than inside the first query's limit
  if (world.has_motion()) world.cspace().exact_union();
  if (options.time_limit_ms)
    problem.stop = Stop(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double, std::milli>(*options.time_limit_ms)));
  if (world.has_motion()) return solve_timed(world, query, options, *planner, problem, std::move(s));
  const Clock::time_point t0 = Clock::now();
  PlanResult plan = plan_with_margin_escape(*planner, problem, judge);
  const double plan_ms = ms_since(t0);
  const bool optimum_is_the_plan = find_planner_info(options.planner)->capabilities.returns_optimum;
  if (optimum_is_the_plan && plan.status == PlanStatus::ok) take_optimum(s, plan);
  take_plan(s, std::move(plan), plan_ms);
  if (options.compare_optimal && !optimum_is_the_plan) {
    PlanProblem exact = problem;
    exact.stop = Stop();  // the optimum is measured whole (it is fast: see docs/benchmarks.md)
    PlanResult best = plan_with_margin_escape(*optimum_planner_registration()->make({}, 0), exact, judge);
    if (best.status == PlanStatus::ok) take_optimum(s, best);
  }
  const bool whole = !s.path.empty() && s.path.front() == query.start && s.path.back() == query.goal;
  if (s.status == SolveStatus::not_found) return prove_no_path(world, query, std::move(s));
  if (!whole) return s;
  s.validation = validate_path(judge, s.path);
  keep_curve(s, judge, options.curves);
  if (!s.validation->valid) {  // ok or timeout: either way a path the planner stood behind
    const Violation& v = *s.validation->violation;
    return refused(s, SolveStatus::internal_error,
                   "the planned path failed exact validation: " + violation_message(world, v));
  }
  return s;
}

ValidationResult validate(const World& world, const Query& query, const std::vector<Point>& path) {
  refuse_untimed(world);
  check_validation_input(query, path, [](Point p) { return p; });
  return validate_path(truth(world, query), path);
}

ValidationResult validate(const World& world, const Query& query, const CurvedPath& path) {
  refuse_untimed(world);
  check_validation_input(query, path, [](const CurveVertex& v) { return v.p; });
  return validate_curve(truth(world, query), path);
}

ValidationResult validate(const World& world, const Query& query, const TimedPath& path) {
  check_validation_input(query, path, [](const TimedPoint& q) { return q.p(); });
  for (std::size_t i = 0; i < path.size(); ++i)
    if (!acceptable_time(path[i].t))
      throw InputError("path: point " + std::to_string(i) + ": time is not a finite number of magnitude at most 1e300");
  return validate_timed_path(timed_truth(world, query), path);
}

std::string violation_message(const World& world, const Violation& v) {
  if (!v.also.empty()) {  // too fast, and in a mover's way: each named as the world names it
    Violation first = v;
    first.also.clear();
    std::string m = violation_message(world, first);
    for (const Violation& a : v.also) m += "; also " + violation_message(world, a);
    return m;
  }
  if (v.kind == Violation::Kind::moving_obstacle) return v.message(world.describe_moving(v.obstacle));
  return v.message(world.describe_obstacle(v.obstacle));
}

}  // namespace psoplan
