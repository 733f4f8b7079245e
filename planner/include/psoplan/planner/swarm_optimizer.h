#pragma once
// Particle swarm optimisation as the paper's Algorithm 1, eqs. 1-5, over a box in R^D.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "psoplan/planner/parameters.h"
#include "psoplan/planner/random.h"

namespace psoplan {

struct SwarmParameters {
  int particles = 500;    // N
  int iterations = 100;   // it_max
  double w_max = 0.9, w_min = 0.4;  // eq. 3
  double c1 = 2, c2 = 2;            // eq. 1
  double v_max = 200, v_min = 0;    // eq. 5 and the velocity clamp [-v_max, v_max]
  // Stop once gbest has not improved (by more than a part in 1e9) for this many iterations;
  // 0 runs all it_max, as the paper does. The inertia schedule still spans it_max.
  int stall_iterations = 0;
};

// The swarm's parameters as a planner declares them (defaults from `defaults`; `v_unit` says
// what a velocity is measured in), and read back from checked values.
std::vector<ParameterSpec> swarm_parameter_specs(const SwarmParameters& defaults, const std::string& v_unit);
SwarmParameters read_swarm_parameters(const PlannerInfo& info, const ParameterValues& values);

// Eq. 3: linearly decreasing inertia weight, w(0) = w_max, w(it_max) = w_min.
double inertia_weight(int it, int it_max, double w_max, double w_min);

// A fitness compared lexicographically: feasibility first (less violation wins), then cost.
// No penalty constant trades one against the other.
struct Score {
  double violation = 0;  // 0 for a feasible position
  double cost = 0;
  bool feasible() const { return violation == 0; }
};
inline bool operator<(const Score& a, const Score& b) {
  return a.violation < b.violation || (a.violation == b.violation && a.cost < b.cost);
}

using Fitness = std::function<Score(const std::vector<double>&)>;
// A fitness told the particle's pbest score: when it can prove the position's own score is not
// below it, it may return any score not below it (neither pbest nor gbest then changes, so the
// swarm runs exactly as with the true score) and skip the work.
using BoundedFitness = std::function<Score(const std::vector<double>&, const Score& pbest)>;

struct SwarmResult {
  std::vector<double> best;  // gbest
  Score score;               // f(gbest)
  long long evaluations = 0;
  std::vector<Score> history;  // f(gbest) after each iteration
  bool stopped = false;        // should_stop ended it before it_max (or the stall rule)
};

class SwarmOptimizer {
 public:
  explicit SwarmOptimizer(const SwarmParameters& parameters) : p_(parameters) {}
  // `seeds` replace the first particles' initial positions (e.g. a known route);
  // `should_stop` (optional) is asked after each iteration (a time limit).
  SwarmResult minimise(const std::vector<double>& lo, const std::vector<double>& hi,
                       const Fitness& fitness, Random& random,
                       const std::vector<std::vector<double>>& seeds = {},
                       const std::function<bool()>& should_stop = {}) const;
  SwarmResult minimise(const std::vector<double>& lo, const std::vector<double>& hi,
                       const BoundedFitness& fitness, Random& random,
                       const std::vector<std::vector<double>>& seeds = {},
                       const std::function<bool()>& should_stop = {}) const;
  // The same, with the fitness called directly (inlined): for millions of cheap evaluations.
  template <class F>
  SwarmResult minimise_inline(const std::vector<double>& lo, const std::vector<double>& hi, F&& fitness,
                              Random& random, const std::vector<std::vector<double>>& seeds = {},
                              const std::function<bool()>& should_stop = {}) const;

 private:
  SwarmParameters p_;
};

// Algorithm 1 as printed, with two readings written down in the README:
// - the listing swaps eqs. 1 and 2; the velocity (eq. 1) is updated before the position (eq. 2);
// - pbest and gbest are updated right after each particle's evaluation (asynchronous gbest),
//   so later particles of the same iteration already follow an improved gbest.
// A position leaving [lo, hi] is put back on the bound and that velocity component is zeroed
// ("absorbing wall"); without it, Vmax = 200 on a 10-unit line pins the swarm to the ends.
template <class F>
SwarmResult SwarmOptimizer::minimise_inline(const std::vector<double>& lo, const std::vector<double>& hi,
                                            F&& fitness, Random& random,
                                            const std::vector<std::vector<double>>& seeds,
                                            const std::function<bool()>& should_stop) const {
  const std::size_t d = lo.size();
  const int n = p_.particles > 1 ? p_.particles : 1;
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
