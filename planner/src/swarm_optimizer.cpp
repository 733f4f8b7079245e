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

namespace detail {

Particles::Particles(const SwarmParameters& p, const std::vector<double>& lo, const std::vector<double>& hi,
                     Random& random, const std::vector<std::vector<double>>& seeds)
    : n(p.particles > 1 ? static_cast<std::size_t>(p.particles) : 1), d(lo.size()), x(n * d), v(n * d) {
  for (std::size_t j = 0; j < n * d; ++j) {
    const std::size_t k = j % d;
    x[j] = random.uniform(lo[k], hi[k]);      // eq. 4
    v[j] = random.uniform(p.v_min, p.v_max);  // eq. 5
  }
  for (std::size_t i = 0; i < seeds.size() && i < n; ++i)
    std::copy_n(seeds[i].begin(), std::min(d, seeds[i].size()), x.begin() + i * d);
  pbest = x;
  follow.resize(n * d);
  draws.resize(2 * n * d);
  low.resize(n * d);
  high.resize(n * d);
  for (std::size_t j = 0; j < n * d; ++j) low[j] = lo[j % d], high[j] = hi[j % d];
  pbest_score.assign(n, kWorstScore);
  scores.resize(n);
}

void Particles::update_bests(SwarmResult& result) {
  if (d == 1) {  // the paper's planner: selects instead of branches on unpredictable outcomes
    double gbest = result.best[0];
    Score gbest_score = result.score;  // (a local: no store to the result per particle)
    for (std::size_t i = 0; i < n; ++i) {
      const bool personal = scores[i] < pbest_score[i], global = scores[i] < gbest_score;
      pbest_score[i] = personal ? scores[i] : pbest_score[i];
      pbest[i] = personal ? x[i] : pbest[i];
      gbest_score = global ? scores[i] : gbest_score;
      gbest = global ? x[i] : gbest;
      follow[i] = gbest;
    }
    result.best[0] = gbest;
    result.score = gbest_score;
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double* const xi = x.data() + i * d;  // (pointer arithmetic: d may be 0)
    if (scores[i] < pbest_score[i]) pbest_score[i] = scores[i], std::copy(xi, xi + d, pbest.data() + i * d);
    if (scores[i] < result.score) result.score = scores[i], std::copy(xi, xi + d, result.best.begin());
    std::copy(result.best.begin(), result.best.end(), follow.data() + i * d);
  }
}

// No branches (the compiler vectorises it), drawing per particle and coordinate the c1 number,
// then the c2 number: the order of one loop over both.
void Particles::move(const SwarmParameters& p, double w, Random& random) {
  random.fill(draws.data(), draws.size());
  const double c1 = p.c1, c2 = p.c2, v_max = p.v_max;
  for (std::size_t j = 0; j < n * d; ++j) {
    double vk = w * v[j] + c1 * draws[2 * j] * (pbest[j] - x[j]) + c2 * draws[2 * j + 1] * (follow[j] - x[j]);  // eq. 1
    vk = std::min(std::max(vk, -v_max), v_max);
    const double xk = x[j] + vk;  // eq. 2
    const double kept = std::min(std::max(xk, low[j]), high[j]);
    x[j] = kept;
    v[j] = kept == xk ? vk : 0.0;
  }
}

}  // namespace detail

SwarmResult SwarmOptimizer::minimise(const std::vector<double>& lo, const std::vector<double>& hi,
                                     const Fitness& fitness, Random& random,
                                     const std::vector<std::vector<double>>& seeds,
                                     const Stop& stop, const SwarmObserver& observe) const {
  return minimise_inline(lo, hi, [&fitness](const std::vector<double>& u, const Score&) { return fitness(u); },
                         random, seeds, stop, observe);
}

SwarmResult SwarmOptimizer::minimise(const std::vector<double>& lo, const std::vector<double>& hi,
                                     const BoundedFitness& fitness, Random& random,
                                     const std::vector<std::vector<double>>& seeds,
                                     const Stop& stop, const SwarmObserver& observe) const {
  return minimise_inline(lo, hi, fitness, random, seeds, stop, observe);
}

}  // namespace psoplan
