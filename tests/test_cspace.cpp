// The configuration space: conservative, exact at its boundary, equal to CGAL's Minkowski sum.
#include <CGAL/Gmpq.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "cspace_union.h"
#include "disk_polygon.h"
#include "psoplan/geometry.h"
#include "scene_helpers.h"

using namespace psoplan;
using namespace psoplan::test;

namespace {

ConfigurationSpace make(const std::vector<Obstacle>& obs, double r, int sides = 32) {
  CSpaceOptions o;
  o.robot_radius = r;
  o.disk_sides = sides;
  return ConfigurationSpace(obs, o);
}

std::vector<Obstacle> mixed_scene() {
  return {polygon_obstacle({{0, 0}, {2, 0}, {2, 1}, {0, 1}}),
          // concave L
          polygon_obstacle({{3, 0}, {5, 0}, {5, 0.5}, {3.5, 0.5}, {3.5, 2}, {3, 2}}),
          // square with a square hole, given clockwise
          polygon_obstacle({{0, 3}, {0, 6}, {3, 6}, {3, 3}}, {{{1, 4}, {2, 4}, {2, 5}, {1, 5}}}),
          circle_obstacle(5, 4, 0.7)};
}

}  // namespace

TEST_CASE("disk polygon contains the disk, exactly", "[cspace]") {
  for (int sides : {3, 4, 8, 32, 33, 100}) {
    for (double r : {0.2, 1.0, 0.1, 3e-7, 12345.678}) {
      std::vector<Point> k = detail::disk_polygon(r, 0, sides);
      REQUIRE(k.size() == static_cast<std::size_t>(sides));
      const CGAL::Gmpq r2 = CGAL::Gmpq(r) * CGAL::Gmpq(r);
      for (std::size_t i = 0; i < k.size(); ++i) {
        Point a = k[i], b = k[(i + 1) % k.size()];
        CGAL::Gmpq cross = CGAL::Gmpq(a.x) * CGAL::Gmpq(b.y) - CGAL::Gmpq(a.y) * CGAL::Gmpq(b.x);
        CGAL::Gmpq dx = CGAL::Gmpq(b.x) - CGAL::Gmpq(a.x), dy = CGAL::Gmpq(b.y) - CGAL::Gmpq(a.y);
        REQUIRE(cross > 0);
        REQUIRE(cross * cross >= r2 * (dx * dx + dy * dy));  // edge line at distance >= r
      }
      // and it is not much larger: the reach is r / cos(pi / k) plus rounding
      double reach = std::hypot(k[0].x, k[0].y);
      REQUIRE(reach <= r / std::cos(std::acos(-1.0) / sides) * (1 + 1e-9));
    }
  }
  REQUIRE(detail::disk_polygon(0, 0, 32).size() == 1);
}

TEST_CASE("cells are conservative: points closer than r to an obstacle are blocked", "[cspace]") {
  const std::vector<Obstacle> obs = mixed_scene();
  for (double r : {0.05, 0.2, 0.5}) {
    ConfigurationSpace cs = make(obs, r, 16);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> x(-1, 6.5), y(-1, 7);
    int close = 0;
    for (int i = 0; i < 20000; ++i) {
      Point p{x(rng), y(rng)};
      if (obstacle_too_close(obs, r, p)) {  // exact: distance < r
        ++close;
        REQUIRE_FALSE(cs.point_free(p));
        REQUIRE_FALSE(cs.segment_free(p, {p.x + 0.01, p.y}));
      }
    }
    REQUIRE(close > 1000);
  }
}

TEST_CASE("a point in a hole far enough from its walls is free", "[cspace]") {
  ConfigurationSpace cs = make(mixed_scene(), 0.2);
  REQUIRE(cs.point_free({1.5, 4.5}));   // centre of the 1x1 hole
  REQUIRE_FALSE(cs.point_free({1.1, 4.5}));  // 0.1 from the hole's wall
  REQUIRE(cs.segment_free({1.4, 4.4}, {1.6, 4.6}));
  REQUIRE_FALSE(cs.segment_free({1.5, 4.5}, {1.5, 7}));  // leaves the hole through the wall
}

TEST_CASE("the cells' exact union is CGAL's minkowski_sum_2 union", "[cspace]") {
  const std::vector<Obstacle> obs = mixed_scene();
  REQUIRE(detail::pieces_match_minkowski_sum(obs, 0.2, 8));
  REQUIRE(detail::pieces_match_minkowski_sum(obs, 0.3, 32));
  REQUIRE(detail::pieces_match_minkowski_sum({obs[1]}, 0.05, 12));
}

TEST_CASE("the exact union is written as polygons with holes", "[cspace]") {
  ConfigurationSpace cs = make(mixed_scene(), 0.2);
  const std::vector<Polygon>& u = cs.exact_union();
  REQUIRE(u.size() == 4);  // all four grown obstacles stay apart
  std::size_t holes = 0;
  for (const Polygon& p : u) holes += p.holes.size();
  REQUIRE(holes == 1);
}

TEST_CASE("bounds shrink by r, exactly", "[cspace]") {
  CSpaceOptions o;
  o.robot_radius = 0.1;  // not dyadic: 0 + 0.1 rounds
  o.bounds = Box{0, 0, 1, 1};
  ConfigurationSpace cs({}, o);
  REQUIRE(cs.point_free({0.5, 0.5}));
  REQUIRE_FALSE(cs.point_free({0.05, 0.5}));
  const Box fb = *cs.free_box();
  // every double inside the free box keeps the disk inside the bounds, exactly
  REQUIRE(CGAL::Gmpq(fb.xmin) >= CGAL::Gmpq(0.1));
  REQUIRE(CGAL::Gmpq(fb.xmax) <= CGAL::Gmpq(1) - CGAL::Gmpq(0.1));
  REQUIRE(CGAL::Gmpq(std::nextafter(fb.xmin, 0.0)) < CGAL::Gmpq(0.1));
  REQUIRE_FALSE(cs.segment_free({0.5, 0.5}, {0.5, 0.95}));
}
