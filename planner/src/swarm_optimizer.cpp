#include "psoplan/planner/swarm_optimizer.h"

#include "psoplan/planner/planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace psoplan {

std::vector<ParameterSpec> swarm_parameter_specs(const SwarmParameters& d, const std::string& v_unit) {
  const double any = kMaxCoordinate;
  return {integer_parameter("particles", d.particles, 1, 1000000, "swarm size N"),
          integer_parameter("iterations", d.iterations, 1, 1000000, "PSO iterations it_max"),
          integer_parameter("stall_iterations", d.stall_iterations, 0, 1000000,
                            "stop after this many iterations without improvement (0: run all it_max)"),
          real_parameter("w_max", d.w_max, -any, any, "initial inertia weight (eq. 3)"),
          real_parameter("w_min", d.w_min, -any, any, "final inertia weight (eq. 3)"),
          real_parameter("c1", d.c1, -any, any, "cognitive learning factor, towards pbest (eq. 1)"),
          real_parameter("c2", d.c2, -any, any, "social learning factor, towards gbest (eq. 1)"),
          real_parameter("v_max", d.v_max, 0, any, "velocity clamp and eq. 5's maximum, in " + v_unit, true),
          real_parameter("v_min", d.v_min, -any, any, "eq. 5's minimum initial velocity, in " + v_unit)};
}

SwarmParameters read_swarm_parameters(const PlannerInfo& info, const ParameterValues& values) {
  SwarmParameters s;
  s.particles = parameter<int>(info, values, "particles");
  s.iterations = parameter<int>(info, values, "iterations");
  s.stall_iterations = parameter<int>(info, values, "stall_iterations");
  s.w_max = parameter<double>(info, values, "w_max");
  s.w_min = parameter<double>(info, values, "w_min");
  s.c1 = parameter<double>(info, values, "c1");
  s.c2 = parameter<double>(info, values, "c2");
  s.v_max = parameter<double>(info, values, "v_max");
  s.v_min = parameter<double>(info, values, "v_min");
  return s;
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
