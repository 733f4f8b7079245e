// sipp's places among moving obstacles (planner/search/waiting_places.h): where walls meet the
// bounds, and a mover's corners at the poses where it stands, each checked against
// what it must be (free, beyond r, and where the grown shape's corner is).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "psoplan/geometry/world.h"
#include "scene_helpers.h"
#include "waiting_places.h"

using namespace psoplan;
using test::square_obstacle;

namespace {

// The distance from p to the axis-aligned box, 0 inside.
double box_distance(Point p, double x0, double y0, double x1, double y1) {
  const double dx = std::max({x0 - p.x, 0.0, p.x - x1}), dy = std::max({y0 - p.y, 0.0, p.y - y1});
  return std::hypot(dx, dy);
}

}  // namespace

TEST_CASE("a niche whose back wall is the bounds has waiting places at its back corners") {
  // walls above y = 1.2 but for the niche x in [9, 11]; the bounds' top y = 4 closes it
  WorldOptions o;
  o.robot_radius = 0.5;
  o.bounds = Box{0, 0, 20, 4};
  const World w({square_obstacle(-1, 1.2, 9, 5), square_obstacle(11, 1.2, 21, 5)}, o);
  const std::vector<Point> places = static_waiting_places(w.cspace());
  // the niche's back corners, where the walls' grown sides meet the free box's top (y = 3.5)
  for (double x : {9.5, 10.5}) {
    INFO("corner at x = " << x);
    const bool found = std::any_of(places.begin(), places.end(), [&](Point p) {
      return std::abs(p.x - x) < 0.3 && p.y > 3.0 && p.y <= 3.5 && p.x > 9.5 - 1e-9 && p.x < 10.5 + 1e-9;
    });
    REQUIRE(found);
  }
  for (Point p : places) REQUIRE(w.cspace().point_free(p));
}

TEST_CASE("a mover's corners stand where its grown shape turns, at each pose it stands at") {
  WorldOptions o;
  o.robot_radius = 0.4;
  const World w({}, o);
  // a unit box that stands at (0, 0) until t = 0, goes to (3, 0) by t = 1, waits there until
  // t = 2, turns up to (5, 5) by t = 3 and rests: three poses, four corners each (a turn is none)
  const MovingObstacle cart{square_obstacle(0, 0, 1, 1), {{0, 0, 0}, {1, 3, 0}, {2, 3, 0}, {3, 5, 5}}, "cart"};
  const std::vector<Point> places = mover_corner_places(w.cspace(), cart);
  REQUIRE(places.size() == 12);  // keys 0 (first), 1 (it waits from then), 3 (last)
  for (const MotionKey& k : cart.motion) {
    for (double cx : {k.dx - 0.4, k.dx + 1.4})
      for (double cy : {k.dy - 0.4, k.dy + 1.4}) {
        // the grown box's corner, a hair farther out along the diagonal
        const auto near = std::find_if(places.begin(), places.end(),
                                       [&](Point p) { return std::hypot(p.x - cx, p.y - cy) < 1e-5; });
        REQUIRE(near != places.end());
        REQUIRE(box_distance(*near, k.dx, k.dy, k.dx + 1, k.dy + 1) > 0.4);
      }
  }
  // a circle: its circumscribed octagon, beyond R + r; a corner inside a static obstacle is left out
  const MovingObstacle ball{make_circle({0, 0}, 1), {{0, 0, 0}}, "ball"};
  const std::vector<Point> octagon = mover_corner_places(w.cspace(), ball);
  REQUIRE(octagon.size() == 8);
  for (Point p : octagon) REQUIRE(std::hypot(p.x, p.y) > 1.4);
  const World walled({square_obstacle(1.5, -0.5, 3, 0.5)}, o);
  REQUIRE(mover_corner_places(walled.cspace(), ball).size() == 7);
}
