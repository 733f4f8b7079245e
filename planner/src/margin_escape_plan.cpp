#include "psoplan/planner/margin_escape_plan.h"

#include <optional>
#include <string>
#include <tuple>

#include "psoplan/geometry/margin_escape.h"

namespace psoplan {

PlanResult plan_with_margin_escape(const Planner& planner, const PlanProblem& problem,
                                   const ValidationProblem& truth) {
  const ConfigurationSpace& cs = *problem.cspace;
  PlanProblem inner = problem;
  for (auto [name, endpoint, other, free] : {std::tuple{"start", problem.start, problem.goal, &inner.start},
                                             std::tuple{"goal", problem.goal, problem.start, &inner.goal}}) {
    if (cs.point_free(endpoint)) continue;
    if (std::optional<Point> q = escape_point(cs, truth, endpoint, other)) {
      *free = *q;
      continue;
    }
    PlanResult refused;
    refused.reason = std::string(name) + " keeps distance >= r from every obstacle but lies inside "
                     "the k-gon C-space's margin (up to r(1/cos(pi/k) - 1) beyond r) with no exactly "
                     "valid way out of it; move it farther than r from the obstacles or use more disk sides";
    return refused;
  }
  PlanResult result = planner.plan(inner);
  if (result.status != PlanStatus::ok) return result;
  if (inner.start != problem.start) result.path.insert(result.path.begin(), problem.start);
  if (inner.goal != problem.goal) result.path.push_back(problem.goal);
  return result;
}

}  // namespace psoplan
