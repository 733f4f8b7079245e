#pragma once
// Internal: the visibility graphs a search keeps per C-space, each made on first use
// (thread-safe) and held in the C-space's cache slots (cspace_internals.h): they live as long
// as it does, and every query on it shares them. Also a search's cache of the cells that
// blocked its latest segments, and a prepared world's byte form of the tested tangents.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "psoplan/geometry/configuration_space.h"
#include "psoplan/geometry/cspace_internals.h"
#include "psoplan/search/corner_graph.h"
#include "psoplan/search/tangent_graph.h"

namespace psoplan {

// Does the visibility planner search the true disk's tangent graph on this C-space (model disk,
// and a robot of radius r > 0 or some circle obstacle)? Else the corners' graph is its search,
// and the corners' shortest path its optimum.
bool searches_tangents(const ConfigurationSpace& cs);

// The bitangent visibility graph of cs.corners(), filled lazily by the queries that use it.
const CornerGraph& corner_graph_of(const ConfigurationSpace& cs);
// The true disk's tangent graph, on circles grown by 2^-40 of the obstacles' coordinate scale;
// with `exact_radius`, on the true circles (for passages exactly 2r wide, where the grown
// circles leave no room).
const TangentGraph& tangent_graph_of(const ConfigurationSpace& cs, bool exact_radius = false);

// The true disk's tangent graph with every tangent tested exactly, once (on `threads` threads):
// which are free, as bytes, a prepared world's second payload. Empty unless the model is disk
// and the robot a disk (r > 0) or some obstacle a circle (the graph the visibility planner
// searches), or the graph is too large to test whole.
std::string prepared_tangents_bytes(const ConfigurationSpace& cs, unsigned threads);
// Takes prepared_tangents_bytes() of a C-space made from the same obstacles and options (the
// prepared world's fingerprint checks that), before the first search: searches then offer free
// tangents only and test none. Throws std::invalid_argument for malformed bytes.
void adopt_prepared_tangents(const ConfigurationSpace& cs, std::string_view bytes);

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
  // test(a, b, round, ...) trying these cells first, and noting the one that blocks (any one
  // cell that blocks ab decides it: not free)
  bool segment_free(const ExactSegmentTest& test, Point a, Point b, const DiskCircle* round = nullptr) {
    CellsFirst first{cells_.data(), size_};
    if (test(a, b, round, &first)) return true;
    if (first.found) blocked_by(first.blocker, first.blocker_at);
    return false;
  }

 private:
  std::array<std::uint32_t, kKept> cells_{};
  std::size_t size_ = 0;
};

}  // namespace psoplan
