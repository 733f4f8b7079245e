#pragma once
// Internal: the visibility graphs a ConfigurationSpace keeps for the planners, each created on
// first use (thread-safe) and owned by the C-space (they live as long as it does).
#include "psoplan/geometry/configuration_space.h"
#include "psoplan/geometry/corner_graph.h"
#include "psoplan/geometry/tangent_graph.h"

namespace psoplan {

// The bitangent visibility graph of cs.corners(), filled lazily by the queries that use it.
const CornerGraph& corner_graph_of(const ConfigurationSpace& cs);
// The true disk's tangent graph, on circles grown by 2^-40 of the obstacles' coordinate scale;
// with `exact_radius`, on the true circles (for passages exactly 2r wide, where the grown
// circles leave no room).
const TangentGraph& tangent_graph_of(const ConfigurationSpace& cs, bool exact_radius = false);

}  // namespace psoplan
