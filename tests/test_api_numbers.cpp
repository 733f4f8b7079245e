// The library answers every number it is given in memory: NaN, inf, beyond 1e150 or out of range
// is bad input (bad_input / InputError / std::invalid_argument), never a signal (issue 22, 1-3).
#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <limits>
#include <random>

#include "api_numbers.h"
#include "psoplan/psoplan.h"

using namespace psoplan;

namespace {

World unit_square_world(std::optional<Box> bounds = std::nullopt) {
  WorldOptions o;
  o.robot_radius = 0.2;
  o.bounds = bounds;
  return World({make_polygon({{1, 1}, {2, 1}, {2, 2}, {1, 2}})}, o);
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// The numbers a careless caller passes: special values, ordinary ones, and any magnitude.
std::vector<double> random_numbers(std::mt19937_64& rng, std::size_t n) {
  static const double special[] = {kNaN, -kNaN, kInf, -kInf, 1e300, -1e300, 1e200, 1e151, -1e151, 1e150, -1e150,
                                   DBL_MAX, -DBL_MAX, DBL_MIN, 4.9e-324, -4.9e-324, 2.2e-310, -0.0, 0.0, 1.0, 2.0, 1e12};
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<double> v(n);
  for (double& x : v) {
    const double u = unit(rng);
    if (u < 0.35) x = special[rng() % (sizeof special / sizeof *special)];
    else if (u < 0.8) x = unit(rng) * 12 - 6;
    else x = (rng() & 1 ? 1 : -1) * std::pow(10.0, unit(rng) * 620 - 320);
  }
  return v;
}

}  // namespace

TEST_CASE("solve answers NaN, inf and beyond 1e150 with bad_input, for every planner", "[solve][input]") {
  for (const PlannerInfo& planner : planner_infos())
    for (const std::optional<Box>& bounds : {std::optional<Box>(), std::optional<Box>(Box{-1, -1, 6, 6})}) {
      const World world = unit_square_world(bounds);
      SolveOptions o;
      o.planner = planner.name;
      for (double bad : {kNaN, kInf, -kInf, 1e200, 1e151}) {
        INFO(planner.name << " " << bad << (bounds ? " bounded" : ""));
        const Solution start = solve(world, {{bad, 0}, {5, 5}}, o);
        REQUIRE(start.status == SolveStatus::bad_input);
        REQUIRE_THAT(start.reason, Catch::StartsWith("start: ") &&
                                        Catch::Contains("is not a point of finite coordinates of magnitude at most 1e150"));
        const Solution goal = solve(world, {{0, 0}, {5, bad}}, o);
        REQUIRE(goal.status == SolveStatus::bad_input);
        REQUIRE_THAT(goal.reason, Catch::StartsWith("goal: "));
      }
      REQUIRE(solve(world, {{0, 0}, {5, 5}}, o).status == SolveStatus::ok);  // 1e150 itself is in range below
    }
  REQUIRE(solve(unit_square_world(), {{1e150, 0}, {5, 5}}).status == SolveStatus::ok);
}

TEST_CASE("solve checks its time limit: more than 0 ms, at most 1e12", "[solve][input]") {
  const World world = unit_square_world();
  for (double bad : {kNaN, kInf, -kInf, 0.0, -0.0, -1.0, 1e13, 1e300}) {
    SolveOptions o;
    o.time_limit_ms = bad;
    INFO(bad);
    const Solution s = solve(world, {{0, 0}, {5, 5}}, o);
    REQUIRE(s.status == SolveStatus::bad_input);
    REQUIRE_THAT(s.reason, Catch::StartsWith("time_limit_ms: "));
  }
  SolveOptions tiny;
  tiny.time_limit_ms = 4.9e-324;  // in range: the deadline has passed before planning starts
  REQUIRE(solve(world, {{0, 0}, {5, 5}}, tiny).status != SolveStatus::bad_input);
  SolveOptions longest;
  longest.time_limit_ms = kMaxTimeLimitMs;
  REQUIRE(solve(world, {{0, 0}, {5, 5}}, longest).status == SolveStatus::ok);
}

TEST_CASE("validate throws InputError for a bad number in the query or the path, not a verdict", "[validate][input]") {
  const World world = unit_square_world();
  REQUIRE_THROWS_WITH(validate(world, {{kNaN, 0}, {5, 5}}, {{0, 0}, {5, 5}}),
                      Catch::StartsWith("start: (nan, 0) is not a point"));
  REQUIRE_THROWS_AS(validate(world, {{0, 0}, {5, -kInf}}, {{0, 0}, {5, 5}}), InputError);
  REQUIRE_THROWS_WITH(validate(world, {{0, 0}, {5, 5}}, {{0, 0}, {1e151, 3}, {5, 5}}),
                      Catch::StartsWith("path: point 1: (1e+151, 3) is not a point"));
  CurvedPath curve{{{0, 0}}, {{2.5, kNaN}, true}, {{5, 5}}};
  REQUIRE_THROWS_AS(validate(world, {{0, 0}, {5, 5}}, curve), InputError);
  REQUIRE_FALSE(validate(world, {{0, 0}, {5, 5}}, {{0, 0}, {5, 5}}).valid);  // fine numbers: a verdict
  REQUIRE_THAT(world.endpoint_fault({kNaN, kNaN}), Catch::Contains("not a point of finite coordinates"));
}

TEST_CASE("the API on random numbers: bad ones are bad input, fine ones get an answer", "[solve][validate][input]") {
  std::mt19937_64 rng(20261218);
  for (int i = 0; i < 400; ++i) {
    const std::vector<double> numbers = random_numbers(rng, 40);
    test::NumberFeed feed(numbers.data(), numbers.size());
    std::string fault;
    try {
      fault = test::drive_api(feed);
    } catch (const std::exception& e) {
      fault = std::string("unexpected exception: ") + e.what();
    }
    INFO("case " << i);
    REQUIRE(fault == "");
  }
}

namespace {

World moving_world_at(double speed, double r = 1e58) {
  WorldOptions o;
  o.robot_radius = r;
  o.robot_speed = speed;
  // a circle that moves a little near the start and is never in the way
  std::vector<MovingObstacle> moving{{make_circle({0, 1e60}, 1e58), {{0, 0, 0}, {1, 1e58, 0}}, "aside"}};
  return World({}, o, {}, "test", std::move(moving));
}

}  // namespace

// Issue 32, item 8: a speed of 1e-308 was accepted and its times (10 / v = inf) reached GMP, which
// killed the process with SIGFPE; 1e-300 gave plans whose times validate refused (beyond 1e150).
TEST_CASE("a robot speed outside [1e-100, 1e150] is refused by World, naming the speed", "[world][input][timed]") {
  for (double v : {1e-308, 5e-324, 2e-307, 1e-300, 1e-101, std::nextafter(1e-100, 0.0), 1e151, -1.0, kNaN, kInf}) {
    INFO(v);
    try {
      moving_world_at(v);
      FAIL("World accepted the speed");
    } catch (const std::invalid_argument& e) {
      REQUIRE(std::string(e.what()).find("robot speed must be a finite number in [1e-100, 1e150], not ") == 0);
    }
  }
  REQUIRE(moving_world_at(1e-100).options().robot_speed == 1e-100);
  REQUIRE(moving_world_at(1e150).options().robot_speed == 1e150);
  REQUIRE(std::string(speed_fault(1e-308)).find("not 1e-308 ") != std::string::npos);  // shortest digits
  REQUIRE(speed_fault(1).empty());
}

// 0.4: robot_speed is optional. Unset is "no speed"; an explicit 0 is a speed out of range (in
// 0.3 it meant "none"), on a static world as on a moving one.
TEST_CASE("WorldOptions::robot_speed: unset is no speed, an explicit 0 is refused", "[world][input][timed]") {
  REQUIRE_FALSE(WorldOptions().robot_speed);
  REQUIRE_FALSE(unit_square_world().options().robot_speed);
  const std::string zero =
      "robot speed must be a finite number in [1e-100, 1e150], not 0 (see docs/formats.md, Speeds and times)";
  WorldOptions o;
  o.robot_radius = 0.2;
  o.robot_speed = 0;
  REQUIRE_THROWS_WITH(World({make_polygon({{1, 1}, {2, 1}, {2, 2}, {1, 2}})}, o), zero);
  REQUIRE_THROWS_WITH(moving_world_at(0), zero);
  REQUIRE_THROWS_WITH(moving_world_at(-0.0), "robot speed must be a finite number in [1e-100, 1e150], not -0 "
                                             "(see docs/formats.md, Speeds and times)");
  o.robot_speed.reset();
  REQUIRE_FALSE(World({}, o).options().robot_speed);
  o.robot_speed = 2;
  REQUIRE(World({}, o).options().robot_speed == 2);  // a static world may give one (validate judges it)
}

TEST_CASE("at the slowest speed every planned time is one validate accepts", "[solve][validate][timed]") {
  // 1e60 at 1e-100 takes 1e160 s: beyond the old limit of 1e150, within kMaxTime = 1e300
  const World world = moving_world_at(kMinSpeed);
  const Query q{{0, 0}, {1e60, 0}};
  for (const char* planner : {"sipp", "pso"}) {
    INFO(planner);
    SolveOptions o;
    o.planner = planner;
    const Solution s = solve(world, q, o);
    REQUIRE(s.status == SolveStatus::ok);
    REQUIRE(*s.arrival_time >= 1e160);
    REQUIRE(*s.arrival_time <= kMaxTime);
    REQUIRE(*s.arrival_time >= *s.static_lower_bound);
    const ValidationResult v = validate(world, q, s.timed_path);  // (threw InputError: beyond 1e150)
    REQUIRE(v.valid);
    REQUIRE(v.arrival_time == *s.arrival_time);
  }
  // the longest segment at the slowest speed stays far below kMaxTime (motion.h's derivation)
  REQUIRE(2 * std::sqrt(2.0) * 3 * kMaxCoordinate / kMinSpeed < kMaxTime / 1e48);
}
