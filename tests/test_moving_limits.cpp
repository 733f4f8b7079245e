// Time limits and pso's shortcuts among moving obstacles (issue 32, items 10 and 17). Nothing
// here is timed: a stop rule that counts its questions stands for the clock, which shows where
// and how often a planner or the judge asks, and that it stops at the first yes.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "psoplan/geometry/timed_validator.h"
#include "psoplan/planner/plan_trace.h"
#include "psoplan/planner/planner.h"
#include "psoplan/planner/solve.h"
#include "scene_helpers.h"

namespace psoplan {
namespace {

using test::circle_obstacle;
using test::square_obstacle;

World moving_world(std::vector<Obstacle> statics, std::vector<MovingObstacle> movers, double r, double v,
                   std::optional<Box> bounds = std::nullopt) {
  WorldOptions o;
  o.robot_radius = r;
  o.robot_speed = v;
  o.bounds = bounds;
  return World(std::move(statics), o, {}, "test", std::move(movers));
}

// `keys` keys 0.01 s apart: the offset (amplitude * sin(k / 20), 0) along x, or along y with
// `across`.
Motion swinging(int keys, double amplitude, bool across) {
  Motion m;
  for (int k = 0; k < keys; ++k) {
    const double d = amplitude * std::sin(0.05 * k);
    m.push_back({0.01 * k, across ? 0 : d, across ? d : 0});
  }
  return m;
}

// A box with 20,000 keys that swings sideways far above the route (0,0) -> (20,0): never in
// the way.
World idle_mover_world() {
  return moving_world({}, {{square_obstacle(9.5, 8, 10.5, 9), swinging(20000, 1, false), "idle"}}, 0.25, 1,
                      Box{-1, -6, 21, 12});
}

// A stop rule that says yes from its nth question on, and counts the questions.
struct CountingStop {
  long long yes_from;
  long long asked = 0;
  Stop rule() {
    return Stop(std::nullopt, [this] { return ++asked >= yes_from; });
  }
};

PlanProblem problem_on(const World& w, Query q) {
  PlanProblem p{q.start, q.goal, &w.cspace()};
  p.moving = &w.moving_obstacles();
  p.robot_speed = w.options().robot_speed;
  return p;
}

PlanResult plan_with(const char* planner, const PlanProblem& p, const ParameterValues& values = {}) {
  const PlannerRegistration* r = find_planner_registration(planner);
  REQUIRE(r);
  const std::unique_ptr<Planner> made = r->make(values, 1);
  made->prepare(*p.cspace);
  return made->plan(p);
}

TEST_CASE("sipp asks its stop rule along a long motion's pieces and stops at the first yes", "[time_limit]") {
  // The start's and the goal's safe times alone read the 20,000 pieces of the motion (at least
  // one question per 64): a rule that says yes at its 100th question stops the search. Before,
  // sipp asked only every 16th pop of its search, which ends in a few pops here: it planned on.
  const World w = idle_mover_world();
  for (const char* planner : {"sipp", "pso"}) {
    CountingStop stop{100};
    PlanProblem p = problem_on(w, {{0, 0}, {20, 0}});
    p.stop = stop.rule();
    const PlanResult r = plan_with(planner, p);
    INFO(planner << ": " << r.reason);
    REQUIRE(r.status == PlanStatus::timeout);
    REQUIRE(r.timed_path.empty());
    REQUIRE(stop.asked == 100);  // not one question after the yes
  }
}

TEST_CASE("pso stopped at any question returns a timeout with an exactly valid path or none", "[time_limit]") {
  // a mover with 500 keys swinging across the route: sipp's guide waits, the swarm runs (a
  // small one: five plans of the default swarm took 13 minutes under the sanitizers)
  const World w = moving_world({square_obstacle(4, 3, 5, 4)},
                               {{square_obstacle(9.5, -0.5, 10.5, 0.5), swinging(500, 3, true), "swing"}}, 0.25, 1,
                               Box{-1, -6, 21, 6});
  const ParameterValues small_swarm{{"particles", std::int64_t{10}}, {"iterations", std::int64_t{10}}};
  const Query q{{0, 0}, {20, 0}};
  long long unstopped_questions = 0;
  {
    CountingStop never{std::numeric_limits<long long>::max()};
    PlanProblem p = problem_on(w, q);
    p.stop = never.rule();
    const PlanResult r = plan_with("pso", p, small_swarm);
    REQUIRE(r.status == PlanStatus::ok);
    unstopped_questions = never.asked;
  }
  REQUIRE(unstopped_questions > 1000);  // along the pieces, not once per swarm iteration
  for (long long at : {1LL, 50LL, unstopped_questions / 2, unstopped_questions - 1}) {
    CountingStop stop{at};
    PlanProblem p = problem_on(w, q);
    p.stop = stop.rule();
    const PlanResult r = plan_with("pso", p, small_swarm);
    INFO("stopped at question " << at << ": " << r.reason);
    REQUIRE(r.status == PlanStatus::timeout);
    REQUIRE(stop.asked <= at + 2);  // then the swarm's own question, and the exact re-check's, at most
    if (!r.timed_path.empty()) REQUIRE(validate(w, q, r.timed_path).valid);
  }
}

TEST_CASE("the timed judge asks its stop rule along the pieces and gives no verdict once stopped", "[time_limit]") {
  // a wait of 100 s while a small circle with 20,000 keys circles the start 1.5 away: its swept
  // box holds the start, so the judge splits the wait at 10,000 key times and tests each piece
  // exactly
  Motion orbit;
  for (int k = 0; k < 20000; ++k) orbit.push_back({0.01 * k, 1.5 * std::cos(0.05 * k), 1.5 * std::sin(0.05 * k)});
  const World w = moving_world({}, {{circle_obstacle(0, 0, 0.2), orbit, "orbit"}}, 0.25, 1);
  const Query q{{0, 0}, {0.5, 0}};
  const TimedPath path{{0, 0, 0}, {0, 0, 100}, {0.5, 0, 101}};
  const TimedValidationProblem judge{{&w.obstacles(), 0.25, std::nullopt, q.start, q.goal}, &w.moving_obstacles(), 1};
  const ValidationResult whole = validate_timed_path(judge, path);
  CountingStop never{std::numeric_limits<long long>::max()};
  const std::optional<ValidationResult> asked = validate_timed_path_until(judge, path, never.rule());
  REQUIRE(asked);
  REQUIRE(asked->valid == whole.valid);
  REQUIRE(whole.valid);
  REQUIRE(never.asked >= 10000 / 64);  // at least one question per 64 exact pieces' work
  for (long long at : {1LL, never.asked / 2, never.asked}) {
    CountingStop stop{at};
    REQUIRE_FALSE(validate_timed_path_until(judge, path, stop.rule()));
    REQUIRE(stop.asked == at);
  }
}

TEST_CASE("solve with a limit already past on a long motion is a timeout without a path", "[time_limit]") {
  const World w = moving_world({}, {{square_obstacle(9.5, -0.5, 10.5, 0.5), swinging(20000, 3, true), "swing"}},
                               0.25, 1, Box{-1, -6, 21, 6});
  for (const char* planner : {"sipp", "pso"}) {
    SolveOptions o;
    o.planner = planner;
    o.time_limit_ms = 1e-9;  // past at the first question
    const Solution s = solve(w, {{0, 0}, {20, 0}}, o);
    INFO(planner << ": " << s.reason);
    REQUIRE(s.status == SolveStatus::timeout);
    REQUIRE(s.timed_path.empty());
    REQUIRE_FALSE(s.validation);
  }
}

TEST_CASE("pso returns sipp's route without a swarm when it arrives at the static lower bound", "[pso][moving]") {
  const World w = idle_mover_world();
  const Query q{{0, 0}, {20, 0}};
  SolveOptions o;
  o.planner = "sipp";
  const Solution sipp = solve(w, q, o);
  REQUIRE(sipp.ok());
  REQUIRE(*sipp.arrival_time <= *sipp.static_lower_bound * (1 + 1e-12));
  o.planner = "pso";
  PlanTrace trace;
  o.trace = &trace;
  const Solution pso = solve(w, q, o);
  REQUIRE(pso.ok());
  REQUIRE(pso.evaluations == sipp.evaluations);  // no swarm evaluation
  REQUIRE(trace.swarm.skipped == SwarmSkip::optimal_guide);
  REQUIRE(trace.convergence.size() == 1);  // no iteration: the guide's cost alone
  REQUIRE(trace.grid_lines.empty());
  REQUIRE(pso.timed_path.size() == sipp.timed_path.size());
  for (std::size_t i = 0; i < pso.timed_path.size(); ++i) {
    REQUIRE(pso.timed_path[i].p() == sipp.timed_path[i].p());
    REQUIRE(pso.timed_path[i].t == sipp.timed_path[i].t);
  }
  o.parameters["swarm_on_optimal_guide"] = true;  // the swarm on request, as on static worlds
  REQUIRE(solve(w, q, o).evaluations > sipp.evaluations);
  REQUIRE(trace.swarm.skipped == SwarmSkip::none);  // (the trace afresh: the swarm ran)
  REQUIRE(trace.convergence.size() > 1);
  REQUIRE_FALSE(trace.grid_lines.empty());
}

// The plan with its wait at point k + 1 taken out, each later segment as long as before (rounded
// up to the exact speed test): valid and no later means the wait was not needed.
bool wait_needed(const World& w, const Query& q, const TimedPath& path, std::size_t k) {
  TimedPath out(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(k) + 1);
  for (std::size_t j = k + 2; j < path.size(); ++j) {
    TimedPoint next = path[j];
    next.t = out.back().t + (path[j].t - path[j - 1].t);
    while (!within_speed(out.back(), next, *w.options().robot_speed)) next.t = std::nextafter(next.t, 1e300);
    out.push_back(next);
  }
  return !validate(w, q, out).valid || arrival_time(out) > arrival_time(path);
}

TEST_CASE("pso's plans among moving obstacles carry no wait that the exact judge shows is not needed",
          "[pso][moving]") {
  std::vector<Obstacle> walls{square_obstacle(4, 1, 5, 10), square_obstacle(4, -10, 5, -1)};
  const World door = moving_world(walls, {{square_obstacle(4, -1, 5, 1), {{6, 0, 0}, {8, 0, 3}}, "door"}}, 0.4, 1);
  const World crossing = moving_world({square_obstacle(2, 2, 3, 3)},
                                      {{circle_obstacle(5, -6, 1), {{0, 0, 0}, {12, 0, 12}}, ""},
                                       {square_obstacle(7, 4, 8, 5), {{1, 0, 0}, {9, 0, -9}}, ""}},
                                      0.5, 1);
  int waits = 0;
  for (const World* w : {&door, &crossing})
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      const Query q{{0, 0}, {9, 0}};
      SolveOptions o;
      o.planner = "pso";
      o.seed = seed;
      const Solution s = solve(*w, q, o);
      REQUIRE(s.ok());
      const TimedPath& p = s.timed_path;
      for (std::size_t k = 0; k + 1 < p.size(); ++k)
        if (p[k].p() == p[k + 1].p() && p[k + 1].t > p[k].t) {
          ++waits;
          INFO("seed " << seed << ": a wait of " << p[k + 1].t - p[k].t << " s at point " << k);
          REQUIRE(wait_needed(*w, q, p, k));
        }
    }
  REQUIRE(waits > 0);  // the door is waited for
}

}  // namespace
}  // namespace psoplan
