#pragma once
#include <vector>

#include "psoplan/geometry/primitives.h"

namespace psoplan::detail {

// The exact C-space: CGAL minkowski_sum_2 (Epeck) of every polygon with the k-gon, circles as
// their own k-gon of radius R + r, joined by Polygon_set_2. Rounded to nearest for output.
std::vector<Polygon> cspace_union(const std::vector<Obstacle>& obstacles, double robot_radius,
                                  int disk_sides);

// Test hook: true iff the union of the exactly grown convex pieces (what the cells contain) is
// the same point set as the minkowski_sum_2 union (exact symmetric difference is empty).
bool pieces_match_minkowski_sum(const std::vector<Obstacle>& obstacles, double robot_radius,
                                int disk_sides);

}  // namespace psoplan::detail
