#include "psoplan/geometry/margin_escape.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace psoplan {

std::optional<Point> escape_point(const ConfigurationSpace& cspace, const ValidationProblem& truth,
                                  Point p, Point toward) {
  const double r = truth.robot_radius;
  const int sides = cspace.options().disk_sides;
  if (cspace.point_free(p) || !(r > 0)) return std::nullopt;
  const double pi = 3.14159265358979323846;
  const double margin = r * (1 / std::cos(pi / sides) - 1);
  // directions, the one towards `toward` first, then by how far they turn from it
  const double heading = toward == p ? 0 : std::atan2(toward.y - p.y, toward.x - p.x);
  std::vector<double> turns;
  for (int k = 0; k < 32; ++k) turns.push_back(2 * pi * k / 32);
  std::stable_sort(turns.begin(), turns.end(), [&](double a, double b) {
    return std::abs(std::remainder(a, 2 * pi)) < std::abs(std::remainder(b, 2 * pi));
  });
  for (double d = 1.5 * margin + 4 * std::abs(r) * 0x1p-52; d <= 6 * r; d *= 2) {
    for (double turn : turns) {
      const Point q{p.x + d * std::cos(heading + turn), p.y + d * std::sin(heading + turn)};
      if (!acceptable_magnitude(q.x) || !acceptable_magnitude(q.y) || !cspace.point_free(q)) continue;
      ValidationProblem segment = truth;
      segment.start = p;
      segment.goal = q;
      if (validate_path(segment, {p, q}).valid) return q;
    }
  }
  return std::nullopt;
}

}  // namespace psoplan
