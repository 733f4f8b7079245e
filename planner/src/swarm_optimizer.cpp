#include "psoplan/planner/swarm_optimizer.h"

#include "psoplan/planner/planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace psoplan {

BoundParameters<SwarmParameters> swarm_run_parameters(const SwarmParameters& d) {
  const ParameterBinder<SwarmParameters> bind{d};
  return {bind.integer("particles", &SwarmParameters::particles, 1, 1000000, "swarm size N"),
          bind.integer("iterations", &SwarmParameters::iterations, 1, 1000000, "PSO iterations it_max"),
          bind.integer("stall_iterations", &SwarmParameters::stall_iterations, 0, 1000000,
                       "stop after this many iterations without improvement (0: run all it_max)")};
}

BoundParameters<SwarmParameters> swarm_motion_parameters(const SwarmParameters& d, const std::string& v_unit) {
  const double any = kMaxCoordinate;
  const ParameterBinder<SwarmParameters> bind{d};
  return {bind.real("w_max", &SwarmParameters::w_max, -any, any, "initial inertia weight (eq. 3)"),
          bind.real("w_min", &SwarmParameters::w_min, -any, any, "final inertia weight (eq. 3)"),
          bind.real("c1", &SwarmParameters::c1, -any, any, "cognitive learning factor, towards pbest (eq. 1)"),
          bind.real("c2", &SwarmParameters::c2, -any, any, "social learning factor, towards gbest (eq. 1)"),
          bind.real("v_max", &SwarmParameters::v_max, 0, any, "velocity clamp and eq. 5's maximum, in " + v_unit, true),
          bind.real("v_min", &SwarmParameters::v_min, -any, any, "eq. 5's minimum initial velocity, in " + v_unit)};
}

double inertia_weight(int it, int it_max, double w_max, double w_min) {
  if (it_max <= 0) return w_max;
  return w_max - (w_max - w_min) / it_max * it;
}

SwarmResult SwarmOptimizer::minimise(const std::vector<double>& lo, const std::vector<double>& hi,
                                     const Fitness& fitness, Random& random,
                                     const std::vector<std::vector<double>>& seeds,
                                     const std::function<bool()>& should_stop, const SwarmObserver& observe) const {
  return minimise_inline(lo, hi, [&fitness](const std::vector<double>& u, const Score&) { return fitness(u); },
                         random, seeds, should_stop, observe);
}

SwarmResult SwarmOptimizer::minimise(const std::vector<double>& lo, const std::vector<double>& hi,
                                     const BoundedFitness& fitness, Random& random,
                                     const std::vector<std::vector<double>>& seeds,
                                     const std::function<bool()>& should_stop, const SwarmObserver& observe) const {
  return minimise_inline(lo, hi, fitness, random, seeds, should_stop, observe);
}

}  // namespace psoplan
