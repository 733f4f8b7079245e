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

// Algorithm 1 as printed, with two readings written down in the README:
// - the listing swaps eqs. 1 and 2; the velocity (eq. 1) is updated before the position (eq. 2);
// - pbest and gbest are updated right after each particle's evaluation (asynchronous gbest),
//   so later particles of the same iteration already follow an improved gbest.
// A position leaving [lo, hi] is put back on the bound and that velocity component is zeroed
// ("absorbing wall"); without it, Vmax = 200 on a 10-unit line pins the swarm to the ends.
SwarmResult SwarmOptimizer::minimise(const std::vector<double>& lo, const std::vector<double>& hi,
                                     const Fitness& fitness, Random& random,
                                     const std::vector<std::vector<double>>& seeds,
                                     const std::function<bool()>& should_stop) const {
  return minimise(lo, hi, [&fitness](const std::vector<double>& u, const Score&) { return fitness(u); }, random,
                  seeds, should_stop);
}

SwarmResult SwarmOptimizer::minimise(const std::vector<double>& lo, const std::vector<double>& hi,
                                     const BoundedFitness& fitness, Random& random,
                                     const std::vector<std::vector<double>>& seeds,
                                     const std::function<bool()>& should_stop) const {
  const std::size_t d = lo.size();
  const int n = std::max(1, p_.particles);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> x(n, std::vector<double>(d)), v = x, pbest;
  for (int i = 0; i < n; ++i)
    for (std::size_t k = 0; k < d; ++k) {
      x[i][k] = random.uniform(lo[k], hi[k]);       // eq. 4
      v[i][k] = random.uniform(p_.v_min, p_.v_max);  // eq. 5
    }
  for (std::size_t i = 0; i < seeds.size() && i < x.size(); ++i) x[i] = seeds[i];
  pbest = x;
  const Score worst{inf, inf};
  std::vector<Score> pbest_f(n, worst);
  SwarmResult result;
  result.best = x[0];
  result.score = worst;
  int stalled = 0;
  for (int it = 0; it < p_.iterations; ++it) {
    const Score before = result.score;
    const double w = inertia_weight(it, p_.iterations, p_.w_max, p_.w_min);
    for (int i = 0; i < n; ++i) {
      const Score f = fitness(x[i], pbest_f[i]);
      ++result.evaluations;
      if (f < pbest_f[i]) pbest_f[i] = f, pbest[i] = x[i];
      if (f < result.score) result.score = f, result.best = x[i];
      for (std::size_t k = 0; k < d; ++k) {
        double vk = w * v[i][k] + p_.c1 * random.uniform() * (pbest[i][k] - x[i][k]) +
                    p_.c2 * random.uniform() * (result.best[k] - x[i][k]);  // eq. 1
        vk = std::clamp(vk, -p_.v_max, p_.v_max);
        double xk = x[i][k] + vk;  // eq. 2
        if (xk < lo[k] || xk > hi[k]) xk = std::clamp(xk, lo[k], hi[k]), vk = 0;
        x[i][k] = xk;
        v[i][k] = vk;
      }
    }
    result.history.push_back(result.score);
    const bool improved = result.score.violation < before.violation ||
                          result.score.cost < before.cost - 1e-9 * std::abs(before.cost);
    stalled = improved ? 0 : stalled + 1;
    if (p_.stall_iterations > 0 && stalled >= p_.stall_iterations) break;
    if (should_stop && it + 1 < p_.iterations && should_stop()) {
      result.stopped = true;
      break;
    }
  }
  return result;
}

}  // namespace psoplan
