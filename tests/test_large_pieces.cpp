// Convex pieces of many vertices (issue 32: a convex polygon of 1,000,000 vertices is one piece,
// and every segment test read all its edges): the edge grid's test answers as the plain loop.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "psoplan/geometry.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/predicates.h"
#include "scene_helpers.h"

using namespace psoplan;
using psoplan::test::polygon_obstacle;

namespace {
constexpr double kPi = 3.14159265358979323846;

std::vector<Point> regular_gon(int n, double radius, Point c) {
  std::vector<Point> v;
  for (int i = 0; i < n; ++i) v.push_back({c.x + radius * std::cos(2 * kPi * i / n), c.y + radius * std::sin(2 * kPi * i / n)});
  return v;
}
}  // namespace

TEST_CASE("a large convex piece's edge grid decides segments and points as the plain loop", "[cspace][disk]") {
  std::mt19937_64 rnd(32);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int n : {64, 500, 4000}) {
    // a polygon with collinear runs too: the bisection must hold for weakly convex pieces
    std::vector<Point> piece = regular_gon(n, 10, {3, -2});
    if (n == 500) piece = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {2, 3}, {0, 3}, {0, 2}};
    const detail::PieceEdges edges(piece);
    int blocked = 0, clear = 0;
    for (int k = 0; k < 4000; ++k) {
      const double r = k % 3 == 0 ? 0.5 : 0.01 + unit(rnd);
      // ends around the polygon: near its boundary at about r, inside, outside
      auto around = [&] {
        const Point v = piece[rnd() % piece.size()];
        const double a = 2 * kPi * unit(rnd), d = (k % 4 == 0 ? r : r * 4 * unit(rnd));
        return Point{v.x + d * std::cos(a), v.y + d * std::sin(a)};
      };
      const Point a = around(), b = k % 5 == 0 ? a : around();
      const bool plain = detail::segment_clears_piece(piece, r, a, b);
      REQUIRE(detail::segment_clears_piece(edges, r, a, b) == plain);
      ++(plain ? clear : blocked);
    }
    REQUIRE(blocked > 100);  // both answers met often
    REQUIRE(clear > 100);
    // exactly r from a vertex straight out along an axis (the regular gon's vertex 0 is its
    // rightmost point, its edges turn back left): clear, and an ulp nearer blocked, both ways
    if (n != 500) {
      const Point v = piece[0];
      for (double r : {0.5, 0.25}) {
        const Point at{v.x + r, v.y}, nearer{std::nextafter(v.x + r, v.x), v.y};
        REQUIRE(detail::segment_clears_piece(piece, r, at, at) == detail::segment_clears_piece(edges, r, at, at));
        REQUIRE(detail::segment_clears_piece(piece, r, nearer, nearer) == detail::segment_clears_piece(edges, r, nearer, nearer));
        REQUIRE_FALSE(detail::segment_clears_piece(edges, r, nearer, nearer));
      }
    }
    // inside: a point deep inside is blocked; strictly_inside_convex agrees with the loop
    for (int k = 0; k < 2000; ++k) {
      const Point p{piece[rnd() % piece.size()].x * (0.5 + unit(rnd)), piece[rnd() % piece.size()].y * (0.5 + unit(rnd))};
      bool inside = true;
      for (std::size_t i = 0; i < piece.size(); ++i)
        inside = inside && orientation(piece[i], piece[(i + 1) % piece.size()], p) > 0;
      REQUIRE(detail::strictly_inside_convex(piece, p) == inside);
    }
  }
}

TEST_CASE("a convex polygon of many vertices is one cell whose tests answer exactly", "[cspace][disk]") {
  std::vector<Point> gon = regular_gon(20000, 1000, {0, 0});
  CSpaceOptions o;
  o.robot_radius = 1;
  const std::vector<Obstacle> obstacles{polygon_obstacle(gon)};
  const ConfigurationSpace cs(obstacles, o);
  REQUIRE(cs.cells().size() == 1);
  REQUIRE(cs.segment_free({-1500, 0}, {-1500, 1500}));
  REQUIRE_FALSE(cs.segment_free({-1500, 0}, {1500, 0}));
  REQUIRE_FALSE(cs.point_free({0, 0}));  // deep inside: no edge near, the bisection says inside
  REQUIRE(cs.point_free({1001 + 1e-9, 0}));
  REQUIRE_FALSE(cs.point_free({1001 - 1e-9, 0}));
}
