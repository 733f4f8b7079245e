#include "psoplan/geometry/predicates.h"

#include "epick.h"

namespace psoplan {

int orientation(Point a, Point b, Point c) { return detail::orient(a, b, c); }

}  // namespace psoplan
