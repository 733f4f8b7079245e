#include "guide_grid.h"

#include <algorithm>
#include <cmath>

#include "psoplan/geometry/predicates.h"

namespace psoplan {
namespace {

// Where the grid lines cross the guide: one at every bend (along the bisector's normal), the
// rest spread over the guide's segments in proportion to their length.
std::vector<GridLine> guide_lines(const std::vector<Point>& guide, int wanted, const Box& clip,
                                  double half_width) {
  const std::size_t bends = guide.size() - 2;
  const std::size_t extra = wanted > static_cast<int>(bends) ? wanted - bends : 0;
  const double total = path_length(guide);
  auto unit_normal = [](Point a, Point b) {
    double l = distance(a, b);
    return Point{-(b.y - a.y) / l, (b.x - a.x) / l};
  };
  std::vector<GridLine> lines;
  auto add = [&](Point origin, Point dir) {
    // guide points are free, hence inside the clip box: the clipped line holds s = 0
    GridLine g = clipped_line(origin, dir, clip);
    g.lo = std::min(std::max(g.lo, -half_width), 0.0);
    g.hi = std::max(std::min(g.hi, half_width), 0.0);
    lines.push_back(g);
  };
  for (std::size_t s = 0; s + 1 < guide.size(); ++s) {
    Point a = guide[s], b = guide[s + 1];
    if (s > 0) {  // the bend at a; +s points away from the inside of the turn
      Point n1 = unit_normal(guide[s - 1], a), n2 = unit_normal(a, b);
      double side = orientation(guide[s - 1], a, b) > 0 ? -1 : 1;
      Point m{side * (n1.x + n2.x), side * (n1.y + n2.y)};
      double l = std::hypot(m.x, m.y);
      add(a, l > 1e-12 ? Point{m.x / l, m.y / l} : n2);
    }
    int k = total > 0 ? static_cast<int>(std::lround(extra * distance(a, b) / total)) : 0;
    for (int j = 1; j <= k; ++j) {
      double t = static_cast<double>(j) / (k + 1);
      add({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}, unit_normal(a, b));
    }
  }
  return lines;
}

}  // namespace

// The swarm searches a band around the guide: wide enough to trade length for clearance,
// narrow enough that a random particle is not hopelessly infeasible.
GuideGrid grid_across(const PlanProblem& problem, const std::vector<Point>& route, int waypoints) {
  const ConfigurationSpace& cs = *problem.cspace;
  const Box clip = grid_clip_box(problem.start, problem.goal, cs.free_box(), cs.extent());
  const double spacing = path_length(route) / (std::max(waypoints, 1) + 1);
  GuideGrid grid{problem.start, problem.goal,
                 guide_lines(route, waypoints, clip, std::max(4 * cs.options().robot_radius, spacing)), {}};
  for (const GridLine& l : grid.lines) grid.on_guide.push_back(l.hi > l.lo ? -l.lo / (l.hi - l.lo) : 0);
  return grid;
}

void trace_swarm_run(PlanTrace& trace, const GuideGrid& grid, const std::vector<Score>& history) {
  trace.grid_lines = grid.lines;
  trace.convergence.clear();
  for (const Score& sc : history) trace.convergence.push_back(sc.feasible() ? sc.cost : std::nan(""));
}

}  // namespace psoplan
