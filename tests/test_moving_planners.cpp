// Planning among moving obstacles: every plan passes the exact timed judge, never arrives
// before the static lower bound, and the earliest-arrival reference (sipp) is never later than
// a plan it could have made (waiting at the start, then the straight line at top speed).
#include <catch2/catch.hpp>

#include <cmath>

#include "psoplan/planner/solve.h"
#include "scene_helpers.h"
#include "timed_reference_judge.h"

namespace psoplan {
namespace {

using test::circle_obstacle;
using test::square_obstacle;

MovingObstacle mover(Obstacle shape, Motion motion, std::string name = "") {
  return {std::move(shape), std::move(motion), std::move(name)};
}

// The independent judge of tests/timed_reference_judge.h agrees that a planned path is valid.
void require_reference_valid(const World& w, const Solution& s) {
  const test::TimedReferenceVerdict v = test::timed_reference_check(w.obstacles(), w.moving_obstacles(),
                                                                   w.robot_radius(), *w.options().robot_speed,
                                                                   s.timed_path);
  REQUIRE(v.kind == test::TimedReferenceVerdict::Kind::valid);
}

World moving_world(std::vector<Obstacle> statics, std::vector<MovingObstacle> movers, double r, double v,
                   AfterArrival after = AfterArrival::stay) {
  WorldOptions o;
  o.robot_radius = r;
  o.robot_speed = v;
  o.after_arrival = after;
  return World(std::move(statics), o, {}, "test", std::move(movers));
}

// The named planner's plan with its defaults.
Solution plan_with(const char* planner, const World& w, const Query& q) {
  SolveOptions o;
  o.planner = planner;
  return solve(w, q, o);
}

// sipp's plan, exactly valid by both judges (the test fails when it is not ok).
Solution sipp_plan(const World& w, const Query& q) {
  const Solution s = plan_with("sipp", w, q);
  INFO(s.reason);
  REQUIRE(s.ok());
  REQUIRE(s.validation->valid);
  require_reference_valid(w, s);
  return s;
}

// The earliest arrival of "wait at the start until tau, then straight at top speed", over tau on
// a grid of `step`, judged exactly: an upper bound on the earliest arrival (up to the step).
std::optional<double> wait_then_go(const World& w, Query q, double step, double horizon) {
  const double T = distance(q.start, q.goal) / *w.options().robot_speed;
  for (double tau = 0; tau <= horizon; tau += step) {
    TimedPath p{{q.start.x, q.start.y, 0}};
    if (tau > 0) p.push_back({q.start.x, q.start.y, tau});
    p.push_back({q.goal.x, q.goal.y, std::nextafter(tau + T, 1e300)});
    if (validate(w, q, p).valid) return p.back().t;
  }
  return std::nullopt;
}

TEST_CASE("sipp dodges a circle crossing the straight route and arrives no later than waiting can") {
  // the mover crosses x = 5 upwards at speed 1; the straight route meets it at t = 5
  const World w = moving_world({}, {mover(circle_obstacle(5, -6, 1), {{0, 0, 0}, {12, 0, 12}})}, 0.5, 1);
  const Query q{{0, 0}, {10, 0}};
  const Solution s = sipp_plan(w, q);
  REQUIRE(s.timed_path.front().t == 0);
  REQUIRE(*s.arrival_time >= *s.static_lower_bound);
  REQUIRE(*s.static_lower_bound == Approx(10));
  REQUIRE(*s.arrival_time > 10);  // the straight line at top speed collides
  const std::optional<double> upper = wait_then_go(w, q, 0.01, 30);
  REQUIRE(upper);
  REQUIRE(*s.arrival_time <= *upper + 1e-6);
  // going round behind the circle (by its corners and step-aside places) beats waiting for it:
  // 10.56 against 13.12
  REQUIRE(*s.arrival_time < *upper - 1);
}

TEST_CASE("sipp passes a door that slides open by waiting in front of it") {
  // a wall x in [4, 5] with a gap y in [-1, 1], closed by a box that slides up out of it
  // between t = 6 and t = 8
  std::vector<Obstacle> walls{square_obstacle(4, 1, 5, 10), square_obstacle(4, -10, 5, -1)};
  const World w =
      moving_world(walls, {mover(square_obstacle(4, -1, 5, 1), {{6, 0, 0}, {8, 0, 3}}, "door")}, 0.4, 1);
  const Query q{{0, 0}, {9, 0}};
  const Solution s = sipp_plan(w, q);
  // the disk's centre is in the gap (x in [4, 5], y >= -0.6: above the lower wall) only once the
  // box's bottom is at y >= -0.2, offset 0.8, at t = 6 + 2 * 0.8 / 3; from x = 4 to the goal is 5
  // at least (before that it may come as near as the box's corner allows)
  const double open = 6 + 2 * 0.8 / 3;
  REQUIRE(*s.arrival_time >= open + 5 - 1e-6);
  REQUIRE(*s.arrival_time <= *wait_then_go(w, q, 0.01, 30) + 1e-6);
}

TEST_CASE("pso on moving scenes arrives no later than its sipp guide, exactly valid, the same for the same seed") {
  std::vector<Obstacle> walls{square_obstacle(4, 1, 5, 10), square_obstacle(4, -10, 5, -1)};
  const World door = moving_world(walls, {mover(square_obstacle(4, -1, 5, 1), {{6, 0, 0}, {8, 0, 3}})}, 0.4, 1);
  const World crossing = moving_world({square_obstacle(2, 2, 3, 3)},
                                      {mover(circle_obstacle(5, -6, 1), {{0, 0, 0}, {12, 0, 12}}),
                                       mover(square_obstacle(7, 4, 8, 5), {{1, 0, 0}, {9, 0, -9}})},
                                      0.5, 1);
  for (const World* w : {&door, &crossing}) {
    const Query q{{0, 0}, {9, 0}};
    SolveOptions o;
    o.planner = "sipp";
    const Solution reference = solve(*w, q, o);
    REQUIRE(reference.ok());
    o.planner = "pso";
    const Solution s = solve(*w, q, o);
    REQUIRE(s.ok());
    REQUIRE(s.validation->valid);
    require_reference_valid(*w, s);
    require_reference_valid(*w, reference);
    REQUIRE(*s.arrival_time <= *reference.arrival_time);
    REQUIRE(*s.arrival_time >= *s.static_lower_bound);
    const Solution again = solve(*w, q, o);
    REQUIRE(again.timed_path.size() == s.timed_path.size());
    for (std::size_t i = 0; i < s.timed_path.size(); ++i) {
      REQUIRE(again.timed_path[i].x == s.timed_path[i].x);
      REQUIRE(again.timed_path[i].t == s.timed_path[i].t);
    }
    o.parameters["minimise_length"] = true;
    const Solution shortest = solve(*w, q, o);
    REQUIRE(shortest.ok());
    REQUIRE(shortest.validation->valid);
    REQUIRE(shortest.validation->length <= reference.validation->length + 1e-9);
  }
}

TEST_CASE("sipp lets an oncoming box pass from the back of a niche in the corridor's wall") {
  // a corridor y in [-1, 1] with a niche [9, 11] x [1, 2.2] in its upper wall; a box as wide as
  // the corridor comes the other way and parks left of it at t = 36.25
  std::vector<Obstacle> walls{square_obstacle(0, 1, 9, 3), square_obstacle(11, 1, 20, 3),
                              square_obstacle(9, 2.2, 11, 3), square_obstacle(0, -3, 20, -1)};
  WorldOptions o;
  o.robot_radius = 0.4;
  o.robot_speed = 1;
  o.bounds = Box{-6, -3, 26, 3};
  const World w(walls, o, {}, "test", {mover(square_obstacle(24, -0.9, 25, 0.9), {{0, 0, 0}, {36.25, -29, 0}})});
  const Query q{{-2, -2}, {22, -2}};
  const Solution s = sipp_plan(w, q);
  bool in_niche = false;  // the disk's centre above the corridor: only in the niche
  for (const TimedPoint& p : s.timed_path) in_niche = in_niche || p.y > 1;
  REQUIRE(in_niche);
  // waiting left of the corridor until the box is out (x < -5 + 0.4 at t = 36.25) and then
  // going is later than 36.25 + 20: the niche is faster
  REQUIRE(*s.arrival_time < 45);
}

TEST_CASE("planners that do not take moving obstacles are refused on a moving world, with the ones that do") {
  const World w = moving_world({}, {mover(circle_obstacle(5, 5, 1), {{0, 0, 0}})}, 0.5, 1);
  for (const PlannerInfo& p : planner_infos()) {
    SolveOptions o;
    o.planner = p.name;
    o.parameters = test::quick_parameters(p);
    const Solution s = solve(w, {{0, 0}, {10, 0}}, o);
    if (p.capabilities.takes_moving_obstacles) {
      REQUIRE(s.ok());
      REQUIRE(s.validation->timed);
      REQUIRE(s.validation->valid);
    } else {
      REQUIRE(s.status == SolveStatus::bad_input);
      REQUIRE_THAT(s.reason, Catch::Contains("does not plan among moving obstacles") && Catch::Contains("sipp"));
    }
  }
}

TEST_CASE("a start that a mover covers at t = 0 is bad input naming the mover") {
  const World w = moving_world({}, {mover(circle_obstacle(0, 0, 1), {{0, 0, 0}, {5, 10, 0}}, "cart")}, 0.5, 1);
  const Solution s = plan_with("sipp", w, {{0, 0}, {10, 5}});
  REQUIRE(s.status == SolveStatus::bad_input);
  REQUIRE_THAT(s.reason, Catch::Contains("start") && Catch::Contains("moving obstacle 0 (cart)"));
}

TEST_CASE("a mover that parks on the only route for ever is no path for sipp and pso, not a crash") {
  // no static obstacles, so the corner graph has only the straight edge; the circle moves onto
  // it by t = 3 and stays: every departure is unsafe from then on, and before it the robot
  // cannot get past (it once departed at t = infinity and crashed converting it to a rational)
  // (a plan round the parked cart exists: issue 34; none found is not_found, never no_path)
  const World w = moving_world({}, {mover(circle_obstacle(5, -5, 1), {{0, 0, 0}, {3, 0, 5}}, "parked")}, 0.5, 1);
  for (const char* planner : {"sipp", "pso"}) {
    const Solution s = plan_with(planner, w, {{0, 0}, {10, 0}});
    INFO(planner << ": " << s.reason);
    REQUIRE((s.status == SolveStatus::not_found || s.ok()));
  }
}

TEST_CASE("no plan because a mover comes to rest on the goal: the reason names it and when") {
  // the cart reaches the goal (10, 0) at t = 4 and stays; the robot needs 10 s to get there
  const std::vector<MovingObstacle> cart{mover(circle_obstacle(10, 8, 1), {{0, 0, 0}, {4, 0, -8}}, "cart")};
  for (const char* planner : {"sipp", "pso"}) {
    const Solution s = plan_with(planner, moving_world({}, cart, 0.5, 1, AfterArrival::leave), {{0, 0}, {10, 0}});
    INFO(planner << ": " << s.reason);
    REQUIRE(s.status == SolveStatus::no_path);  // proven: it rests there from t = 4, the robot needs 10 s
    REQUIRE_THAT(s.reason, Catch::Contains("moving obstacle 0 (cart) comes to rest closer than the robot radius to the "
                                           "goal at t = 4 (its last key), no later than the robot could first get there"));
  }
  // a robot that stays at its goal has no plan when a mover comes to rest there at any time: at
  // t = 20 here, long after the straight line arrives (10)
  const std::vector<MovingObstacle> late{mover(circle_obstacle(10, 8, 1), {{16, 0, 0}, {20, 0, -8}}, "cart")};
  for (const char* planner : {"sipp", "pso"}) {
    const Solution stays = plan_with(planner, moving_world({}, late, 0.5, 1), {{0, 0}, {10, 0}});
    INFO(planner << ": " << stays.reason);
    REQUIRE(stays.status == SolveStatus::no_path);
    REQUIRE_THAT(stays.reason, Catch::Contains("comes to rest closer than the robot radius to the goal at t = 20 (its "
                                               "last key), where the robot stays after arriving"));
    const Solution leaves = plan_with(planner, moving_world({}, late, 0.5, 1, AfterArrival::leave), {{0, 0}, {10, 0}});
    REQUIRE(leaves.ok());
    REQUIRE(*leaves.arrival_time < 20);
  }
  // a goal it rests beside at exactly r is reachable (touching is valid): pso gets there (its
  // swarm starts from the static route); sipp's margin may not, but then it blames no goal
  const World beside = moving_world({}, {mover(circle_obstacle(10, 9.5, 1), {{0, 0, 0}, {4, 0, -8}})}, 0.5, 1);
  const Solution p = plan_with("pso", beside, {{0, 0}, {10, 0}});
  INFO(p.reason);
  REQUIRE(p.ok());
  REQUIRE(*p.arrival_time == 10);
  REQUIRE_THAT(plan_with("sipp", beside, {{0, 0}, {10, 0}}).reason, !Catch::Contains("the goal:"));
}

// Every sampled point within v t of the start is closer than r to the mover at t (the exact
// reference judge, one point at a time): a check of the proof's claim beside it.
bool samples_all_covered(const World& w, Point start, double t) {
  const double rho = *w.options().robot_speed * t;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j) {
      const Point q{start.x + rho * i / 20, start.y + rho * j / 20};
      if (distance(q, start) > rho) continue;
      const TimedPoint at{q.x, q.y, t};
      if (!test::first_contact(w.moving_obstacles()[0], w.robot_radius(), at, at)) return false;
    }
  return true;
}

TEST_CASE("no plan because a mover overruns the start before the robot can get away: proven, exact at the edge") {
  const Query q{{0, 0}, {10, 0}};
  // a circle (R = 1) that reaches the start at t = 0.5; by then the robot (r = 0.5, v = 1) is
  // within 0.5 of it, all of that closer than R + r = 1.5 to the circle's centre
  const World onto = moving_world({}, {mover(circle_obstacle(3, 0, 1), {{0, 0, 0}, {0.5, -3, 0}}, "ram")}, 0.5, 1);
  // a 10 x 10 box sliding over the start by t = 1: the start 5 deep inside it
  const World box =
      moving_world({}, {mover(square_obstacle(1, -5, 11, 5), {{0, 0, 0}, {1, -6, 0}}, "wall")}, 0.5, 1);
  for (const World* w : {&onto, &box})
    for (const char* planner : {"sipp", "pso"}) {
      const Solution s = plan_with(planner, *w, q);
      INFO(planner << ": " << s.reason);
      REQUIRE(s.status == SolveStatus::no_path);
      REQUIRE_THAT(s.reason, Catch::Contains("comes closer than the robot radius to every point the robot can reach"));
    }
  REQUIRE(samples_all_covered(onto, q.start, 0.5));
  REQUIRE(samples_all_covered(box, q.start, 1));
  // the circle stopping at exactly 1 from the start: running straight away, the robot is at
  // exactly R + r from its centre at t = 0.5 (touching is valid): no proof, and a plan exists
  const World edge = moving_world({}, {mover(circle_obstacle(3, 0, 1), {{0, 0, 0}, {0.5, -2, 0}}, "ram")}, 0.5, 1);
  REQUIRE_FALSE(samples_all_covered(edge, q.start, 0.5));
  const Solution e = plan_with("pso", edge, {{0, 0}, {-10, 0}});
  INFO(e.reason);
  REQUIRE(e.status != SolveStatus::no_path);
  // arriving a while later, the robot is gone: no proof either
  const World late = moving_world({}, {mover(circle_obstacle(3, 0, 1), {{0, 0, 0}, {3, -3, 0}}, "ram")}, 0.5, 1);
  REQUIRE(plan_with("sipp", late, q).status != SolveStatus::no_path);
}

TEST_CASE("the static lower bound is below every valid plan: with the K-gon C-space the straight line's") {
  // the K-gon's shortest path round the box is longer than the true disk's: it bounds no plan
  // judged on the true disk (an earlier version reported it)
  std::vector<MovingObstacle> far{mover(circle_obstacle(50, 50, 1), {{0, 0, 0}, {1, 1, 0}}, "far")};
  WorldOptions o;
  o.robot_radius = 0.5;
  o.robot_speed = 2;
  const World disk({square_obstacle(4, -1, 6, 1)}, o, {}, "test", far);
  o.cspace = CSpaceModel::kgon;
  o.disk_sides = 8;
  const World kgon({square_obstacle(4, -1, 6, 1)}, o, {}, "test", far);
  const Query q{{0, 0}, {10, 0}};
  const Solution d = plan_with("sipp", disk, q), k = plan_with("sipp", kgon, q);
  REQUIRE(d.ok());
  REQUIRE(k.ok());
  REQUIRE(*d.static_lower_bound > 5.0);  // the proven optimum round the box, over v = 2
  REQUIRE(*d.static_lower_bound <= *d.arrival_time);
  REQUIRE(*k.static_lower_bound <= *d.static_lower_bound);
  REQUIRE(*k.static_lower_bound <= 5.0);  // the straight line's 10, over v = 2, rounded down
  REQUIRE(*k.static_lower_bound > 5.0 * (1 - 1e-12));
}

TEST_CASE("sipp plans random moving circles among static boxes, every plan exactly valid") {
  Random rnd(7);
  for (int scene = 0; scene < 12; ++scene) {
    std::vector<Obstacle> statics;
    for (int i = 0; i < 4; ++i) {
      const double x = rnd.uniform(2, 18), y = rnd.uniform(-6, 6);
      statics.push_back(square_obstacle(x, y, x + 1.5, y + 1.5));
    }
    std::vector<MovingObstacle> movers;
    for (int i = 0; i < 10; ++i) {
      const double x = rnd.uniform(0, 20), y = rnd.uniform(-8, 8);
      movers.push_back(mover(circle_obstacle(x, y, 0.5),
                             {{0, 0, 0}, {rnd.uniform(5, 20), rnd.uniform(-8, 8), rnd.uniform(-8, 8)}}));
    }
    const World w = moving_world(statics, movers, 0.3, 1.5);
    const Query q{{-2, 0}, {22, 0}};
    if (!w.endpoint_fault(q.start).empty() || !w.endpoint_fault(q.goal).empty()) continue;
    SolveOptions o;
    o.planner = "sipp";
    const Solution s = solve(w, q, o);
    INFO("scene " << scene << ": " << s.reason);
    if (s.status == SolveStatus::bad_input) continue;  // a mover on the start at t = 0
    REQUIRE(s.status != SolveStatus::internal_error);
    if (!s.ok()) continue;
    REQUIRE(s.validation->valid);
    require_reference_valid(w, s);
    REQUIRE(*s.arrival_time >= *s.static_lower_bound);
    o.planner = "pso";
    const Solution p = solve(w, q, o);
    REQUIRE(p.ok());
    REQUIRE(p.validation->valid);
    require_reference_valid(w, p);
    REQUIRE(*p.arrival_time <= *s.arrival_time);
  }
}

// Issue 32, item 14: every timed plan carried optimal_length and gap (a length gap) without
// compare_optimal, against formats.md. Its headline is the arrival against static_lower_bound.
TEST_CASE("a timed plan has its static lower bound always and the length gap only with compare_optimal") {
  const World w = moving_world({}, {mover(circle_obstacle(5, -6, 1), {{0, 0, 0}, {12, 0, 12}})}, 0.5, 1);
  const Query q{{0, 0}, {10, 0}};
  for (const char* planner : {"sipp", "pso"}) {
    INFO(planner);
    SolveOptions o;
    o.planner = planner;
    const Solution plain = solve(w, q, o);
    REQUIRE(plain.ok());
    REQUIRE(plain.static_lower_bound);
    REQUIRE(*plain.arrival_time >= *plain.static_lower_bound);
    REQUIRE_FALSE(plain.optimal_length);
    REQUIRE_FALSE(plain.optimal_bounds);
    REQUIRE_FALSE(plain.gap());
    o.compare_optimal = true;
    const Solution compared = solve(w, q, o);
    REQUIRE(compared.static_lower_bound == plain.static_lower_bound);
    REQUIRE(compared.optimal_length);
    REQUIRE(compared.gap());
    REQUIRE(*compared.gap() >= -1e-9);
  }
}

TEST_CASE("the static lower bound stays below a plan through a door exactly 2r wide that the static search goes round") {
  // a corridor exactly 2r wide between two boxes (x = 0 its mid-line), a detour round either box;
  // the static search bends round circles grown past r, which close the corridor: its route goes
  // round (about 11.6 long) and is not proven the shortest, so it is no bound
  WorldOptions o;
  o.robot_radius = 0.5;
  o.robot_speed = 1;
  o.bounds = Box{-6, -5, 6, 5};
  const World w({make_polygon({{-3, -1}, {-0.5, -1}, {-0.5, 1}, {-3, 1}}), make_polygon({{0.5, -1}, {3, -1}, {3, 1}, {0.5, 1}})}, o,
                {}, "door", {mover(circle_obstacle(5, 4, 0.2), {{0, 0, 0}, {1, 0, -0.5}})});
  const Query q{{-2, -4}, {2, 4}};
  // through the corridor along its mid-line, exactly r from both boxes, at top speed (times
  // rounded up): 2 sqrt(5) + 6 = 10.47
  const double leg = std::sqrt(5.0);
  const TimedPath through{{-2, -4, 0},
                          {0, -3, std::nextafter(leg, INFINITY)},
                          {0, 3, std::nextafter(leg + 6, INFINITY)},
                          {2, 4, std::nextafter(2 * leg + 6, INFINITY)}};
  REQUIRE(validate(w, q, through).valid);
  for (const char* planner : {"sipp", "pso"}) {
    const Solution s = plan_with(planner, w, q);
    INFO(planner);
    REQUIRE(s.static_lower_bound);
    REQUIRE(*s.static_lower_bound <= through.back().t);
    if (s.arrival_time) REQUIRE(*s.static_lower_bound <= *s.arrival_time);
  }
}

}  // namespace
}  // namespace psoplan
