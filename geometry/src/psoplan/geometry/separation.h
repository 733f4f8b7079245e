#pragma once
// A proof that no path joins two points: a closed polygon every point of which is strictly
// blocked (closer than r to an obstacle, or outside the free box), winding round one point and
// not the other, decided exactly. Internal: solve() uses it to tell `no_path` from `not_found`.
#include <cstddef>
#include <optional>
#include <vector>

#include "psoplan/geometry/configuration_space.h"

namespace psoplan {

struct Separation {
  std::vector<Point> curve;             // closed (the last point joins the first)
  std::vector<std::size_t> obstacles;   // the obstacles it runs through, ascending, each once
  bool bounds = false;                  // it runs outside the free box too
};

// The blockers: each convex piece grown by r (an open convex set), each circle grown by r, and
// the four open half-planes outside the free box. Two that meet share a witness point strictly
// inside both; each blocker has an anchor inside it. A cycle of blockers whose path (anchor,
// witness, anchor, ...) crosses the segment from start to goal an odd number of times is a closed
// curve inside the blocked set that separates them; its winding numbers round start and goal are
// then checked exactly. nullopt: none found (r = 0, or no such cycle: the points may still be
// apart).
std::optional<Separation> separating_curve(const ConfigurationSpace& cs, Point start, Point goal);

}  // namespace psoplan
