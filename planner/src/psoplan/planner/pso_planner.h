#pragma once
// psoplan's own PSO planner: the paper's idea (PSO over offsets along grid lines), made to
// reach the optimum. One swarm moves all n waypoints at once; the grid lines cross a guide
// route through free space (the visibility route), so cups and mazes are solved; fitness is the
// true cost with the feasibility rule (see Score); an exact post-pass makes the path taut.
#include <cstdint>

#include "psoplan/planner/planner.h"
#include "psoplan/planner/swarm_optimizer.h"

namespace psoplan {

struct PsoParameters {
  SwarmParameters swarm = default_swarm();
  int waypoints = 12;              // grid lines across the guide (at least one per guide bend)
  double clearance_weight = 0;     // reward per unit of clearance above r (capped)
  double clearance_cap = 0;        // cap of the rewarded clearance; 0 means r (or 1 if r = 0)
  double smoothness_weight = 0;    // cost per radian of total turning
  bool tighten = true;             // exact post-pass (only when both weights are 0)
  // When only length counts and the guide is the optimum (visibility's PlanResult::optimal),
  // the swarm can gain at most the arc tolerance: it is skipped unless this is set.
  bool swarm_on_optimal_guide = false;
  // On a world with moving obstacles: minimise the path's length, not its arrival time.
  bool minimise_length = false;
  std::uint64_t seed = 1;

  // The cap used for a robot of radius r: clearance_cap, or r when it is 0 (1 when r is 0 too).
  double clearance_cap_for(double robot_radius) const;

  // Positions live in [0, 1] per line, so v_max is a fraction of a line's extent.
  static SwarmParameters default_swarm() {
    SwarmParameters s;
    s.particles = 30;
    s.iterations = 60;
    s.c1 = 1.5;
    s.c2 = 1.5;
    s.v_max = 0.05;
    s.v_min = -0.05;
    // seeded on an optimal guide (swarm_on_optimal_guide), a length-only swarm has nothing to find: it stops after
    // 20 quiet iterations (measured on the Iron Harvest map: the swarm's share of a query
    // went from ~28 ms to ~9 ms; weighted objectives keep improving and run longer)
    s.stall_iterations = 20;
    return s;
  }
};

class PsoPlanner : public Planner {
 public:
  explicit PsoPlanner(const PsoParameters& parameters) : p_(parameters) {}
  std::string name() const override { return "pso"; }
  ParameterList parameters(double robot_radius) const override;
  PlanResult plan(const PlanProblem& problem) const override;
  void prepare(const ConfigurationSpace& cspace) const override;  // its guide's graph

 private:
  PsoParameters p_;
};

}  // namespace psoplan
