#pragma once
// The reference for TangentGraph::partners: every circle and side a tangent leaves circle i's
// side to, by trying them all (tests of the pruned lists: regions, convex rings).
#include <cstdint>
#include <vector>

#include "psoplan/search/tangent_graph.h"

namespace psoplan::test {

inline std::vector<std::uint32_t> brute_partners(const TangentGraph& graph, std::size_t i, int side) {
  std::vector<std::uint32_t> all;
  Tangent t;
  for (std::size_t j = 0; j < graph.size(); ++j)
    for (int side_j : {-1, 1})
      if (j != i && disk_tangent(graph.circle(i), side, graph.circle(j), side_j, t))
        all.push_back(static_cast<std::uint32_t>(j << 1 | (side_j > 0)));
  return all;
}

}  // namespace psoplan::test
