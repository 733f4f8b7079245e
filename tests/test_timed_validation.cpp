// The exact timed judge (issue 24) through the public API: World with moving obstacles and
// validate(world, query, TimedPath). Cases decided by hand: touching at exactly r is valid and
// one ulp closer is not, a wait one ulp too short, a segment one ulp too fast, the timing rules,
// the start at t = 0 and the goal at arrival, motion held before its first and after its last
// key, a motion split at its key times; and the small helpers of motion.h.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "psoplan/psoplan.h"

using namespace psoplan;

namespace {

using Kind = Violation::Kind;

MovingObstacle mover(Obstacle shape, Motion motion, std::string name = "") {
  return {std::move(shape), std::move(motion), std::move(name)};
}

// A far-away decoy, so that a violation's obstacle index is not 0 by default.
MovingObstacle decoy() { return mover(make_circle({100, 100}, 1), {{0, 0, 0}}, "decoy"); }

World moving_world(std::vector<MovingObstacle> moving, double r = 1, double v = 1,
                   std::vector<Obstacle> statics = {}, std::optional<Box> bounds = std::nullopt,
                   AfterArrival after = AfterArrival::stay) {
  WorldOptions o;
  o.robot_radius = r;
  o.robot_speed = v;
  o.bounds = bounds;
  o.after_arrival = after;
  return World(std::move(statics), o, {}, "test", std::move(moving));
}

ValidationResult judge(const World& world, const TimedPath& path) {
  return validate(world, {path.front().p(), path.back().p()}, path);
}

// The robot waits at (-4, 0) until t = 4, then runs along the x axis at speed 1 to (4, 0) at
// t = 12, so x(t) = t - 8. Moving obstacle 1 moves the other way, x(t) = 16 - 2t, at height
// `lift` (its motion's dy): at t = 8 both are at x = 0, the only instant they are closest.
TimedPath wait_then_run() { return {{-4, 0, 0}, {-4, 0, 4}, {4, 0, 12}}; }

void require_violation_at_instant(const ValidationResult& v, std::size_t segment, std::size_t obstacle, double t) {
  REQUIRE_FALSE(v.valid);
  REQUIRE(v.violation->kind == Kind::moving_obstacle);
  REQUIRE(v.violation->segment == segment);
  REQUIRE(v.violation->obstacle == obstacle);
  REQUIRE(v.violation->time_from <= t);
  REQUIRE(t <= v.violation->time_to);
  REQUIRE(v.violation->time_to - v.violation->time_from < 1e-6);  // an ulp's worth of overlap
  // r^2 - d^2 > 0, exactly (it may be far below the smallest double)
  REQUIRE(v.violation->shortfall_exact.find_first_of("-0") != 0);
  REQUIRE_FALSE(v.violation->shortfall_exact.empty());
}

}  // namespace

TEST_CASE("a moving circle passing the robot at exactly r at one instant is valid, one ulp closer is not",
          "[timed]") {
  // centre (0, 1) lifted by dy: at dy = 1 the distance at t = 8 is exactly R + r = 2
  auto world = [](double dy) {
    return moving_world({decoy(), mover(make_circle({0, 1}, 1), {{4, 8, dy}, {12, -8, dy}}, "cart")});
  };
  const ValidationResult touching = judge(world(1), wait_then_run());
  REQUIRE(touching.valid);
  REQUIRE(touching.timed);
  REQUIRE(touching.arrival_time == 12);

  const World closer = world(std::nextafter(1.0, 0.0));
  const ValidationResult v = judge(closer, wait_then_run());
  require_violation_at_instant(v, 1, 1, 8);
  REQUIRE(v.violation->piece_exact == "[4/1, 12/1]");
  const std::string message = violation_message(closer, *v.violation);
  REQUIRE(message.find("segment 1 comes closer than r to moving obstacle 1 (cart) between t = ") == 0);
}

TEST_CASE("a moving polygon whose corner passes the robot at exactly r is valid, one ulp closer is not",
          "[timed]") {
  // a diamond whose lowest corner, (0, 0) as written, is lifted by dy: at dy = 1 it passes the
  // robot's centre at exactly r = 1 at t = 8
  const Obstacle diamond = make_polygon({{0, 0}, {1, 1}, {0, 2}, {-1, 1}});
  auto world = [&](double dy) { return moving_world({decoy(), mover(diamond, {{4, 8, dy}, {12, -8, dy}})}); };
  REQUIRE(judge(world(1), wait_then_run()).valid);
  require_violation_at_instant(judge(world(std::nextafter(1.0, 0.0)), wait_then_run()), 1, 1, 8);
  // the robot's own course one ulp lower brings it one ulp closer just as well
  const double low = std::nextafter(0.0, 1.0);
  const TimedPath raised{{-4, low, 0}, {-4, low, 4}, {4, low, 12}};
  require_violation_at_instant(judge(world(1), raised), 1, 1, 8);
}

TEST_CASE("a moving polygon edge sliding past at exactly r is valid throughout, one ulp closer is not",
          "[timed]") {
  // a box whose bottom edge moves along y = 1 while the robot (r = 1) runs along y = 0 under it:
  // distance exactly r for as long as they overlap, then the box is past
  const Obstacle box = make_polygon({{-1, 1}, {1, 1}, {1, 3}, {-1, 3}});
  auto world = [&](double dy) { return moving_world({decoy(), mover(box, {{4, 8, dy}, {12, -8, dy}})}); };
  REQUIRE(judge(world(0), wait_then_run()).valid);
  const ValidationResult v = judge(world(-std::numeric_limits<double>::denorm_min()), wait_then_run());
  REQUIRE_FALSE(v.valid);
  REQUIRE(v.violation->kind == Kind::moving_obstacle);
  REQUIRE(v.violation->obstacle == 1);
  // they overlap in x while |(16 - 2t) - (t - 8)| <= 1, for t in [23/3, 25/3]
  REQUIRE(v.violation->time_from <= 23.0 / 3);
  REQUIRE(v.violation->time_from > 23.0 / 3 - 1e-9);
  REQUIRE(v.violation->time_to >= 25.0 / 3);
  REQUIRE(v.violation->time_to < 25.0 / 3 + 1e-9);
}

TEST_CASE("a mover passing diagonally at exactly r is valid where no bounding box decides it", "[timed]") {
  // The robot waits at the origin; seen from it the mover runs along (4, -3) and its nearest
  // point passes (3, 4) or (-3, -4) at t = 5: distance exactly 5, while the boxes swept by robot
  // and mover overlap. One ulp closer (the robot's wait one ulp off the origin) is a violation.
  const World circle = moving_world({decoy(), mover(make_circle({0, 0}, 1), {{0, -1, 7}, {10, 7, 1}})}, 4);
  const Obstacle box = make_polygon({{-2, -2}, {0, -2}, {0, 0}, {-2, 0}});  // corner (0, 0) passes (-3, -4)
  const World corner = moving_world({decoy(), mover(box, {{0, -7, -1}, {10, 1, -7}})}, 5);
  auto wait_at = [](double x) { return TimedPath{{x, 0, 0}, {x, 0, 10}}; };
  REQUIRE(judge(circle, wait_at(0)).valid);
  require_violation_at_instant(judge(circle, wait_at(std::nextafter(0.0, 1.0))), 0, 1, 5);
  REQUIRE(judge(corner, wait_at(0)).valid);
  require_violation_at_instant(judge(corner, wait_at(std::nextafter(0.0, -1.0))), 0, 1, 5);
}

TEST_CASE("a robot wholly inside a moving polygon is a violation, inside its hole it is not", "[timed]") {
  const Obstacle ring = make_polygon({{-10, -10}, {10, -10}, {10, 10}, {-10, 10}}, {{{-3, -3}, {3, -3}, {3, 3}, {-3, 3}}});
  const World world = moving_world({decoy(), mover(ring, {{0, 0, 0}, {4, 1, 1}})});
  REQUIRE(judge(world, {{0, 0, 0}, {0, 0, 4}, {1, 0, 5}}).valid);  // in the hole, 1.5 or more from its edges
  const ValidationResult solid = judge(world, {{6, 0, 0}, {6, 0, 4}, {7, 0, 5}});  // in the ring, 2 from its edges
  REQUIRE_FALSE(solid.valid);
  REQUIRE(solid.violation->segment == 0);
  REQUIRE(solid.violation->obstacle == 1);
  REQUIRE(solid.violation->time_from == 0);
  REQUIRE(solid.violation->time_to == 4);
}

TEST_CASE("a wait exactly long enough is valid, one ulp too short is not", "[timed]") {
  // A circle (R = 1, r = 1) comes down onto the robot's route, touching the waiting robot at
  // t = 5, then runs ahead of it at the robot's speed: leaving at t = 5 the robot follows at
  // exactly R + r; leaving one ulp earlier it is closer throughout.
  const World world = moving_world({decoy(), mover(make_circle({2, 0}, 1), {{0, 0, 10}, {5, 0, 0}, {100, 95, 0}})});
  auto path = [](double leave) { return TimedPath{{0, 0, 0}, {0, 0, leave}, {10, 0, 15}}; };
  REQUIRE(judge(world, path(5)).valid);
  const ValidationResult early = judge(world, path(std::nextafter(5.0, 0.0)));
  REQUIRE_FALSE(early.valid);
  REQUIRE(early.violation->kind == Kind::moving_obstacle);
  REQUIRE(early.violation->segment == 1);
  REQUIRE(early.violation->obstacle == 1);
  REQUIRE(early.violation->time_from < 5);
  REQUIRE(early.violation->time_to >= 5);
  // waiting is judged as well: a wait while the circle comes closer than r is a violation
  const World lower = moving_world({mover(make_circle({1.5, 0}, 1), {{0, 0, 10}, {5, 0, 0}})});
  const ValidationResult waiting = judge(lower, {{0, 0, 0}, {0, 0, 6}});
  REQUIRE_FALSE(waiting.valid);
  REQUIRE(waiting.violation->segment == 0);
  REQUIRE(waiting.violation->time_to >= 5);
}

TEST_CASE("a segment exactly at the robot speed is valid, one ulp faster is too_fast", "[timed]") {
  const World world = moving_world({decoy()}, 1, 2);  // v = 2: 3-4-5 in 2.5 s, exact in doubles
  const TimedPath exact{{0, 0, 0}, {0, 0, 1}, {3, 4, 3.5}};
  REQUIRE(judge(world, exact).valid);
  const TimedPath fast{{0, 0, 0}, {0, 0, 1}, {3, 4, std::nextafter(3.5, 0.0)}};
  const ValidationResult v = judge(world, fast);
  REQUIRE_FALSE(v.valid);
  REQUIRE(v.violation->kind == Kind::too_fast);
  REQUIRE(v.violation->segment == 1);
  REQUIRE(v.violation->time_from == 1);
  REQUIRE(v.violation->time_to == fast[2].t);
  REQUIRE(std::stod(v.violation->shortfall) > 0);
  // the times as they are (shortest round-trip digits): %.12g wrote 3.5, which is not too fast
  REQUIRE(violation_message(world, *v.violation)
              .find("segment 1 (t = 1 to 3.4999999999999996) covers 5 in 2.4999999999999996 s: faster than the "
                    "robot speed 2 (it needs 2.5 s; ") == 0);
  // a jump: moving in no time at all
  const ValidationResult jump = judge(world, {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}});
  REQUIRE(jump.violation->kind == Kind::too_fast);
}

TEST_CASE("a timed path begins at t = 0 and its times never decrease: else bad_timing", "[timed]") {
  const World world = moving_world({decoy()});
  const ValidationResult late = judge(world, {{0, 0, 0.5}, {1, 0, 2}});
  REQUIRE_FALSE(late.valid);
  REQUIRE(late.violation->kind == Kind::bad_timing);
  REQUIRE(late.violation->message() == "the path begins at t = 0.5: a timed path begins at t = 0");
  const ValidationResult back = judge(world, {{0, 0, 0}, {1, 0, 2}, {1, 0, 1}, {2, 0, 3}});
  REQUIRE(back.violation->kind == Kind::bad_timing);
  REQUIRE(back.violation->segment == 2);  // the point whose time is wrong
  REQUIRE(back.violation->message() == "point 2: t = 1 comes before the previous point's 2 (t never decreases)");
  // -0 is 0, and repeated times at one place are a (zero-length) wait
  REQUIRE(judge(world, {{0, 0, -0.0}, {0, 0, 0}, {1, 0, 1}, {1, 0, 1}}).valid);
}

TEST_CASE("a time that is not finite and an untimed path on a moving world are input errors", "[timed]") {
  const World world = moving_world({decoy()});
  const Query q{{0, 0}, {1, 0}};
  for (double bad : {std::nan(""), double(INFINITY), -double(INFINITY), 1e301, -1e301})
    REQUIRE_THROWS_AS(validate(world, q, TimedPath{{0, 0, 0}, {1, 0, bad}}), InputError);
  REQUIRE_THROWS_AS(validate(world, q, TimedPath{{0, 0, 0}, {1, std::nan(""), 2}}), InputError);
  try {
    validate(world, q, std::vector<Point>{{0, 0}, {1, 0}});
    FAIL("an untimed path was judged");
  } catch (const InputError& e) {
    REQUIRE(std::string(e.what()).find("LINESTRING M") != std::string::npos);
  }
  REQUIRE_THROWS_AS(validate(world, q, CurvedPath{{{0, 0}, false}, {{1, 0}, false}}), InputError);
}

TEST_CASE("the goal is judged at the arrival time and, with after_arrival leave, the robot is gone after it", "[timed]") {
  // a circle that comes down onto the goal (10, 0) between t = 4.95 and t = 5 and stays there
  const std::vector<MovingObstacle> onto_goal{decoy(), mover(make_circle({10, 0}, 0.5), {{4.95, 0, 50}, {5, 0, 0}})};
  const World world = moving_world(onto_goal, 1, 4, {}, std::nullopt, AfterArrival::leave);
  REQUIRE(judge(world, {{0, 0, 0}, {10, 0, 4.9}}).valid);
  // a robot that stays there (the default) is hit after it arrived: the hold is the last segment
  const ValidationResult stays = judge(moving_world(onto_goal, 1, 4), {{0, 0, 0}, {10, 0, 4.9}});
  REQUIRE_FALSE(stays.valid);
  REQUIRE(stays.violation->kind == Kind::moving_obstacle);
  REQUIRE(stays.violation->at_goal);
  REQUIRE(stays.violation->segment == 1);
  REQUIRE(stays.violation->obstacle == 1);
  REQUIRE(stays.violation->time_from >= 4.9);
  REQUIRE(stays.violation->time_to <= 5);
  REQUIRE_THAT(stays.violation->message(), Catch::StartsWith("staying at the goal after arriving, the robot comes closer "
                                                             "than r to moving obstacle 1 between t = "));
  const ValidationResult at5 = judge(world, {{0, 0, 0}, {10, 0, 5}});
  REQUIRE_FALSE(at5.valid);
  REQUIRE(at5.violation->kind == Kind::moving_obstacle);
  REQUIRE(at5.violation->obstacle == 1);
  REQUIRE(at5.violation->time_from < 5);
  REQUIRE(at5.violation->time_to == 5);
  // a circle that crosses the goal after the robot arrived
  const std::vector<MovingObstacle> crossing{mover(make_circle({10, 0}, 0.5), {{6, 0, 50}, {8, 0, -50}})};
  const World after = moving_world(crossing, 1, 4, {}, std::nullopt, AfterArrival::leave);
  REQUIRE(judge(after, {{0, 0, 0}, {10, 0, 5}}).valid);
  REQUIRE_FALSE(judge(after, {{0, 0, 0}, {10, 0, 5}, {10, 0, 7}}).valid);  // waiting there: met
  const ValidationResult held = judge(moving_world(crossing, 1, 4), {{0, 0, 0}, {10, 0, 5}});
  REQUIRE_FALSE(held.valid);  // staying there: met too
  REQUIRE(held.violation->at_goal);
  REQUIRE(held.violation->time_from > 6);
  REQUIRE(held.violation->time_to < 8);
}

TEST_CASE("the start is judged at t = 0 and not before", "[timed]") {
  // on the start at t = 0, leaving by t = 1
  const World leaving = moving_world({decoy(), mover(make_circle({0, 0}, 0.5), {{0, 0, 0}, {1, 0, 50}})}, 1, 1);
  const ValidationResult v = judge(leaving, {{0, 0, 0}, {0, 0, 2}, {1, 0, 3}});
  REQUIRE_FALSE(v.valid);
  REQUIRE(v.violation->segment == 0);
  REQUIRE(v.violation->obstacle == 1);
  REQUIRE(v.violation->time_from == 0);
  // a path that stays at the start for no time is judged at t = 0 too (a single point is not a
  // path: validate refuses it, as the CLI and Python do)
  REQUIRE_FALSE(judge(leaving, {{0, 0, 0}, {0, 0, 0}}).valid);
  // on the start until t = -1, gone by t = 0: the robot was not there yet
  const World gone = moving_world({mover(make_circle({0, 0}, 0.5), {{-5, 0, 0}, {-1, 0, 50}})}, 1, 1);
  REQUIRE(judge(gone, {{0, 0, 0}, {0, 0, 2}, {1, 0, 3}}).valid);
  REQUIRE(judge(gone, {{0, 0, 0}, {0, 0, 0}}).valid);
}

TEST_CASE("a motion holds its first offset before its first key and its last after its last", "[timed]") {
  // keys only at t = 3 and 4: before t = 3 the circle stands at (1, 0), after t = 4 at (8, 0)
  const World world = moving_world({mover(make_circle({0, 0}, 0.5), {{3, 1, 0}, {4, 8, 0}})}, 0.5, 1);
  // up the line x = 1, at y = 0 at t = 2: met before the first key, while |y| < R + r = 1
  const ValidationResult before = judge(world, {{1, -2, 0}, {1, 2, 4}});
  REQUIRE_FALSE(before.valid);
  REQUIRE(before.violation->piece_exact == "[0/1, 3/1]");
  REQUIRE(before.violation->time_from == Approx(1).epsilon(1e-12));
  REQUIRE(before.violation->time_to == Approx(3).epsilon(1e-12));
  // up the line x = 8, at y = 0 at t = 5: met after the last key
  const ValidationResult after = judge(world, {{8, -5, 0}, {8, 5, 10}});
  REQUIRE_FALSE(after.valid);
  REQUIRE(after.violation->piece_exact == "[4/1, 10/1]");
  REQUIRE(after.violation->time_from == Approx(4).epsilon(1e-12));
  REQUIRE(after.violation->time_to == Approx(6).epsilon(1e-12));
  // up the line x = 1 again, at y = 0 at t = 5: the circle has gone to (8, 0)
  REQUIRE(judge(world, {{1, -5, 0}, {1, 5, 10}}).valid);
}

TEST_CASE("a motion of several keys is split at its key times: a violation only in the middle piece", "[timed]") {
  // the robot waits at the origin for 6 s; the circle's keys at t = 0, 2, 4, 6 are all far away,
  // and so is the straight line from its first to its last offset, but between t = 2 and 4 it
  // passes through the origin (at t = 3)
  const Motion m{{0, 10, 10}, {2, 8, 8}, {4, -8, -8}, {6, 10, -10}};
  const World world = moving_world({decoy(), mover(make_circle({0, 0}, 1), m)});
  const ValidationResult v = judge(world, {{0, 0, 0}, {0, 0, 6}});
  REQUIRE_FALSE(v.valid);
  REQUIRE(v.violation->kind == Kind::moving_obstacle);
  REQUIRE(v.violation->segment == 0);
  REQUIRE(v.violation->obstacle == 1);
  REQUIRE(v.violation->piece_exact == "[2/1, 4/1]");
  // |centre| = 16 sqrt(2) |t - 3| / 2 < 2 for |t - 3| < 1 / (4 sqrt(2))
  const double half = 1 / (4 * std::sqrt(2.0));
  REQUIRE(v.violation->time_from == Approx(3 - half).epsilon(1e-12));
  REQUIRE(v.violation->time_to == Approx(3 + half).epsilon(1e-12));
  // and exactly: 3 -+ sqrt(1/32), the roots of |centre|^2 = 4 (the circle's R + r = 1 + 1)
  REQUIRE(v.violation->time_exact.first == "3/1 - sqrt(1/32)");
  REQUIRE(v.violation->time_exact.second == "3/1 + sqrt(1/32)");
  // robot moving through the key times on one segment: the same piece, split inside the segment
  const ValidationResult moving = judge(world, {{0, 0, 0}, {0, 0, 1}, {0, 0, 6}});
  REQUIRE(moving.violation->segment == 1);
  REQUIRE(moving.violation->piece_exact == "[2/1, 4/1]");
  // the circle sweeps the diagonal y = x: a robot waiting at (0, 5) is never within 2 of it
  REQUIRE(judge(world, {{0, 5, 0}, {0, 5, 6}}).valid);
}

TEST_CASE("static obstacles and the bounds are still judged on a moving world", "[timed]") {
  const Obstacle wall = make_polygon({{4, -1}, {5, -1}, {5, 1}, {4, 1}});
  const World world = moving_world({decoy()}, 0.5, 1, {wall}, Box{-10, -10, 10, 10});
  const ValidationResult hits = judge(world, {{0, 0, 0}, {0, 0, 1}, {8, 0, 9}});
  REQUIRE_FALSE(hits.valid);
  REQUIRE(hits.violation->kind == Kind::obstacle);
  REQUIRE(hits.violation->segment == 1);
  REQUIRE(hits.violation->obstacle == 0);
  REQUIRE(judge(world, {{0, 0, 0}, {0, 3, 3}, {8, 3, 11}}).valid);
  const ValidationResult out = judge(world, {{0, 0, 0}, {0, 9.75, 9.75}});
  REQUIRE_FALSE(out.valid);
  REQUIRE(out.violation->kind == Kind::out_of_bounds);
  // a moving obstacle met on an earlier segment than a static one comes first
  const World both = moving_world({mover(make_circle({0, 0}, 0.5), {{0, 0, 0}, {1, 0, 50}})}, 0.5, 1, {wall});
  const ValidationResult first = judge(both, {{0, 0, 0}, {0, 0, 0.5}, {8, 0, 8.5}});
  REQUIRE(first.violation->kind == Kind::moving_obstacle);
  REQUIRE(first.violation->segment == 0);
  // within one segment the static obstacle is reported before the moving one (the documented order)
  REQUIRE(judge(both, {{0, 0, 0}, {8, 0, 8}}).violation->kind == Kind::obstacle);
  // a static obstacle met on an earlier segment than a moving one comes first
  const World standing = moving_world({mover(make_circle({0, 0}, 0.5), {{0, 6, 3}})}, 0.5, 1, {wall});
  const ValidationResult later = judge(standing, {{0, 0, 0}, {0, 0, 2}, {6, 0, 8}, {6, 3, 11}});
  REQUIRE(later.violation->kind == Kind::obstacle);
  REQUIRE(later.violation->segment == 1);
  const ValidationResult around = judge(standing, {{0, 0, 0}, {0, 3, 3}, {6, 3, 9}});
  REQUIRE(around.violation->kind == Kind::moving_obstacle);
  REQUIRE(around.violation->segment == 1);
  // the endpoints are still the query's
  const ValidationResult wrong_goal = validate(world, {{0, 0}, {1, 1}}, TimedPath{{0, 0, 0}, {0, 3, 3}});
  REQUIRE(wrong_goal.violation->kind == Kind::goal_mismatch);
}

TEST_CASE("motion_fault names the key and what is wrong with it", "[timed]") {
  REQUIRE(motion_fault({}) == "motion: needs at least one [t, dx, dy]");
  REQUIRE(motion_fault({{0, 0, 0}}).empty());
  REQUIRE(motion_fault({{-3, 1, 2}, {0.5, 0, 0}, {7, -1e150, 1e150}}).empty());
  REQUIRE(motion_fault({{0, 0, 0}, {1, std::nan(""), 0}}) ==
          "motion[1]: not a finite number of magnitude at most 1e150");
  REQUIRE(motion_fault({{INFINITY, 0, 0}}) == "motion[0]: not a finite number of magnitude at most 1e150");
  REQUIRE(motion_fault({{0, 0, 1e151}}) == "motion[0]: not a finite number of magnitude at most 1e150");
  REQUIRE(motion_fault({{0, 0, 0}, {3, 0, 0}, {1, 0, 0}}) ==
          "motion[2]: time 1 is not after 3 (times must increase strictly)");
  REQUIRE(motion_fault({{0, 0, 0}, {0, 1, 0}}) == "motion[1]: time 0 is not after 0 (times must increase strictly)");
  REQUIRE(motion_fault({{0.1, 0, 0}, {0.1, 1, 0}}) ==
          "motion[1]: time 0.10000000000000001 is not after 0.10000000000000001 (times must increase strictly)");
}

TEST_CASE("a World refuses a bad motion naming the moving obstacle, and movers need a speed and a radius",
          "[timed]") {
  WorldOptions o;
  o.robot_radius = 1;
  o.robot_speed = 1;
  try {
    World({}, o, {}, "", {decoy(), mover(make_circle({0, 0}, 1), {{1, 0, 0}, {1, 2, 0}}, "door")});
    FAIL("a bad motion was taken");
  } catch (const std::invalid_argument& e) {
    REQUIRE(std::string(e.what()) ==
            "moving obstacle 1 (door): motion[1]: time 1 is not after 1 (times must increase strictly)");
  }
  o.robot_speed.reset();
  REQUIRE_THROWS_WITH(World({}, o, {}, "", {decoy()}),
                      "a world with moving obstacles needs the robot's speed (robot_speed > 0)");
  o.robot_speed = 0;  // a speed out of range, not "none"
  REQUIRE_THROWS_WITH(World({}, o, {}, "", {decoy()}), Catch::StartsWith("robot speed must be a finite number in "));
  o.robot_speed = 1, o.robot_radius = 0;
  REQUIRE_THROWS_AS(World({}, o, {}, "", {decoy()}), std::invalid_argument);
  o.robot_radius = 1, o.robot_speed = std::nan("");
  REQUIRE_THROWS_AS(World({}, o, {}, "", {decoy()}), std::invalid_argument);
  o.robot_speed = 1;
  const World w({}, o, {}, "", {decoy(), mover(make_circle({0, 0}, 1), {{0, 0, 0}})});
  REQUIRE(w.has_motion());
  REQUIRE(w.describe_moving(0) == "moving obstacle 0 (decoy)");
  REQUIRE(w.describe_moving(1) == "moving obstacle 1");
}

TEST_CASE("offset_at holds the first offset before the keys, the last after them, and is linear between",
          "[timed]") {
  const Motion m{{1, 2, -2}, {3, 6, 0}, {4, 6, 10}};
  REQUIRE(offset_at(m, -1e9) == Point{2, -2});
  REQUIRE(offset_at(m, 1) == Point{2, -2});
  REQUIRE(offset_at(m, 2) == Point{4, -1});
  REQUIRE(offset_at(m, 3) == Point{6, 0});
  REQUIRE(offset_at(m, 3.5) == Point{6, 5});
  REQUIRE(offset_at(m, 4) == Point{6, 10});
  REQUIRE(offset_at(m, 1e9) == Point{6, 10});
  REQUIRE(offset_at({{5, 7, 8}}, 0) == Point{7, 8});
  REQUIRE(offset_at({{5, 7, 8}}, 9) == Point{7, 8});
  REQUIRE(offset_at({}, 9) == Point{0, 0});
  REQUIRE(motion_end(m) == 4);
  REQUIRE(motion_end({}) == 0);
}

TEST_CASE("translated moves a shape by an offset, and a timed path's points and arrival time", "[timed]") {
  const Obstacle c = translated(make_circle({1, 2}, 3), {10, -1});
  REQUIRE(c.circle.center == Point{11, 1});
  REQUIRE(c.circle.radius == 3);
  const Obstacle p = translated(make_polygon({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {2, 1}, {2, 2}, {1, 2}}}), {1, 1});
  for (Point q : p.polygons[0].outer) REQUIRE((q.x >= 1 && q.x <= 5 && q.y >= 1 && q.y <= 5));
  for (Point q : p.polygons[0].holes[0]) REQUIRE((q.x >= 2 && q.x <= 3 && q.y >= 2 && q.y <= 3));
  const TimedPath path{{0, 0, 0}, {1, 2, 3}, {1, 2, 4.5}};
  REQUIRE(timed_points(path) == std::vector<Point>{{0, 0}, {1, 2}, {1, 2}});
  REQUIRE(arrival_time(path) == 4.5);
  REQUIRE(arrival_time({}) == 0);
}

TEST_CASE("a timed path on a static world: its times are judged always, its speed when the world has one",
          "[timed]") {
  WorldOptions o;
  o.robot_radius = 0.5;
  const World no_speed({make_circle({5, 5}, 1)}, o);
  auto verdict = [](const World& w, const TimedPath& p) { return validate(w, {p.front().p(), p.back().p()}, p); };
  REQUIRE(verdict(no_speed, {{0, 0, 1}, {1, 0, 2}}).violation->kind == Kind::bad_timing);
  REQUIRE(verdict(no_speed, {{0, 0, 0}, {1, 0, 2}, {2, 0, 1}}).violation->kind == Kind::bad_timing);
  REQUIRE(verdict(no_speed, {{0, 0, 0}, {100, 0, 0.001}}).valid);  // no speed: any speed
  REQUIRE(verdict(no_speed, {{0, 0, 0}, {5, 4, 1}}).violation->kind == Kind::obstacle);
  o.robot_speed = 1;
  const World with_speed({make_circle({5, 5}, 1)}, o);
  REQUIRE(verdict(with_speed, {{0, 0, 0}, {100, 0, 0.001}}).violation->kind == Kind::too_fast);
  REQUIRE(verdict(with_speed, {{0, 0, 0}, {3, 4, 5}}).valid);
  // and an untimed path there is judged as ever
  REQUIRE(validate(with_speed, {{0, 0}, {100, 0}}, std::vector<Point>{{0, 0}, {100, 0}}).valid);
}

// Issue 32, item 13: "covers 10 in 10 s: faster than the robot speed 1 (it needs 10 s)" said no
// why: 11.2 - 1.2 is 9.99999999999999933... exactly, which %.12g (and the double difference) round to 10.
TEST_CASE("a too_fast message shows why: the exact duration and the exact excess", "[timed]") {
  const World world = moving_world({decoy()});
  const ValidationResult v = judge(world, {{0, 0, 0}, {0, 0, 1.2}, {10, 0, 11.2}});
  REQUIRE(v.violation->kind == Kind::too_fast);
  const std::string m = violation_message(world, *v.violation);
  INFO(m);
  REQUIRE(m.find("segment 1 (t = 1.2 to 11.2) covers 10 in 9.999999999999999333866185 s: faster than the robot speed 1 "
                 "(it needs 10 s; |dp|^2 - v^2 dt^2 = ") == 0);
  REQUIRE(m.find(" = " + v.violation->shortfall + " (exactly " + v.violation->shortfall_exact + ") > 0)") !=
          std::string::npos);
  REQUIRE(std::stod(v.violation->shortfall) > 0);
  // a duration the doubles hold exactly is written in its shortest digits
  const std::string plain = judge(world, {{0, 0, 0}, {0, 0, 0.5}, {10, 0, 2.5}}).violation->message();
  REQUIRE(plain == "segment 1 (t = 0.5 to 2.5) covers 10 in 2 s: faster than the robot speed 1 (it needs 10 s; "
                   "|dp|^2 - v^2 dt^2 = 96 > 0)");
}

TEST_CASE("a segment both too fast and in a mover's way is told both", "[timed]") {
  const World world = moving_world({decoy(), mover(make_circle({0, 0}, 1), {{0, 0, 0}}, "post")});
  const ValidationResult v = judge(world, {{-4, 0, 0}, {4, 0, 1}});  // 8 in 1 s, through the post
  REQUIRE(v.violation->kind == Kind::too_fast);
  const std::string m = violation_message(world, *v.violation);
  INFO(m);
  REQUIRE(m.find("segment 0 (t = 0 to 1) covers 8 in 1 s: faster than the robot speed 1 (it needs 8 s; ") == 0);
  REQUIRE(m.find("; also segment 0 comes closer than r to moving obstacle 1 (post) between t = ") != std::string::npos);
  // only too fast: nothing more is said
  const std::string alone = violation_message(world, *judge(world, {{-4, 5, 0}, {4, 5, 1}}).violation);
  REQUIRE(alone.find("; also") == std::string::npos);
}

// Issue 32, item 20: validate(world, query, TimedPath{}) said "the path begins at (0, 0), not at
// the start (0, 0), 0 away"; the CLI and Python say a path needs 2 points, and so does the library.
TEST_CASE("validate refuses a path of fewer than 2 points with one message, every overload", "[timed][validate][input]") {
  auto message = [](auto&& call) {
    try {
      call();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no InputError");
  };
  const World moving = moving_world({decoy()});
  const Query q{{0, 0}, {0, 0}};
  REQUIRE(message([&] { validate(moving, q, TimedPath{}); }) == "path: a path needs at least 2 points, found 0");
  REQUIRE(message([&] { validate(moving, q, TimedPath{{0, 0, 0}}); }) == "path: a path needs at least 2 points, found 1");
  const World still = World({}, WorldOptions{});
  REQUIRE(message([&] { validate(still, q, std::vector<Point>{}); }) == "path: a path needs at least 2 points, found 0");
  REQUIRE(message([&] { validate(still, q, std::vector<Point>{{0, 0}}); }) == "path: a path needs at least 2 points, found 1");
  REQUIRE(message([&] { validate(still, q, CurvedPath{}); }) == "path: a path needs at least 2 points, found 0");
  REQUIRE(path_size_fault(2).empty());
}
