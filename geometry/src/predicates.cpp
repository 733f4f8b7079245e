#include "psoplan/geometry/predicates.h"

#include "epick.h"

namespace psoplan {

int orientation_exact(Point a, Point b, Point c) {
  return static_cast<int>(CGAL::orientation(detail::to_cgal(a), detail::to_cgal(b), detail::to_cgal(c)));
}

}  // namespace psoplan
