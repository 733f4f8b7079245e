#pragma once
// What a swarm did, for figures (psoplan plan --swarm-svg / --swarm-strip): a few particles and
// gbest, iteration by iteration, as points and paths in the world: part of a PlanTrace
// (plan_trace.h), recorded only when it asks (record_swarm); else the swarm does no extra work.
#include <cstddef>
#include <vector>

#include "psoplan/geometry/primitives.h"

namespace psoplan {

struct SwarmSnapshot {
  int stage = 0;      // the paper's planner: the grid line (from 0); pso: 0
  int iteration = 0;  // 0 .. iterations - 1: the positions evaluated in that iteration
  // pso: each kept particle's whole path; paper: each kept particle's candidate point (a path
  // of one point) on the stage's grid line
  std::vector<std::vector<Point>> particles;
  // gbest after the iteration: pso its path; paper the path so far ending at gbest's point
  std::vector<Point> best;
};

// Why a planner ran no swarm (its snapshots are then empty): only length counts and the guide
// route is a straight segment, or proven optimal (pso's swarm_on_optimal_guide runs it anyway);
// or the guide bends more than kMaxSwarmLines times (round a polygon of many vertices: a swarm
// of that many dimensions could not improve it, and one iteration would take seconds).
enum class SwarmSkip { none, straight_guide, optimal_guide, long_guide };
inline constexpr std::size_t kMaxSwarmLines = 4096;

struct SwarmTrace {
  int keep = 12;          // how many particles to keep (the first ones)
  bool per_line = false;  // set by the paper's planner: one swarm per grid line (stage)
  SwarmSkip skipped = SwarmSkip::none;  // set by pso when it ran no swarm
  std::vector<SwarmSnapshot> snapshots;
};

}  // namespace psoplan
