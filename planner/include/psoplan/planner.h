#pragma once
// psoplan planners, the public part: solve and validate, every planner's facts and parameters,
// the paper's grid lines, a plan's trace (its grid lines, convergence and swarm).
#include "psoplan/planner/grid_lines.h"
#include "psoplan/planner/parameters.h"
#include "psoplan/planner/plan_trace.h"
#include "psoplan/planner/solve.h"
#include "psoplan/planner/swarm_trace.h"
