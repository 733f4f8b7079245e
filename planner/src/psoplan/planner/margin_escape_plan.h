#pragma once
// Planning when the start or goal lies in the K-gon's margin (valid for the true disk, blocked
// in the C-space; see geometry/margin_escape.h): plan between the free points escape_point
// finds, then put the endpoints back in front of and after the path.
#include "psoplan/geometry/path_validator.h"
#include "psoplan/planner/planner.h"

namespace psoplan {

// `truth` holds the true obstacles, radius and bounds. An endpoint with no way out gives
// no_path with the reason; otherwise the planner's result, with the endpoints put back.
PlanResult plan_with_margin_escape(const Planner& planner, const PlanProblem& problem,
                                   const ValidationProblem& truth);

}  // namespace psoplan
