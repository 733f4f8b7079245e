#pragma once
// The exact validator's verdict on a path (see solve.h: validate, and path_validator.h).
#include <cstddef>
#include <optional>
#include <string>

#include "psoplan/geometry/primitives.h"

namespace psoplan {

struct Violation {
  enum class Kind { start_mismatch, goal_mismatch, out_of_bounds, obstacle };
  Kind kind = Kind::obstacle;
  std::size_t segment = 0;   // index of the offending segment (vertex index for bounds)
  std::size_t obstacle = 0;  // index in the obstacle list (kind == obstacle)
  std::string shortfall;     // r^2 (or (R+r)^2) minus the squared distance, as a decimal
  std::string shortfall_exact;  // the same as an exact fraction p/q
  Point path_end, expected;  // start/goal mismatch: the path's end point and the one it must equal
  // `obstacle_name` (optional) names the obstacle, e.g. "obstacle 3 (file.wkt:4)".
  std::string message(const std::string& obstacle_name = "") const;
};

struct ValidationResult {
  bool valid = false;
  std::optional<Violation> violation;  // the first one found, in segment order
  double length = 0;                   // Euclidean length, rounded to double
  double clearance = 0;  // min distance from the path to any obstacle's surface (rounded)
  bool has_clearance = false;  // false when there are no obstacles
};

}  // namespace psoplan
