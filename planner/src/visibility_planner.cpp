#include "psoplan/planner/visibility_planner.h"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>

#include "psoplan/geometry/predicates.h"

namespace psoplan {
namespace {

// sqrt, not hypot: this runs for every corner at every expansion (coordinates stay <= 1e150)
double fast_distance(Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  return std::sqrt(dx * dx + dy * dy);
}

using Corner = ConfigurationSpace::Corner;

// The line from v towards w leaves every cell at v on one side. A shortest path bends only at
// vertices where both its edges are tangent this way, so other edges can be left out.
bool tangent(const Corner& v, Point w) {
  for (const auto& [prev, next] : v.neighbours)
    if (orientation(v.p, w, prev) * orientation(v.p, w, next) < 0) return false;
  return true;
}

// A* over the visibility graph without building it, testing edges lazily. Expanding u gives
// every corner w that is tangent at both ends a tentative cost g(u) + |uw| (no segment test
// yet) when that improves w. Only when w is taken from the
// queue is its edge tested exactly; if it is blocked, w's best parent among the expanded nodes
// is found by testing them in order of cost. The Euclidean heuristic is consistent, so a node's
// cost is final when it is taken with a free edge, and the goal's is the optimum.
struct LazyAStar {
  const ConfigurationSpace& cs;
  std::vector<const Corner*> nodes;  // 0 start, 1 goal, then the corners
  long long& tests;

  bool visible(std::size_t a, std::size_t b) {
    ++tests;
    return cs.segment_free(nodes[a]->p, nodes[b]->p);
  }

  std::optional<std::vector<Point>> run() {
    const std::size_t n = nodes.size();
    const Point goal = nodes[1]->p;
    auto h = [&](std::size_t v) { return fast_distance(nodes[v]->p, goal); };
    auto d = [&](std::size_t a, std::size_t b) { return fast_distance(nodes[a]->p, nodes[b]->p); };
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> g(n, inf);
    std::vector<std::size_t> parent(n, n), expanded;
    std::vector<char> closed(n, 0);
    using Entry = std::pair<double, std::size_t>;  // (f, node)
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    g[0] = 0;
    parent[0] = 0;
    open.push({h(0), 0});
    while (!open.empty()) {
      auto [f, u] = open.top();
      open.pop();
      if (closed[u] || f != g[u] + h(u)) continue;  // stale
      if (u != 0 && !visible(parent[u], u)) {
        // the tentative edge is blocked: the best expanded parent whose edge is free, if any
        std::vector<std::pair<double, std::size_t>> options;
        for (std::size_t c : expanded)
          if (tangent(*nodes[c], nodes[u]->p) && tangent(*nodes[u], nodes[c]->p))
            options.push_back({g[c] + d(c, u), c});
        std::sort(options.begin(), options.end());
        g[u] = inf;
        for (const auto& [cost, c] : options)
          if (c != parent[u] && visible(c, u)) {
            g[u] = cost;
            parent[u] = c;
            break;
          }
        if (g[u] < inf) open.push({g[u] + h(u), u});
        continue;
      }
      closed[u] = 1;
      expanded.push_back(u);
      if (u == 1) break;
      const Corner& cu = *nodes[u];
      for (std::size_t w = 1; w < n; ++w) {
        if (closed[w]) continue;
        const double ng = g[u] + d(u, w);
        if (!(ng < g[w])) continue;  // (g[1] is tentative too: it cannot prune)
        if (!tangent(cu, nodes[w]->p) || !tangent(*nodes[w], cu.p)) continue;
        g[w] = ng;
        parent[w] = u;
        open.push({ng + h(w), w});
      }
    }
    if (!closed[1]) return std::nullopt;
    std::vector<Point> reversed;
    for (std::size_t v = 1;; v = parent[v]) {
      reversed.push_back(nodes[v]->p);
      if (v == 0) break;
    }
    return std::vector<Point>(reversed.rbegin(), reversed.rend());
  }
};

}  // namespace

// Local first, still exact: every vertex of a path of length <= L lies in the ellipse
// |s - v| + |v - g| <= L, so the search runs on the corners inside it. A path found with
// length <= L is the optimum; otherwise L grows (to the length found, or by 25 %) until the
// ellipse holds every corner.
PlanResult VisibilityPlanner::plan(const PlanProblem& problem) const {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  const Corner start{problem.start, {}}, goal{problem.goal, {}};
  const std::vector<Corner>& corners = problem.cspace->corners();
  auto through = [&](Point p) { return fast_distance(problem.start, p) + fast_distance(p, problem.goal); };
  double farthest = 0;
  for (const Corner& c : corners) farthest = std::max(farthest, through(c.p));
  const double direct = fast_distance(problem.start, problem.goal);
  double limit = std::max(1.05 * direct, direct + 1e-9);
  for (;;) {
    const bool everything = limit >= farthest;
    LazyAStar search{*problem.cspace, {&start, &goal}, result.evaluations};
    // the 1e-12 slack keeps rounding in the sum from dropping a corner that belongs inside
    for (const Corner& c : corners)
      if (everything || through(c.p) <= limit * (1 + 1e-12)) search.nodes.push_back(&c);
    std::optional<std::vector<Point>> path = search.run();
    if (path && (everything || path_length(*path) <= limit)) {
      result.path = *path;
      result.status = PlanStatus::ok;
      break;
    }
    if (everything) {
      result.reason = "the goal is not reachable from the start in the C-space";
      break;
    }
    // growth by 1.25 measured against 2 and 1.12 on the Iron Harvest map: median 274 vs 434 and
    // 271 ms, p90 1.57 vs 1.74 and 2.15 s
    limit = path ? std::max(path_length(*path), limit * (1 + 1e-9)) : 1.25 * limit;
  }
  result.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace psoplan
