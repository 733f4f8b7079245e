#pragma once
// Particle swarm optimisation as the paper's Algorithm 1, eqs. 1-5, over a box in R^D.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "psoplan/geometry/stop.h"
#include "psoplan/planner/parameters.h"
#include "psoplan/planner/planner.h"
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

// The swarm's parameters, declared once for every planner that runs one (defaults from
// `defaults`): how long it runs (particles, iterations, stall_iterations), and how its
// particles move (w_max ... v_min; `v_unit` says what a velocity is measured in).
BoundParameters<SwarmParameters> swarm_run_parameters(const SwarmParameters& defaults);
BoundParameters<SwarmParameters> swarm_motion_parameters(const SwarmParameters& defaults, const std::string& v_unit);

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
  // (bitwise, not short-circuit: no branch on an outcome the swarm makes unpredictable)
  return (a.violation < b.violation) | ((a.violation == b.violation) & (a.cost < b.cost));
}

// Told after each iteration's evaluations, before the moves: the iteration, the positions just
// evaluated (x[i * d .. i * d + d) for i < n) and gbest. For figures; it changes nothing.
using SwarmObserver = std::function<void(int iteration, const double* x, std::size_t n, std::size_t d,
                                         const std::vector<double>& gbest)>;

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
  bool stopped = false;        // the stop ended it before it_max (or the stall rule)
};

namespace detail {

inline constexpr Score kWorstScore{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};

// gbest improved by more than a part in 1e9 (or became less infeasible): the stall rule's test.
inline bool improved(const Score& now, const Score& before) {
  return now.violation < before.violation || now.cost < before.cost - 1e-9 * std::abs(before.cost);
}

// The swarm's particles. Particle i's coordinates are x[i * d .. i * d + d), likewise v and
// pbest: one block each, no pointer to chase per particle (the paper's planner makes 5 * 10^6
// evaluations with d = 1).
struct Particles {
  std::size_t n, d;
  std::vector<double> x, v, pbest, follow, draws, low, high;
  std::vector<Score> pbest_score, scores;

  // Eqs. 4 and 5: positions and velocities drawn uniformly, per particle and coordinate;
  // `seeds` replace the first particles' positions.
  Particles(const SwarmParameters& p, const std::vector<double>& lo, const std::vector<double>& hi, Random& random,
            const std::vector<std::vector<double>>& seeds);
  // Particle by particle, after its evaluation: pbest, gbest, and the gbest it then follows.
  void update_bests(SwarmResult& result);
  // Eqs. 1 and 2 for every particle at once, inside the absorbing walls [lo, hi].
  void move(const SwarmParameters& p, double w, Random& random);
};

}  // namespace detail

class SwarmOptimizer {
 public:
  explicit SwarmOptimizer(const SwarmParameters& parameters) : p_(parameters) {}
  // `seeds` replace the first particles' initial positions (e.g. a known route);
  // `stop` is asked after each iteration.
  SwarmResult minimise(const std::vector<double>& lo, const std::vector<double>& hi,
                       const Fitness& fitness, Random& random,
                       const std::vector<std::vector<double>>& seeds = {},
                       const Stop& stop = Stop(), const SwarmObserver& observe = {}) const;
  SwarmResult minimise(const std::vector<double>& lo, const std::vector<double>& hi,
                       const BoundedFitness& fitness, Random& random,
                       const std::vector<std::vector<double>>& seeds = {},
                       const Stop& stop = Stop(), const SwarmObserver& observe = {}) const;
  // The same, with the fitness called directly (inlined): for millions of cheap evaluations.
  template <class F>
  SwarmResult minimise_inline(const std::vector<double>& lo, const std::vector<double>& hi, F&& fitness,
                              Random& random, const std::vector<std::vector<double>>& seeds = {},
                              const Stop& stop = Stop(), const SwarmObserver& observe = {}) const;
  // The same, with each iteration's evaluations asked at once, so a fitness can filter them in
  // one loop: score_all(x, n, d, pbest, scores) sets scores[i] to the BoundedFitness of the
  // position x[i*d .. i*d + d) against pbest[i], for i < n. The swarm runs exactly as with one
  // call per particle: a particle's position and pbest change only at its own update, after its
  // evaluation.
  template <class ScoreAll>
  SwarmResult minimise_batched(const std::vector<double>& lo, const std::vector<double>& hi, ScoreAll&& score_all,
                               Random& random, const std::vector<std::vector<double>>& seeds = {},
                               const Stop& stop = Stop(), const SwarmObserver& observe = {}) const;

 private:
  SwarmParameters p_;
};

template <class F>
SwarmResult SwarmOptimizer::minimise_inline(const std::vector<double>& lo, const std::vector<double>& hi,
                                            F&& fitness, Random& random,
                                            const std::vector<std::vector<double>>& seeds,
                                            const Stop& stop, const SwarmObserver& observe) const {
  std::vector<double> position(lo.size());
  auto score_all = [&](const double* x, std::size_t n, std::size_t d, const Score* pbest, Score* scores) {
    for (std::size_t i = 0; i < n; ++i) {
      std::copy(x + i * d, x + i * d + d, position.begin());
      scores[i] = fitness(static_cast<const std::vector<double>&>(position), pbest[i]);
    }
  };
  return minimise_batched(lo, hi, score_all, random, seeds, stop, observe);
}

// Algorithm 1 as printed, with two readings written down in docs/planners.md:
// - the listing swaps eqs. 1 and 2; the velocity (eq. 1) is updated before the position (eq. 2);
// - pbest and gbest are updated right after each particle's evaluation (asynchronous gbest),
//   so later particles of the same iteration already follow an improved gbest.
// A position leaving [lo, hi] is put back on the bound and that velocity component is zeroed
// ("absorbing wall"); without it, Vmax = 200 on a 10-unit line pins the swarm to the ends.
template <class ScoreAll>
SwarmResult SwarmOptimizer::minimise_batched(const std::vector<double>& lo, const std::vector<double>& hi,
                                             ScoreAll&& score_all, Random& random,
                                             const std::vector<std::vector<double>>& seeds,
                                             const Stop& stop, const SwarmObserver& observe) const {
  detail::Particles swarm(p_, lo, hi, random, seeds);
  SwarmResult result;
  result.best.assign(swarm.x.begin(), swarm.x.begin() + swarm.d);
  result.score = detail::kWorstScore;
  int stalled = 0;
  for (int it = 0; it < p_.iterations; ++it) {
    const Score before = result.score;
    const double w = inertia_weight(it, p_.iterations, p_.w_max, p_.w_min);
    score_all(swarm.x.data(), swarm.n, swarm.d, swarm.pbest_score.data(), swarm.scores.data());
    result.evaluations += static_cast<long long>(swarm.n);
    swarm.update_bests(result);
    if (observe) observe(it, swarm.x.data(), swarm.n, swarm.d, result.best);
    swarm.move(p_, w, random);
    result.history.push_back(result.score);
    stalled = detail::improved(result.score, before) ? 0 : stalled + 1;
    if (p_.stall_iterations > 0 && stalled >= p_.stall_iterations) break;
    if (stop.active() && it + 1 < p_.iterations && stop.reached()) {
      result.stopped = true;
      break;
    }
  }
  return result;
}

}  // namespace psoplan
