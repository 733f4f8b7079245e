// The exact judge's spatial index (JudgeIndex, BoxGrid) against the loop over every obstacle
// and edge: two strategies for one verdict, which must agree in every field, bit for bit.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>
#include <set>

#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/squared_distance_2.h>

#include "psoplan/geometry/box_grid.h"
#include "psoplan/geometry/path_validator.h"
#include "scene_helpers.h"

using namespace psoplan;
using namespace psoplan::test;

namespace {

// A frame: a square ring of side 2 * half with `holes` square holes in a row, every edge cut
// into `cuts` collinear pieces (so the polygon has hundreds of edges, like a game map's frame).
Obstacle frame(double half, int holes, int cuts) {
  auto cut_ring = [&](std::vector<Point> corners) {
    Ring ring;
    for (std::size_t k = 0; k < corners.size(); ++k) {
      const Point a = corners[k], b = corners[(k + 1) % corners.size()];
      for (int i = 0; i < cuts; ++i) ring.push_back({a.x + (b.x - a.x) * i / cuts, a.y + (b.y - a.y) * i / cuts});
    }
    return ring;
  };
  Ring outer = cut_ring({{-half, -half}, {half, -half}, {half, half}, {-half, half}});
  std::vector<Ring> hole_rings;
  const double w = 2 * half / (holes + 1);
  for (int h = 0; h < holes; ++h) {
    const double x0 = -half + w * (h + 0.5), x1 = x0 + 0.8 * w, y0 = -half + 0.1 * w, y1 = half - 0.1 * w;
    hole_rings.push_back(cut_ring({{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}}));  // clockwise
  }
  return polygon_obstacle(outer, hole_rings);
}

void require_same(const ValidationResult& a, const ValidationResult& b) {
  REQUIRE(a.valid == b.valid);
  REQUIRE(a.has_clearance == b.has_clearance);
  if (a.has_clearance) REQUIRE(std::memcmp(&a.clearance, &b.clearance, sizeof(double)) == 0);
  REQUIRE(a.length == b.length);
  REQUIRE(a.violation.has_value() == b.violation.has_value());
  if (!a.violation) return;
  const Violation &u = *a.violation, &v = *b.violation;
  REQUIRE(u.kind == v.kind);
  REQUIRE(u.segment == v.segment);
  REQUIRE(u.obstacle == v.obstacle);
  REQUIRE(u.shortfall_exact == v.shortfall_exact);
  REQUIRE(u.crosses == v.crosses);
  REQUIRE(u.entry == v.entry);
}

// A random polyline in `room`; every third vertex snapped to r from the room's left wall, so
// segments run at exactly r, a hair closer or a hair farther.
std::vector<Point> random_path(Random& rnd, const Box& room, double r, int vertices) {
  std::vector<Point> path;
  for (int k = 0; k < vertices; ++k) {
    Point p{rnd.uniform(room.xmin, room.xmax), rnd.uniform(room.ymin, room.ymax)};
    if (k % 3 == 2) {
      p.x = room.xmin + r;
      const int nudge = static_cast<int>(rnd.uniform(0, 3));
      if (nudge == 1) p.x = std::nextafter(p.x, -INFINITY);
      if (nudge == 2) p.x = std::nextafter(p.x, INFINITY);
    }
    path.push_back(p);
  }
  return path;
}

// The middle of the frame's second hole.
double x_in_room(double half) {
  const double w = 2 * half / 6;
  return -half + w * 1.9;
}

}  // namespace

TEST_CASE("box grid: every box that meets a query is reported, once", "[judge_index]") {
  Random rnd(7);
  std::vector<Box> boxes;
  for (int i = 0; i < 400; ++i) {
    const double x = rnd.uniform(-50, 50), y = rnd.uniform(-50, 50);
    const double w = i % 10 == 0 ? rnd.uniform(0, 80) : rnd.uniform(0, 2), h = i % 7 == 0 ? 0 : rnd.uniform(0, 2);
    boxes.push_back({x, y, x + w, y + h});
  }
  boxes.push_back({-INFINITY, 3, INFINITY, 3});  // unbounded along x
  const BoxGrid grid(boxes);
  for (int q = 0; q < 500; ++q) {
    const double x = rnd.uniform(-70, 70), y = rnd.uniform(-70, 70), w = rnd.uniform(0, q % 50 == 0 ? 150 : 3);
    const Box query{x, y, x + w, q % 5 == 0 ? INFINITY : y + w};
    std::multiset<std::uint32_t> reported;
    grid.query(query, [&](std::uint32_t i) { reported.insert(i); });
    for (std::uint32_t i : reported) REQUIRE(reported.count(i) == 1);
    for (std::uint32_t i = 0; i < boxes.size(); ++i) {
      const Box& b = boxes[i];
      const bool meets = b.xmin <= query.xmax && query.xmin <= b.xmax && b.ymin <= query.ymax && query.ymin <= b.ymax;
      if (meets) REQUIRE(reported.count(i) == 1);
    }
  }
}

namespace {

// Does segment ab meet the closed box? Exact for coordinates on a 2^-10 lattice within 2^12
// (every sum and product below is an exact double): the boxes overlap and the box's corners are
// not all strictly on one side of ab's line.
bool segment_meets_box(Point a, Point b, const Box& box) {
  if (std::max(a.x, b.x) < box.xmin || box.xmax < std::min(a.x, b.x) || std::max(a.y, b.y) < box.ymin ||
      box.ymax < std::min(a.y, b.y))
    return false;
  int above = 0, below = 0;
  for (Point c : {Point{box.xmin, box.ymin}, Point{box.xmax, box.ymin}, Point{box.xmin, box.ymax}, Point{box.xmax, box.ymax}}) {
    const double side = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    above += side > 0, below += side < 0;
  }
  return above < 4 && below < 4;
}

double lattice(Random& rnd, double lo, double hi) { return std::round(rnd.uniform(lo, hi) * 1024) / 1024; }

}  // namespace

TEST_CASE("box grid: the corridor along a segment reports every box near it, once", "[judge_index]") {
  Random rnd(11);
  // the edges of a ring of 2,000 (a large convex piece), a few long boxes and an unbounded one
  std::vector<Box> boxes;
  std::vector<Point> ring;
  for (int i = 0; i < 2000; ++i)
    ring.push_back({std::round(900 * std::cos(i * 2 * M_PI / 2000) * 1024) / 1024,
                    std::round(900 * std::sin(i * 2 * M_PI / 2000) * 1024) / 1024});
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point c = ring[i], d = ring[(i + 1) % ring.size()];
    boxes.push_back({std::min(c.x, d.x), std::min(c.y, d.y), std::max(c.x, d.x), std::max(c.y, d.y)});
  }
  for (int i = 0; i < 40; ++i) {
    const double x = lattice(rnd, -1000, 1000), y = lattice(rnd, -1000, 1000);
    boxes.push_back({x, y, x + lattice(rnd, 0, i % 4 ? 5 : 600), y + lattice(rnd, 0, i % 3 ? 5 : 600)});
  }
  boxes.push_back({-INFINITY, 7, INFINITY, 7});
  const BoxGrid grid(boxes);
  std::size_t corridor_total = 0, box_total = 0;
  for (int q = 0; q < 3000; ++q) {
    Point a{lattice(rnd, -1200, 1200), lattice(rnd, -1200, 1200)};
    Point b = q % 4 == 0 ? Point{lattice(rnd, -1200, 1200), lattice(rnd, -1200, 1200)}
                         : Point{a.x + lattice(rnd, -60, 60), a.y + lattice(rnd, -60, 60)};
    if (q % 17 == 0) b.x = a.x;  // vertical
    if (q % 19 == 0) b.y = a.y;  // horizontal
    if (q % 23 == 0) b = a;      // a point
    const double e = q % 3 == 0 ? 0 : lattice(rnd, 0, q % 7 == 0 ? 200 : 3);
    std::multiset<std::uint32_t> reported;
    grid.query_near_segment(a, b, e, [&](std::uint32_t i) { reported.insert(i); });
    for (std::uint32_t i : reported) REQUIRE(reported.count(i) == 1);
    for (std::uint32_t i = 0; i < boxes.size(); ++i) {
      const Box& o = boxes[i];
      const Box grown{o.xmin - e, o.ymin - e, o.xmax + e, o.ymax + e};  // (exact, or infinite)
      if (segment_meets_box(a, b, grown)) REQUIRE(reported.count(i) == 1);
    }
    corridor_total += reported.size();
    grid.query(grown_box(a, b, e), [&](std::uint32_t) { ++box_total; });
  }
  // the corridor's point: long slanted segments' boxes hold far more of the ring
  CHECK(corridor_total * 2 < box_total);
}

TEST_CASE("the indexed judge gives the full loop's verdict, clearance and violation", "[judge_index]") {
  const double half = 20;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    Random rnd(seed);
    std::vector<Obstacle> obs{frame(half, 5, 16)};
    for (const Obstacle& o : random_obstacles(rnd, 30, -half + 2, half - 2, 0.2, 1.5)) obs.push_back(o);
    obs.push_back(circle_obstacle(0, 0, 6));  // a large circle: its reach box is grown by R
    obs.push_back(circle_obstacle(x_in_room(half), 0, 0.5));
    const JudgeIndex index(obs);
    // the whole square (paths that cross the frame), and the frame's second hole (a room)
    const double w = 2 * half / 6, x0 = -half + w * 1.5;
    const Box square{-half, -half, half, half}, room{x0, -half + 0.1 * w, x0 + 0.8 * w, half - 0.1 * w};
    for (double r : {0.0, 0.25, 1.0}) {
      for (int k = 0; k < 60; ++k) {
        const std::vector<Point> path = random_path(rnd, k % 2 ? room : square, r, 3 + k % 9);
        ValidationProblem plain{&obs, r, std::nullopt, path.front(), path.back()};
        ValidationProblem indexed = plain;
        indexed.index = &index;
        const ValidationResult a = validate_path(plain, path), b = validate_path(indexed, path);
        require_same(a, b);
      }
    }
  }
}

TEST_CASE("the indexed judge on a path that keeps exactly r from a long wall", "[judge_index]") {
  const double half = 20, r = 0.25;
  const std::vector<Obstacle> obs{frame(half, 3, 128)};
  const JudgeIndex index(obs);
  // inside the first hole (x from -15 to -7, y from -19 to 19), along its left wall at exactly
  // r; then one ulp closer in the middle
  const double x = -15 + r;
  std::vector<Point> touching, closer;
  for (int i = 0; i <= 60; ++i) touching.push_back({x, -18 + i * 0.6});
  closer = touching;
  closer[30].x = std::nextafter(x, -INFINITY);
  // a staircase towards the wall: each step sets a new minimum a little below the last, which
  // an index that looked less far than the judge's pruning bound would miss
  std::vector<Point> stairs;
  for (int i = 0; i <= 30; ++i) {
    const double d = r + (30 - i) * 0.125;
    stairs.push_back({-15 + d, -18 + i * 1.0});
    stairs.push_back({-15 + d, -17.5 + i * 1.0});
  }
  // one step: 3.5 from the wall, then 2.5 (the edges within the pruning bound, not half of it)
  const std::vector<Point> step{{-11.5, -10}, {-11.5, -5}, {-12.5, 0}, {-12.5, 5}};
  for (const auto& [path, valid] :
       {std::pair{touching, true}, std::pair{closer, false}, std::pair{stairs, true}, std::pair{step, true}}) {
    ValidationProblem plain{&obs, r, std::nullopt, path.front(), path.back()};
    ValidationProblem indexed = plain;
    indexed.index = &index;
    const ValidationResult a = validate_path(plain, path), b = validate_path(indexed, path);
    REQUIRE(b.valid == valid);
    require_same(a, b);
  }
}

TEST_CASE("an index made for other obstacles is not used", "[judge_index]") {
  const std::vector<Obstacle> obs{square_obstacle(0, 0, 1, 1)}, other{square_obstacle(5, 5, 6, 6)};
  const JudgeIndex index(other);
  const std::vector<Point> path{{-1, 0.5}, {2, 0.5}};
  ValidationProblem p{&obs, 0.1, std::nullopt, path.front(), path.back(), &index};
  REQUIRE_FALSE(validate_path(p, path).valid);
}

TEST_CASE("obstacle_too_close through the index names the same obstacle", "[judge_index]") {
  Random rnd(11);
  const double half = 20;
  std::vector<Obstacle> obs{frame(half, 5, 16)};
  for (const Obstacle& o : random_obstacles(rnd, 40, -half + 2, half - 2, 0.2, 1.5)) obs.push_back(o);
  const JudgeIndex index(obs);
  int too_close = 0;
  for (int k = 0; k < 2000; ++k) {
    Point p{rnd.uniform(-half, half), rnd.uniform(-half, half)};
    if (k % 4 == 0) p.x = -half + 2 * half / 6 * 0.5 + 0.25;  // exactly r from a hole's left wall
    for (double r : {0.0, 0.25}) {
      const auto plain = obstacle_too_close(obs, r, p), indexed = obstacle_too_close(obs, r, p, &index);
      REQUIRE(plain == indexed);
      too_close += plain.has_value();
    }
  }
  REQUIRE(too_close > 100);  // both kinds of answer were asked
}

TEST_CASE("the intervals-first judgement reports the exact loop's clearance on near ties", "[judge_index]") {
  // a corridor between two long walls (many edges, so indexed), the path at equal distance from
  // both, then a hair nearer one; a circle whose clearance ties a wall's within an ulp
  Ring lower, upper;
  for (int i = 0; i <= 40; ++i) lower.push_back({i * 0.5, 0.0}), upper.push_back({20 - i * 0.5, 3.0});
  lower.push_back({20, -1}), lower.push_back({0, -1});
  upper.push_back({0, 4}), upper.push_back({20, 4});
  std::vector<Obstacle> obs{polygon_obstacle(lower), polygon_obstacle(upper), circle_obstacle(10, 2.75, 0.25)};
  const JudgeIndex index(obs);
  const double r = 0.5;
  for (double y : {1.5, std::nextafter(1.5, 0.0), std::nextafter(1.5, 2.0), 1.75, 0.5, std::nextafter(0.5, 1.0)}) {
    for (const std::vector<Point>& path : {std::vector<Point>{{1, y}, {19, y}},
                                           std::vector<Point>{{1, y}, {5, y}, {9, y}, {9.5, 1.5}, {19, y}}}) {
      ValidationProblem plain{&obs, r, std::nullopt, path.front(), path.back()};
      ValidationProblem indexed = plain;
      indexed.index = &index;
      INFO("y " << y);
      require_same(validate_path(plain, path), validate_path(indexed, path));
    }
  }
}

namespace {

// The exact squared distance from p to segment cd, in rationals.
CGAL::Gmpq exact_point_segment(Point p, Point c, Point d) {
  using Q = CGAL::Gmpq;
  const Q px(p.x), py(p.y), cx(c.x), cy(c.y), ex = Q(d.x) - cx, ey = Q(d.y) - cy;
  const Q wx = px - cx, wy = py - cy, len2 = ex * ex + ey * ey;
  Q t = len2 == 0 ? Q(0) : (wx * ex + wy * ey) / len2;
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  const Q dx = wx - t * ex, dy = wy - t * ey;
  return dx * dx + dy * dy;
}

}  // namespace

TEST_CASE("the plain-double distance filter brackets the exact squared distance, or says nothing",
          "[validator][index]") {
  std::mt19937_64 rnd(29);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> exponent(-60, 60), kind(0, 5);
  int answered = 0, tight = 0;
  for (int k = 0; k < 200000; ++k) {
    const double scale = std::ldexp(1.0, exponent(rnd));
    Point c{unit(rnd) * scale, unit(rnd) * scale}, d{unit(rnd) * scale, unit(rnd) * scale}, p{unit(rnd) * scale, unit(rnd) * scale};
    switch (kind(rnd)) {
      case 0: d = c; break;                                         // a point
      case 1: p = {c.x + (d.x - c.x) * 0.5, c.y + (d.y - c.y) * 0.5}; break;  // (nearly) on cd
      case 2: p = {std::nextafter(c.x, INFINITY), c.y}; break;      // an ulp from an end
      case 3: d = {std::nextafter(c.x, INFINITY), std::nextafter(c.y, -INFINITY)}; break;  // a tiny cd
      case 4: p = {c.x * 1e140, c.y}, d = {d.x * 1e140, d.y}; break;  // far beyond the filter's range
      default: break;
    }
    double lower = 0, upper = 0;
    if (!detail::point_segment_bounds_fast(p, c, d, lower, upper)) continue;
    ++answered;
    const CGAL::Gmpq exact = exact_point_segment(p, c, d);
    INFO("p " << p.x << " " << p.y << " c " << c.x << " " << c.y << " d " << d.x << " " << d.y);
    REQUIRE(lower >= 0);
    REQUIRE(CGAL::Gmpq(lower) <= exact);
    REQUIRE(exact <= CGAL::Gmpq(upper));
    tight += upper - lower <= 0x1p-40 * upper;
  }
  REQUIRE(answered > 150000);  // the far and tiny cases are left to the intervals
  REQUIRE(tight > 100000);     // and the bounds are worth having
}

TEST_CASE("the judge's clearance is the exact least distance, end to segment or CGAL's segment to segment",
          "[validator][index]") {
  using K = CGAL::Simple_cartesian<CGAL::Gmpq>;
  std::mt19937_64 rnd(31);
  std::uniform_real_distribution<double> coordinate(-3, 3), angle(0, 6.283185307179586);
  // an irregular polygon of many edges near the origin
  Ring ring;
  for (int k = 0; k < 40; ++k) {
    const double t = 6.283185307179586 * k / 40, radius = 1 + 0.3 * std::sin(5 * t);
    ring.push_back({radius * std::cos(t), radius * std::sin(t)});
  }
  const std::vector<Obstacle> obs{polygon_obstacle(ring)};
  const JudgeIndex index(obs);
  int compared = 0, certified = 0;
  for (int k = 0; k < 3000; ++k) {
    // ends outside the polygon (it lies within radius 1.3): a segment that does not meet it is outside
    auto outside = [&] {
      Point p{coordinate(rnd), coordinate(rnd)};
      while (std::hypot(p.x, p.y) <= 1.31) p = {coordinate(rnd), coordinate(rnd)};
      return p;
    };
    Point a = outside(), b = outside();
    if (k % 3 == 0) {  // short pieces close to the boundary, as an arc's are
      const double t = angle(rnd), reach = 1.35 + 0.1 * (k % 7);
      a = {reach * std::cos(t), reach * std::sin(t)};
      b = {a.x + 0.01 * std::cos(3 * t), a.y + 0.01 * std::sin(3 * t)};
    }
    CGAL::Gmpq least;
    bool first = true;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point c = ring[i], d = ring[(i + 1) % ring.size()];
      const CGAL::Gmpq e = CGAL::squared_distance(K::Segment_2({a.x, a.y}, {b.x, b.y}), K::Segment_2({c.x, c.y}, {d.x, d.y}));
      if (first || e < least) least = e, first = false;
    }
    if (least == 0) continue;  // crossing: no distance to compare
    for (double r : {0.0, 0.01}) {
      ValidationProblem problem{&obs, r, std::nullopt, a, b};
      problem.index = &index;
      const ValidationResult v = validate_path(problem, {a, b});
      if (v.valid && r > 0) ++certified;
      INFO("a " << a.x << " " << a.y << " b " << b.x << " " << b.y << " r " << r);
      REQUIRE(v.has_clearance);
      REQUIRE(v.clearance == std::sqrt(CGAL::to_double(least)));
      ++compared;
    }
  }
  REQUIRE(compared > 1000);
  REQUIRE(certified > 500);  // the intervals-first judgement (its exact minima) was exercised
}
