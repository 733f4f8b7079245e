#include "psoplan/planner/visibility_planner.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/astar_search.hpp>
#include <chrono>
#include <cmath>
#include <map>

#include "psoplan/geometry/predicates.h"

namespace psoplan {
namespace {

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                    boost::property<boost::edge_weight_t, double>>;
using Vertex = Graph::vertex_descriptor;

double distance(Point a, Point b) { return std::hypot(b.x - a.x, b.y - a.y); }

// A graph node: a free cell vertex (with its neighbours in every cell it is a vertex of), or
// the start or goal (no neighbours: never pruned).
struct Node {
  Point p;
  std::vector<std::pair<Point, Point>> corners;  // (previous, next) in each cell
};

// The line from v towards w leaves every cell at v on one side. A shortest path bends only at
// vertices where both its edges are tangent this way, so other edges can be left out.
bool tangent(const Node& v, Point w) {
  for (const auto& [prev, next] : v.corners)
    if (orientation(v.p, w, prev) * orientation(v.p, w, next) < 0) return false;
  return true;
}

std::vector<Node> collect_nodes(const PlanProblem& problem) {
  std::vector<Node> nodes{{problem.start, {}}, {problem.goal, {}}};
  std::map<std::pair<double, double>, std::size_t> index;
  for (const ConvexCell& cell : problem.cspace->cells()) {
    const std::size_t n = cell.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point v = cell.vertices[i];
      auto [it, fresh] = index.try_emplace({v.x, v.y}, nodes.size());
      if (fresh) nodes.push_back({v, {}});
      nodes[it->second].corners.emplace_back(cell.vertices[(i + n - 1) % n], cell.vertices[(i + 1) % n]);
    }
  }
  std::vector<Node> free{nodes[0], nodes[1]};
  for (std::size_t i = 2; i < nodes.size(); ++i)
    if (problem.cspace->point_free(nodes[i].p)) free.push_back(nodes[i]);
  return free;
}

struct GoalReached {};

class GoalVisitor : public boost::default_astar_visitor {
 public:
  explicit GoalVisitor(Vertex goal) : goal_(goal) {}
  void examine_vertex(Vertex u, const Graph&) const {
    if (u == goal_) throw GoalReached();
  }

 private:
  Vertex goal_;
};

}  // namespace

PlanResult VisibilityPlanner::plan(const PlanProblem& problem) const {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  const ConfigurationSpace& cs = *problem.cspace;
  const std::vector<Node> nodes = collect_nodes(problem);
  Graph g(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (std::size_t j = i + 1; j < nodes.size(); ++j) {
      if (!tangent(nodes[i], nodes[j].p) || !tangent(nodes[j], nodes[i].p)) continue;
      ++result.evaluations;
      if (cs.segment_free(nodes[i].p, nodes[j].p))
        boost::add_edge(i, j, distance(nodes[i].p, nodes[j].p), g);
    }

  const Point goal = problem.goal;
  std::vector<Vertex> predecessor(nodes.size());
  std::vector<double> cost(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) predecessor[i] = i;
  bool reached = false;
  try {
    boost::astar_search(
        g, 0, [&](Vertex v) { return distance(nodes[v].p, goal); },
        boost::predecessor_map(predecessor.data()).distance_map(cost.data()).visitor(GoalVisitor(1)));
  } catch (const GoalReached&) {
    reached = true;
  }
  if (reached) {
    std::vector<Point> reversed;
    for (Vertex v = 1;; v = predecessor[v]) {
      reversed.push_back(nodes[v].p);
      if (v == 0) break;
    }
    result.path.assign(reversed.rbegin(), reversed.rend());
    result.status = PlanStatus::ok;
  } else {
    result.reason = "the goal is not reachable from the start in the C-space";
  }
  result.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace psoplan
