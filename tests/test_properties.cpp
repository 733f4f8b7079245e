// Property tests on seeded random scenes: the validator agrees with a second exact judge
// (tests/reference_check.h), planners only report paths that judge accepts, the same seed gives
// the same output, and no planner beats the visibility optimum.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <memory>

#include "psoplan/geometry.h"
#include "psoplan/planner.h"
#include "psoplan/planner/planner.h"
#include "psoplan/planner/random.h"
#include "psoplan/planner/solve.h"
#include "reference_check.h"
#include "scene_helpers.h"

using namespace psoplan;
using namespace psoplan::test;

namespace {

std::vector<Obstacle> random_scene(Random& rnd, int count) { return random_obstacles(rnd, count, 1, 9, 0.2, 0.9); }

// Points at about distance r (times 1 + jitter) outside a random obstacle's boundary: paths
// through them decide on the last bits. Two points come from the same edge and jitter, so the
// segment between them runs along the edge at about r (one point for a circle).
std::vector<Point> near_boundary(const std::vector<Obstacle>& obs, double r, Random& rnd) {
  const Obstacle& o = obs[static_cast<std::size_t>(rnd.uniform(0, static_cast<double>(obs.size()) - 1e-9))];
  const double jitter = std::array<double, 5>{0, 1e-15, -1e-15, 1e-9, -1e-9}[static_cast<std::size_t>(rnd.uniform(0, 5 - 1e-9))];
  if (o.kind == Obstacle::Kind::circle) {
    const double a = rnd.uniform(0, 6.283185307179586), d = (o.circle.radius + r) * (1 + jitter);
    return {{o.circle.center.x + d * std::cos(a), o.circle.center.y + d * std::sin(a)}};
  }
  const Ring& ring = o.polygons.front().outer;
  const std::size_t i = static_cast<std::size_t>(rnd.uniform(0, static_cast<double>(ring.size()) - 1e-9));
  const Point c = ring[i], d = ring[(i + 1) % ring.size()];
  const double len = distance(c, d);
  // outer rings are counter-clockwise: the outward normal is on the right
  const Point n{(d.y - c.y) / len, -(d.x - c.x) / len};
  const double off = r * (1 + jitter);
  std::vector<Point> out;
  for (double t : {rnd.uniform(0, 1), rnd.uniform(0, 1)})
    out.push_back({c.x + t * (d.x - c.x) + off * n.x, c.y + t * (d.y - c.y) + off * n.y});
  return out;
}

}  // namespace

TEST_CASE("validate agrees with an independent GMP judge on random paths near obstacles",
          "[validator][property]") {
  Random rnd(2024);
  int valid = 0, invalid = 0;
  for (int scene = 0; scene < 100; ++scene) {
    const std::vector<Obstacle> obs = random_scene(rnd, 6);
    const double r = rnd.uniform(0.05, 0.4);
    WorldOptions options;
    options.robot_radius = r;
    const World world(obs, options);
    for (int k = 0; k < 20; ++k) {
      std::vector<Point> path;
      const int pieces = 1 + static_cast<int>(rnd.uniform(0, 3));
      for (int i = 0; i < pieces || path.size() < 2; ++i) {
        if (rnd.uniform(0, 1) < 0.8) {
          for (Point p : near_boundary(obs, r, rnd)) path.push_back(p);
        } else {
          path.push_back({rnd.uniform(0, 10), rnd.uniform(0, 10)});
        }
      }
      const ReferenceVerdict expected = reference_check(obs, r, path);
      const ValidationResult got = validate(world, {path.front(), path.back()}, path);
      INFO("scene " << scene << " path " << k);
      REQUIRE(got.valid == expected.valid);
      REQUIRE(got.has_clearance);
      REQUIRE(got.clearance == Approx(expected.clearance).epsilon(1e-9).margin(1e-12));
      (expected.valid ? valid : invalid)++;
    }
  }
  // both verdicts occur often enough for the agreement to mean something
  REQUIRE(valid >= 150);
  REQUIRE(invalid >= 200);
}

TEST_CASE("every planner's reported path passes the independent judge, none beats the optimum, "
          "same seed, same path", "[planner][property]") {
  Random rnd(77);
  int solved = 0;
  for (int scene = 0; scene < 10; ++scene) {
    const std::vector<Obstacle> obs = random_scene(rnd, 7);
    WorldOptions o;
    o.robot_radius = rnd.uniform(0.05, 0.25);
    o.bounds = Box{0, 0, 10, 10};
    const World world(obs, o);
    const Point s{rnd.uniform(0.3, 9.7), rnd.uniform(0.3, 9.7)}, g{rnd.uniform(0.3, 9.7), rnd.uniform(0.3, 9.7)};
    if (!world.cspace().point_free(s) || !world.cspace().point_free(g)) continue;
    const Query query{s, g};
    SolveOptions visibility;
    visibility.planner = "visibility";
    const Solution best = solve(world, query, visibility);
    if (!best.ok()) continue;
    ++solved;
    // the plan stands for the true-disk route: within the arc tolerance of its certified length
    REQUIRE(best.optimal_bounds);
    const double optimum = best.optimal_bounds->lower;
    REQUIRE(path_length(best.path) >= optimum);
    REQUIRE(path_length(best.path) <= best.optimal_bounds->upper * (1 + 1e-9) * (1 + 1e-14));
    // every registered planner, and each that weighs clearance weighted too
    std::vector<SolveOptions> hows;
    for (const PlannerRegistration& r : planner_registrations()) {
      SolveOptions how;
      how.planner = r.info.name;
      how.parameters = quick_parameters(r.info);
      hows.push_back(how);
      if (!r.info.find("clearance_weight")) continue;
      how.parameters["clearance_weight"] = 2.0;
      how.seed = 5;
      hows.push_back(how);
    }
    for (const SolveOptions& how : hows) {
      const Solution a = solve(world, query, how), b = solve(world, query, how);
      INFO("scene " << scene << " planner " << how.planner);
      REQUIRE(a.status == b.status);
      REQUIRE(a.path == b.path);
      REQUIRE(a.status != SolveStatus::internal_error);
      if (!a.ok()) continue;
      REQUIRE(a.validation->valid);
      REQUIRE(reference_check(obs, o.robot_radius, a.path).valid);
      REQUIRE(a.path.front() == s);
      REQUIRE(a.path.back() == g);
      REQUIRE(path_length(a.path) >= optimum);
    }
    // the default swarm's particle 0 is the guide itself, so it is feasible from the start
    PlanTrace trace;
    SolveOptions traced;
    traced.trace = &trace;
    solve(world, query, traced);
    // (the coarse form of the route: a few pieces per arc, at most 2 % beyond r round them)
    if (!trace.convergence.empty()) REQUIRE(trace.convergence.front() >= optimum);
    if (!trace.convergence.empty()) REQUIRE(trace.convergence.front() <= optimum * 1.02);
  }
  REQUIRE(solved >= 5);
}

namespace {

struct Scene {
  const char* name;
  std::vector<Obstacle> obstacles;
  double radius;
  std::optional<Box> bounds;
  Point start, goal;
};

std::vector<Scene> planner_scenes() {
  std::vector<Scene> scenes{{"a square", {square_obstacle(1, 1, 2, 2)}, 0.25, Box{-1, -1, 5, 5}, {0, 0}, {3, 3}},
                            {"a circle and an L", {circle_obstacle(5, 1, 0.7), polygon_obstacle({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}})},
                             0.2, std::nullopt, {2, 2}, {7, 1.5}}};
  std::vector<Obstacle> wall;  // a row of boxes across the straight line: a search is needed
  for (int i = 0; i < 6; ++i) wall.push_back(square_obstacle(2.0 + i, -2.0 + i, 2.6 + i, 3.0 + i));
  scenes.push_back({"a row of boxes", wall, 0.1, std::nullopt, {0, 0}, {10, 5}});
  Random rnd(31);
  scenes.push_back({"a random scene", random_obstacles(rnd, 7, 1, 9, 0.2, 0.9), 0.15, Box{0, 0, 10, 10}, {0.5, 0.5}, {9.5, 9.5}});
  return scenes;
}

// What a planner's capabilities promise about a plan it returned (ok) with a trace attached
// that asked for the swarm too.
void require_capabilities(const PlannerCapabilities& can, const Solution& s, const PlanTrace& trace) {
  REQUIRE(trace.convergence.empty() == !can.has_convergence);
  REQUIRE((trace.swarm.snapshots.empty() && trace.swarm.skipped == SwarmSkip::none) == !can.runs_swarm);
  // a series of the path's cost (the length alone, by default) never goes below the optimum
  if (can.convergence_is_path_cost)
    for (double c : trace.convergence)
      if (!std::isnan(c)) REQUIRE(c >= s.optimal_bounds->lower);
  // the certified optimum: within the arc tolerance (1e-9, relative) of the route's bounds
  if (can.returns_optimum) REQUIRE(path_length(s.path) <= s.optimal_bounds->upper * (1 + 1e-9) * (1 + 1e-14));
  // (takes_moving_obstacles: test_moving_planners.cpp plans moving scenes with every planner)
}

}  // namespace

TEST_CASE("every registered planner: exactly valid, the same path per seed, never shorter than the certified "
          "optimum, stopped by a time limit, and its capabilities hold", "[planner][registry][property]") {
  std::size_t planners = 0, plans = 0;
  const std::vector<Scene> scenes = planner_scenes();
  for (const PlannerRegistration& r : planner_registrations()) {
    ++planners;
    const PlannerCapabilities& can = r.info.capabilities;
    for (const Scene& scene : scenes) {
      INFO(r.info.name << " on " << scene.name);
      WorldOptions wo;
      wo.robot_radius = scene.radius;
      wo.bounds = scene.bounds;
      const World world(scene.obstacles, wo);
      const Query q{scene.start, scene.goal};
      SolveOptions o;
      o.planner = r.info.name;
      o.parameters = quick_parameters(r.info);
      o.seed = 3;
      o.compare_optimal = true;  // the certified bounds on the optimum, whatever the planner
      PlanTrace trace;
      trace.record_swarm = true;
      o.trace = &trace;
      const Solution a = solve(world, q, o);
      REQUIRE(a.ok());
      REQUIRE(a.validation->valid);
      REQUIRE(validate(world, q, a.path).valid);
      REQUIRE(reference_check(scene.obstacles, scene.radius, a.path).valid);
      REQUIRE(a.optimal_bounds);
      REQUIRE(path_length(a.path) >= a.optimal_bounds->lower);
      require_capabilities(can, a, trace);
      o.trace = nullptr;
      REQUIRE(solve(world, q, o).path == a.path);  // same seed, same path
      if (can.honours_time_limit) {
        o.time_limit_ms = 4.9e-324;  // passed before the plan starts
        const Solution cut = solve(world, q, o);
        // timeout with what it had (valid if it reaches the goal); or, with no search to stop,
        // the same plan
        if (cut.status == SolveStatus::timeout) {
          REQUIRE_THAT(cut.reason, Catch::Contains("time limit"));
          if (!cut.path.empty() && cut.path.back() == scene.goal) REQUIRE(cut.validation->valid);
        } else {
          REQUIRE(cut.status == SolveStatus::ok);
          REQUIRE(cut.path == a.path);
        }
        if (std::string(scene.name) == "a row of boxes") REQUIRE(cut.status == SolveStatus::timeout);
      }
      ++plans;
    }
  }
  // the loop covers every registered planner, a new one included
  REQUIRE(planners == planner_registrations().size());
  REQUIRE(plans == planners * scenes.size());
}
