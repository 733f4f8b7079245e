// The true disk: decisions, doors the robot just fits through, the tangent-and-arc optimum
// against its closed form and against certified bounds from inscribed and circumscribed k-gons.
#include <catch2/catch.hpp>
#include <cmath>

#include "psoplan/geometry.h"
#include "detour_bound.h"
#include "psoplan/search/graphs.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/search/tangent_graph.h"
#include "psoplan/planner.h"
#include "psoplan/planner/planner.h"
#include "psoplan/planner/random.h"
#include "psoplan/planner/visibility_planner.h"
#include "brute_partners.h"
#include "reference_check.h"
#include "scene_helpers.h"

using namespace psoplan;
using namespace psoplan::test;

namespace {

const double kPi = std::acos(-1.0);

Point turned(double x, double y, double angle) {
  return {std::cos(angle) * x - std::sin(angle) * y, std::sin(angle) * x + std::cos(angle) * y};
}

// Four walls across the x axis at x = 3, 6, 9, 12, each with a door 2r(1 + widening) wide
// centred on the axis, the scene turned by pi/32 so each door faces a vertex of the 32-gon.
std::vector<Obstacle> four_doors(double r) {
  std::vector<Obstacle> obs;
  const double widening[] = {0.01, 0.0048, 0.001, 0.00001};
  for (int k = 0; k < 4; ++k) {
    const double x = 3.0 * (k + 1), half = r * (1 + widening[k]);
    for (double side : {1.0, -1.0}) {
      Ring ring;
      for (auto [dx, dy] : {std::pair{-0.1, half}, {0.1, half}, {0.1, half + 6}, {-0.1, half + 6}})
        ring.push_back(turned(x + dx, side * dy, kPi / 32));
      obs.push_back(make_polygon(ring));
    }
  }
  return obs;
}

double length_of(const World& w, Query q, const std::string& planner, ParameterValues parameters = {}) {
  SolveOptions o;
  o.planner = planner;
  o.parameters = std::move(parameters);
  const Solution s = solve(w, q, o);
  if (!s.ok()) return -1;
  REQUIRE(s.validation->valid);
  REQUIRE(reference_check(w.obstacles(), w.robot_radius(), s.path).valid);
  return path_length(s.path);
}

}  // namespace

TEST_CASE("doors 1 % to 0.001 % wider than the robot, facing a 32-gon vertex: straight through on the true disk",
          "[true disk]") {
  const double r = 0.5;
  WorldOptions disk, kgon;
  disk.robot_radius = kgon.robot_radius = r;
  disk.bounds = kgon.bounds = Box{-1, -5, 15, 7};  // the way round the walls is closed
  kgon.cspace = CSpaceModel::kgon;
  const World on_disk(four_doors(r), disk), on_kgon(four_doors(r), kgon);
  const Query q{turned(0, 0, kPi / 32), turned(14, 0, kPi / 32)};
  const double straight = distance(q.start, q.goal);
  for (const char* planner : {"visibility", "pso"}) {
    INFO(planner);
    REQUIRE(length_of(on_disk, q, planner) == straight);
    REQUIRE(length_of(on_kgon, q, planner) == -1);  // the 32-gon closes every door
  }
  // the paper's planner samples its grid lines at random: no sample lands in a window 1e-5 r
  // wide, so on its own lines it finds no way; its straight segment (no lines) is open
  REQUIRE(length_of(on_disk, q, "paper", {{"waypoints", std::int64_t{0}}}) == straight);
  REQUIRE(length_of(on_kgon, q, "paper", {{"waypoints", std::int64_t{0}}}) == -1);
  REQUIRE(validate(on_disk, q, {q.start, q.goal}).valid);
}

TEST_CASE("a door exactly 2r wide is open, an ulp narrower it is shut", "[true disk]") {
  const double r = 0.5;
  for (double lower_jamb : {-0.5, std::nextafter(-0.5, 0.0)}) {
    const std::vector<Obstacle> obs{square_obstacle(3, 0.5, 3.2, 6), square_obstacle(3, -6, 3.2, lower_jamb)};
    WorldOptions o;
    o.robot_radius = r;
    o.bounds = Box{-1, -6, 7, 6};
    const World w(obs, o);
    const Query q{{0, 0}, {6, 0}};
    const bool open = lower_jamb == -0.5;
    INFO("open " << open);
    REQUIRE(w.cspace().segment_free(q.start, q.goal) == open);
    REQUIRE(w.cspace().point_free({3.1, 0}) == open);
    REQUIRE(validate(w, q, {q.start, q.goal}).valid == open);
    for (const char* planner : {"visibility", "pso"}) REQUIRE(length_of(w, q, planner) == (open ? 6 : -1));
    REQUIRE(length_of(w, q, "paper", {{"waypoints", std::int64_t{0}}}) == (open ? 6 : -1));
  }
}

TEST_CASE("round one circle: the route's certified length is the closed form (tangents + arc) to 1e-12",
          "[true disk]") {
  for (auto [R, r, d] : {std::tuple{1.0, 0.25, 3.0}, {0.3, 0.05, 10.0}, {1e-3, 2e-3, 1e-2}, {5.0, 0.1, 5.2}}) {
    const double rho = R + r;
    const double exact = 2 * std::sqrt(d * d - rho * rho) + rho * (kPi - 2 * std::acos(rho / d));
    WorldOptions o;
    o.robot_radius = r;
    const World w({make_circle({0, 0}, R)}, o);
    SolveOptions v;
    v.planner = "visibility";
    const Solution s = solve(w, {{-d, 0}, {d, 0}}, v);
    INFO("R " << R << " r " << r << " d " << d);
    REQUIRE(s.ok());
    REQUIRE(s.optimal_bounds);
    REQUIRE(s.optimal_bounds->lower <= exact * (1 + 1e-15));
    REQUIRE(s.optimal_bounds->upper >= exact * (1 - 1e-15));
    REQUIRE(s.optimal_bounds->upper - s.optimal_bounds->lower <= 1e-12 * exact);
    REQUIRE(*s.optimal_length == Approx(exact).epsilon(1e-12));
    const double l = path_length(s.path);
    REQUIRE(l >= exact * (1 - 1e-15));
    REQUIRE(l <= exact * (1 + 1e-9) * (1 + 1e-14));  // --arc-tolerance 1e-9
    REQUIRE(reference_check(w.obstacles(), r, s.path).valid);
  }
}

TEST_CASE("the arc tolerance bounds the polyline's extra length, a coarser one needs fewer vertices",
          "[true disk]") {
  WorldOptions o;
  o.robot_radius = 0.2;
  const World w({make_circle({0, 0}, 1), square_obstacle(2, -2, 3, -0.5)}, o);
  const Query q{{-3, 0.1}, {4, -1}};
  std::size_t previous = 0;
  for (double tolerance : {1e-3, 1e-6, 1e-9}) {
    SolveOptions v;
    v.planner = "visibility";
    v.parameters = {{"arc_tolerance", tolerance}};
    const Solution s = solve(w, q, v);
    REQUIRE(s.ok());
    INFO("tolerance " << tolerance << " vertices " << s.path.size());
    REQUIRE(path_length(s.path) <= s.optimal_bounds->lower * (1 + tolerance));
    REQUIRE(path_length(s.path) >= s.optimal_bounds->lower);
    REQUIRE(s.path.size() > previous);
    previous = s.path.size();
  }
}

TEST_CASE("random scenes: the true disk's route lies between the inscribed and the circumscribed k-gon "
          "optima, and every planner's path passes the independent judge",
          "[true disk][property]") {
  Random rnd(2026);
  int compared = 0;
  for (int scene = 0; scene < 24; ++scene) {
    const std::vector<Obstacle> obs = random_obstacles(rnd, 9, 1.5, 8.5, 0.3, 1.0);
    const double r = rnd.uniform(0.02, 0.3);
    const Point s{0.3, rnd.uniform(0.3, 9.7)}, g{9.7, rnd.uniform(0.3, 9.7)};
    WorldOptions o;
    o.robot_radius = r;
    o.bounds = Box{0, 0, 10, 10};
    const World w(obs, o);
    if (!w.endpoint_fault(s).empty() || !w.endpoint_fault(g).empty()) continue;
    SolveOptions v;
    v.planner = "visibility";
    const Solution best = solve(w, {s, g}, v);
    // a lower bound: the shortest path on the C-space of a 64-gon inside the disk
    CSpaceOptions inner;
    inner.robot_radius = r;
    inner.bounds = o.bounds;
    inner.cspace = CSpaceModel::kgon;
    inner.inscribed = true;
    inner.disk_sides = 64;
    const ConfigurationSpace inscribed(obs, inner);
    const PlanResult lower = VisibilityPlanner().plan({s, g, &inscribed});
    WorldOptions outer = o;
    outer.cspace = CSpaceModel::kgon;
    const World circumscribed(obs, outer);
    const Solution upper = solve(circumscribed, {s, g}, v);
    INFO("scene " << scene << " r " << r);
    if (upper.ok()) REQUIRE(best.ok());  // the true disk's free space holds the k-gon's
    if (!best.ok()) {
      REQUIRE((lower.status != PlanStatus::ok || best.status == SolveStatus::no_path));
      continue;
    }
    REQUIRE(lower.status == PlanStatus::ok);
    ++compared;
    const double l = path_length(best.path);
    REQUIRE(best.optimal_bounds->lower >= path_length(lower.path) * (1 - 1e-12));
    if (upper.ok()) REQUIRE(l <= path_length(upper.path) * (1 + 1e-12));
    REQUIRE(reference_check(obs, r, best.path).valid);
    // the curve itself: tangent segments and arcs through three rounded points, judged exactly
    if (!best.curve.empty()) {
      const ValidationResult c = validate(w, {s, g}, best.curve);
      REQUIRE(c.valid);
      REQUIRE(c.length == Approx(*best.optimal_length).epsilon(1e-9));
    }
    for (const PlannerInfo& planner : planner_infos()) {  // every swarm planner
      if (!planner.capabilities.runs_swarm) continue;
      SolveOptions p;
      p.planner = planner.name;
      p.parameters = {{"particles", std::int64_t{30}}, {"iterations", std::int64_t{20}}};
      const Solution a = solve(w, {s, g}, p);
      INFO(planner.name);
      REQUIRE(a.status != SolveStatus::internal_error);
      if (!a.ok()) continue;
      REQUIRE(reference_check(obs, r, a.path).valid);
      REQUIRE(path_length(a.path) >= path_length(lower.path) * (1 - 1e-12));
    }
  }
  REQUIRE(compared >= 12);
}

TEST_CASE("arc pieces: skipping the circle's own material agrees with the whole exact test and the judge",
          "[true disk][property]") {
  Random rnd(77);
  long long pieces = 0, blocked = 0, isolated_pieces = 0;
  for (int scene = 0; scene < 12; ++scene) {
    std::vector<Obstacle> obs = random_obstacles(rnd, 9, 1.5, 8.5, 0.3, 1.0);
    Ring star;  // concave: its convex pieces meet at vertices (diagonals)
    const double cx = rnd.uniform(2, 8), cy = rnd.uniform(2, 8);
    for (int k = 0; k < 14; ++k) {
      const double a = 2 * kPi * k / 14, radius = k % 2 ? 0.35 : 1.1;
      star.push_back({cx + radius * std::cos(a), cy + radius * std::sin(a)});
    }
    obs.push_back(polygon_obstacle(star));
    CSpaceOptions o;
    o.robot_radius = rnd.uniform(0.02, 0.4);
    // a U whose slot is narrower than 2r: arcs round a prong's inner vertex meet the other prong,
    // another piece of the same obstacle
    const double ux = rnd.uniform(1, 7), uy = rnd.uniform(1, 7), w = 0.4, g = o.robot_radius * rnd.uniform(0.5, 1.9);
    obs.push_back(polygon_obstacle({{ux, uy}, {ux + 2 * w + g, uy}, {ux + 2 * w + g, uy + 2}, {ux + w + g, uy + 2},
                                    {ux + w + g, uy + 0.5}, {ux + w, uy + 0.5}, {ux + w, uy + 2}, {ux, uy + 2}}));
    const ConfigurationSpace cs(obs, o);
    const TangentGraph& graph = tangent_graph_of(cs);
    for (std::size_t i = 0; i < graph.size(); ++i) {
      const DiskCircle& c = graph.circle(i);
      for (int trial = 0; trial < 3; ++trial) {
        const double width = c.full ? 2 * kPi : c.cone_width;
        const double from = rnd.uniform(0, width), swept = rnd.uniform(0, width - from);
        const double h = trial == 0 ? kIsolationHalfAngle : rnd.uniform(1e-4, 0.2);
        const int side = trial == 1 ? -1 : 1;
        const double start = c.full ? from : (side > 0 ? c.cone_start + from : c.cone_start + from + swept);
        const std::vector<Point> v = arc_polyline(c, side, start, swept, h);
        for (std::size_t k = 0; k + 1 < v.size(); ++k) {
          const bool skipping = graph.arc_piece_free(i, v[k], v[k + 1]);
          INFO("scene " << scene << " circle " << i << " piece " << k);
          REQUIRE(skipping == cs.segment_free(v[k], v[k + 1]));
          REQUIRE(skipping == reference_check(obs, o.robot_radius, {v[k], v[k + 1]}).valid);
          ++pieces;
          blocked += !skipping;
          if (c.isolated && h <= kIsolationHalfAngle) {
            REQUIRE(skipping);  // the certificate's claim
            ++isolated_pieces;
          }
        }
      }
    }
  }
  REQUIRE(pieces > 1000);
  REQUIRE(blocked > 50);  // both answers occur
  REQUIRE(isolated_pieces > 100);
}

TEST_CASE("a convex polygon with edges much shorter than 2r: its circles are isolated", "[true disk]") {
  Ring ring;  // a regular 24-gon of radius 0.3: edges ~0.078, the robot's diameter 1
  for (int k = 0; k < 24; ++k) ring.push_back({0.3 * std::cos(2 * kPi * k / 24), 0.3 * std::sin(2 * kPi * k / 24)});
  CSpaceOptions o;
  o.robot_radius = 0.5;
  const ConfigurationSpace cs({polygon_obstacle(ring)}, o);
  const TangentGraph& graph = tangent_graph_of(cs);
  REQUIRE(graph.size() == 24);
  for (std::size_t i = 0; i < graph.size(); ++i) REQUIRE(graph.circle(i).isolated);
  // and a second obstacle within reach spoils the certificate of the circles facing it
  const ConfigurationSpace crowded({polygon_obstacle(ring), circle_obstacle(1.5, 0, 0.2)}, o);
  const TangentGraph& g2 = tangent_graph_of(crowded);
  int spoiled = 0;
  for (std::size_t i = 0; i < g2.size(); ++i) spoiled += !g2.circle(i).full && !g2.circle(i).isolated;
  REQUIRE(spoiled > 0);
  REQUIRE(spoiled < 24);
}

TEST_CASE("partner lists found through the regions equal a scan of every circle", "[true disk]") {
  Random rnd(404);
  std::size_t partners = 0, pruned = 0;
  for (int scene = 0; scene < 6; ++scene) {
    std::vector<Obstacle> obs;
    const double spread = scene < 3 ? 20 : 2e5;  // large coordinates too
    for (int i = 0; i < 60; ++i) {
      const double x = rnd.uniform(0, spread), y = rnd.uniform(0, spread), s = rnd.uniform(0.01, 0.08) * spread;
      if (i % 4 == 0) {
        obs.push_back(circle_obstacle(x, y, s / 2));
        continue;
      }
      Ring ring;  // convex, 3-7 vertices, some nearly straight
      const int k = 3 + i % 5;
      std::vector<double> angles;
      for (int j = 0; j < k; ++j) angles.push_back(rnd.uniform(0, 2 * kPi));
      std::sort(angles.begin(), angles.end());
      for (double a : angles) ring.push_back({x + s * std::cos(a), y + s * std::sin(a)});
      obs.push_back(polygon_obstacle(ring));
    }
    CSpaceOptions o;
    o.robot_radius = scene % 3 == 0 ? 0.0 : rnd.uniform(0.001, 0.02) * spread;
    const ConfigurationSpace cs(obs, o);
    for (bool exact_radius : {false, true}) {
      const TangentGraph& graph = tangent_graph_of(cs, exact_radius);
      for (std::size_t i = 0; i < graph.size(); ++i)
        for (int side : {-1, 1}) {
          const std::vector<std::uint32_t> all = brute_partners(graph, i, side);
          INFO("scene " << scene << " circle " << i << " side " << side << " exact radius " << exact_radius);
          REQUIRE(graph.partners(i, side) == all);
          partners += all.size();
          pruned += 2 * (graph.size() - 1) - all.size();
        }
    }
  }
  REQUIRE(partners > 10000);
  REQUIRE(pruned > partners);  // most pairs have no tangent in both cones: the grid skips them
}

TEST_CASE("a query's route does not depend on what earlier queries left in the shared graph, even "
          "among routes of equal length",
          "[true disk]") {
  // a symmetric lattice: many routes tie exactly
  std::vector<Obstacle> obs;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double x = 2.0 * i + 1, y = 2.0 * j + 1;
      obs.push_back((i + j) % 2 ? circle_obstacle(x, y, 0.5) : square_obstacle(x - 0.5, y - 0.5, x + 0.5, y + 0.5));
    }
  WorldOptions o;
  o.robot_radius = 0.2;
  o.bounds = Box{-1, -1, 13, 13};
  std::vector<Query> queries;
  for (int k = 0; k < 120; ++k)
    queries.push_back({{2.0 * (k % 6), 2.0 * ((k / 6) % 6)}, {2.0 * ((k * 5 + 3) % 6), 2.0 * ((k * 7 + 1) % 6) + 2}});
  const World warmed(obs, o);
  for (const Query& q : queries) solve(warmed, q);  // fills the shared graph's lists and tests
  int differ = 0;
  for (const Query& q : queries) {
    const World fresh(obs, o);
    differ += solve(fresh, q).path != solve(warmed, q).path;
  }
  REQUIRE(differ == 0);
}

namespace {

// Doors exactly 2r wide (r = 0.5, widening 0) or wider, whose door runs along y = -widening / 2
// from x = x0 to x1; each scene comes with a path through its door (start, two points on the
// door's line `reach` outside it, goal) that the tests certify with validate. transposed: x and y
// swapped (the door runs up the y axis instead).
struct DoorScene {
  const char* name;
  std::vector<Obstacle> obstacles;
  double x0, x1, reach;
};

std::vector<DoorScene> door_scenes(double widening) {
  const double low = -0.5 - widening;  // the lower jamb
  return {
      {"two walls", {square_obstacle(3, 0.5, 3.2, 6), square_obstacle(3, -6, 3.2, low)}, 3, 3.2, 1},
      {"two circles", {circle_obstacle(3, 1.5, 1), circle_obstacle(3, low - 1, 1)}, 3, 3, 2},
      {"a circle and a wall", {circle_obstacle(3, 1.5, 1), square_obstacle(2.5, -6, 3.5, low)}, 2.5, 3.5, 1},
  };
}

Point swapped(Point p, bool transposed) { return transposed ? Point{p.y, p.x} : p; }

std::vector<Obstacle> swapped(const std::vector<Obstacle>& obstacles, bool transposed) {
  std::vector<Obstacle> out;
  for (const Obstacle& o : obstacles) {
    if (o.kind == Obstacle::Kind::circle) {
      out.push_back(circle_obstacle(swapped(o.circle.center, transposed).x, swapped(o.circle.center, transposed).y,
                                    o.circle.radius));
      continue;
    }
    Ring ring;
    for (Point p : o.polygons.front().outer) ring.push_back(swapped(p, transposed));
    out.push_back(polygon_obstacle(ring));
  }
  return out;
}

// Approaches from several angles: (start, goal), the door at x ~ 3 between them.
const std::pair<Point, Point> kDoorQueries[] = {
    {{0, 3}, {6, -3}}, {{0, 1}, {6, -1}}, {{0, -2}, {6, 2}}, {{0.5, 4}, {6, -4}}, {{-1, 0.25}, {7, -2}}};

}  // namespace

TEST_CASE("a door exactly 2r wide, approached at an angle: visibility goes through it (its contacts), as through a "
          "wider door, within the length of a valid path through it, and proves it",
          "[true disk][optimal][door]") {
  const double r = 0.5;
  for (double widening : {0.0, 0.125}) {
    for (const DoorScene& scene : door_scenes(widening)) {
      for (bool transposed : {false, true}) {
        WorldOptions o;
        o.robot_radius = r;
        const World w(swapped(scene.obstacles, transposed), o);
        const ConfigurationSpace& cs = w.cspace();
        REQUIRE(tangent_graph_of(cs).tight() == (widening == 0));
        for (const auto& [s, g] : kDoorQueries) {
          const Query q{swapped(s, transposed), swapped(g, transposed)};
          INFO(scene.name << " widening " << widening << " transposed " << transposed << " from (" << s.x << ", "
                          << s.y << ") to (" << g.x << ", " << g.y << ")");
          const double door = -widening / 2;
          const std::vector<Point> through{q.start, swapped({scene.x0 - scene.reach, door}, transposed),
                                           swapped({scene.x1 + scene.reach, door}, transposed), q.goal};
          REQUIRE(validate(w, q, through).valid);
          const PlanResult plan = VisibilityPlanner().plan({q.start, q.goal, &cs});
          REQUIRE(plan.status == PlanStatus::ok);
          REQUIRE(validate(w, q, plan.path).valid);
          REQUIRE(reference_check(w.obstacles(), r, plan.path).valid);
          REQUIRE(plan.optimal);
          REQUIRE(path_length(plan.path) <= path_length(through));
        }
      }
    }
  }
}

TEST_CASE("near a pinch: a corner exactly 2r from the bounds is tight, one 1/8 farther is not, and both are proven",
          "[true disk][door]") {
  for (double below : {0.0, 0.125}) {
    WorldOptions o;
    o.robot_radius = 0.5;
    o.bounds = Box{-2, -below, 8, 6};  // the square's lower corners 1 + below above the bounds
    const World w({square_obstacle(3, 1, 4, 2)}, o);
    INFO("below " << below);
    REQUIRE(tangent_graph_of(w.cspace()).tight() == (below == 0));
    const Query q{{0, 3}, {6, 0.5}};
    const PlanResult plan = VisibilityPlanner().plan({q.start, q.goal, &w.cspace()});
    REQUIRE(plan.status == PlanStatus::ok);
    REQUIRE(validate(w, q, plan.path).valid);
    REQUIRE(plan.optimal);
  }
}

TEST_CASE("least_through: the least of |p - a| + |p - b| over a box, never above it (the search's region bound)",
          "[true disk]") {
  // against the box's boundary sampled finely (the least over a box without a or b is on it)
  // and its interior coarsely: never above the samples' least, and within the sampling's step
  Random rnd(21);
  for (int n = 0; n < 3000; ++n) {
    const double s = std::ldexp(1.0, static_cast<int>(rnd.uniform(-20, 20)));
    const Point a{s * rnd.uniform(-10, 10), s * rnd.uniform(-10, 10)};
    const Point b = n % 5 == 0 ? a : Point{s * rnd.uniform(-10, 10), s * rnd.uniform(-10, 10)};
    const double x = s * rnd.uniform(-10, 10), y = s * rnd.uniform(-10, 10);
    const Box q{x, y, x + s * rnd.uniform(0, 6) * (n % 7 != 0), y + s * rnd.uniform(0, 6)};
    auto f = [&](Point p) { return std::hypot(p.x - a.x, p.y - a.y) + std::hypot(p.x - b.x, p.y - b.y); };
    double sampled = INFINITY;
    const int k = 2000;
    for (int i = 0; i <= k; ++i) {
      const double u = q.xmin + (q.xmax - q.xmin) * i / k, v = q.ymin + (q.ymax - q.ymin) * i / k;
      for (Point p : {Point{u, q.ymin}, Point{u, q.ymax}, Point{q.xmin, v}, Point{q.xmax, v}}) sampled = std::min(sampled, f(p));
    }
    for (int i = 0; i <= 40; ++i)
      for (int j = 0; j <= 40; ++j)
        sampled = std::min(sampled, f({q.xmin + (q.xmax - q.xmin) * i / 40, q.ymin + (q.ymax - q.ymin) * j / 40}));
    const double least = least_through(a, b, q), step = 2 * std::max(q.xmax - q.xmin, q.ymax - q.ymin) / k;
    INFO("a " << a.x << ", " << a.y << " b " << b.x << ", " << b.y << " box " << q.xmin << ", " << q.ymin << ", "
              << q.xmax << ", " << q.ymax);
    REQUIRE(least <= sampled * (1 + 1e-12));
    REQUIRE(least >= std::hypot(b.x - a.x, b.y - a.y) * (1 - 1e-12));
    const bool holds_end = inside_closed(q, a) || inside_closed(q, b);
    if (!holds_end) REQUIRE(least >= sampled - step * 1.01 - 1e-12 * sampled);
  }
}
