#pragma once
// Internal: the filtered exact-predicates kernel on double coordinates.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "psoplan/geometry/predicates.h"
#include "psoplan/geometry/primitives.h"

namespace psoplan::detail {
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using EPoint = Epick::Point_2;
inline EPoint to_cgal(Point p) { return EPoint(p.x, p.y); }
// Exact orientation of (a, b, c): +1 left turn, -1 right turn, 0 collinear.
inline int orient(Point a, Point b, Point c) { return orientation(a, b, c); }
}  // namespace psoplan::detail
