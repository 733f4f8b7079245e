#pragma once
// The exact optimum. Model disk (r > 0): the true disk's shortest route, tangent segments and
// arcs round the obstacles' convex vertices (geometry/tangent_graph.h), returned as a polyline
// whose arcs are circumscribed by tangent pieces (at most arc_tolerance longer, relative), exactly
// valid. Model kgon (or r = 0): the shortest path over the visibility graph of the C-space's
// convex vertices (geometry/corner_graph.h). Both searched with lazy A*, edges tested with the
// same exact predicates as every planner; the graphs are shared with other queries.
#include <vector>

#include "psoplan/planner/planner.h"

namespace psoplan {

struct VisibilityParameters {
  double arc_tolerance = 1e-9;  // polyline length <= (1 + this) x the curved route's
};

class VisibilityPlanner : public Planner {
 public:
  explicit VisibilityPlanner(VisibilityParameters p = {}) : p_(p) {}
  std::string name() const override { return "visibility"; }
  ParameterList parameters(double robot_radius) const override;
  PlanResult plan(const PlanProblem& problem) const override;
  void prepare(const ConfigurationSpace& cspace) const override;  // the graph plan() searches

 private:
  VisibilityParameters p_;
};

}  // namespace psoplan
