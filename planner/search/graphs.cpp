#include "psoplan/search/graphs.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "psoplan/geometry/path_validator.h"

namespace psoplan {
namespace {

// The slots' keys (one type each, so only the tangent graphs need two)
constexpr int kGrownCircles = 0, kTrueCircles = 1;

// Each obstacle's convex pieces, for the circles' certificates.
std::vector<std::vector<ConvexPiece>> convex_pieces(const ConfigurationSpace& cs) {
  std::vector<std::vector<ConvexPiece>> pieces(cs.obstacles().size());
  const std::vector<ConvexCell>& cells = cs.cells();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const ConvexCell& cell = cells[i];
    if (cell.piece.empty()) continue;
    ConvexPiece p{&cell.piece, {INFINITY, INFINITY, -INFINITY, -INFINITY}, piece_edges(cs, i)};
    for (Point q : cell.piece) extend(p.box, q);
    pieces[cell.obstacle].push_back(p);
  }
  return pieces;
}

std::unique_ptr<TangentGraph> make_tangent_graph(const ConfigurationSpace& cs, bool exact_radius) {
  double scale = cs.options().robot_radius;
  for (const Obstacle& o : cs.obstacles()) {
    Box b{INFINITY, INFINITY, -INFINITY, -INFINITY};
    extend(b, o);
    scale = std::max({scale, std::abs(b.xmin), std::abs(b.xmax), std::abs(b.ymin), std::abs(b.ymax)});
  }
  const double inflation = exact_radius ? 0 : std::ldexp(scale, -40);
  return std::make_unique<TangentGraph>(
      disk_circles(cs.obstacles(), convex_pieces(cs), cs.options().robot_radius, inflation, cs.free_box()),
      exact_segment_test(cs));
}

TangentGraph& grown_graph(const ConfigurationSpace& cs) {
  return cspace_cache<TangentGraph>(cs, kGrownCircles, [&cs] { return make_tangent_graph(cs, false); });
}

// How many tangents the graph's partner lists hold, from a sample of 64 circles' lists.
double estimated_tangents(const TangentGraph& graph) {
  const std::size_t n = graph.size(), step = std::max<std::size_t>(1, n / 64);
  std::size_t sampled = 0, entries = 0;
  for (std::size_t i = 0; i < n; i += step, ++sampled)
    entries += graph.partners(i, -1).size() + graph.partners(i, 1).size();
  return sampled ? double(entries) * n / sampled : 0;
}

// Tangents tested when a world is prepared, at most (about 0.5 us each on one core): beyond,
// on large open maps where the lists grow with the square of the circles, the file keeps the
// cells only and searches test tangents as they meet them, as without a prepared world.
constexpr double kTangentBudget = 16e6;

}  // namespace

bool searches_tangents(const ConfigurationSpace& cs) {
  const CSpaceOptions& o = cs.options();
  if (o.cspace != CSpaceModel::disk) return false;
  return o.robot_radius > 0 || std::any_of(cs.obstacles().begin(), cs.obstacles().end(), [](const Obstacle& ob) {
           return ob.kind == Obstacle::Kind::circle;
         });
}

const CornerGraph& corner_graph_of(const ConfigurationSpace& cs) {
  return cspace_cache<CornerGraph>(cs, 0, [&cs] {
    const ExactSegmentTest test = exact_segment_test(cs);
    // where the corners' shortest path is the optimum claimed (the K-gon, or a point robot among
    // polygons), its touching corners pair freely (corner_graph.h); on the true disk's C-space
    // (sipp's graph, the tangent search's fallback, neither claiming an optimum) they keep the
    // bitangent rule: its grown cells' collinear edges touch everywhere on a grid map
    return std::make_unique<CornerGraph>(
        cs.corners(), [test](Point a, Point b) { return test(a, b, nullptr, nullptr); },
        searches_tangents(cs) ? std::vector<char>{} : touching_corners(cs));
  });
}

const TangentGraph& tangent_graph_of(const ConfigurationSpace& cs, bool exact_radius) {
  if (!exact_radius) return grown_graph(cs);
  return cspace_cache<TangentGraph>(cs, kTrueCircles, [&cs] { return make_tangent_graph(cs, true); });
}

std::string prepared_tangents_bytes(const ConfigurationSpace& cs, unsigned threads) {
  if (!searches_tangents(cs)) return "";
  const TangentGraph& graph = tangent_graph_of(cs);
  if (estimated_tangents(graph) > kTangentBudget) return "";
  return id_lists_bytes(graph.free_partner_ids(threads));
}

void adopt_prepared_tangents(const ConfigurationSpace& cs, std::string_view bytes) {
  if (bytes.empty()) return;
  const std::vector<std::vector<std::uint32_t>> free = id_lists_from_bytes(bytes, "tangents");
  grown_graph(cs).adopt_free_partners(free);  // ids that name no tangent are refused here
}

}  // namespace psoplan
