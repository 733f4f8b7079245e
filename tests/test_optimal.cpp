// The visibility optimum and the PSO planner that reaches it.
#include <catch2/catch.hpp>
#include <cmath>

#include "psoplan/geometry.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/planner.h"
#include "psoplan/planner/paper_planner.h"
#include "psoplan/planner/planner.h"
#include "psoplan/planner/pso_planner.h"
#include "psoplan/planner/random.h"
#include "psoplan/planner/visibility_planner.h"
#include "scene_helpers.h"

using namespace psoplan;
using namespace psoplan::test;

namespace {

// A cup around the start that opens away from the goal: the paper's planner cannot leave it.
std::vector<Obstacle> cup_scene() {
  return {polygon_obstacle({{-1, -2}, {1.5, -2}, {1.5, 2}, {-1, 2}, {-1, 1.5}, {1, 1.5}, {1, -1.5}, {-1, -1.5}})};
}

}  // namespace

TEST_CASE("visibility: the shortest path around a square for a point robot", "[visibility]") {
  std::vector<Obstacle> obs{polygon_obstacle({{0, 0}, {1, 0}, {1, 1}, {0, 1}})};
  ConfigurationSpace cs(obs, CSpaceOptions{});
  PlanResult r = VisibilityPlanner().plan({{-1, 0.5}, {2, 0.5}, &cs});
  REQUIRE(r.status == PlanStatus::ok);
  REQUIRE(r.path.size() == 4);
  REQUIRE(path_length(r.path) == Approx(2 * std::sqrt(1.25) + 1).epsilon(1e-12));
  REQUIRE(validate_path({&obs, 0, std::nullopt, {-1, 0.5}, {2, 0.5}}, r.path).valid);
}

TEST_CASE("visibility length is an upper bound that shrinks to the disk optimum", "[visibility]") {
  // One circle of radius R, robot radius r; start and goal at distance d on opposite sides.
  const double R = 1, r = 0.25, d = 3, rho = R + r;
  const double exact = 2 * std::sqrt(d * d - rho * rho) + rho * (std::acos(-1.0) - 2 * std::acos(rho / d));
  Obstacle c;
  c.kind = Obstacle::Kind::circle;
  c.circle = {{0, 0}, R};
  std::vector<Obstacle> obs{c};
  double previous = std::numeric_limits<double>::infinity();
  for (int sides : {8, 16, 32, 64, 128, 256}) {
    CSpaceOptions o;
    o.robot_radius = r;
    o.disk_sides = sides;
    o.cspace = CSpaceModel::kgon;  // (the true disk's route: test_true_disk.cpp)
    ConfigurationSpace cs(obs, o);
    PlanResult p = VisibilityPlanner().plan({{-d, 0}, {d, 0}, &cs});
    REQUIRE(p.status == PlanStatus::ok);
    const double l = path_length(p.path);
    INFO("sides " << sides << " length " << l << " exact " << exact);
    REQUIRE(l >= exact);       // the k-gon contains the disk
    REQUIRE(l <= previous);    // and a finer k-gon is never worse here
    previous = l;
  }
  REQUIRE(previous / exact - 1 < 1e-4);
}

TEST_CASE("a cup that opens away from the goal: paper fails, visibility and pso solve it",
          "[pso][visibility]") {
  const std::vector<Obstacle> obs = cup_scene();
  CSpaceOptions o;
  o.robot_radius = 0.1;
  o.bounds = Box{-3, -4, 5, 4};
  ConfigurationSpace cs(obs, o);
  const PlanProblem problem{{0, 0}, {4, 0}, &cs};
  PaperParameters paper;
  paper.swarm.particles = 50;
  paper.swarm.iterations = 20;
  paper.waypoints = 20;
  REQUIRE(PaperPlanner(paper).plan(problem).status == PlanStatus::not_found);
  PlanResult best = VisibilityPlanner().plan(problem);
  REQUIRE(best.status == PlanStatus::ok);
  PlanResult pso = PsoPlanner(PsoParameters{}).plan(problem);
  REQUIRE(pso.status == PlanStatus::ok);
  ValidationProblem vp{&obs, 0.1, o.bounds, problem.start, problem.goal};
  REQUIRE(validate_path(vp, best.path).valid);
  REQUIRE(validate_path(vp, pso.path).valid);
  REQUIRE(path_length(pso.path) >= path_length(best.path) * (1 - 1e-12));
  REQUIRE(path_length(pso.path) <= path_length(best.path) * (1 + 5e-4));
  REQUIRE(pso.path == PsoPlanner(PsoParameters{}).plan(problem).path);  // same seed, same path
}

TEST_CASE("pso cost terms: a clearance weight buys clearance with length", "[pso]") {
  std::vector<Obstacle> obs{polygon_obstacle({{2, -1}, {3, -1}, {3, 1}, {2, 1}}),
                            polygon_obstacle({{5, -0.5}, {6, -0.5}, {6, 2}, {5, 2}})};
  CSpaceOptions o;
  o.robot_radius = 0.2;
  o.bounds = Box{-1, -3, 9, 4};
  ConfigurationSpace cs(obs, o);
  const PlanProblem problem{{0, 0}, {8, 0.5}, &cs};
  PlanResult taut = PsoPlanner(PsoParameters{}).plan(problem);
  PsoParameters wide;
  wide.clearance_weight = 20;
  wide.clearance_cap = 0.5;
  PlanTrace safe_trace;
  PlanProblem traced = problem;
  traced.trace = &safe_trace;
  PlanResult safe = PsoPlanner(wide).plan(traced);
  REQUIRE(taut.status == PlanStatus::ok);
  REQUIRE(safe.status == PlanStatus::ok);
  ValidationProblem vp{&obs, 0.2, o.bounds, problem.start, problem.goal};
  ValidationResult vt = validate_path(vp, taut.path), vs = validate_path(vp, safe.path);
  REQUIRE(vt.valid);
  REQUIRE(vs.valid);
  REQUIRE(vs.length > vt.length);
  auto term = [](const PlanResult& r, const std::string& k) {
    for (const auto& [name, v] : r.cost_terms)
      if (name == k) return v;
    return std::nan("");
  };
  REQUIRE(term(safe, "clearance_reward") > term(taut, "clearance_reward"));
  const std::vector<double>& series = safe_trace.convergence;
  REQUIRE_FALSE(series.empty());
  REQUIRE(series.size() <= static_cast<std::size_t>(wide.swarm.iterations));
  REQUIRE(series.back() <= series.front());
  REQUIRE(safe_trace.grid_lines.size() >= static_cast<std::size_t>(wide.waypoints));  // (one per bend at least)
}

TEST_CASE("the lazy visibility search over the corner graph equals a brute-force shortest path",
          "[visibility]") {
  Random rnd(99);
  for (int scene = 0; scene < 12; ++scene) {
    std::vector<Obstacle> obs;
    for (int i = 0; i < 6; ++i) {
      double x = rnd.uniform(1.5, 8.5), y = rnd.uniform(1.5, 8.5), h = rnd.uniform(0.3, 1.2);
      if (i % 2) {
        Obstacle c;
        c.kind = Obstacle::Kind::circle;
        c.circle = {{x, y}, h};
        obs.push_back(c);
      } else {
        obs.push_back(polygon_obstacle({{x - h, y - h / 2}, {x + h, y - h}, {x + h / 2, y + h}, {x - h, y + h / 3}}));
      }
    }
    CSpaceOptions o;
    o.robot_radius = 0.1;
    o.disk_sides = 8;
    o.bounds = Box{0, 0, 10, 10};
    o.cspace = CSpaceModel::kgon;  // the corner graph's C-space (the true disk's: below)
    ConfigurationSpace cs(obs, o);
    Point s{0.5, rnd.uniform(0.5, 9.5)}, g{9.5, rnd.uniform(0.5, 9.5)};
    if (!cs.point_free(s) || !cs.point_free(g)) continue;
    // reference: every pair of nodes, no tangent pruning, no corner graph, Dijkstra in O(V^2)
    std::vector<Point> nodes{s, g};
    for (const auto& c : cs.corners()) nodes.push_back(c.p);
    const std::size_t n = nodes.size();
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    std::vector<char> done(n, 0);
    dist[0] = 0;
    for (std::size_t it = 0; it < n; ++it) {
      std::size_t u = n;
      for (std::size_t v = 0; v < n; ++v)
        if (!done[v] && (u == n || dist[v] < dist[u])) u = v;
      if (u == n || !std::isfinite(dist[u])) break;
      done[u] = 1;
      for (std::size_t v = 0; v < n; ++v)
        if (!done[v] && cs.segment_free(nodes[u], nodes[v]))
          dist[v] = std::min(dist[v], dist[u] + std::hypot(nodes[v].x - nodes[u].x, nodes[v].y - nodes[u].y));
    }
    PlanResult r = VisibilityPlanner().plan({s, g, &cs});
    INFO("scene " << scene);
    REQUIRE((r.status == PlanStatus::ok) == std::isfinite(dist[1]));
    if (r.status == PlanStatus::ok) REQUIRE(path_length(r.path) == Approx(dist[1]).epsilon(1e-12));
  }
}

namespace {

// A C-space in the box [0, 10]^2 for a robot of radius r.
ConfigurationSpace ten_by_ten(const std::vector<Obstacle>& obs, double r, CSpaceModel model) {
  CSpaceOptions o;
  o.robot_radius = r;
  o.bounds = Box{0, 0, 10, 10};
  o.cspace = model;
  return ConfigurationSpace(obs, o);
}

}  // namespace

TEST_CASE("pso's particle 0 is the guide exactly: feasible from the first iteration", "[pso]") {
  // a route around a square's rounded corner: a waypoint a rounding error off the guide's bend
  // would fall just inside a cell
  const std::vector<Obstacle> obs{square_obstacle(2, 2, 8, 8)};
  for (CSpaceModel model : {CSpaceModel::kgon, CSpaceModel::disk}) {
    const ConfigurationSpace cs = ten_by_ten(obs, 0.5, model);
    const PlanProblem problem{{0.5, 0.5}, {9.5, 9.5}, &cs};
    // the guide's lines cross: on the true disk the route's coarse form (which pso asks for)
    PlanProblem guided = problem;
    guided.wants_coarse_path = true;
    const PlanResult guide = VisibilityPlanner().plan(guided);
    const double start = path_length(model == CSpaceModel::disk ? guide.coarse_path : guide.path);
    PsoParameters run_anyway;  // (by default the swarm is skipped: only length counts, the guide is optimal)
    run_anyway.swarm_on_optimal_guide = true;
    PlanTrace trace;
    PlanProblem traced = problem;
    traced.trace = &trace;
    const PlanResult r = PsoPlanner(run_anyway).plan(traced);
    INFO(to_string(model));
    REQUIRE(r.status == PlanStatus::ok);
    REQUIRE_FALSE(trace.convergence.empty());
    REQUIRE(trace.convergence.front() == Approx(start).epsilon(1e-12));
  }
}

TEST_CASE("pso skips its swarm only when length alone counts and the guide is proven optimal", "[pso]") {
  const std::vector<Obstacle> obs{square_obstacle(2, 2, 5, 5), square_obstacle(6, 1, 8, 7)};
  for (CSpaceModel model : {CSpaceModel::kgon, CSpaceModel::disk}) {
    const ConfigurationSpace cs = ten_by_ten(obs, 0.3, model);
    const PlanProblem problem{{0.5, 0.5}, {9.5, 9.5}, &cs};
    PlanProblem guided = problem;
    guided.wants_coarse_path = true;  // as pso asks for its guide
    const PlanResult guide = VisibilityPlanner().plan(guided);
    INFO(to_string(model));
    REQUIRE(guide.status == PlanStatus::ok);
    REQUIRE(guide.optimal);
    // the coarse polyline only when asked for (or under a time limit): the same fine path
    const PlanResult plain = VisibilityPlanner().plan(problem);
    REQUIRE(plain.path == guide.path);
    if (model == CSpaceModel::disk) {
      REQUIRE(plain.coarse_path == plain.path);
      REQUIRE(guide.coarse_path.size() < guide.path.size());
    }
    // skipped: the guide itself, no evaluation beyond the guide's tests, one convergence value
    PlanTrace trace;
    PlanProblem traced = problem;
    traced.trace = &trace;
    const PlanResult skipped = PsoPlanner(PsoParameters{}).plan(traced);
    REQUIRE(skipped.status == PlanStatus::ok);
    REQUIRE(skipped.path == guide.path);
    REQUIRE(skipped.evaluations == guide.evaluations);
    REQUIRE(trace.convergence == std::vector<double>{path_length(guide.path)});
    REQUIRE(trace.grid_lines.empty());  // (no swarm, no lines)
    REQUIRE(trace.swarm.skipped == SwarmSkip::optimal_guide);
    // run anyway: the swarm works, and finds nothing shorter than the arc tolerance allows
    PsoParameters anyway;
    anyway.swarm_on_optimal_guide = true;
    trace = PlanTrace{};
    const PlanResult ran = PsoPlanner(anyway).plan(traced);
    REQUIRE(ran.status == PlanStatus::ok);
    REQUIRE(ran.evaluations > guide.evaluations);
    REQUIRE(trace.convergence.size() > 1);
    REQUIRE(path_length(ran.path) >= path_length(guide.path) * (1 - 1e-9));
    // a weight: the swarm always runs
    PsoParameters smooth;
    smooth.smoothness_weight = 0.1;
    trace = PlanTrace{};
    const PlanResult weighted = PsoPlanner(smooth).plan(traced);
    REQUIRE(weighted.status == PlanStatus::ok);
    REQUIRE(trace.convergence.size() > 1);
  }
}
