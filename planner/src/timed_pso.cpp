#include "timed_pso.h"

#include <algorithm>
#include <chrono>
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
class TimedFeasibility {
 public:
  TimedFeasibility(const PlanProblem& p) : p_(p), r_(p.cspace->options().robot_radius) {}

  // The exact test alone: the swarm's best is checked with it before it replaces the guide (the
  // filter's boxes and band are rounded).
  bool clears_exactly(const TimedPath& path) const {
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      if (!p_.cspace->segment_free(path[i].p(), path[i + 1].p())) return false;
      for (const MovingObstacle& m : *p_.moving)
        if (!timed_segment_clears(m, r_, path[i], path[i + 1])) return false;
    }
    return true;
  }

  bool clears(TimedPoint a, TimedPoint b) const {
    if (!p_.cspace->segment_free(a.p(), b.p())) return false;
    for (const MovingObstacle& m : *p_.moving) {
      const double d = timed_segment_distance(m, a, b, 2 * r_ + 1e-6), band = 1e-7 * (1 + r_ + d);
      if (d >= r_ + band) continue;
      if (d < r_ - band || !timed_segment_clears(m, r_, a, b)) return false;
    }
    return true;
  }

 private:
  const PlanProblem& p_;
  double r_;
};

struct TimedObjective {
  bool length;
  double cost(const TimedPath& path) const { return length ? path_length(timed_points(path)) : arrival_time(path); }
};

Fitness timed_fitness(const TimedGrid& tg, const TimedFeasibility& feasible, const TimedObjective& objective) {
  return [&tg, &feasible, &objective](const std::vector<double>& u) {
    const TimedPath path = tg.path_at(u);
    double blocked = 0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) blocked += !feasible.clears(path[i], path[i + 1]);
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
  r.status = timed_out ? PlanStatus::timeout : PlanStatus::no_path;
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
  PlanProblem statics = problem;
  statics.moving = nullptr;
  statics.wants_coarse_path = true;
  PlanResult route = VisibilityPlanner().plan(statics);
  tests += route.evaluations;
  if (route.status != PlanStatus::ok) return timed_out = route.status == PlanStatus::timeout, std::nullopt;
  return Guide{at_top_speed(route.coarse_path.empty() ? route.path : route.coarse_path, problem.robot_speed), false};
}

std::vector<Point> without_waits(const TimedPath& path) {
  std::vector<Point> route;
  for (const TimedPoint& q : path)
    if (route.empty() || route.back() != q.p()) route.push_back(q.p());
  if (route.size() < 2) route.push_back(route.back());
  return route;
}

}  // namespace

PlanResult plan_timed_pso(const PsoParameters& p, const PlanProblem& problem) {
  long long tests = 0;
  bool timed_out = false;
  const std::optional<Guide> found = timed_guide(problem, tests, timed_out);
  if (!found) return no_guide(tests, timed_out);
  const TimedPath* guide = &found->path;
  // the waits reach the guide's arrival (sipp's), or twice the route's time (the static route)
  const TimedGrid tg{grid_across(problem, without_waits(*guide), p.waypoints), problem.robot_speed,
                     std::max(arrival_time(*guide) * (found->valid ? 1 : 2), 1e-9)};
  const TimedFeasibility feasible(problem);
  const TimedObjective objective{p.minimise_length};
  Random random(p.seed);
  const std::vector<double> lo(tg.dimension(), 0.0), hi(tg.dimension(), 1.0);
  const SwarmResult swarm =
      SwarmOptimizer(p.swarm).minimise(lo, hi, timed_fitness(tg, feasible, objective), random,
                                       timed_seeds(tg, guide_genes(tg, *guide), p.swarm.particles, random),
                                       problem.stop_rule());
  PlanResult result;
  result.evaluations = tests + swarm.evaluations;
  result.grid_lines = tg.grid.lines;
  for (const Score& sc : swarm.history) result.convergence.push_back(sc.feasible() ? sc.cost : std::nan(""));
  TimedPath best = tg.path_at(swarm.best);
  const bool swarm_found = swarm.score.feasible() && feasible.clears_exactly(best);
  if (!swarm_found && !found->valid) {
    result.status = swarm.stopped ? PlanStatus::timeout : PlanStatus::no_path;
    result.reason = "no route on sipp's graph reaches the goal clear of the moving obstacles, and the swarm across "
                    "the static route found no timing that does";
    return result;
  }
  if (!swarm_found || (found->valid && objective.cost(*guide) <= objective.cost(best))) best = *guide;
  result.timed_path = best;
  result.status = swarm.stopped ? PlanStatus::timeout : PlanStatus::ok;
  if (swarm.stopped) result.reason = "the time limit was reached during the swarm (the path is its best so far)";
  result.cost_terms = {{"arrival_time", arrival_time(best)}, {"length", path_length(timed_points(best))},
                       {"cost", objective.cost(best)}};
  return result;
}

}  // namespace psoplan
