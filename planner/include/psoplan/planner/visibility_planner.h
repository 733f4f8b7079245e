#pragma once
// The exact optimum in the C-space: shortest path over the visibility graph of the C-space's
// convex vertices (cell vertices outside every other cell) plus start and goal, kept to
// bitangent edges (geometry/corner_graph.h), edges tested with the same exact predicates as
// every planner, searched with lazy A*. Shares the C-space's corner graph with other queries.
#include <vector>

#include "psoplan/planner/planner.h"

namespace psoplan {

class VisibilityPlanner : public Planner {
 public:
  std::string name() const override { return "visibility"; }
  ParameterList parameters(double) const override { return {}; }
  PlanResult plan(const PlanProblem& problem) const override;
};

}  // namespace psoplan
