// The library's one pipeline: World, solve, validate, the planner registry and the world cache.
#include <catch2/catch.hpp>

#include <thread>

#include "psoplan/psoplan.h"
#include "temp_files.h"

using namespace psoplan;
using test::temp_file;

namespace {

World square_world(double r = 0.25) {
  WorldOptions o;
  o.robot_radius = r;
  o.bounds = Box{-1, -1, 5, 5};
  return World({make_polygon({{1, 1}, {2, 1}, {2, 2}, {1, 2}})}, o, {"the square"}, "test");
}

}  // namespace

TEST_CASE("solve says what happened: ok, no_path, bad_input, timeout", "[solve]") {
  const World world = square_world();
  const Solution ok = solve(world, {{0, 0}, {3, 3}});
  REQUIRE(ok.status == SolveStatus::ok);
  REQUIRE(ok.validation->valid);
  REQUIRE(ok.path.front() == Point{0, 0});
  REQUIRE(ok.path.back() == Point{3, 3});
  REQUIRE(validate(world, {{0, 0}, {3, 3}}, ok.path).valid);
  REQUIRE_FALSE(validate(world, {{0, 0}, {3, 3}}, {{0, 0}, {3, 3}}).valid);  // through the square

  const Solution inside = solve(world, {{1.5, 1.5}, {3, 3}});
  REQUIRE(inside.status == SolveStatus::bad_input);
  REQUIRE_THAT(inside.reason, Catch::Contains("start: (1.5, 1.5) is closer than the robot radius to obstacle 0 (the square)"));
  REQUIRE(solve(world, {{0, 0}, {4.9, 3}}).status == SolveStatus::bad_input);  // the disk leaves the bounds

  SolveOptions unknown;
  unknown.planner = "rrt";
  REQUIRE_THAT(solve(world, {{0, 0}, {3, 3}}, unknown).reason, Catch::Contains("unknown planner rrt"));
  SolveOptions stray;
  stray.planner = "paper";
  stray.parameters = {{"clearance_weight", 1.0}};
  const Solution s = solve(world, {{0, 0}, {3, 3}}, stray);
  REQUIRE(s.status == SolveStatus::bad_input);
  REQUIRE_THAT(s.reason, Catch::Contains("the paper planner has no parameter clearance_weight"));
  SolveOptions range;
  range.parameters = {{"particles", std::int64_t{0}}};
  REQUIRE_THAT(solve(world, {{0, 0}, {3, 3}}, range).reason, Catch::Contains("particles: 0 is outside [1, 1000000]"));
  SolveOptions typed;
  typed.parameters = {{"particles", 2.5}};
  REQUIRE_THAT(solve(world, {{0, 0}, {3, 3}}, typed).reason, Catch::Contains("particles: expected an integer"));

  // a wall across the bounded box: no way round
  WorldOptions o;
  o.robot_radius = 0.1;
  o.bounds = Box{-1, -2, 5, 2};
  const World walled({make_polygon({{2, -3}, {2.5, -3}, {2.5, 3}, {2, 3}})}, o);
  const Solution none = solve(walled, {{0, 0}, {4, 0}});
  REQUIRE(none.status == SolveStatus::no_path);
  REQUIRE_FALSE(none.reason.empty());

  // the paper's planner with its 5e6 evaluations, cut short: what it had, marked as such
  SolveOptions slow;
  slow.planner = "paper";
  slow.time_limit_ms = 1;
  const Solution cut = solve(world, {{0, 0}, {3, 3}}, slow);
  REQUIRE(cut.status == SolveStatus::timeout);
  REQUIRE_THAT(cut.reason, Catch::Contains("time limit"));
  REQUIRE(cut.path.front() == Point{0, 0});
  REQUIRE(cut.path.back() != Point{3, 3});  // it had not reached the goal
  REQUIRE(cut.plan_ms < 1000);
}

TEST_CASE("solve's parameters: integers stay integers, defaults resolved, the seed flows", "[solve][registry]") {
  const World world = square_world(0.25);
  SolveOptions o;
  o.seed = 18446744073709551615ULL;
  const Solution s = solve(world, {{0, 0}, {3, 3}}, o);
  auto value = [&](const std::string& name) {
    for (const auto& [k, v] : s.parameters)
      if (k == name) return v;
    FAIL("no parameter " << name);
    return ParameterValue{};
  };
  REQUIRE(std::get<std::int64_t>(value("particles")) == 30);
  REQUIRE(std::get<bool>(value("tighten")));
  REQUIRE(std::get<double>(value("clearance_cap")) == 0.25);  // the default: r
  REQUIRE(std::get<std::uint64_t>(value("seed")) == 18446744073709551615ULL);
  // same seed, same path; the paper's planner depends on it
  SolveOptions a, b;
  a.planner = b.planner = "paper";
  a.parameters = b.parameters = {{"particles", std::int64_t{20}}, {"iterations", std::int64_t{10}}, {"waypoints", std::int64_t{8}}};
  b.seed = 2;
  REQUIRE(solve(world, {{0, 0}, {3, 3}}, a).path == solve(world, {{0, 0}, {3, 3}}, a).path);
  REQUIRE(solve(world, {{0, 0}, {3, 3}}, a).path != solve(world, {{0, 0}, {3, 3}}, b).path);
}

TEST_CASE("the registry declares every planner's parameters once", "[registry]") {
  REQUIRE(planner_infos().size() == 4);
  REQUIRE(planner_infos().front().name == "pso");  // the default
  const PlannerInfo* paper = find_planner_info("paper");
  REQUIRE(paper);
  REQUIRE(std::get<std::int64_t>(paper->find("particles")->default_value) == 500);  // the paper's N
  REQUIRE(std::get<std::int64_t>(paper->find("stall_iterations")->default_value) == 0);
  REQUIRE(std::get<double>(paper->find("v_max")->default_value) == 200);
  REQUIRE(find_planner_info("visibility")->parameters.size() == 1);
  REQUIRE(std::get<double>(find_planner_info("visibility")->find("arc_tolerance")->default_value) == 1e-9);
  REQUIRE(find_planner_info("sipp")->parameters.empty());
  REQUIRE(parameter_fault(*paper, {{"particles", std::int64_t{500}}}).empty());
  REQUIRE_THAT(parameter_fault(*paper, {{"v_max", 0.0}}), Catch::Contains("v_max: 0 is outside (0, 1e150]"));
  REQUIRE_THAT(parameter_fault(*find_planner_info("pso"), {{"tighten", 1.0}}), Catch::Contains("expected a boolean"));
  for (const PlannerInfo& p : planner_infos())
    for (const ParameterSpec& s : p.parameters) {
      INFO(p.name << "." << s.name);
      REQUIRE(parameter_fault(p, {{s.name, s.default_value}}).empty());  // every default in range
      REQUIRE_FALSE(s.help.empty());
    }
}

TEST_CASE("World: options checked, C-space built once for every thread, in-memory obstacles", "[world]") {
  WorldOptions bad;
  bad.robot_radius = -1;
  REQUIRE_THROWS_AS(World({}, bad), std::invalid_argument);
  WorldOptions sides;
  sides.disk_sides = 2;
  REQUIRE_THROWS_AS(World({}, sides), std::invalid_argument);
  REQUIRE_THROWS_WITH(make_polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), Catch::Contains("self-intersecting"));
  REQUIRE_THROWS_AS(make_circle({0, 0}, 0), std::invalid_argument);
  REQUIRE(make_polygon({{0, 0}, {0, 1}, {1, 1}, {1, 0}, {0, 0}}).polygons.front().outer.size() == 4);  // closed, clockwise

  const World world = square_world();
  const ConfigurationSpace* seen[4] = {};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) threads.emplace_back([&, t] { seen[t] = &world.cspace(); });
  for (std::thread& t : threads) t.join();
  for (const ConfigurationSpace* c : seen) REQUIRE(c == seen[0]);

  const World wkt = world_from_wkt({"POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))"}, {{{4, 4}, 0.5}}, {});
  REQUIRE(wkt.obstacles().size() == 2);
  REQUIRE(wkt.describe_obstacle(1) == "obstacle 1 (circles[0])");
  REQUIRE_THROWS_WITH(world_from_wkt({"POLYGON((1 1, 2 1, 2 2))"}, {}, {}), Catch::Contains("wkt[0]: ring is not closed"));
}

TEST_CASE("WorldCache: one World per (file, options), errors kept, least recently used dropped", "[world][cache]") {
  const std::string file = temp_file("cache.wkt", "POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))\n");
  const std::string bad = temp_file("cache_bad.wkt", "POLYGON((1 1, 2 1, 2 2))\n");
  WorldCache cache(2);
  WorldOptions r1, r2;
  r1.robot_radius = 0.1;
  r2.robot_radius = 0.2;
  const auto a = cache.get(file, r1);
  REQUIRE(cache.get(file, r1) == a);
  REQUIRE(cache.get(std::string(PSOPLAN_TEST_TMP) + "/./cache.wkt", r1) == a);  // the same file
  REQUIRE(cache.get(file, r2) != a);
  REQUIRE(a->source() == file);
  REQUIRE_THROWS_WITH(cache.get(bad, r1), Catch::Contains("cache_bad.wkt:1: obstacle 0: ring is not closed"));
  REQUIRE_THROWS_AS(cache.get(bad, r1), InputError);  // every later query of it too
  // capacity 2: the first world was dropped, and is rebuilt the same
  const auto again = cache.get(file, r1);
  REQUIRE(again != a);
  REQUIRE(solve(*again, {{0, 0}, {3, 3}}).path == solve(*a, {{0, 0}, {3, 3}}).path);
}

TEST_CASE("every planner holds a time limit that has passed: timeout, on both C-space models", "[solve][time_limit]") {
  // a deadline already passed when planning starts (the smallest limit in range): every loop
  // that asks the clock stops at its first question, so the answer does not depend on timing
  for (CSpaceModel model : {CSpaceModel::disk, CSpaceModel::kgon}) {
    WorldOptions o;
    o.robot_radius = 0.1;
    o.cspace = model;
    std::vector<Obstacle> wall;
    for (int i = 0; i < 6; ++i)  // a row of boxes across the straight line: a search is needed
      wall.push_back(make_polygon({{2.0 + i, -2.0 + i}, {2.6 + i, -2.0 + i}, {2.6 + i, 3.0 + i}, {2.0 + i, 3.0 + i}}));
    const World world(std::move(wall), o);
    for (const PlannerInfo& planner : planner_infos()) {
      INFO(planner.name << (model == CSpaceModel::kgon ? " kgon" : " disk"));
      SolveOptions limited;
      limited.planner = planner.name;
      limited.time_limit_ms = 4.9e-324;
      const Solution s = solve(world, {{0, 0}, {10, 5}}, limited);
      REQUIRE(s.status == SolveStatus::timeout);
      REQUIRE_THAT(s.reason, Catch::Contains("time limit"));
      if (!s.path.empty() && s.path.back() == Point{10, 5}) REQUIRE(s.validation->valid);  // written only if valid
      SolveOptions unlimited = limited;
      unlimited.time_limit_ms.reset();
      unlimited.parameters = !planner.find("particles") ? ParameterValues{}
                                                        : ParameterValues{{"particles", std::int64_t{10}},
                                                                          {"iterations", std::int64_t{10}}};
      REQUIRE(solve(world, {{0, 0}, {10, 5}}, unlimited).status == SolveStatus::ok);
    }
  }
}

TEST_CASE("an optimum through a passage exactly 2r wide is proven, as beside a wider one", "[solve][door]") {
  // two walls with a door between them, exactly 2r = 1 wide, then 1/8 wider (data/door.wkt)
  for (double extra : {0.0, 0.125}) {
    WorldOptions o;
    o.robot_radius = 0.5;
    const World world({make_polygon({{3, 0.5 + extra}, {3.2, 0.5 + extra}, {3.2, 6}, {3, 6}}),
                       make_polygon({{3, -6}, {3.2, -6}, {3.2, -0.5}, {3, -0.5}})},
                      o);
    SolveOptions compare;
    compare.compare_optimal = true;
    const Solution s = solve(world, {{0, 3}, {6, -3}}, compare);
    INFO("door 1 + " << extra);
    REQUIRE(s.ok());
    REQUIRE(s.optimal_length);
    REQUIRE(s.optimal_proven);
    REQUIRE(s.optimal_unproven_reason.empty());
  }
}

TEST_CASE("a door 2r + 1e-11 wide, the only route: the shortest path through it, proven", "[solve][door]") {
  // a door 2r + 1e-11 wide between two triangles' tips, walls from their backs past the bounds
  // (a vertex-vertex door of issue 33's door family, the only route): the grown circles closed it,
  // and the corners' polyline (12.000473) was reported as the optimum with gap 0, 2.8e-5 longer
  // than an independent reference's shortest path (12.000139); now the circles beside it are grown
  // by a quarter of its excess over 2r
  WorldOptions o;
  o.robot_radius = 0.625;
  o.bounds = Box{-15, -15, 15, 15};
  const double x = 0.625000000005;
  const World world({make_polygon({{-x, 0}, {-x - 2, -2}, {-x - 2, 2}}), make_polygon({{x + 2, -2}, {x + 2, 2}, {x, 0}}),
                     make_polygon({{-60 - x, -0.5}, {-1.5 - x, -0.5}, {-1.5 - x, 0.5}, {-60 - x, 0.5}}),
                     make_polygon({{1.5 + x, -0.5}, {60 + x, -0.5}, {60 + x, 0.5}, {1.5 + x, 0.5}})},
                    o);
  SolveOptions visibility;
  visibility.planner = "visibility";
  const Solution s = solve(world, {{-0.522934456485949, -5.977168188550474}, {0.522934456485949, 5.977168188550474}}, visibility);
  REQUIRE(s.ok());
  REQUIRE(s.validation->valid);
  REQUIRE(s.optimal_length);
  REQUIRE(s.optimal_proven);
  REQUIRE(path_length(s.path) <= 12.000139362 * (1 + 1e-9));
}
