// Issue 34's scenes ("Among moving obstacles, every plan that exists, early and fast"): each
// TEST_CASE asserts what the issue wants, and each failed on main before it (846baa5). The scenes
// are the files of tests/moving34/ (scenario JSON and witness LINESTRING M files, each witness
// valid by `psoplan validate` and by the independent judge of tests/timed_reference_judge.h).
#include <catch2/catch.hpp>

#include <string>

#include "psoplan/io/wkt.h"
#include "psoplan/io/world_io.h"
#include "psoplan/planner/solve.h"
#include "timed_reference_judge.h"

namespace psoplan {
namespace {

std::string scene_file(const std::string& name) { return std::string(PSOPLAN_MOVING34_DIR) + "/" + name; }

Problem scene(const std::string& name) { return load_problem(scene_file(name + ".json")); }

TimedPath witness(const std::string& name) { return read_timed_path_file(scene_file(name + ".wkt")); }

// The independent judge (no bounds: only for scenes whose witness or plan needs none to be
// checked, or as a second opinion beside validate's verdict).
bool reference_valid(const World& w, const TimedPath& p) {
  return test::timed_reference_check(w.obstacles(), w.moving_obstacles(), w.robot_radius(), *w.options().robot_speed,
                                     p)
             .kind == test::TimedReferenceVerdict::Kind::valid;
}

// The robot stays at its goal after arrival (after_arrival stay, the default).
bool reference_valid_staying(const World& w, const TimedPath& p) {
  return test::timed_reference_check_staying(w.obstacles(), w.moving_obstacles(), w.robot_radius(),
                                             *w.options().robot_speed, p)
             .kind == test::TimedReferenceVerdict::Kind::valid;
}

Solution plan_with(const char* planner, const Problem& p) {
  SolveOptions o;
  o.planner = planner;
  return solve(p.world, p.query(), o);
}

// The witness is exactly valid on the scene (validate, the library's timed judge; with bounds).
void require_witness_valid(const Problem& p, const TimedPath& w) {
  const ValidationResult v = validate(p.world, p.query(), w);
  INFO(p.name);
  REQUIRE(v.valid);
}

// Both planners return ok with a plan exactly valid, arriving no later than `latest` (when given).
// CHECK, not REQUIRE: every planner's verdict is reported.
void check_planners(const Problem& p, std::optional<double> latest) {
  for (const char* planner : {"sipp", "pso"}) {
    const Solution s = plan_with(planner, p);
    INFO(p.name << ", planner " << planner << ": " << to_string(s.status) << " "
                << (s.arrival_time ? std::to_string(*s.arrival_time) : std::string("(no arrival)")) << " "
                << s.reason);
    CHECK(s.ok());
    if (!s.ok()) continue;
    CHECK(s.validation->valid);
    if (latest) CHECK(*s.arrival_time <= *latest);
  }
}

}  // namespace

// Issue 34, "A parked cart": a box crosses the robot's line and stops on it (at t = 3 it covers
// [4, 6] x [-0.5, 0.5]). Open floor: going round it above at y = 1 arrives at 10.5. The issue's
// witness passes the box's top corners at 2/sqrt(17) = 0.485 from its legs to and from y = 1, so
// it is valid for r <= 0.485, not the default 0.5: the scene takes r = 0.4.
TEST_CASE("issue 34: a parked cart on the open floor, sipp and pso arrive by the witness's 10.5", "[moving][issue34]") {
  const Problem p = scene("parked_cart");
  const TimedPath w = witness("parked_cart_witness");
  require_witness_valid(p, w);
  REQUIRE(reference_valid(p.world, w));
  REQUIRE(w.back().t == 10.5);
  check_planners(p, 10.5);
}

// The same within bounds [-2, -8, 12, 8] (the witness stays inside them): today both plan round
// the box by a corner of the bounds, arriving far later than 10.5.
TEST_CASE("issue 34: a parked cart within bounds, sipp and pso arrive by the witness's 10.5", "[moving][issue34]") {
  const Problem p = scene("parked_cart_bounded");
  const TimedPath w = witness("parked_cart_witness");
  require_witness_valid(p, w);
  check_planners(p, 10.5);
}

// Issue 34, "A niche whose back wall is the bounds": a corridor 1.2 wide along the bottom bound
// (walls above it from y = 1.2), a niche [9, 11] x [1.2, 4] in its wall whose back is the top
// bound y = 4, and a cart [16, 18] x [0, 1.2], the corridor's full width, that waits until t = 10
// and then comes the other way at speed 2. The robot must wait in the niche while the cart
// passes. Witness: into the niche at (10, 2) by t = 10.5, wait until 14.5, out, arrive at 25.
// niche_polygon.json closes the niche with a polygon instead (bounds further up): there sipp
// plans today, and that plan (niche_polygon_sipp_plan.wkt, arrival 23.10) is valid here too.
TEST_CASE("issue 34: a niche backed by the bounds, sipp and pso wait in it for the cart", "[moving][issue34]") {
  const Problem p = scene("niche_bounds");
  require_witness_valid(p, witness("niche_witness"));
  require_witness_valid(p, witness("niche_polygon_sipp_plan"));
  require_witness_valid(scene("niche_polygon"), witness("niche_polygon_sipp_plan"));
  check_planners(p, 25.0);
}

// Issue 34, "A far-future key": a circle next to the route drifts away at speed 1, its last
// key at t = T. The straight line at top speed (arrival 10) is valid whatever T is. The target:
// both planners plan for every T that the formats allow (up to 1e150); today sipp's search ends
// without a plan from T = 1e10 on, while at T = 1e9 it plans.
TEST_CASE("issue 34: a far-future last key, sipp and pso plan at T = 1e9, 1e10 and 1e150", "[moving][issue34]") {
  const TimedPath w = witness("far_key_witness");
  for (const char* name : {"far_key_1e9", "far_key_1e10", "far_key_1e150"}) {
    const Problem p = scene(name);
    require_witness_valid(p, w);
    REQUIRE(reference_valid(p.world, w));
    check_planners(p, std::nullopt);
  }
}

// The same scenes, early: no later than the straight line's 10 (today sipp arrives at 10.54 at
// T = 1e9 where it arrives at 10 with T = 100: its waits lose time in proportion to T).
TEST_CASE("issue 34: a far-future last key, sipp and pso arrive by the straight line's 10", "[moving][issue34]") {
  for (const char* name : {"far_key_1e9", "far_key_1e10", "far_key_1e150"}) check_planners(scene(name), 10.0);
}

// Issue 34, "After arrival": a circle crosses the goal (10, 0) upwards at t = 20, long after the
// straight line arrives (t = 10). 846baa5's judge took the robot off the floor at its last point,
// so the straight line was valid and both planners returned it. The robot stays at its goal
// (the default; "after_arrival": "leave" keeps the old verdict): judged here also by
// tests/timed_reference_judge.h's timed_reference_check_staying, which holds the plan's
// last point until the last motion key + 1 (t = 41). The witness waits at the start until 12
// and arrives at 22, after the circle has passed; it is written with its hold to t = 41, so
// validate and the reference judge accept it as it stands.
TEST_CASE("issue 34: after arrival the robot stays at its goal, and the plan is not hit there", "[moving][issue34]") {
  const Problem p = scene("after_arrival");
  const TimedPath w = witness("after_arrival_witness");
  require_witness_valid(p, w);
  REQUIRE(reference_valid(p.world, w));
  REQUIRE(reference_valid_staying(p.world, w));
  for (const char* planner : {"sipp", "pso"}) {
    const Solution s = plan_with(planner, p);
    INFO("planner " << planner << ": " << to_string(s.status) << " "
                    << (s.arrival_time ? std::to_string(*s.arrival_time) : std::string("(no arrival)")));
    CHECK(s.ok());
    if (!s.ok()) continue;
    CHECK(reference_valid_staying(p.world, s.timed_path));
  }
}

}  // namespace psoplan
