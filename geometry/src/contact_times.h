#pragma once
// Internal: the exact times a moving obstacle's violation begins and ends within one piece of a
// timed path (timed_validator.cpp), for the report's time interval.
#include <string>
#include <utility>

#include "psoplan/geometry/primitives.h"
#include "rational.h"

namespace psoplan {

// The robot seen from the obstacle moves from q0 at t0 to q1 at t1 (t0 <= t1, rationals): the
// infimum and supremum of the times in [t0, t1] at which it is closer than r to `shape` (as
// written), written exactly: a fraction "p/q", or "p/q - sqrt(p/q)" / "p/q + sqrt(p/q)" (each
// feature's distance is a quadratic in t, so its times are the roots a ± sqrt(d) of rational a,
// d). When several features meet the robot, the earliest (latest) is chosen by comparing their
// times exactly. Call only for a piece that violates (else the strings are empty).
std::pair<std::string, std::string> exact_contact_times(const Obstacle& shape, double r, const rational::QPoint& q0,
                                                        const rational::QPoint& q1, const rational::Q& t0,
                                                        const rational::Q& t1);

// Is p strictly inside a polygon obstacle (inside an outer ring, in none of its holes)? Exact.
bool inside_shape(const Obstacle& shape, const rational::QPoint& p);

}  // namespace psoplan
