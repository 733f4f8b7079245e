#pragma once
// Internal: the search space pso's swarms share (static and timed): grid lines across a guide
// route, a position u in [0, 1] per line.
#include <vector>

#include "psoplan/planner/grid_lines.h"
#include "psoplan/planner/plan_trace.h"
#include "psoplan/planner/planner.h"
#include "psoplan/planner/swarm_optimizer.h"

namespace psoplan {

// The swarm's search space: grid lines across the guide, a position u in [0, 1] per line.
struct GuideGrid {
  Point start, goal;
  std::vector<GridLine> lines;
  std::vector<double> on_guide;  // the position of the guide's own point on each line

  // A position exactly on the guide maps to the guide's own point: lo + u (hi - lo) rounds to
  // a hair off it, which can put a waypoint just inside a cell at a bend.
  std::vector<Point> path_at(const std::vector<double>& u) const {
    std::vector<Point> path{start};
    for (std::size_t k = 0; k < lines.size(); ++k)
      path.push_back(lines[k].at(u[k] == on_guide[k] ? 0.0 : lines[k].lo + u[k] * (lines[k].hi - lines[k].lo)));
    path.push_back(goal);
    return path;
  }
};

// The swarm searches a band around the guide: wide enough to trade length for clearance,
// narrow enough that a random particle is not hopelessly infeasible.
GuideGrid grid_across(const PlanProblem& problem, const std::vector<Point>& route, int waypoints);

// Into the trace, after a swarm ran on `grid`: its lines, and its convergence series (gbest's
// cost after each iteration, NaN while no position was feasible).
void trace_swarm_run(PlanTrace& trace, const GuideGrid& grid, const std::vector<Score>& history);

}  // namespace psoplan
