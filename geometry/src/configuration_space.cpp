#include "psoplan/geometry/configuration_space.h"

#include <CGAL/Gmpq.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "convex_cells.h"
#include "cspace_union.h"
#include "disk_polygon.h"
#include "epick.h"

namespace psoplan {
namespace {
using detail::orient;

// Bounds shrunk by r, each side rounded inward so that a double inside it is exactly inside.
std::optional<Box> shrink_exactly(const Box& b, double r) {
  const double inf = std::numeric_limits<double>::infinity();
  auto lower = [&](double v) {
    double lo = v + r;
    if (CGAL::Gmpq(lo) < CGAL::Gmpq(v) + CGAL::Gmpq(r)) lo = std::nextafter(lo, inf);
    return lo;
  };
  auto upper = [&](double v) {
    double hi = v - r;
    if (CGAL::Gmpq(hi) > CGAL::Gmpq(v) - CGAL::Gmpq(r)) hi = std::nextafter(hi, -inf);
    return hi;
  };
  Box s{lower(b.xmin), lower(b.ymin), upper(b.xmax), upper(b.ymax)};
  if (s.xmin > s.xmax || s.ymin > s.ymax) return std::nullopt;
  return s;
}

bool inside_closed(const Box& b, Point p) {
  return b.xmin <= p.x && p.x <= b.xmax && b.ymin <= p.y && p.y <= b.ymax;
}

bool inside_open(const ConvexCell& c, Point p) {
  if (!(c.box.xmin < p.x && p.x < c.box.xmax && c.box.ymin < p.y && p.y < c.box.ymax))
    return false;
  const std::size_t n = c.vertices.size();
  for (std::size_t i = 0; i < n; ++i)
    if (orient(c.vertices[i], c.vertices[(i + 1) % n], p) <= 0) return false;
  return true;
}

// Separating-axis test against the cell's open interior: the segment misses it iff one of the
// cell's edge lines, or the segment's own line, weakly separates the two. All predicates exact.
bool meets_interior(const ConvexCell& c, Point a, Point b) {
  if (std::max(a.x, b.x) <= c.box.xmin || std::min(a.x, b.x) >= c.box.xmax ||
      std::max(a.y, b.y) <= c.box.ymin || std::min(a.y, b.y) >= c.box.ymax)
    return false;
  const std::size_t n = c.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    Point p = c.vertices[i], q = c.vertices[(i + 1) % n];
    if (orient(p, q, a) <= 0 && orient(p, q, b) <= 0) return false;
  }
  bool left = false, right = false;
  for (Point v : c.vertices) {
    int o = orient(a, b, v);
    left |= o > 0;
    right |= o < 0;
  }
  return left && right;
}

// Point robot: a seam's relative interior is inside its obstacle.
bool on_seam_interior(const detail::Seam& s, Point p) {
  if (orient(s.a, s.b, p) != 0 || p == s.a || p == s.b) return false;
  return std::min(s.a.x, s.b.x) <= p.x && p.x <= std::max(s.a.x, s.b.x) &&
         std::min(s.a.y, s.b.y) <= p.y && p.y <= std::max(s.a.y, s.b.y);
}

// Position along the seam's dominant axis; exact for collinear double points.
double along(const detail::Seam& s, Point p) {
  return std::abs(s.b.x - s.a.x) >= std::abs(s.b.y - s.a.y) ? p.x : p.y;
}

// Does ab share a piece of positive length with the seam?
bool overlaps_seam(const detail::Seam& s, Point a, Point b) {
  if (orient(s.a, s.b, a) != 0 || orient(s.a, s.b, b) != 0) return false;
  double s0 = along(s, s.a), s1 = along(s, s.b), t0 = along(s, a), t1 = along(s, b);
  return std::max(std::min(s0, s1), std::min(t0, t1)) < std::min(std::max(s0, s1), std::max(t0, t1));
}

Box bounding_box(const std::vector<ConvexCell>& cells, const std::optional<Box>& free) {
  Box e = free ? *free : cells.front().box;
  for (const ConvexCell& c : cells) {
    e.xmin = std::min(e.xmin, c.box.xmin);
    e.ymin = std::min(e.ymin, c.box.ymin);
    e.xmax = std::max(e.xmax, c.box.xmax);
    e.ymax = std::max(e.ymax, c.box.ymax);
  }
  return e;
}

}  // namespace

struct ConfigurationSpace::Impl {
  std::vector<Obstacle> obstacles;
  CSpaceOptions options;
  std::vector<ConvexCell> cells;
  std::vector<detail::Seam> seams;
  std::vector<Point> kgon;
  std::optional<Box> free_box;
  bool bounds_empty = false;  // bounds too small for the disk: nothing is free
  std::optional<Box> extent;
  double build_ms = 0;
  mutable std::once_flag union_once;
  mutable std::vector<Polygon> exact_union;
};

ConfigurationSpace::ConfigurationSpace(const std::vector<Obstacle>& obstacles,
                                       const CSpaceOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (!(options.robot_radius >= 0) || !std::isfinite(options.robot_radius))
    throw std::invalid_argument("robot radius must be finite and >= 0");
  if (options.disk_sides < 3) throw std::invalid_argument("disk sides must be >= 3");
  auto t0 = std::chrono::steady_clock::now();
  impl_->obstacles = obstacles;
  impl_->options = options;
  impl_->kgon = detail::disk_polygon(options.robot_radius, 0, options.disk_sides);
  detail::CellSet set = detail::build_cells(obstacles, options.robot_radius, options.disk_sides);
  impl_->cells = std::move(set.cells);
  impl_->seams = std::move(set.seams);
  if (options.bounds) {
    impl_->free_box = shrink_exactly(*options.bounds, options.robot_radius);
    impl_->bounds_empty = !impl_->free_box;
  }
  if (!impl_->cells.empty() || impl_->free_box)
    impl_->extent = bounding_box(impl_->cells, impl_->free_box);
  impl_->build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

ConfigurationSpace::~ConfigurationSpace() = default;
ConfigurationSpace::ConfigurationSpace(ConfigurationSpace&&) noexcept = default;
ConfigurationSpace& ConfigurationSpace::operator=(ConfigurationSpace&&) noexcept = default;

bool ConfigurationSpace::point_free(Point p) const {
  if (impl_->bounds_empty) return false;
  if (impl_->free_box && !inside_closed(*impl_->free_box, p)) return false;
  for (const ConvexCell& c : impl_->cells)
    if (inside_open(c, p)) return false;
  for (const detail::Seam& s : impl_->seams)
    if (on_seam_interior(s, p)) return false;
  return true;
}

bool ConfigurationSpace::segment_free(Point a, Point b) const {
  if (a == b) return point_free(a);
  if (impl_->bounds_empty) return false;
  if (impl_->free_box && !(inside_closed(*impl_->free_box, a) && inside_closed(*impl_->free_box, b)))
    return false;
  for (const ConvexCell& c : impl_->cells)
    if (meets_interior(c, a, b)) return false;
  for (const detail::Seam& s : impl_->seams)
    if (overlaps_seam(s, a, b)) return false;
  return true;
}

const std::vector<ConvexCell>& ConfigurationSpace::cells() const { return impl_->cells; }
const CSpaceOptions& ConfigurationSpace::options() const { return impl_->options; }
std::optional<Box> ConfigurationSpace::extent() const { return impl_->extent; }
std::optional<Box> ConfigurationSpace::free_box() const { return impl_->free_box; }
const std::vector<Point>& ConfigurationSpace::disk_polygon() const { return impl_->kgon; }
double ConfigurationSpace::build_ms() const { return impl_->build_ms; }

const std::vector<Polygon>& ConfigurationSpace::exact_union() const {
  std::call_once(impl_->union_once, [this] {
    impl_->exact_union = detail::cspace_union(impl_->obstacles, impl_->options.robot_radius,
                                              impl_->options.disk_sides);
  });
  return impl_->exact_union;
}

}  // namespace psoplan
