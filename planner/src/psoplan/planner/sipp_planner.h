#pragma once
// The earliest-arrival reference among moving obstacles: a safe-interval search (SIPP) over the
// static corner graph. Places are the start, the goal, the C-space's corners (the K-gon cells'
// convex vertices, all at distance > r from every static obstacle) and waiting places (its
// pocket corners, the back of a niche, and the free box's corners, moved just into free
// space); edges are the corner graph's bitangent pairs, the start's and the goal's tangent
// edges, and every free segment from a waiting place, each tested exactly; the robot moves
// along an edge at top speed and may wait at any place. Each place's
// safe intervals and each edge's unsafe departure times come from unsafe_times.h (sets that
// contain the exact ones, with a margin); the search keeps, per (place, safe interval), the
// earliest arrival, and A* with distance / speed as heuristic returns the earliest arrival at
// the goal over those routes (SIPP's optimality, Phillips and Likhachev 2011).
#include "psoplan/planner/planner.h"

namespace psoplan {

struct SippParameters {};

class SippPlanner : public Planner {
 public:
  explicit SippPlanner(SippParameters p = {}) : p_(p) {}
  std::string name() const override { return "sipp"; }
  ParameterList parameters(double robot_radius) const override;
  PlanResult plan(const PlanProblem& problem) const override;
  void prepare(const ConfigurationSpace& cspace) const override;  // the corner graph

 private:
  SippParameters p_;
};

// The search alone, for other planners (pso seeds a particle with it): the timed path, or
// nullopt (then `timed_out` says whether the deadline ended it). `tests` counts exact segment tests.
// `problem` must give the robot speed.
std::optional<TimedPath> earliest_arrival(const PlanProblem& problem, long long& tests, bool& timed_out);

}  // namespace psoplan
