#pragma once
// psoplan planners, the public part: solve and validate, every planner's facts and parameters,
// the paper's grid lines, a swarm's trace.
#include "psoplan/planner/grid_lines.h"
#include "psoplan/planner/parameters.h"
#include "psoplan/planner/solve.h"
#include "psoplan/planner/swarm_trace.h"
