#include "timed_pso.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "guide_grid.h"
#include "psoplan/geometry/timed_validator.h"
#include "psoplan/planner/sipp_planner.h"
#include "psoplan/planner/visibility_planner.h"
#include "psoplan/planner/swarm_optimizer.h"
#include "unsafe_times.h"

namespace psoplan {
namespace {

constexpr double kSlowest = 0.25;  // the least speed a particle may choose, as a fraction of v

// A particle's genes: n line positions, then per segment (n + 1 of them) a wait in [0, 1] of
// `max_wait`, then per segment a speed in [0, 1] mapped to [kSlowest, 1] of the top speed.
struct TimedGrid {
  GuideGrid grid;
  double speed, max_wait;

  std::size_t segments() const { return grid.lines.size() + 1; }
  std::size_t dimension() const { return grid.lines.size() + 2 * segments(); }

  TimedPath path_at(const std::vector<double>& u) const {
    const std::vector<Point> points = grid.path_at(u);
    const std::size_t n = grid.lines.size();
    TimedPath path{{points[0].x, points[0].y, 0}};
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const double wait = u[n + i] * max_wait;
      if (wait > 0) path.push_back({points[i].x, points[i].y, path.back().t + wait});
      const double v = speed * (kSlowest + (1 - kSlowest) * u[n + segments() + i]);
      path.push_back(arrival_at(path.back(), points[i + 1], v, speed));
    }
    return path;
  }
};

// The guide's own timing in the genes: its waits at the lines' points (each bend of the guide
// has a line through it), full speed. `route` is the guide without its waits.
std::vector<double> guide_genes(const TimedGrid& tg, const TimedPath& guide) {
  std::vector<double> u = tg.grid.on_guide;
  const std::vector<Point> points = tg.grid.path_at(u);
  u.resize(tg.dimension(), 0.0);
  std::fill(u.end() - static_cast<std::ptrdiff_t>(tg.segments()), u.end(), 1.0);
  for (std::size_t k = 0; k + 1 < guide.size(); ++k) {
    if (guide[k].p() != guide[k + 1].p()) continue;  // not a wait
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
      if (points[i] == guide[k].p()) u[tg.grid.lines.size() + i] = std::min(1.0, (guide[k + 1].t - guide[k].t) / tg.max_wait);
  }
  return u;
}

// Exact where it matters: a rounded distance decides a segment only outside a band of r.
// Both tests tick `poll` along the motions' pieces: a long motion makes one evaluation long, and
// the swarm asks its stop rule only between iterations (Stopped is thrown when it says stop).
class TimedFeasibility {
 public:
  TimedFeasibility(const PlanProblem& p)
      : p_(p), r_(p.cspace->options().robot_radius), stays_(p.after_arrival == AfterArrival::stay), poll_(p.stop) {}

  // The exact test alone: the swarm's best is checked with it before it replaces the guide (the
  // filter's boxes and band are rounded). Segments from `first` on.
  bool clears_exactly(const TimedPath& path, std::size_t first = 0) const {
    for (std::size_t i = first; i + 1 < path.size(); ++i) {
      if (!p_.cspace->segment_free(path[i].p(), path[i + 1].p())) return false;
      for (const MovingObstacle& m : *p_.moving)
        if (!timed_segment_clears(m, r_, path[i], path[i + 1], &poll_)) return false;
    }
    if (!stays_) return true;
    const auto [arrived, until] = hold_at_goal(path, *p_.moving);
    for (const MovingObstacle& m : *p_.moving)
      if (!timed_segment_clears(m, r_, arrived, until, &poll_)) return false;
    return true;
  }

  // Is the goal clear from the path's arrival for as long as the robot stays there (filtered)?
  bool holds_goal(const TimedPath& path) const {
    if (!stays_) return true;
    const auto [arrived, until] = hold_at_goal(path, *p_.moving);
    return clears_movers(arrived, until);
  }

  bool clears(TimedPoint a, TimedPoint b) const { return p_.cspace->segment_free(a.p(), b.p()) && clears_movers(a, b); }

 private:
  bool clears_movers(TimedPoint a, TimedPoint b) const {
    for (const MovingObstacle& m : *p_.moving) {
      const std::optional<bool> rounded = clearance_beyond_band(m, r_, a, b, &poll_);
      if (rounded ? !*rounded : !timed_segment_clears(m, r_, a, b, &poll_)) return false;
    }
    return true;
  }

  const PlanProblem& p_;
  double r_;
  bool stays_;
  mutable StopPoll poll_;
};

struct TimedObjective {
  bool length;
  double cost(const TimedPath& path) const { return length ? path_length(timed_points(path)) : arrival_time(path); }
};

// Once the stop rule has said stop (during an evaluation), every later evaluation of the
// iteration is the worst score at once: the swarm then stops at the iteration's end.
Fitness timed_fitness(const TimedGrid& tg, const TimedFeasibility& feasible, const TimedObjective& objective,
                      bool& stopped) {
  return [&tg, &feasible, &objective, &stopped](const std::vector<double>& u) {
    if (stopped) return detail::kWorstScore;
    const TimedPath path = tg.path_at(u);
    double blocked = 0;
    try {
      for (std::size_t i = 0; i + 1 < path.size(); ++i) blocked += !feasible.clears(path[i], path[i + 1]);
      blocked += !feasible.holds_goal(path);
    } catch (const Stopped&) {
      stopped = true;
      return detail::kWorstScore;
    }
    return Score{blocked, objective.cost(path)};
  };
}

// Particle 0 is the guide; particle 1 its route without waits at top speed (the static route's
// timing: the answer when nothing crosses it, which the guide's margins may wait a hair for); the
// others start near the guide, pushed off by amounts growing with their index.
std::vector<std::vector<double>> timed_seeds(const TimedGrid& tg, const std::vector<double>& guide, int particles,
                                             Random& random) {
  std::vector<std::vector<double>> seeds{guide};
  if (particles > 1) {
    std::vector<double> straight = guide;
    std::fill(straight.begin() + static_cast<std::ptrdiff_t>(tg.grid.lines.size()),
              straight.end() - static_cast<std::ptrdiff_t>(tg.segments()), 0.0);
    seeds.push_back(straight);
  }
  for (int i = static_cast<int>(seeds.size()); i < particles; ++i) {
    const double push = 0.5 * i / particles;
    std::vector<double> u = guide;
    for (double& x : u) x = std::clamp(x + push * random.uniform(-1.0, 1.0), 0.0, 1.0);
    seeds.push_back(u);
  }
  return seeds;
}

PlanResult no_guide(long long tests, bool timed_out) {
  PlanResult r;
  r.evaluations = tests;
  r.status = timed_out ? PlanStatus::timeout : PlanStatus::not_found;
  r.reason = timed_out ? "the time limit was reached while pso's guide (sipp) searched, before it had a path"
                       : "the goal is not reachable from the start in the static C-space";
  return r;
}

// The route at top speed from t = 0, each time rounded up until the exact speed test holds.
TimedPath at_top_speed(const std::vector<Point>& route, double v) {
  TimedPath path{{route[0].x, route[0].y, 0}};
  for (std::size_t i = 1; i < route.size(); ++i) path.push_back(arrival_at(path.back(), route[i], v, v));
  return path;
}

// What the swarm starts from: sipp's earliest arrival (valid), or, when sipp finds no route on
// its graph, the static optimum's route at top speed (not valid among the movers: the swarm
// then searches its waits, speeds and detours, and only a feasible best is returned).
struct Guide {
  TimedPath path;
  bool valid = true;
};

std::optional<Guide> timed_guide(const PlanProblem& problem, long long& tests, bool& timed_out) {
  if (std::optional<TimedPath> earliest = earliest_arrival(problem, tests, timed_out)) return Guide{*earliest, true};
  if (timed_out) return std::nullopt;
  if (!problem.static_route.empty()) return Guide{at_top_speed(problem.static_route, *problem.robot_speed), false};
  PlanProblem statics = problem;
  statics.moving = nullptr;
  statics.wants_coarse_path = true;
  PlanResult route = VisibilityPlanner().plan(statics);
  tests += route.evaluations;
  if (route.status != PlanStatus::ok) return timed_out = route.status == PlanStatus::timeout, std::nullopt;
  return Guide{at_top_speed(route.coarse_path.empty() ? route.path : route.coarse_path, *problem.robot_speed), false};
}

std::vector<Point> without_waits(const TimedPath& path) {
  std::vector<Point> route;
  for (const TimedPoint& q : path)
    if (route.empty() || route.back() != q.p()) route.push_back(q.p());
  if (route.size() < 2) route.push_back(route.back());
  return route;
}

// Does the guide arrive by the static optimum's time (its certified upper bound over v, whose
// lower bound no plan can beat), up to the rounding of its times (arrival_at rounds each up by a
// few ulps)? Then no plan arrives earlier by more than the bounds' width and that rounding: the
// swarm has nothing to find.
bool arrives_by_static_optimum(const TimedPath& guide, const PlanProblem& problem) {
  if (!problem.static_time_upper) return false;
  const double rounding = 4 * std::numeric_limits<double>::epsilon() * static_cast<double>(guide.size());
  return arrival_time(guide) <= *problem.static_time_upper * (1 + rounding);
}

// The path with the wait at point k + 1 (a wait: points k and k + 1 at one place) taken out and
// every later point as early as that: each later segment keeps its duration, rounded up until
// the exact speed test holds.
TimedPath without_wait(const TimedPath& path, std::size_t k, double v) {
  TimedPath out(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(k) + 1);
  for (std::size_t j = k + 2; j < path.size(); ++j) {
    TimedPoint next = path[j];
    next.t = out.back().t + (path[j].t - path[j - 1].t);
    while (!within_speed(out.back(), next, v)) next.t = std::nextafter(next.t, std::numeric_limits<double>::infinity());
    out.push_back(next);
  }
  return out;
}

// Each wait in turn taken out when the exact tests (static and timed) pass on the segments it
// moves and the arrival is not later: a swarm's wait genes rarely land on exactly 0, and a wait
// of a few microseconds that nothing needs is noise in a plan.
TimedPath drop_needless_waits(TimedPath path, const TimedFeasibility& feasible, double v) {
  for (std::size_t k = 0; k + 1 < path.size();) {
    if (path[k].p() != path[k + 1].p() || !(path[k + 1].t > path[k].t)) {
      ++k;
      continue;
    }
    TimedPath shorter = without_wait(path, k, v);
    if (arrival_time(shorter) <= arrival_time(path) && feasible.clears_exactly(shorter, k)) path = std::move(shorter);
    else ++k;
  }
  return path;
}

PlanResult guide_only(const TimedPath& guide, const TimedObjective& objective, long long tests, PlanTrace* trace) {
  PlanResult result;
  result.evaluations = tests;
  result.timed_path = guide;
  result.status = PlanStatus::ok;
  if (trace) trace->convergence = {objective.cost(guide)};  // no iteration: the guide's cost
  result.cost_terms = {{"arrival_time", arrival_time(guide)}, {"length", path_length(timed_points(guide))},
                       {"cost", objective.cost(guide)}};
  return result;
}

}  // namespace

PlanResult plan_timed_pso(const PsoParameters& p, const PlanProblem& problem) {
  long long tests = 0;
  bool timed_out = false;
  const std::optional<Guide> found = timed_guide(problem, tests, timed_out);
  if (!found) return no_guide(tests, timed_out);
  const TimedPath* guide = &found->path;
  const TimedObjective objective{p.minimise_length};
  // a guide at the lower bound is as early as any plan, and at top speed on a shortest route: as
  // short as any too
  if (found->valid && !p.swarm_on_optimal_guide && arrives_by_static_optimum(*guide, problem)) {
    if (problem.trace) problem.trace->swarm.skipped = SwarmSkip::optimal_guide;
    return guide_only(*guide, objective, tests, problem.trace);
  }
  // the waits reach the guide's arrival (sipp's), or twice the route's time (the static route)
  const TimedGrid tg{grid_across(problem, without_waits(*guide), p.waypoints), *problem.robot_speed,
                     std::max(arrival_time(*guide) * (found->valid ? 1 : 2), 1e-9)};
  const TimedFeasibility feasible(problem);
  Random random(p.seed);
  const std::vector<double> lo(tg.dimension(), 0.0), hi(tg.dimension(), 1.0);
  bool stopped = false;
  const SwarmResult swarm =
      SwarmOptimizer(p.swarm).minimise(lo, hi, timed_fitness(tg, feasible, objective, stopped), random,
                                       timed_seeds(tg, guide_genes(tg, *guide), p.swarm.particles, random),
                                       problem.stop);
  bool at_limit = swarm.stopped || stopped;
  PlanResult result;
  result.evaluations = tests + swarm.evaluations;
  if (problem.trace) trace_swarm_run(*problem.trace, tg.grid, swarm.history);
  TimedPath best = tg.path_at(swarm.best);
  bool swarm_found = false;
  try {  // (at the limit, a best not yet shown exactly valid is not returned)
    swarm_found = swarm.score.feasible() && feasible.clears_exactly(best);
  } catch (const Stopped&) {
    at_limit = true;
  }
  if (!swarm_found && !found->valid) {
    result.status = at_limit ? PlanStatus::timeout : PlanStatus::not_found;
    result.reason = at_limit ? "the time limit was reached while the swarm searched a timing of the static route "
                               "(sipp's graph has no route clear of the moving obstacles), before it found one"
                             : "no route on sipp's graph reaches the goal clear of the moving obstacles, and the "
                               "swarm across the static route found no timing that does";
    return result;
  }
  if (!swarm_found || (found->valid && objective.cost(*guide) <= objective.cost(best))) best = *guide;
  try {  // (at the limit: the plan as it is, exactly valid already)
    if (!at_limit) best = drop_needless_waits(std::move(best), feasible, *problem.robot_speed);
  } catch (const Stopped&) {
    at_limit = true;
  }
  result.timed_path = best;
  result.status = at_limit ? PlanStatus::timeout : PlanStatus::ok;
  if (at_limit) result.reason = "the time limit was reached during the swarm or its exact re-check (the path is the "
                                "best exactly valid one so far)";
  result.cost_terms = {{"arrival_time", arrival_time(best)}, {"length", path_length(timed_points(best))},
                       {"cost", objective.cost(best)}};
  return result;
}

}  // namespace psoplan
