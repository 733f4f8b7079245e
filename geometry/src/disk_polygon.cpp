#include "disk_polygon.h"

#include <CGAL/Gmpq.h>

#include <cmath>
#include <stdexcept>

namespace psoplan::detail {

// Is cross(a, b) > 0 and cross(a, b)^2 >= R^2 |b - a|^2 certainly, in plain doubles (R_up >= the
// exact R)? Each rounded quantity is within 2^-51 of its magnitude (u = 2^-53: a product or
// difference rounds once, the cross's difference of products once more), so bounds widened by
// 2^-48 hold; below 1e-100 (underflow near) and above 1e100 (the squares' overflow near) it does
// not answer. False: not certain.
bool edge_clears_disk_fast(Point a, Point b, double r_up) {
  const double cross = a.x * b.y - a.y * b.x;
  const double cross_lo = cross - 0x1p-48 * (std::abs(a.x * b.y) + std::abs(a.y * b.x));
  if (!(cross_lo > 1e-100 && cross_lo < 1e100) || !(r_up > 1e-100)) return false;
  const double dx = std::abs(b.x - a.x) * (1 + 0x1p-48), dy = std::abs(b.y - a.y) * (1 + 0x1p-48);
  const double lhs = cross_lo * cross_lo * (1 - 0x1p-48);
  const double rhs = r_up * r_up * (dx * dx + dy * dy) * (1 + 0x1p-46);
  return lhs >= rhs;
}

namespace {

// Every edge line at squared distance >= R^2 from the origin, and the polygon strictly convex
// around it: cross(q_i, q_{i+1})^2 >= R^2 |q_{i+1} - q_i|^2 with cross > 0. The plain-double
// filter first (the k-gons here clear the disk by 2^-40 of it, far above rounding); exact
// rationals when it is unsure.
bool contains_disk(const std::vector<Point>& q, const CGAL::Gmpq& radius, double r_up) {
  const CGAL::Gmpq r2 = radius * radius;
  for (std::size_t i = 0; i < q.size(); ++i) {
    Point a = q[i], b = q[(i + 1) % q.size()];
    if (edge_clears_disk_fast(a, b, r_up)) continue;
    CGAL::Gmpq ax(a.x), ay(a.y), bx(b.x), by(b.y);
    CGAL::Gmpq cross = ax * by - ay * bx;
    CGAL::Gmpq dx = bx - ax, dy = by - ay;
    if (cross <= 0 || cross * cross < r2 * (dx * dx + dy * dy)) return false;
  }
  return true;
}

}  // namespace

std::vector<Point> disk_polygon(double a, double b, int sides) {
  if (sides < 3) throw std::invalid_argument("disk polygon needs at least 3 sides");
  const CGAL::Gmpq radius = CGAL::Gmpq(a) + CGAL::Gmpq(b);
  if (radius == 0) return {Point{0, 0}};
  const double pi = std::acos(-1.0);
  // Circumradius of the regular k-gon whose inscribed circle has radius a + b; doubles round,
  // so grow it by a relative 2^-40 and retry until the exact check passes.
  double circumradius = (a + b) / std::cos(pi / sides);
  for (int attempt = 0; attempt < 64; ++attempt) {
    circumradius *= 1 + std::ldexp(1.0, -40 + attempt);
    std::vector<Point> q;
    for (int j = 0; j < sides; ++j) {
      double angle = (2 * j + 1) * pi / sides;
      q.push_back({circumradius * std::cos(angle), circumradius * std::sin(angle)});
    }
    if (contains_disk(q, radius, (a + b) * (1 + 0x1p-50))) return q;
  }
  throw std::logic_error("could not certify a disk polygon");
}

std::vector<Point> inscribed_disk_polygon(double a, double b, int sides) {
  if (sides < 3) throw std::invalid_argument("disk polygon needs at least 3 sides");
  const CGAL::Gmpq radius = CGAL::Gmpq(a) + CGAL::Gmpq(b);
  if (radius == 0) return {Point{0, 0}};
  const double pi = std::acos(-1.0);
  double reach = a + b;
  for (int attempt = 0; attempt < 64; ++attempt) {
    reach *= 1 - std::ldexp(1.0, -50 + attempt);
    std::vector<Point> q;
    bool inside = true;
    for (int j = 0; j < sides && inside; ++j) {
      const double angle = 2 * j * pi / sides;
      q.push_back({reach * std::cos(angle), reach * std::sin(angle)});
      const CGAL::Gmpq x(q.back().x), y(q.back().y);
      inside = x * x + y * y <= radius * radius;
    }
    if (inside) return q;
  }
  throw std::logic_error("could not certify an inscribed disk polygon");
}

}  // namespace psoplan::detail
