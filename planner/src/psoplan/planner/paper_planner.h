#pragma once
// The planner of Alam, Rafique and Khan: waypoint by waypoint, PSO on each grid line.
#include <cstdint>

#include "psoplan/planner/planner.h"
#include "psoplan/planner/swarm_optimizer.h"

namespace psoplan {

struct PaperParameters {
  SwarmParameters swarm;  // the paper's defaults
  int waypoints = 100;    // n
  std::uint64_t seed = 1;
};

class PaperPlanner : public Planner {
 public:
  explicit PaperPlanner(const PaperParameters& parameters) : p_(parameters) {}
  std::string name() const override { return "paper"; }
  ParameterList parameters(double robot_radius) const override;
  PlanResult plan(const PlanProblem& problem) const override;

 private:
  PaperParameters p_;
};

}  // namespace psoplan
