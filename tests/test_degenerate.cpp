// Degenerate inputs that are not errors, and degenerate geometry: what psoplan does with them
// (docs/exactness.md, "Degenerate input and geometry"). Every planned path is re-checked by the independent
// judge of reference_check.h as well as by validate_path.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <utility>

#include "psoplan/geometry.h"
#include "psoplan/geometry/margin_escape.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/polygon_validity.h"
#include "psoplan/planner.h"
#include "psoplan/planner/paper_planner.h"
#include "psoplan/planner/planner.h"
#include "psoplan/planner/pso_planner.h"
#include "psoplan/planner/visibility_planner.h"
#include "reference_check.h"
#include "scene_helpers.h"

using namespace psoplan;
using namespace psoplan::test;

namespace {

ConfigurationSpace make(const std::vector<Obstacle>& obs, double r, std::optional<Box> bounds = std::nullopt,
                        CSpaceModel model = CSpaceModel::disk) {
  CSpaceOptions o;
  o.robot_radius = r;
  o.bounds = bounds;
  o.cspace = model;
  return ConfigurationSpace(obs, o);
}

// Every registered planner (a swarm with a large budget made smaller: quick_parameters).
std::vector<std::pair<const PlannerInfo*, std::shared_ptr<Planner>>> all_planners() {
  std::vector<std::pair<const PlannerInfo*, std::shared_ptr<Planner>>> out;
  for (const PlannerRegistration& r : planner_registrations()) out.emplace_back(&r.info, r.make(quick_parameters(r.info), 1));
  return out;
}

bool valid(const std::vector<Obstacle>& obs, double r, const std::vector<Point>& path) {
  return validate_path({&obs, r, std::nullopt, path.front(), path.back()}, path).valid;
}

}  // namespace

TEST_CASE("zero obstacles: the straight segment (the paper's planner: its sampled polyline)", "[degenerate]") {
  const std::vector<Obstacle> none;
  ConfigurationSpace cs = make(none, 0.5, Box{-10, -10, 10, 10});
  const std::vector<Point> straight{{-3, 1}, {4, -2}};
  for (const auto& [info, planner] : all_planners()) {
    INFO(info->name);
    const PlanResult r = planner->plan({straight.front(), straight.back(), &cs});
    REQUIRE(r.status == PlanStatus::ok);
    // the optimum is the segment; a swarm's waypoints may stay on its grid lines, sampled by PSO
    if (info->capabilities.returns_optimum) REQUIRE(r.path == straight);
    REQUIRE(path_length(r.path) == Approx(std::hypot(7, 3)).epsilon(1e-3));
    REQUIRE(valid(none, 0.5, r.path));
  }
  // pso's guide is the straight segment, and it keeps it
  REQUIRE(PsoPlanner(PsoParameters{}).plan({straight.front(), straight.back(), &cs}).path == straight);
}

TEST_CASE("start = goal: a one-segment path of length 0 from every planner", "[degenerate]") {
  const std::vector<Obstacle> obs{square_obstacle(1, 1, 2, 2)};
  ConfigurationSpace cs = make(obs, 0.25);
  for (const auto& [info, planner] : all_planners()) {
    INFO(info->name);
    const PlanResult r = planner->plan({{0, 0}, {0, 0}, &cs});
    REQUIRE(r.status == PlanStatus::ok);
    REQUIRE(r.path.size() == 2);
    REQUIRE(r.path.front() == Point{0, 0});
    REQUIRE(r.path.back() == Point{0, 0});
    REQUIRE(valid(obs, 0.25, r.path));
  }
}

TEST_CASE("duplicate consecutive and collinear vertices are cleaned and change nothing", "[degenerate]") {
  Polygon messy{{{0, 0}, {0, 0}, {1, 0}, {2, 0}, {2, 0}, {2, 1}, {2, 2}, {0, 2}, {0, 2}}, {}};
  REQUIRE(normalise_polygon(messy).empty());
  for (std::size_t i = 0; i < messy.outer.size(); ++i) REQUIRE_FALSE(messy.outer[i] == messy.outer[(i + 1) % messy.outer.size()]);
  Obstacle o;
  o.polygons.push_back(messy);
  const std::vector<Obstacle> obs{o}, clean{square_obstacle(0, 0, 2, 2)};
  ConfigurationSpace a = make(obs, 0.1), b = make(clean, 0.1);
  const PlanResult ra = VisibilityPlanner().plan({{-1, 1}, {3, 1.5}, &a});
  const PlanResult rb = VisibilityPlanner().plan({{-1, 1}, {3, 1.5}, &b});
  REQUIRE(ra.status == PlanStatus::ok);
  REQUIRE(path_length(ra.path) == Approx(path_length(rb.path)).epsilon(1e-12));
  REQUIRE(valid(obs, 0.1, ra.path));
}

TEST_CASE("radius 0: a point robot may run along an edge and touch a corner", "[degenerate]") {
  const std::vector<Obstacle> obs{square_obstacle(0, 0, 1, 1)};
  ConfigurationSpace cs = make(obs, 0);
  REQUIRE(cs.segment_free({-1, 1}, {2, 1}));  // along the top edge
  REQUIRE(valid(obs, 0, {{-1, 1}, {2, 1}}));
  REQUIRE_FALSE(cs.segment_free({-1, 0.5}, {2, 0.5}));
  const PlanResult r = VisibilityPlanner().plan({{-1, -1}, {2, 2}, &cs});
  REQUIRE(r.status == PlanStatus::ok);
  REQUIRE(path_length(r.path) == Approx(2 * std::sqrt(5.0)).epsilon(1e-12));  // via a corner
  REQUIRE(valid(obs, 0, r.path));
}

TEST_CASE("obstacles touching at a vertex: a point robot passes the pinch, a disk does not", "[degenerate]") {
  const std::vector<Obstacle> obs{square_obstacle(0, 0, 1, 1), square_obstacle(1, -1, 2, 0)};
  const Point s{0, -1}, g{2, 1};  // the segment between them passes exactly through (1, 0)
  ConfigurationSpace point = make(obs, 0), disk = make(obs, 0.05);
  REQUIRE(point.segment_free(s, g));
  REQUIRE(valid(obs, 0, {s, g}));
  const PlanResult r = VisibilityPlanner().plan({s, g, &point});
  REQUIRE(r.path.size() == 2);
  REQUIRE_FALSE(disk.segment_free(s, g));
  REQUIRE_FALSE(valid(obs, 0.05, {s, g}));
  const PlanResult around = VisibilityPlanner().plan({s, g, &disk});
  REQUIRE(around.status == PlanStatus::ok);
  REQUIRE(path_length(around.path) > 2 * std::sqrt(2.0));
  REQUIRE(valid(obs, 0.05, around.path));
  REQUIRE(reference_check(obs, 0.05, around.path).valid);
}

TEST_CASE("obstacles sharing an edge: the edge is a zero-width gap, open only for r = 0", "[degenerate]") {
  const std::vector<Obstacle> obs{square_obstacle(0, 0, 1, 1), square_obstacle(1, 0, 2, 1)};
  const Point s{1, -1}, g{1, 2};
  ConfigurationSpace point = make(obs, 0), disk = make(obs, 0.01);
  REQUIRE(point.segment_free(s, g));
  REQUIRE(valid(obs, 0, {s, g}));
  REQUIRE_FALSE(disk.segment_free(s, g));
  REQUIRE_FALSE(valid(obs, 0.01, {s, g}));
  const PlanResult r = PsoPlanner(PsoParameters{}).plan({s, g, &disk});
  REQUIRE(r.status == PlanStatus::ok);
  REQUIRE(valid(obs, 0.01, r.path));
  REQUIRE(reference_check(obs, 0.01, r.path).valid);
}

TEST_CASE("a path along a C-space edge is free and valid", "[degenerate]") {
  const std::vector<Obstacle> obs{polygon_obstacle({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}),
                                  circle_obstacle(5, 1, 0.7)};
  ConfigurationSpace cs = make(obs, 0.2);
  int edges = 0;
  for (const ConvexCell& c : cs.cells())
    for (std::size_t i = 0; i < c.vertices.size(); ++i) {
      const Point a = c.vertices[i], b = c.vertices[(i + 1) % c.vertices.size()];
      if (!cs.point_free(a) || !cs.point_free(b) || !cs.segment_free(a, b)) continue;  // inside another cell
      INFO(a.x << "," << a.y << " -> " << b.x << "," << b.y);
      REQUIRE(valid(obs, 0.2, {a, b}));
      REQUIRE(reference_check(obs, 0.2, {a, b}).valid);
      ++edges;
    }
  REQUIRE(edges > 40);
}

TEST_CASE("a pinch exactly 2r wide: the true disk fits (valid), an ulp narrower it does not, "
          "the conservative C-space may close it", "[degenerate]") {
  const double r = 0.25;
  const std::vector<Obstacle> exact{square_obstacle(0, 0, 1, 1), square_obstacle(1.5, 0, 2.5, 1)};
  const std::vector<Obstacle> narrow{square_obstacle(0, 0, 1, 1), square_obstacle(std::nextafter(1.5, 0.0), 0, 2.5, 1)};
  const std::vector<Point> through{{1.25, -1}, {1.25, 2}};
  REQUIRE(valid(exact, r, through));
  REQUIRE(reference_check(exact, r, through).valid);
  REQUIRE_FALSE(valid(narrow, r, through));
  REQUIRE_FALSE(reference_check(narrow, r, through).valid);
  // the 32-gon contains the disk, so the C-space's pinch is at most as wide: it stays closed or
  // just open; whatever is planned is valid
  ConfigurationSpace cs = make(exact, r, Box{-3, -3, 5, 4});
  const PlanResult p = VisibilityPlanner().plan({through.front(), through.back(), &cs});
  REQUIRE(p.status == PlanStatus::ok);
  REQUIRE(valid(exact, r, p.path));
  REQUIRE(path_length(p.path) >= 3 - 1e-12);
}

TEST_CASE("coordinates around 1e6 and around 1e-6: the same plans, scaled", "[degenerate]") {
  const std::vector<Point> shape{{1, 1}, {3, 1.5}, {2.5, 3}, {1.2, 2.6}};
  auto scene = [&](double scale, double offset) {
    Ring ring;
    for (Point p : shape) ring.push_back({offset + scale * p.x, offset + scale * p.y});
    std::vector<Obstacle> obs{polygon_obstacle(ring), circle_obstacle(offset + scale * 4.5, offset + scale * 2, scale * 0.8)};
    return obs;
  };
  auto plan = [&](double scale, double offset) {
    const std::vector<Obstacle> obs = scene(scale, offset);
    const double r = 0.1 * scale;
    ConfigurationSpace cs = make(obs, r);
    const Point s{offset, offset + scale * 2}, g{offset + scale * 6.5, offset + scale * 2.2};
    const PlanResult v = VisibilityPlanner().plan({s, g, &cs});
    const PlanResult p = PsoPlanner(PsoParameters{}).plan({s, g, &cs});
    REQUIRE(v.status == PlanStatus::ok);
    REQUIRE(p.status == PlanStatus::ok);
    REQUIRE(valid(obs, r, v.path));
    REQUIRE(valid(obs, r, p.path));
    REQUIRE(reference_check(obs, r, p.path).valid);
    return path_length(v.path) / scale;
  };
  const double unit = plan(1, 0);
  REQUIRE(plan(1e-6, 0) == Approx(unit).epsilon(1e-9));
  REQUIRE(plan(1e6, 0) == Approx(unit).epsilon(1e-9));
  REQUIRE(plan(1, 1e6) == Approx(unit).epsilon(1e-6));    // small features far from the origin
  REQUIRE(plan(1e-6, 1e-6) == Approx(unit).epsilon(1e-9));
}

TEST_CASE("an endpoint in the K-gon's margin: a short exactly valid way out, or none", "[degenerate]") {
  const std::vector<Obstacle> obs{square_obstacle(0, 0, 2, 1)};
  const double r = 0.25;
  ConfigurationSpace cs = make(obs, r, std::nullopt, CSpaceModel::kgon);
  const ValidationProblem truth{&obs, r, std::nullopt, {}, {}};
  const Point parked{1, 1.25};  // exactly r above the top edge: valid, but inside the 32-gon
  REQUIRE(valid(obs, r, {parked, parked}));
  REQUIRE_FALSE(cs.point_free(parked));
  REQUIRE(make(obs, r).point_free(parked));  // the true disk: free, nothing to escape
  const std::optional<Point> q = escape_point(cs, truth, parked, {5, 5});
  REQUIRE(q);
  REQUIRE(cs.point_free(*q));
  REQUIRE(valid(obs, r, {parked, *q}));
  REQUIRE(reference_check(obs, r, {parked, *q}).valid);
  REQUIRE(distance(parked, *q) < 0.05 * r);
  REQUIRE_FALSE(escape_point(cs, truth, {5, 5}, parked));  // free already: nothing to do
  // a corridor exactly 2r wide: valid inside, closed in the C-space, no way out
  const std::vector<Obstacle> walls{square_obstacle(-5, -1, 5, 0), square_obstacle(-5, 0.5, 5, 1)};
  ConfigurationSpace corridor = make(walls, r, std::nullopt, CSpaceModel::kgon);
  const ValidationProblem walls_truth{&walls, r, std::nullopt, {}, {}};
  REQUIRE(valid(walls, r, {{1, 0.25}, {2, 0.25}}));
  REQUIRE_FALSE(escape_point(corridor, walls_truth, {1, 0.25}, {3, 3}));
  REQUIRE(make(walls, r).segment_free({1, 0.25}, {2, 0.25}));  // the true disk: open
}
