#pragma once
#include <string>
#include <vector>

#include "psoplan/geometry/primitives.h"

namespace psoplan::detail {

// The approximation bound handed to CGAL::approximated_offset_2 (dimensionless: it bounds the
// relative error of the square roots behind the offset edges' directions). The offset edges are
// replaced by tangent segments that lie OUTSIDE the true offset, at most about
// kDiskOffsetEps * (edge length + r) farther out; the arcs are the exact circles.
inline constexpr double kDiskOffsetEps = 1e-10;

// The C-space of the true disk of radius r: every polygon grown by the disk with
// CGAL::approximated_offset_2 (circle-segment traits, Epeck), circles as exact circles of
// radius R + r, all joined with General_polygon_set_2. It contains the true C-space (never
// smaller); r = 0 gives the obstacles themselves. Boundaries converted to curve rings (see
// CurvePolygon): consecutive arcs on one circle merged, arcs of more than 180 degrees split in
// two, coordinates rounded to double.
// A polygon whose slanted edges' lengths span more than 2^41 (where CGAL's offset would not end)
// is grown by a certified 64-gon instead, with a warning naming it. A strictly convex polygon of
// 64 vertices or more whose grown box meets no other obstacle's is its own component: its offset
// is drawn directly in doubles (arcs and offset edges, each point rounded once or twice),
// after CGAL's components.
struct DiskCSpaceUnion {
  std::vector<CurvePolygon> polygons;
  std::vector<std::string> warnings;  // what was drawn otherwise, one line each
};
DiskCSpaceUnion disk_cspace_union(const std::vector<Obstacle>& obstacles, double robot_radius);

}  // namespace psoplan::detail
