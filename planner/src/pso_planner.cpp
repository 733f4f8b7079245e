#include "psoplan/planner/pso_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "psoplan/geometry/predicates.h"
#include "psoplan/planner/visibility_planner.h"
#include "guide_grid.h"
#include "timed_pso.h"
#include "rounded_distance.h"

namespace psoplan {
namespace {

// Total turning angle at the interior vertices, in radians.
double turning(const std::vector<Point>& path) {
  double t = 0;
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    double ax = path[i].x - path[i - 1].x, ay = path[i].y - path[i - 1].y;
    double bx = path[i + 1].x - path[i].x, by = path[i + 1].y - path[i].y;
    if ((ax == 0 && ay == 0) || (bx == 0 && by == 0)) continue;
    t += std::abs(std::atan2(ax * by - ay * bx, ax * bx + ay * by));
  }
  return t;
}

// Distance from segment ab to the given cell edges (rounded, at most cap): an objective term
// only; the reported clearance comes from the exact validator. Squared until the end.
double segment_clearance(Point a, Point b, const std::vector<std::pair<Point, Point>>& edges, double cap) {
  double best = cap, best2 = cap * cap;
  for (const auto& [p, q] : edges) {
    // boxes apart by more than best: the edge cannot come closer
    if (std::min(a.x, b.x) - std::max(p.x, q.x) > best || std::min(p.x, q.x) - std::max(a.x, b.x) > best ||
        std::min(a.y, b.y) - std::max(p.y, q.y) > best || std::min(p.y, q.y) - std::max(a.y, b.y) > best)
      continue;
    best2 = std::min(best2, rounded::segment_segment2(a, b, p, q));
    best = std::sqrt(best2);
  }
  return best;
}

// The clearance reward: the length-weighted mean over segments of their capped clearance to
// the cells' edges. The edges are filtered once per run of segments (the true disk's paths
// have thousands of pieces, a run of them round one corner), then per segment.
double clearance_reward(const std::vector<Point>& path, const ConfigurationSpace& cs, double cap) {
  constexpr std::size_t kRun = 32;
  double sum = 0, total = 0;
  std::vector<std::pair<Point, Point>> near;
  for (std::size_t first = 0; first + 1 < path.size(); first += kRun) {
    const std::size_t last = std::min(first + kRun, path.size() - 1);  // the run's final point
    Box run{path[first].x, path[first].y, path[first].x, path[first].y};
    for (std::size_t i = first + 1; i <= last; ++i) extend(run, path[i]);
    near.clear();
    cs.cell_edges_near(run, cap, near);
    for (std::size_t i = first; i < last; ++i) {
      double l = distance(path[i], path[i + 1]);
      sum += l * segment_clearance(path[i], path[i + 1], near, cap);
      total += l;
    }
  }
  return total > 0 ? sum / total : 0;
}

// Drops every waypoint whose neighbours see each other, exactly: from each kept point, the
// farthest of the next kShortcutReach points it sees (a path of a few dozen points: the
// farthest of all, as before; a path of 200,000 round a polygon of a million vertices would
// take 2 x 10^10 tests). Stopped (`stop`), it keeps the rest of the path as it was: valid.
constexpr std::size_t kShortcutReach = 256;
std::vector<Point> shortcut(const std::vector<Point>& path, const ConfigurationSpace& cs, long long& tests,
                            const Stop& stop, bool& stopped) {
  std::vector<Point> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    if (stop.reached()) {
      stopped = true;
      out.insert(out.end(), path.begin() + i + 1, path.end());
      return out;
    }
    std::size_t j = std::min(path.size() - 1, i + kShortcutReach);
    while (j > i + 1) {
      ++tests;
      if (cs.segment_free(path[i], path[j])) break;
      --j;
    }
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

}  // namespace

namespace {

// Every pso parameter, declared once: the registry's specs, make() and parameters(r) come from it.
const BoundParameters<PsoParameters>& pso_parameters() {
  static const BoundParameters<PsoParameters> all = [] {
    const PsoParameters d;
    const ParameterBinder<PsoParameters> bind{d};
    const double any = kMaxCoordinate;
    using P = PsoParameters;
    return joined<P>(
        {within(&P::swarm, swarm_run_parameters(d.swarm)),
         {bind.integer("waypoints", &P::waypoints, 0, 100000, "grid lines n (at least one per bend of the guide)")},
         within(&P::swarm, swarm_motion_parameters(d.swarm, "fractions of a line's extent")),
         {bind.real("clearance_weight", &P::clearance_weight, 0, any, "reward per unit of (capped) clearance above r"),
          reported_as<P>(bind.real("clearance_cap", &P::clearance_cap, 0, any,
                                   "clearance beyond this earns nothing (0: r, or 1 if r = 0)"),
                         [](const P& p, double r) -> ParameterValue { return p.clearance_cap_for(r); }),
          bind.real("smoothness_weight", &P::smoothness_weight, 0, any, "cost per radian of total turning"),
          bind.boolean("tighten", &P::tighten, "exact tightening post-pass (when both weights are 0): from each waypoint, the farthest of the next 256 it sees"),
          bind.boolean("swarm_on_optimal_guide", &P::swarm_on_optimal_guide,
                       "run the swarm even when only length counts and the guide is already "
                       "the optimum (it can gain at most the arc tolerance)"),
          moving_only<P>(bind.boolean("minimise_length", &P::minimise_length,
                                      "among moving obstacles: minimise the length, not the arrival time")),
          bind.seed(&P::seed)}});
  }();
  return all;
}

}  // namespace

PlannerRegistration pso_registration() {
  PlannerCapabilities can;
  can.runs_swarm = can.has_convergence = can.convergence_is_path_cost = can.honours_time_limit = true;
  can.takes_moving_obstacles = true;
  return bound_registration<PsoPlanner>(
      {"pso", "psoplan's PSO: one swarm over grid lines across the optimal guide route, then exact tightening", can, {}},
      pso_parameters());
}

double PsoParameters::clearance_cap_for(double robot_radius) const {
  return clearance_cap > 0 ? clearance_cap : (robot_radius > 0 ? robot_radius : 1.0);
}

ParameterList PsoPlanner::parameters(double robot_radius) const {
  return parameters_as_used(pso_parameters(), p_, robot_radius);
}

void PsoPlanner::prepare(const ConfigurationSpace& cspace) const { VisibilityPlanner().prepare(cspace); }

namespace {

// The objective pso minimises: length, plus the weighted turning, less the weighted clearance
// reward (capped at `cap`).
struct Objective {
  const PsoParameters& p;
  const ConfigurationSpace& cs;
  double cap;

  bool length_only() const { return p.clearance_weight == 0 && p.smoothness_weight == 0; }
  // The length and turning terms, which floor and cost share (the fitness computes them once).
  double length_and_turning(const std::vector<Point>& path) const {
    const double length = path_length(path);
    return p.smoothness_weight != 0 ? length_and_turning(length, turning(path)) : length;
  }
  double length_and_turning(double length, double turned) const {
    return p.smoothness_weight != 0 ? length + p.smoothness_weight * turned : length;
  }
  double cost(const std::vector<Point>& path) const { return cost(path, length_and_turning(path)); }
  double cost(const std::vector<Point>& path, double base) const {
    return p.clearance_weight != 0 ? with_reward(base, clearance_reward(path, cs, cap)) : base;
  }
  double with_reward(double base, double reward) const {
    return p.clearance_weight != 0 ? base - p.clearance_weight * reward : base;
  }
  // No path of this length and turning costs less: the most clearance could earn is the cap.
  double floor(double base) const { return p.clearance_weight != 0 ? base - p.clearance_weight * cap : base; }
};

// Violation: the blocked share of the path's segments and waypoints; feasible when 0.
// A free segment has free ends, so a waypoint is tested only between two blocked segments.
// Beside a feasible pbest, a position whose cost cannot be lower (Objective::floor) needs no
// test: the swarm keeps pbest. `segment_free` is the fitness's scratch, reused across calls.
BoundedFitness path_fitness(const GuideGrid& grid, const Objective& objective, std::vector<char>& segment_free) {
  return [&grid, &objective, &segment_free](const std::vector<double>& u, const Score& pbest) {
    const ConfigurationSpace& cs = objective.cs;
    std::vector<Point> path = grid.path_at(u);
    const bool bounded = pbest.feasible();
    const double base = bounded ? objective.length_and_turning(path) : 0;
    if (bounded && objective.floor(base) >= pbest.cost) return pbest;
    double blocked = 0;
    segment_free.assign(path.size() - 1, 0);
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      segment_free[i] = cs.segment_free(path[i], path[i + 1]);
      blocked += !segment_free[i];
    }
    for (std::size_t i = 1; i + 1 < path.size(); ++i)
      if (!segment_free[i - 1] && !segment_free[i]) blocked += !cs.point_free(path[i]);
    return blocked > 0 ? Score{blocked, path_length(path)} : Score{0, objective.cost(path, bounded ? base : objective.length_and_turning(path))};
  };
}

// Particle 0 starts on the guide; the others start pushed off it, every bend away from the
// inside of its turn, by amounts growing with the particle's index, so the swarm starts
// feasible and spread between the taut route and routes with more clearance.
std::vector<std::vector<double>> starts_off_guide(const GuideGrid& grid, int particles, Random& random) {
  std::vector<std::vector<double>> seeds{grid.on_guide};
  for (int i = 1; i < particles; ++i) {
    const double push = static_cast<double>(i) / particles;
    std::vector<double> u = grid.on_guide;
    for (double& x : u) x = std::clamp(x + push * random.uniform(0.2, 1.0) * (1 - x), 0.0, 1.0);
    seeds.push_back(u);
  }
  return seeds;
}

// For figures: the first particles' paths, and gbest's, after every iteration (none unless the
// trace asks for them).
SwarmObserver swarm_recorder(const GuideGrid& grid, PlanTrace* plan_trace) {
  if (!plan_trace || !plan_trace->record_swarm) return {};
  SwarmTrace* trace = &plan_trace->swarm;
  return [&grid, trace](int iteration, const double* x, std::size_t n, std::size_t d, const std::vector<double>& gbest) {
    SwarmSnapshot shot{0, iteration, {}, grid.path_at(gbest)};
    for (std::size_t j = 0; j < n && j < static_cast<std::size_t>(trace->keep); ++j)
      shot.particles.push_back(grid.path_at(std::vector<double>(x + j * d, x + j * d + d)));
    trace->snapshots.push_back(std::move(shot));
  };
}

// Runs the swarm over grid lines across `route` into `result` (its evaluations, and at a time
// limit its reason) and the trace (its lines and convergence); true when its best path replaces
// `best_path`.
bool swarm_improves(const PsoParameters& p, const PlanProblem& problem, const std::vector<Point>& route,
                    const Objective& objective, PlanResult& result, std::vector<Point>& best_path) {
  const GuideGrid grid = grid_across(problem, route, p.waypoints);
  std::vector<char> segment_free;
  const BoundedFitness fitness = path_fitness(grid, objective, segment_free);
  Random random(p.seed);
  const std::vector<std::vector<double>> seeds = starts_off_guide(grid, p.swarm.particles, random);
  const std::vector<double> lo(grid.lines.size(), 0.0), hi(grid.lines.size(), 1.0);
  const SwarmResult swarm = SwarmOptimizer(p.swarm).minimise(lo, hi, fitness, random, seeds,
                                                             problem.stop,
                                                             swarm_recorder(grid, problem.trace));
  if (swarm.stopped) result.reason = "the time limit was reached during the swarm (the path is its best so far)";
  result.evaluations += swarm.evaluations;
  if (problem.trace) trace_swarm_run(*problem.trace, grid, swarm.history);
  std::vector<Point> candidate = grid.path_at(swarm.best);
  if (!swarm.score.feasible() || objective.cost(best_path) < objective.cost(candidate)) return false;
  best_path = std::move(candidate);
  return true;
}

// The guide found no path, or reached the time limit: pso returns what it had.
PlanResult without_swarm(PlanResult guide) {
  PlanResult result;
  result.evaluations = guide.evaluations;
  result.status = guide.status;
  result.reason = guide.reason;
  result.path = guide.path;  // at a time limit, the guide's valid route if it had one
  result.curve = std::move(guide.curve);
  return result;
}

}  // namespace

PlanResult PsoPlanner::plan(const PlanProblem& problem) const {
  const ConfigurationSpace& cs = *problem.cspace;
  if (problem.has_motion()) return plan_timed_pso(p_, problem);
  PlanProblem guided = problem;
  guided.wants_coarse_path = true;  // the swarm's lines cross the coarse route (below)
  PlanResult guide = VisibilityPlanner().plan(guided);
  if (guide.status != PlanStatus::ok) return without_swarm(std::move(guide));  // not found, or a time limit
  if (problem.stop.reached()) {  // the guide ended at the limit: its path, and no swarm
    guide.status = PlanStatus::timeout;
    guide.reason = "the time limit was reached when the guide route was found (the path is the guide's)";
    return without_swarm(std::move(guide));
  }
  const Objective objective{p_, cs, p_.clearance_cap_for(cs.options().robot_radius)};
  PlanResult result;
  result.evaluations = guide.evaluations;
  std::vector<Point> best_path = guide.path;
  // The swarm's lines cross the guide at its bends: on the true disk's route, its coarse form
  // (the fine one bends every few milliradians round each arc).
  const std::vector<Point>& route = guide.coarse_path.empty() ? guide.path : guide.coarse_path;
  // length only: a straight guide, or one proven optimal, leaves the swarm nothing to find;
  // a guide of more bends than kMaxSwarmLines, a swarm of that many dimensions no time to
  const bool long_guide = route.size() > kMaxSwarmLines + 2;
  const bool nothing_to_find =
      objective.length_only() && (route.size() <= 2 || (guide.optimal && !p_.swarm_on_optimal_guide));
  if ((nothing_to_find || long_guide) && problem.trace)
    problem.trace->swarm.skipped = nothing_to_find ? (route.size() <= 2 ? SwarmSkip::straight_guide : SwarmSkip::optimal_guide)
                                                   : SwarmSkip::long_guide;
  const bool swarm_won =
      !nothing_to_find && !long_guide && swarm_improves(p_, problem, route, objective, result, best_path);
  // (the guide is the optimum already: taut, and too finely cut to shortcut cheaply)
  if (p_.tighten && objective.length_only() && swarm_won) {
    bool stopped = false;
    best_path = shortcut(best_path, cs, result.evaluations, problem.stop, stopped);
    if (stopped && result.reason.empty())
      result.reason = "the time limit was reached while the swarm's path was shortcut (the rest of it is as the swarm left it)";
  }

  // the cost's terms once (the clearance reward of a path of 200,000 points takes 0.3 s)
  const double length = path_length(best_path), turned = turning(best_path);
  const double reward = clearance_reward(best_path, cs, objective.cap);
  const double cost = objective.with_reward(objective.length_and_turning(length, turned), reward);
  if ((nothing_to_find || long_guide) && problem.trace)
    problem.trace->convergence = {cost};  // no iteration: the guide's cost
  if (!swarm_won) result.curve = std::move(guide.curve);  // the path is the guide's route
  result.path = best_path;
  result.status = result.reason.empty() ? PlanStatus::ok : PlanStatus::timeout;
  result.cost_terms = {{"length", length}, {"turning", turned}, {"clearance_reward", reward}, {"cost", cost}};
  return result;
}

}  // namespace psoplan
