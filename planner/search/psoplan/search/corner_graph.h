#pragma once
// The visibility graph of the C-space's corners, kept to bitangent pairs and built lazily.
//
// A shortest path bends only at corners, and only where both of its edges there are tangent
// (the line leaves every cell at the corner on one side). So the graph keeps a pair of corners
// only when the line through them is tangent at both ends; a corner's partners are found on its
// first use (a k-d tree over the corners skips the regions its tangent cones miss), and an
// edge's exact segment test runs on its first use. Both are kept for every later query on the
// same C-space: a batch of queries on one map pays for each corner and edge once.
// Thread-safe; no answer depends on what was computed before.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "psoplan/geometry/configuration_space.h"

namespace psoplan {

class CornerGraph {
 public:
  // Usually made by corner_graph_of(cspace) (cspace_graphs.h); segment_free is the C-space's exact test.
  // `corners` is used in place: it must outlive the graph (the C-space owns both).
  // touching (one per corner, or empty: none): the corners on the cells of two obstacles
  // (touching_corners, cspace_internals.h).
  CornerGraph(const std::vector<ConfigurationSpace::Corner>& corners,
              std::function<bool(Point, Point)> segment_free, std::vector<char> touching = {});
  ~CornerGraph();
  CornerGraph(const CornerGraph&) = delete;
  CornerGraph& operator=(const CornerGraph&) = delete;

  std::size_t size() const;  // number of corners
  Point point(std::size_t corner) const;

  // Corners w such that the line from `corner` to w is tangent at both ends, ascending. At a
  // touching corner the line need only leave freely (enter none of the corner's cells): where
  // obstacles touch (a point robot between them, a seam between two that share an edge), the free
  // space is pinched to the point or the seam, and a shortest path may bend there in any
  // direction that is free (into the seam, through the point). The graph so holds every shortest
  // path that bends at corners: its optimum is the true one.
  const std::vector<std::uint32_t>& partners(std::size_t corner) const;
  // Exact: is the segment from `corner` to its k-th partner free? Tested once, then kept.
  bool visible(std::size_t corner, std::size_t k) const;
  // Is the line from `corner` towards p tangent at the corner? (Exact.)
  bool tangent_at(std::size_t corner, Point p) const;
  // Every corner whose line towards p is tangent at that corner (start and goal edges).
  void tangent_towards(Point p, std::vector<std::uint32_t>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace psoplan
