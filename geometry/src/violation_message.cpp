// How a violation is worded (Violation::message, validation.h), for every judge's report: the
// polyline and curve judges' and the timed validator's. Apart from them because it judges
// nothing: it only reads a Violation.
#include <cmath>
#include <cstdio>
#include <string>

#include "psoplan/geometry/number_text.h"
#include "psoplan/geometry/validation.h"

namespace psoplan {
namespace {

// "ends at (3, 2.999), not at the goal (3, 3), 0.001 away": both points, to the last bit.
std::string endpoint_mismatch(Point at, Point expected, const char* verb, const char* what) {
  char b[256];
  std::snprintf(b, sizeof b, "%s at (%.17g, %.17g), not at the %s (%.17g, %.17g), %.17g away", verb, at.x,
                at.y, what, expected.x, expected.y, std::hypot(at.x - expected.x, at.y - expected.y));
  return b;
}

// "(2.5, 1)": a point rounded for reading (12 significant digits).
std::string rounded_point(Point p) {
  char b[64];
  std::snprintf(b, sizeof b, "(%.12g, %.12g)", p.x, p.y);
  return b;
}

// "segment 3" in a polyline; "piece 3 (arc)" in a curve, whose pieces are counted instead.
std::string piece_name(const Violation& v, const char* polyline_word) {
  if (!v.curve) return polyline_word + (" " + std::to_string(v.segment));
  return "piece " + std::to_string(v.segment) + (v.arc ? " (arc)" : " (segment)");
}

}  // namespace

std::string Violation::message(const std::string& obstacle_name) const {
  switch (kind) {
    case Kind::start_mismatch: return "the path " + endpoint_mismatch(path_end, expected, "begins", "start");
    case Kind::goal_mismatch: return "the path " + endpoint_mismatch(path_end, expected, "ends", "goal");
    case Kind::out_of_bounds: return piece_name(*this, "vertex") + " puts the disk outside the bounds by " + shortfall;
    case Kind::obstacle: {
      const std::string name = obstacle_name.empty() ? "obstacle " + std::to_string(obstacle) : obstacle_name;
      if (crosses)
        return piece_name(*this, "segment") + " crosses " + name +
               (starts_inside ? ", starting inside it at " : ", entering it at ") + rounded_point(entry);
      return piece_name(*this, "segment") + " comes closer than r to " + name + ": squared-distance shortfall " +
             shortfall;
    }
    case Kind::bad_arc: return "piece " + std::to_string(segment) + ": " + fault;
    case Kind::bad_timing: return fault;
    case Kind::too_fast: {
      std::string m = "segment " + std::to_string(segment) + " " + fault;
      for (const Violation& v : also) m += "; also " + v.message();
      return m;
    }
    case Kind::moving_obstacle: {
      const std::string name = obstacle_name.empty() ? "moving obstacle " + std::to_string(obstacle) : obstacle_name;
      // the interval's ends as they are (rounded outward): 12 digits could round them inward
      const std::string who = at_goal ? "staying at the goal after arriving, the robot" : "segment " + std::to_string(segment);
      return who + " comes closer than r to " + name + " between t = " +
             shortest_text(time_from) + " and t = " + shortest_text(time_to) + ": squared-distance shortfall " +
             shortfall;
    }
  }
  return "";
}

}  // namespace psoplan
