#pragma once
// psoplan planners: the paper's grid-line PSO and the interface every planner implements.
#include "psoplan/planner/grid_lines.h"
#include "psoplan/planner/margin_escape_plan.h"
#include "psoplan/planner/parameters.h"
#include "psoplan/planner/paper_planner.h"
#include "psoplan/planner/planner.h"
#include "psoplan/planner/pso_planner.h"
#include "psoplan/planner/random.h"
#include "psoplan/planner/solve.h"
#include "psoplan/planner/swarm_optimizer.h"
#include "psoplan/planner/visibility_planner.h"
