// The library's one pipeline: World, solve, validate, the planner registry and the world cache.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <thread>

#include "psoplan/psoplan.h"
#include "scene_helpers.h"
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

namespace {

// Equal, NaN for NaN (a series is NaN while nothing is feasible yet).
bool same_series(const std::vector<double>& a, const std::vector<double>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); });
}

}  // namespace

TEST_CASE("a plan's trace: grid lines and the series only into a trace, the swarm only when it asks, each solve "
          "starting it afresh", "[solve][trace]") {
  const World world = square_world();
  const Query q{{0, 0}, {3, 3}};
  for (const char* planner : {"pso", "paper"}) {
    INFO(planner);
    SolveOptions o;
    o.planner = planner;
    o.parameters = test::quick_parameters(*find_planner_info(planner));
    if (std::string(planner) == "pso") o.parameters["clearance_weight"] = 1.0;  // so that the swarm runs
    const Solution plain = solve(world, q, o);
    PlanTrace trace;
    o.trace = &trace;
    const Solution traced = solve(world, q, o);
    REQUIRE(traced.ok());
    REQUIRE(traced.path == plain.path);  // a trace changes no plan
    REQUIRE(traced.evaluations == plain.evaluations);
    REQUIRE_FALSE(trace.grid_lines.empty());
    REQUIRE_FALSE(trace.convergence.empty());
    REQUIRE(trace.swarm.snapshots.empty());  // not asked for
    // the report has the series only from the trace
    PlanReport report{&traced, &world, "square", q};
    REQUIRE(plan_report_json(report).find("\"convergence\"") == std::string::npos);
    report.trace = &trace;
    REQUIRE(plan_report_json(report).find("\"convergence\"") != std::string::npos);

    PlanTrace with_swarm;
    with_swarm.record_swarm = true;
    o.trace = &with_swarm;
    REQUIRE(solve(world, q, o).path == plain.path);
    REQUIRE(same_series(with_swarm.convergence, trace.convergence));
    REQUIRE(with_swarm.grid_lines.size() == trace.grid_lines.size());
    REQUIRE_FALSE(with_swarm.swarm.snapshots.empty());
    // the same trace again: solve empties what it recorded, keeps what it asks for
    const std::size_t shots = with_swarm.swarm.snapshots.size();
    REQUIRE(solve(world, q, o).ok());
    REQUIRE(with_swarm.record_swarm);
    REQUIRE(with_swarm.swarm.snapshots.size() == shots);
    REQUIRE(same_series(with_swarm.convergence, trace.convergence));
    // a refused query leaves it empty
    REQUIRE(solve(world, {{1.5, 1.5}, {3, 3}}, o).status == SolveStatus::bad_input);
    REQUIRE(with_swarm.grid_lines.empty());
    REQUIRE(with_swarm.convergence.empty());
    REQUIRE(with_swarm.swarm.snapshots.empty());
  }
  // visibility samples no lines and has no series: its trace stays empty
  SolveOptions o;
  o.planner = "visibility";
  PlanTrace trace;
  trace.record_swarm = true;
  o.trace = &trace;
  REQUIRE(solve(world, q, o).ok());
  REQUIRE(trace.grid_lines.empty());
  REQUIRE(trace.convergence.empty());
  REQUIRE(trace.swarm.snapshots.empty());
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

namespace {

// An independent judge for the no_path proofs (floats, with a margin, none of psoplan's code):
// distance from a point to an obstacle (0 inside).
double float_distance(const Obstacle& o, Point p) {
  if (o.kind == Obstacle::Kind::circle)
    return std::max(0.0, std::hypot(p.x - o.circle.center.x, p.y - o.circle.center.y) - o.circle.radius);
  double best = INFINITY;
  bool inside = false;
  for (const Polygon& poly : o.polygons) {
    std::vector<const Ring*> rings{&poly.outer};
    for (const Ring& h : poly.holes) rings.push_back(&h);
    for (const Ring* ring : rings)
      for (std::size_t k = 0; k < ring->size(); ++k) {
        const Point a = (*ring)[k], b = (*ring)[(k + 1) % ring->size()];
        if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
        const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
        const double t = l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0;
        best = std::min(best, std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y));
      }
  }
  return inside ? 0 : best;
}

double float_clearance(const std::vector<Obstacle>& obstacles, Point p) {
  double d = INFINITY;
  for (const Obstacle& o : obstacles) d = std::min(d, float_distance(o, p));
  return d;
}

int float_winding(const std::vector<Point>& v, Point p) {
  double turned = 0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Point a = v[k], b = v[(k + 1) % v.size()];
    turned += std::atan2((a.x - p.x) * (b.y - p.y) - (a.y - p.y) * (b.x - p.x),
                         (a.x - p.x) * (b.x - p.x) + (a.y - p.y) * (b.y - p.y));
  }
  return static_cast<int>(std::lround(turned / (2 * 3.14159265358979323846)));
}

// A grid search for a path (8 neighbours, step h, nodes and midpoints clear by r + h): the
// polyline it finds, start and goal at its ends, or empty.
std::vector<Point> grid_path(const std::vector<Obstacle>& obstacles, double r, const Box& box, Point s, Point g, double h) {
  const int nx = static_cast<int>((box.xmax - box.xmin) / h) + 1, ny = static_cast<int>((box.ymax - box.ymin) / h) + 1;
  auto at = [&](int i, int j) { return Point{box.xmin + i * h, box.ymin + j * h}; };
  auto clear = [&](Point p) { return float_clearance(obstacles, p) >= r + h && inside_closed(box, p); };
  auto nearest = [&](Point p) { return std::pair<int, int>{int(std::lround((p.x - box.xmin) / h)), int(std::lround((p.y - box.ymin) / h))}; };
  std::vector<int> from(nx * ny, -2);
  const auto [si, sj] = nearest(s);
  const auto [gi, gj] = nearest(g);
  if (si < 0 || sj < 0 || si >= nx || sj >= ny || !clear(at(si, sj))) return {};
  std::vector<int> queue{si * ny + sj};
  from[si * ny + sj] = -1;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int i = queue[q] / ny, j = queue[q] % ny;
    if (i == gi && j == gj) {
      std::vector<Point> path{g};
      for (int k = queue[q]; k >= 0; k = from[k]) path.push_back(at(k / ny, k % ny));
      path.push_back(s);
      std::reverse(path.begin(), path.end());
      return path;
    }
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        const int a = i + di, b = j + dj;
        if ((di || dj) && a >= 0 && b >= 0 && a < nx && b < ny && from[a * ny + b] == -2 && clear(at(a, b)) &&
            clear({(at(i, j).x + at(a, b).x) / 2, (at(i, j).y + at(a, b).y) / 2})) {
          from[a * ny + b] = queue[q];
          queue.push_back(a * ny + b);
        }
      }
  }
  return {};
}

}  // namespace

TEST_CASE("no_path is proven: its curve lies in the blocked set and winds round one endpoint only (an independent "
          "judge), and a grid search finds no valid path there",
          "[solve][no path]") {
  Random rnd(33);
  int proven = 0, found = 0, not_found = 0;
  for (int scene = 0; scene < 40; ++scene) {
    WorldOptions o;
    o.robot_radius = rnd.uniform(0.15, 0.5);
    o.bounds = Box{0, 0, 10, 10};
    std::vector<Obstacle> obstacles = test::random_obstacles(rnd, 14, 1, 9, 0.6, 1.6);
    const World world(obstacles, o);
    SolveOptions visibility;
    visibility.planner = "visibility";
    for (int q = 0; q < 12; ++q) {
      const Point s{rnd.uniform(0.6, 9.4), rnd.uniform(0.6, 9.4)}, g{rnd.uniform(0.6, 9.4), rnd.uniform(0.6, 9.4)};
      if (!world.endpoint_fault(s).empty() || !world.endpoint_fault(g).empty()) continue;
      const Solution sol = solve(world, {s, g}, visibility);
      INFO("scene " << scene << " query " << q << ": " << sol.reason);
      if (sol.ok()) {
        ++found;
        continue;
      }
      const Box free{o.robot_radius, o.robot_radius, 10 - o.robot_radius, 10 - o.robot_radius};
      const std::vector<Point> witness = grid_path(obstacles, o.robot_radius, free, s, g, 0.05);
      const bool grid_finds = !witness.empty() && validate(world, {s, g}, witness).valid;
      REQUIRE_FALSE(grid_finds);  // visibility finds every path a grid does, and no_path is never false
      if (sol.status == SolveStatus::not_found) {
        ++not_found;
        REQUIRE_FALSE(sol.no_path_proof);
        continue;
      }
      REQUIRE(sol.status == SolveStatus::no_path);
      REQUIRE(sol.no_path_proof);
      ++proven;
      const std::vector<Point>& c = sol.no_path_proof->curve;
      REQUIRE(c.size() >= 3);
      for (std::size_t k = 0; k < c.size(); ++k)
        for (int t = 0; t <= 100; ++t) {
          const Point a = c[k], b = c[(k + 1) % c.size()];
          const Point p{a.x + t / 100.0 * (b.x - a.x), a.y + t / 100.0 * (b.y - a.y)};
          const bool outside = !inside_closed(free, p);
          REQUIRE((outside || float_clearance(obstacles, p) < o.robot_radius));
        }
      REQUIRE(float_winding(c, s) != float_winding(c, g));
    }
  }
  INFO("proven " << proven << ", found " << found << ", not found " << not_found);
  REQUIRE(proven >= 10);
  REQUIRE(found >= 10);
}

TEST_CASE("an optimum not proven has a lower bound no valid path beats: the straight line's, not its route's",
          "[solve][door]") {
  // a point robot, two squares touching at a corner (a door of width 0 the search cannot make
  // exact): the path through the corner (2.224) is valid; visibility went round (3.558) and now
  // turns at the corner itself, but does not prove it the shortest
  WorldOptions o;
  o.robot_radius = 0;
  const World world({make_polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), make_polygon({{1, -1}, {2, -1}, {2, 0}, {1, 0}}),
                     make_circle({10, 10}, 1)},
                    o);
  SolveOptions visibility;
  visibility.planner = "visibility";
  const Query q{{0.2, -1}, {1.5, 0.8}};
  const Solution s = solve(world, q, visibility);
  REQUIRE(s.ok());
  REQUIRE_FALSE(s.optimal_proven);
  const std::vector<Point> through{q.start, {1, 0}, q.goal};
  REQUIRE(validate(world, q, through).valid);
  REQUIRE(path_length(s.path) <= path_length(through) * (1 + 1e-9));
  REQUIRE(s.optimal_bounds);
  REQUIRE(s.optimal_bounds->lower <= distance(q.start, q.goal));
  REQUIRE(s.optimal_bounds->lower <= path_length(through));
}

TEST_CASE("a point robot through a seam, past a circle tangent to an edge, through a vertex on a circle: the "
          "shortest path, its optimum never overstated",
          "[solve][door]") {
  // doors of width 0 (r = 0): each witness path is valid (it touches the obstacles, at distance
  // exactly 0), and no other route comes near its length (the ways round are metres longer).
  // Before, visibility went round all three, and claimed the detour proven past the circle.
  WorldOptions o;
  o.robot_radius = 0;
  const Obstacle left = make_polygon({{-4, -1}, {0, -1}, {0, 1}, {-4, 1}});
  const Obstacle circle = make_circle({2, 0}, 2);  // tangent to x = 0 at the origin
  const Obstacle triangle = make_polygon({{0, 0}, {-4, 2}, {-4, -2}});  // its apex on the circle
  const Query q{{-1, -3}, {-1, 3}};
  SolveOptions visibility;
  visibility.planner = "visibility";
  auto check = [&](const char* name, const World& world, const std::vector<Point>& witness) {
    INFO(name);
    REQUIRE(validate(world, q, witness).valid);
    const double best = path_length(witness);
    const Solution s = solve(world, q, visibility);
    REQUIRE(s.ok());
    REQUIRE(path_length(s.path) <= best * (1 + 1e-9));
    if (s.optimal_bounds) REQUIRE(s.optimal_bounds->lower <= best);
    if (s.optimal_proven && s.optimal_length) REQUIRE(*s.optimal_length <= best * (1 + 1e-9));
  };
  check("a seam between two boxes that share an edge", World({left, make_polygon({{0, -1}, {4, -1}, {4, 1}, {0, 1}})}, o),
        {q.start, {0, -1}, {0, 1}, q.goal});
  check("past a circle tangent to the box's edge", World({left, circle}, o), {q.start, {0, -1}, {0, 1}, q.goal});
  check("through the triangle's apex on the circle", World({triangle, circle}, o), {q.start, {0, 0}, q.goal});
}
