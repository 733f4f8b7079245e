// Property tests on seeded random scenes: the validator agrees with a second exact judge
// (tests/reference_check.h), planners only report paths that judge accepts, the same seed gives
// the same output, and no planner beats the visibility optimum.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <memory>

#include "psoplan/geometry.h"
#include "psoplan/planner.h"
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
    SolveOptions plain, weighted, paper;
    weighted.parameters = {{"clearance_weight", 2.0}};
    weighted.seed = 5;
    paper.planner = "paper";
    paper.parameters = {{"particles", std::int64_t{60}}, {"iterations", std::int64_t{30}}, {"waypoints", std::int64_t{20}}};
    for (const SolveOptions* how : {&visibility, &plain, &weighted, &paper}) {
      const Solution a = solve(world, query, *how), b = solve(world, query, *how);
      INFO("scene " << scene << " planner " << how->planner);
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
    const Solution p = solve(world, query, plain);
    // (the coarse form of the route: a few pieces per arc, at most 2 % beyond r round them)
    if (!p.convergence.empty()) REQUIRE(p.convergence.front() >= optimum);
    if (!p.convergence.empty()) REQUIRE(p.convergence.front() <= optimum * 1.02);
  }
  REQUIRE(solved >= 5);
}
