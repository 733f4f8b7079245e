// Fuzz target: `validate`. Input: a radius on the first line, a polygon file, a line "---", a
// LINESTRING. For r > 0 the verdict must equal the independent gmpxx judge's
// (tests/reference_check.h), and validate's on the same points as a CurvedPath: a disagreement
// is a bug (trap).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "psoplan/geometry.h"
#include "psoplan/io.h"
#include "psoplan/planner/solve.h"
#include "reference_check.h"

using namespace psoplan;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t line = text.find('\n'), split = text.find("\n---\n");
  if (line == std::string::npos || split == std::string::npos || split < line) return 0;
  std::vector<Obstacle> obstacles;
  std::vector<Point> path;
  double r = 0;
  try {
    std::size_t used = 0;
    r = std::stod(text.substr(0, line), &used);
    if (!std::isfinite(r) || r < 0 || !acceptable_magnitude(r)) return 0;
    obstacles = parse_polygon_file("fuzz.wkt", text.substr(line + 1, split - line - 1));
    path = parse_path_file("fuzz-path.wkt", text.substr(split + 5));
  } catch (...) {  // std::stod's own errors, and bad input: not what this target judges
    return 0;
  }
  std::size_t vertices = 0;
  for (const Obstacle& o : obstacles)
    for (const Polygon& p : o.polygons) {
      vertices += p.outer.size();
      for (const Ring& h : p.holes) vertices += h.size();
    }
  if (vertices > 200 || path.size() > 50) return 0;
  WorldOptions options;
  options.robot_radius = r;
  const World world(std::move(obstacles), options);
  const ValidationResult v = validate(world, {path.front(), path.back()}, path);
  if (r > 0 && v.valid != psoplan::test::reference_check(world.obstacles(), r, path).valid) __builtin_trap();
  // the same polyline as a curve without arcs: the curve judge's verdict must be the same
  CurvedPath curve;
  for (Point p : path) curve.push_back({p});
  if (validate(world, {path.front(), path.back()}, curve).valid != v.valid) __builtin_trap();
  return 0;
}
