#pragma once
// Particle swarm optimisation as the paper's Algorithm 1, eqs. 1-5, over a box in R^D.
#include <functional>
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

 private:
  SwarmParameters p_;
};

}  // namespace psoplan
