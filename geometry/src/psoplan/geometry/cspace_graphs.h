#pragma once
// Internal: the visibility graphs a ConfigurationSpace keeps for the planners, each created on
// first use (thread-safe) and owned by the C-space (they live as long as it does).
#include <array>
#include <cstdint>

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

// The cells that blocked a search's latest segments, the most recent first. A search tests
// many segments from one point (the start's tangents) or to one point (the legs to the goal),
// and most are blocked by the same few cells near it: those are tried first, before the index.
class RecentBlockers {
 public:
  static constexpr std::size_t kKept = 8;
  std::size_t size() const { return size_; }
  std::uint32_t operator[](std::size_t k) const { return cells_[k]; }
  // cell blocked a segment (k: where it was in the list, or size() if it was not)
  void blocked_by(std::uint32_t cell, std::size_t k) {
    if (k == size_) k = size_ < kKept ? size_++ : kKept - 1;
    for (; k > 0; --k) cells_[k] = cells_[k - 1];
    cells_[0] = cell;
  }

 private:
  std::array<std::uint32_t, kKept> cells_{};
  std::size_t size_ = 0;
};

// cs.segment_free(a, b), the same answer, trying `recent`'s cells first and noting the cell
// that blocks (any one cell that blocks ab decides it: not free).
bool segment_free(const ConfigurationSpace& cs, Point a, Point b, RecentBlockers& recent);

}  // namespace psoplan
