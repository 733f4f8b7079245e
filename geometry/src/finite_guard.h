#pragma once
// Internal: the guard in front of GMP in the timed code. Converting a double that is not finite
// to a rational aborts the process (GMP raises SIGFPE); the library's input checks keep such
// numbers out (speeds within [1e-100, 1e150], times within 1e300: motion.h), so one arriving
// here is a bug upstream. It is thrown as std::domain_error naming the number, which solve
// turns into status internal_error, instead of a signal.
#include <cmath>
#include <stdexcept>
#include <string>

#include "psoplan/geometry/number_text.h"
#include "psoplan/geometry/primitives.h"

namespace psoplan {

inline void require_finite(double v, const char* what) {
  if (!std::isfinite(v))
    throw std::domain_error(std::string("a number that is not finite reached the exact timed test: ") + what + " " +
                            shortest_text(v));
}
inline void require_finite(Point p, const char* what) {
  require_finite(p.x, what);
  require_finite(p.y, what);
}

}  // namespace psoplan
