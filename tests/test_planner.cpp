// The paper's PSO (Algorithm 1, eqs. 1-5) and planner (Algorithm 2).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "psoplan/geometry.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/polygon_validity.h"
#include "psoplan/planner.h"
#include "psoplan/planner/paper_planner.h"
#include "psoplan/planner/planner.h"
#include "psoplan/planner/random.h"
#include "psoplan/planner/swarm_optimizer.h"

using namespace psoplan;

namespace {

std::vector<Obstacle> wall_scene() {
  Obstacle wall;
  Polygon p{{{2, -1}, {3, -1}, {3, 2}, {2, 2}}, {}};
  REQUIRE(normalise_polygon(p).empty());
  wall.polygons.push_back(p);
  Obstacle c;
  c.kind = Obstacle::Kind::circle;
  c.circle = {{6, 0.5}, 0.8};
  return {wall, c};
}

PaperParameters small() {
  PaperParameters p;
  p.swarm.particles = 40;
  p.swarm.iterations = 20;
  p.waypoints = 15;
  return p;
}

}  // namespace

TEST_CASE("eq. 3: inertia weight falls linearly from w_max to w_min", "[pso]") {
  REQUIRE(inertia_weight(0, 100, 0.9, 0.4) == Approx(0.9));
  REQUIRE(inertia_weight(100, 100, 0.9, 0.4) == Approx(0.4));
  REQUIRE(inertia_weight(50, 100, 0.9, 0.4) == Approx(0.65));
  REQUIRE(inertia_weight(99, 100, 0.9, 0.4) < inertia_weight(98, 100, 0.9, 0.4));
}

TEST_CASE("the swarm minimises and stays in its box", "[pso]") {
  SwarmParameters sp;
  sp.particles = 30;
  sp.iterations = 60;
  sp.v_max = 2;
  Random random(3);
  bool outside = false;
  SwarmResult r = SwarmOptimizer(sp).minimise(
      {-5, -5}, {5, 5},
      [&](const std::vector<double>& x) {
        outside = outside || std::abs(x[0]) > 5 || std::abs(x[1]) > 5;
        return Score{0, (x[0] - 1.25) * (x[0] - 1.25) + (x[1] + 2) * (x[1] + 2)};
      },
      random);
  REQUIRE_FALSE(outside);
  REQUIRE(r.evaluations == 30 * 60);
  REQUIRE(r.history.size() == 60);
  REQUIRE(r.best[0] == Approx(1.25).margin(1e-3));
  REQUIRE(r.best[1] == Approx(-2).margin(1e-3));
  for (std::size_t i = 1; i < r.history.size(); ++i) REQUIRE_FALSE(r.history[i - 1] < r.history[i]);
}

TEST_CASE("the swarm stops after stall_iterations without improvement, and only then", "[pso]") {
  SwarmParameters sp;
  sp.particles = 10;
  sp.iterations = 200;
  sp.stall_iterations = 7;
  Random random(5);
  // a flat fitness never improves after the first iteration: 1 + 7 iterations
  SwarmResult flat = SwarmOptimizer(sp).minimise({0}, {1}, [](const std::vector<double>&) { return Score{0, 1}; }, random);
  REQUIRE(flat.history.size() == 8);
  REQUIRE(flat.evaluations == 80);
  // a fitness that improves every iteration runs them all
  int calls = 0;
  SwarmResult falling = SwarmOptimizer(sp).minimise(
      {0}, {1}, [&](const std::vector<double>&) { return Score{0, -static_cast<double>(++calls)}; }, random);
  REQUIRE(falling.history.size() == 200);
  sp.stall_iterations = 0;  // never stop early
  SwarmResult all = SwarmOptimizer(sp).minimise({0}, {1}, [](const std::vector<double>&) { return Score{0, 1}; }, random);
  REQUIRE(all.history.size() == 200);
}

TEST_CASE("random: the same words as std::mt19937_64, and the same uniforms, one by one and in blocks", "[pso]") {
  // Our twister replaces the standard one for speed; a plan's bits depend on every word.
  for (std::uint64_t seed : {0ull, 1ull, 5489ull, 2026ull, ~0ull}) {
    std::mt19937_64 reference(seed);
    Random ours(seed), ours_uniform(seed);
    for (int i = 0; i < 5 * 312 + 7; ++i) {
      const std::uint64_t word = reference();
      REQUIRE(ours.next() == word);
      REQUIRE(ours_uniform.uniform() == static_cast<double>(word >> 11) * 0x1.0p-53);
    }
    std::vector<double> block(1000);
    ours_uniform.fill(block.data(), block.size());
    for (double u : block) REQUIRE(u == static_cast<double>(reference() >> 11) * 0x1.0p-53);
    for (std::uint64_t w : {0ull, 1ull, ~0ull, 1ull << 63, (1ull << 63) - 1, 0x7ffull, 0x800ull})
      REQUIRE(Random::to_unit(w) == static_cast<double>(w >> 11) * 0x1.0p-53);
    reference.discard(1000000);
    for (int i = 0; i < 1000000 + 1000; ++i) ours.next();  // (the block above took 1000)
    REQUIRE(ours.next() == reference());
  }
}

TEST_CASE("feasibility rule: feasible beats infeasible, less violation wins", "[pso]") {
  REQUIRE(Score{0, 100} < Score{0.5, 1});
  REQUIRE(Score{0.5, 100} < Score{1, 1});
  REQUIRE(Score{0, 1} < Score{0, 2});
  Random random(1);
  SwarmParameters sp;
  sp.particles = 20;
  sp.iterations = 30;
  sp.v_max = 0.2;
  // feasible only for x > 0.8; violation shrinks towards it; cost prefers small x
  SwarmResult r = SwarmOptimizer(sp).minimise(
      {0}, {1},
      [](const std::vector<double>& x) {
        return x[0] > 0.8 ? Score{0, x[0]} : Score{0.8 - x[0], x[0]};
      },
      random);
  REQUIRE(r.score.feasible());
  REQUIRE(r.best[0] == Approx(0.8).margin(0.01));
  Random again(1);
  SwarmResult none = SwarmOptimizer(sp).minimise(
      {0}, {1}, [](const std::vector<double>&) { return Score{1, 0}; }, again);
  REQUIRE_FALSE(none.score.feasible());
}

TEST_CASE("grid lines: n lines through the n + 1 division points, perpendicular", "[pso]") {
  std::vector<GridLine> g = make_grid_lines({0, 0}, {4, 0}, 3, Box{-1, -2, 5, 3});
  REQUIRE(g.size() == 3);
  REQUIRE(g[0].origin.x == Approx(1));
  REQUIRE(g[2].origin.x == Approx(3));
  REQUIRE(g[1].direction.x == Approx(0).margin(1e-15));
  REQUIRE(g[1].at(g[1].lo).y == Approx(-2));
  REQUIRE(g[1].at(g[1].hi).y == Approx(3));
}

TEST_CASE("paper planner: a valid path, the same for the same seed", "[pso][planner]") {
  const std::vector<Obstacle> obs = wall_scene();
  CSpaceOptions co;
  co.robot_radius = 0.2;
  co.bounds = Box{-1, -3, 9, 4};
  ConfigurationSpace cs(obs, co);
  PaperPlanner planner(small());
  PlanProblem problem{{0, 0}, {8, 0.5}, &cs};
  PlanResult a = planner.plan(problem);
  REQUIRE(a.status == PlanStatus::ok);
  REQUIRE(a.path.size() == 17);
  REQUIRE(a.evaluations == 15LL * 40 * 20);
  ValidationResult v = validate_path({&obs, 0.2, co.bounds, {0, 0}, {8, 0.5}}, a.path);
  REQUIRE(v.valid);
  REQUIRE(v.clearance >= 0.2);
  PlanResult b = planner.plan(problem);
  REQUIRE(a.path == b.path);
  PaperParameters other = small();
  other.seed = 2;
  PlanResult c = PaperPlanner(other).plan(problem);
  REQUIRE(c.status == PlanStatus::ok);
  REQUIRE(c.path != a.path);
}

TEST_CASE("paper planner reports the blocked grid line", "[pso][planner]") {
  // a cup around the goal side: every line near the goal is covered
  Obstacle box;
  Polygon p{{{3, -10}, {4, -10}, {4, 10}, {3, 10}}, {}};
  REQUIRE(normalise_polygon(p).empty());
  box.polygons.push_back(p);
  CSpaceOptions co;
  co.robot_radius = 0.1;
  co.bounds = Box{-1, -10, 9, 10};
  ConfigurationSpace cs({box}, co);
  PlanResult r = PaperPlanner(small()).plan({{0, 0}, {8, 0}, &cs});
  REQUIRE(r.status == PlanStatus::not_found);
  REQUIRE_THAT(r.reason, Catch::Contains("grid line"));
}
