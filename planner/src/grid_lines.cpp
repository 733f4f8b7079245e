#include "psoplan/planner/grid_lines.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace psoplan {
namespace {

// The s-range where origin + s * dir stays within [lo, hi] along one axis.
void clip_axis(double origin, double dir, double lo, double hi, double& s_lo, double& s_hi) {
  if (dir == 0) {
    if (origin < lo || origin > hi) s_lo = 1, s_hi = 0;
    return;
  }
  double a = (lo - origin) / dir, b = (hi - origin) / dir;
  s_lo = std::max(s_lo, std::min(a, b));
  s_hi = std::min(s_hi, std::max(a, b));
}

}  // namespace

GridLine clipped_line(Point origin, Point direction, const Box& clip) {
  GridLine line;
  line.origin = origin;
  line.direction = direction;
  line.lo = -std::numeric_limits<double>::infinity();
  line.hi = std::numeric_limits<double>::infinity();
  clip_axis(origin.x, direction.x, clip.xmin, clip.xmax, line.lo, line.hi);
  clip_axis(origin.y, direction.y, clip.ymin, clip.ymax, line.lo, line.hi);
  return line;
}

std::vector<GridLine> make_grid_lines(Point start, Point goal, int n, const Box& clip) {
  std::vector<GridLine> lines;
  const double dx = goal.x - start.x, dy = goal.y - start.y;
  const double length = std::hypot(dx, dy);
  if (length == 0 || n <= 0) return lines;
  const Point normal{-dy / length, dx / length};
  for (int i = 1; i <= n; ++i) {
    const double t = static_cast<double>(i) / (n + 1);  // eq. 6: n + 1 equal parts
    lines.push_back(clipped_line({start.x + t * dx, start.y + t * dy}, normal, clip));
  }
  return lines;
}

Box grid_clip_box(Point start, Point goal, const std::optional<Box>& free_box,
                  const std::optional<Box>& cspace_extent) {
  if (free_box) return *free_box;
  Box b{std::min(start.x, goal.x), std::min(start.y, goal.y), std::max(start.x, goal.x),
        std::max(start.y, goal.y)};
  if (cspace_extent) extend(b, *cspace_extent);
  double margin = 0.1 * std::max({b.xmax - b.xmin, b.ymax - b.ymin, 1e-9});
  return {b.xmin - margin, b.ymin - margin, b.xmax + margin, b.ymax + margin};
}

}  // namespace psoplan
