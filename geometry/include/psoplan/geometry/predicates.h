#pragma once
// Exact predicates on double points (CGAL's filtered kernel behind a plain interface).
#include "psoplan/geometry/primitives.h"

namespace psoplan {

// Sign of the orientation of (a, b, c), exactly: +1 left turn, -1 right turn, 0 collinear.
int orientation(Point a, Point b, Point c);

}  // namespace psoplan
