#pragma once
// Internal: pso on a world with moving obstacles (called by PsoPlanner::plan).
#include "psoplan/planner/planner.h"
#include "psoplan/planner/pso_planner.h"

namespace psoplan {

// The paper's idea taken where its future work points: a particle holds the waypoints'
// offsets along grid lines across a guide route and, per segment, a wait at its start and a
// speed (a fraction of the top speed); its cost is the arrival time (or the length, with
// minimise_length), feasibility first. The guide is sipp's earliest-arrival route, whose own
// timing is particle 0, so the swarm starts from it and can only return something as good:
// waiting less, or leaving the graph's places (a detour, a wait off the corners).
PlanResult plan_timed_pso(const PsoParameters& p, const PlanProblem& problem);

}  // namespace psoplan
