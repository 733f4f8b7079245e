#pragma once
// The paper's grid (its eq. 6 and Fig. 2): n lines perpendicular to the start-goal segment
// through the points that divide it into n + 1 equal parts.
#include <optional>
#include <vector>

#include "psoplan/geometry/primitives.h"

namespace psoplan {

struct GridLine {
  Point origin;     // the division point on the start-goal segment
  Point direction;  // unit normal to the segment
  double lo = 0, hi = 0;  // extent: origin + s * direction for s in [lo, hi]
  Point at(double s) const { return {origin.x + s * direction.x, origin.y + s * direction.y}; }
};

// The line origin + s * direction clipped to `clip`; lo > hi when it misses the box.
GridLine clipped_line(Point origin, Point direction, const Box& clip);

// Lines clipped to `clip`. A line that misses the box gets lo > hi.
std::vector<GridLine> make_grid_lines(Point start, Point goal, int n, const Box& clip);

// The box the grid is clipped to: the free box when the scenario has bounds, otherwise the
// bounding box of the C-space, start and goal, grown by 10 % of its larger side on every side.
Box grid_clip_box(Point start, Point goal, const std::optional<Box>& free_box,
                  const std::optional<Box>& cspace_extent);

}  // namespace psoplan
