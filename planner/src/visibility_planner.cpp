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

using Corner = ConfigurationSpace::Corner;

// The line from v towards w leaves every cell at v on one side. A shortest path bends only at
// vertices where both its edges are tangent this way, so other edges can be left out.
bool tangent(const Corner& v, Point w) {
  for (const auto& [prev, next] : v.neighbours)
    if (orientation(v.p, w, prev) * orientation(v.p, w, next) < 0) return false;
  return true;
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

namespace {

struct Search {
  bool reached = false;
  std::vector<Point> path;
  double length = 0;
};

// A* over the visibility graph of `nodes` (0 = start, 1 = goal).
Search shortest(const std::vector<const Corner*>& nodes, const ConfigurationSpace& cs, long long& tests) {
  Graph g(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (std::size_t j = i + 1; j < nodes.size(); ++j) {
      if (!tangent(*nodes[i], nodes[j]->p) || !tangent(*nodes[j], nodes[i]->p)) continue;
      ++tests;
      if (cs.segment_free(nodes[i]->p, nodes[j]->p))
        boost::add_edge(i, j, distance(nodes[i]->p, nodes[j]->p), g);
    }
  const Point goal = nodes[1]->p;
  std::vector<Vertex> predecessor(nodes.size());
  std::vector<double> cost(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) predecessor[i] = i;
  Search s;
  try {
    boost::astar_search(
        g, 0, [&](Vertex v) { return distance(nodes[v]->p, goal); },
        boost::predecessor_map(predecessor.data()).distance_map(cost.data()).visitor(GoalVisitor(1)));
  } catch (const GoalReached&) {
    s.reached = true;
  }
  if (!s.reached) return s;
  std::vector<Point> reversed;
  for (Vertex v = 1;; v = predecessor[v]) {
    reversed.push_back(nodes[v]->p);
    if (v == 0) break;
  }
  s.path.assign(reversed.rbegin(), reversed.rend());
  s.length = cost[1];
  return s;
}

}  // namespace

// Exact and local: a path of length <= L has every vertex in the ellipse
// |s - v| + |v - g| <= L, so the search runs on the corners inside it; a path found with
// length <= L is the optimum, otherwise L grows (to the length found, or doubles) until the
// ellipse holds every corner.
PlanResult VisibilityPlanner::plan(const PlanProblem& problem) const {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  const ConfigurationSpace& cs = *problem.cspace;
  const std::vector<Corner>& corners = cs.corners();
  const Corner start{problem.start, {}}, goal{problem.goal, {}};
  const double direct = distance(problem.start, problem.goal);
  double farthest = 0;
  for (const Corner& c : corners)
    farthest = std::max(farthest, distance(problem.start, c.p) + distance(c.p, problem.goal));
  double limit = std::max(direct * 1.05, direct + 1e-9);
  for (;;) {
    const bool everything = limit >= farthest;
    std::vector<const Corner*> nodes{&start, &goal};
    for (const Corner& c : corners)
      // the 1e-12 slack keeps rounding in the sum from dropping a corner that belongs inside
      if (everything || distance(problem.start, c.p) + distance(c.p, problem.goal) <= limit * (1 + 1e-12))
        nodes.push_back(&c);
    Search s = shortest(nodes, cs, result.evaluations);
    if (s.reached && (s.length <= limit || everything)) {
      result.path = s.path;
      result.status = PlanStatus::ok;
      break;
    }
    if (everything) {
      result.reason = "the goal is not reachable from the start in the C-space";
      break;
    }
    limit = s.reached ? std::max(s.length, limit * 1.0000001) : std::max(2 * limit, direct + 1e-9);
  }
  result.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace psoplan
