#pragma once
// What a plan did on its way, for figures and reports: the grid lines it sampled on, its
// convergence series, and on request its swarm iteration by iteration. A caller asks for it with
// SolveOptions::trace; a plan without a trace records none of it (and does no work for it).
#include <vector>

#include "psoplan/planner/grid_lines.h"
#include "psoplan/planner/swarm_trace.h"

namespace psoplan {

struct PlanTrace {
  // Set by the caller. The grid lines and the series cost next to nothing and are always kept;
  // the swarm's snapshots copy swarm.keep paths every iteration, so they are kept only when asked.
  bool record_swarm = false;

  // Filled by solve(), which first empties them (record_swarm and swarm.keep stay), so that one
  // trace can serve one solve after another.
  std::vector<GridLine> grid_lines;  // the lines the planner sampled on (pso, paper)
  // The planner's convergence series, one value per swarm iteration (NaN: nothing feasible yet;
  // pso without a swarm: the guide's cost alone); empty for a planner without one
  // (PlannerCapabilities::has_convergence).
  std::vector<double> convergence;
  // pso and paper: with record_swarm the snapshots (swarm.keep particles and gbest); whether
  // recorded or not, why pso ran no swarm (swarm.skipped).
  SwarmTrace swarm;

  // Forgets what a solve recorded, keeps what the caller asked for.
  void clear_recorded() {
    grid_lines.clear();
    convergence.clear();
    const int keep = swarm.keep;
    swarm = SwarmTrace{};
    swarm.keep = keep;
  }
};

}  // namespace psoplan
