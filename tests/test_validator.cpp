// The exact validator against the true disk: distance exactly r is valid, one ulp closer is not.
#include <catch2/catch.hpp>
#include <cmath>

#include "psoplan/geometry.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/polygon_validity.h"
#include "scene_helpers.h"

using namespace psoplan;
using namespace psoplan::test;

namespace {

ValidationResult check(const std::vector<Obstacle>& obs, double r, std::vector<Point> path,
                       std::optional<Box> bounds = std::nullopt) {
  return validate_path({&obs, r, bounds, path.front(), path.back()}, path);
}

}  // namespace

TEST_CASE("a path at distance exactly r from a polygon is valid, one ulp closer is not", "[validator]") {
  const std::vector<Obstacle> obs{square_obstacle(0, 0, 1, 1)};
  const double r = 0.25, y = 1.25;  // dyadic: the distance is exactly r
  ValidationResult touching = check(obs, r, {{-2, y}, {3, y}});
  REQUIRE(touching.valid);
  REQUIRE(touching.clearance == Approx(0.25));
  REQUIRE(touching.length == Approx(5));

  ValidationResult closer = check(obs, r, {{-2, y}, {0.5, std::nextafter(y, 0.0)}, {3, y}});
  REQUIRE_FALSE(closer.valid);
  REQUIRE(closer.violation->kind == Violation::Kind::obstacle);
  REQUIRE(closer.violation->segment == 0);
  REQUIRE(closer.violation->obstacle == 0);
  // r^2 - (y - 1 - ulp)^2 > 0, tiny but exact
  REQUIRE(std::stod(closer.violation->shortfall) > 0);
  REQUIRE(std::stod(closer.violation->shortfall) < 1e-15);
}

TEST_CASE("passing a corner at exactly r is valid", "[validator]") {
  const std::vector<Obstacle> obs{square_obstacle(0, 0, 1, 1)};
  ValidationResult v = check(obs, 0.5, {{1.5, -1}, {1.5, 3}});
  REQUIRE(v.valid);
  ValidationResult w = check(obs, 0.5, {{std::nextafter(1.5, 0.0), -1}, {1.5, 3}});
  REQUIRE_FALSE(w.valid);
  // the corner (0,0) is at distance exactly 5 from the line through (3,4) along (4,-3)
  const std::vector<Obstacle> tilted{square_obstacle(-10, -10, 0, 0)};
  REQUIRE(check(tilted, 5, {{-5, 10}, {11, -2}}).valid);
  REQUIRE_FALSE(check(tilted, 5, {{-5, std::nextafter(10.0, 0.0)}, {11, -2}}).valid);
}

TEST_CASE("circles: distance exactly R + r is valid, closer is not", "[validator]") {
  const std::vector<Obstacle> obs{circle_obstacle(0, 0, 1)};
  REQUIRE(check(obs, 0.5, {{-3, 1.5}, {3, 1.5}}).valid);
  REQUIRE_FALSE(check(obs, 0.5, {{-3, std::nextafter(1.5, 0.0)}, {3, 1.5}}).valid);
  // passing through a point exactly R + r from the centre (3-4-5 triangle, scaled)
  REQUIRE(check({circle_obstacle(0, 0, 4)}, 1, {{3, 4}, {3, 9}}).valid);
}

TEST_CASE("crossing, inside and bounds violations", "[validator]") {
  const std::vector<Obstacle> obs{square_obstacle(0, 0, 1, 1)};
  ValidationResult crossing = check(obs, 0.1, {{-1, 0.5}, {2, 0.5}});
  REQUIRE_FALSE(crossing.valid);
  REQUIRE(crossing.clearance == 0);
  // a segment wholly inside the obstacle touches no edge but is still invalid
  ValidationResult inside = check(obs, 0.1, {{0.4, 0.4}, {0.6, 0.6}});
  REQUIRE_FALSE(inside.valid);
  ValidationResult out = check({}, 0.5, {{0, 0}, {9.75, 0}}, Box{-1, -1, 10, 10});
  REQUIRE_FALSE(out.valid);
  REQUIRE(out.violation->kind == Violation::Kind::out_of_bounds);
  REQUIRE(check({}, 0.25, {{0, 0}, {9.75, 0}}, Box{-1, -1, 10, 10}).valid);  // touches the wall
}

TEST_CASE("start and goal must match", "[validator]") {
  std::vector<Obstacle> none;
  std::vector<Point> path{{0, 0}, {1, 1}};
  ValidationResult v = validate_path({&none, 0.1, std::nullopt, {0, 0}, {1, 2}}, path);
  REQUIRE_FALSE(v.valid);
  REQUIRE(v.violation->kind == Violation::Kind::goal_mismatch);
  ValidationResult s = validate_path({&none, 0.1, std::nullopt, {0, 1e-300}, {1, 1}}, path);
  REQUIRE(s.violation->kind == Violation::Kind::start_mismatch);
}

TEST_CASE("a point robot may touch but not enter", "[validator]") {
  const std::vector<Obstacle> obs{square_obstacle(0, 0, 1, 1)};
  REQUIRE(check(obs, 0, {{-1, 1}, {2, 1}}).valid);          // along the top edge
  REQUIRE(check(obs, 0, {{0, 2}, {2, 0}}).valid);           // through the corner (1,1)
  REQUIRE_FALSE(check(obs, 0, {{0, 0}, {1, 1}}).valid);     // the diagonal
  REQUIRE_FALSE(check(obs, 0, {{-1, 0.5}, {2, 0.5}}).valid);
}

TEST_CASE("a path through a hole is valid when it clears the hole's walls", "[validator]") {
  Obstacle frame;
  Polygon p{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {3, 1}, {3, 3}, {1, 3}}}};
  REQUIRE(normalise_polygon(p).empty());
  frame.polygons.push_back(p);
  REQUIRE(check({frame}, 0.5, {{1.5, 1.5}, {2.5, 2.5}}).valid);
  REQUIRE_FALSE(check({frame}, 0.5, {{1.5, 1.5}, {2.5, std::nextafter(2.5, 3.0)}}).valid);
  REQUIRE(obstacle_too_close({frame}, 0.5, {2, 2}) == std::nullopt);
  REQUIRE(obstacle_too_close({frame}, 0.5, {0.5, 2}) == std::size_t(0));
}

TEST_CASE("a segment that crosses an obstacle says so and where it enters", "[validator][crossing]") {
  const std::vector<Obstacle> obs{square_obstacle(0, 0, 1, 1)};
  ValidationResult through = check(obs, 0.125, {{-1, 2}, {-1, 0.5}, {2, 0.5}});
  REQUIRE(through.violation->segment == 1);
  REQUIRE(through.violation->crosses);
  REQUIRE_FALSE(through.violation->starts_inside);
  REQUIRE(through.violation->entry.x == 0);
  REQUIRE(through.violation->entry.y == 0.5);
  REQUIRE(through.violation->message() == "segment 1 crosses obstacle 0, entering it at (0, 0.5)");
  REQUIRE(through.violation->message("obstacle 0 (map.wkt:1)") ==
          "segment 1 crosses obstacle 0 (map.wkt:1), entering it at (0, 0.5)");
  // the shortfall is still there for the JSON report
  REQUIRE(through.violation->shortfall_exact == "1/64");

  ValidationResult inside = check(obs, 0.1, {{0.4, 0.4}, {0.6, 0.6}});
  REQUIRE(inside.violation->crosses);
  REQUIRE(inside.violation->starts_inside);
  REQUIRE(inside.violation->message() == "segment 0 crosses obstacle 0, starting inside it at (0.4, 0.4)");

  // a point robot along the diagonal: it begins on the boundary and enters at once
  ValidationResult diagonal = check(obs, 0, {{0, 0}, {1, 1}});
  REQUIRE(diagonal.violation->crosses);
  REQUIRE_FALSE(diagonal.violation->starts_inside);
  REQUIRE((diagonal.violation->entry == Point{0, 0}));
}

TEST_CASE("a segment that grazes one obstacle and crosses a later one names the crossing", "[validator][crossing]") {
  // obstacle 0 a slab just above the segment (within r), obstacle 1 a box the segment runs through
  const std::vector<Obstacle> obs{make_polygon({{0, 0.55}, {10, 0.55}, {10, 1}, {0, 1}}),
                                  make_polygon({{5, -1}, {6, -1}, {6, 0.52}, {5, 0.52}})};
  const ValidationResult v = check(obs, 0.3, {{-1, 0.3}, {9, 0.3}});
  REQUIRE(v.violation->obstacle == 1);
  REQUIRE(v.violation->crosses);
  REQUIRE(v.violation->message() == "segment 0 crosses obstacle 1, entering it at (5, 0.3)");
  // only grazing both: the first in the list, as before
  const ValidationResult graze = check(obs, 0.3, {{-1, 0.5}, {4, 0.25}});
  REQUIRE_FALSE(graze.violation->crosses);
  REQUIRE(graze.violation->obstacle == 0);
}

TEST_CASE("a segment in the r-band only, or along an edge, keeps the old wording", "[validator][crossing]") {
  const std::vector<Obstacle> obs{square_obstacle(0, 0, 1, 1)};
  for (double y : {1.125, 1.0}) {  // above the square, then along its top edge (touching, not entering)
    ValidationResult graze = check(obs, 0.25, {{-2, y}, {3, y}});
    REQUIRE_FALSE(graze.valid);
    REQUIRE_FALSE(graze.violation->crosses);
    REQUIRE(graze.violation->message().rfind("segment 0 comes closer than r to obstacle 0: squared-distance shortfall ", 0) == 0);
  }
  // through the corner (1, 1) exactly: it touches, it does not cross; its end one step lower cuts
  // the corner off, entering just left of it (decided exactly, though the cut is 2^-21 deep)
  REQUIRE_FALSE(check(obs, 0.25, {{0, 2}, {2, 0}}).violation->crosses);
  const double e = 0x1p-20;
  ValidationResult cut = check(obs, 0.25, {{0, 2}, {2, -e}});
  REQUIRE(cut.violation->crosses);
  REQUIRE(cut.violation->entry.y == 1);
  REQUIRE(cut.violation->entry.x < 1);
  REQUIRE(cut.violation->entry.x == Approx(1 - e / 2).epsilon(1e-12));
}

TEST_CASE("crossing a polygon with a hole: the hole is free", "[validator][crossing]") {
  Obstacle frame;
  Polygon p{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {3, 1}, {3, 3}, {1, 3}}}};
  REQUIRE(normalise_polygon(p).empty());
  frame.polygons.push_back(p);
  // inside the hole, too close to its walls: not a crossing
  ValidationResult near = check({frame}, 0.75, {{1.5, 2}, {2.5, 2}});
  REQUIRE_FALSE(near.valid);
  REQUIRE_FALSE(near.violation->crosses);
  REQUIRE(near.violation->message().find("comes closer than r") != std::string::npos);
  // out of the hole through its top wall
  ValidationResult out = check({frame}, 0.25, {{2, 2}, {2, 5}});
  REQUIRE(out.violation->crosses);
  REQUIRE((out.violation->entry == Point{2, 3}));
  // from outside the frame, through it into the hole: it enters at the outer edge
  ValidationResult in = check({frame}, 0.25, {{-1, 2}, {2, 2}});
  REQUIRE((in.violation->entry == Point{0, 2}));
}

TEST_CASE("crossing a circle: the entry point is irrational, rounded", "[validator][crossing]") {
  const std::vector<Obstacle> obs{circle_obstacle(0, 0, 1)};
  ValidationResult v = check(obs, 0.125, {{-3, 0.5}, {3, 0.5}});
  REQUIRE(v.violation->crosses);
  REQUIRE(v.violation->entry.x == Approx(-std::sqrt(0.75)).epsilon(1e-15));
  REQUIRE(v.violation->entry.y == 0.5);
  REQUIRE(v.violation->message() == "segment 0 crosses obstacle 0, entering it at (-0.866025403784, 0.5)");
  // within R + r of the centre but never within R: the old wording
  ValidationResult graze = check(obs, 0.125, {{-3, 1.0625}, {3, 1.0625}});
  REQUIRE_FALSE(graze.violation->crosses);
  REQUIRE(graze.violation->message().rfind("segment 0 comes closer than r", 0) == 0);
  // tangent to the circle itself: touching, not crossing
  REQUIRE_FALSE(check(obs, 0.125, {{-3, 1}, {3, 1}}).violation->crosses);
  // beginning a hair outside the circle, slanted: the entry is still found to full precision,
  // not lost to cancellation (on the circle, a hair from the start)
  const Point start{-1 - 0x1p-40, 0};
  ValidationResult near = check(obs, 0.125, {start, {3, 1}});
  REQUIRE(near.violation->crosses);
  REQUIRE_FALSE(near.violation->starts_inside);
  const Point e = near.violation->entry;
  REQUIRE(std::hypot(e.x, e.y) == Approx(1).epsilon(1e-15));
  REQUIRE(std::hypot(e.x - start.x, e.y - start.y) < 0x1p-39);
  REQUIRE(e.y > 0);
  ValidationResult inside = check(obs, 0.125, {{0, 0.5}, {3, 0.5}});
  REQUIRE(inside.violation->starts_inside);
  REQUIRE((inside.violation->entry == Point{0, 0.5}));
}
