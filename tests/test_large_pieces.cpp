// Convex pieces of many vertices (issue 32: a convex polygon of 1,000,000 vertices is one piece,
// and every segment test read all its edges): the edge grid's test answers as the plain loop.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "psoplan/geometry.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/predicates.h"
#include "psoplan/planner/visibility_planner.h"
#include "psoplan/psoplan.h"
#include "scene_helpers.h"

using namespace psoplan;
using psoplan::test::polygon_obstacle;

namespace {
constexpr double kPi = 3.14159265358979323846;

std::vector<Point> regular_gon(int n, double radius, Point c) {
  std::vector<Point> v;
  for (int i = 0; i < n; ++i) v.push_back({c.x + radius * std::cos(2 * kPi * i / n), c.y + radius * std::sin(2 * kPi * i / n)});
  return v;
}
}  // namespace

TEST_CASE("a large convex piece's edge grid decides segments and points as the plain loop", "[cspace][disk]") {
  std::mt19937_64 rnd(32);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int n : {64, 500, 4000}) {
    // a polygon with collinear runs too: the bisection must hold for weakly convex pieces
    std::vector<Point> piece = regular_gon(n, 10, {3, -2});
    if (n == 500) piece = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {2, 3}, {0, 3}, {0, 2}};
    const detail::PieceEdges edges(piece);
    int blocked = 0, clear = 0;
    for (int k = 0; k < 4000; ++k) {
      const double r = k % 3 == 0 ? 0.5 : 0.01 + unit(rnd);
      // ends around the polygon: near its boundary at about r, inside, outside
      auto around = [&] {
        const Point v = piece[rnd() % piece.size()];
        const double a = 2 * kPi * unit(rnd), d = (k % 4 == 0 ? r : r * 4 * unit(rnd));
        return Point{v.x + d * std::cos(a), v.y + d * std::sin(a)};
      };
      const Point a = around(), b = k % 5 == 0 ? a : around();
      const bool plain = detail::segment_clears_piece(piece, r, a, b);
      REQUIRE(detail::segment_clears_piece(edges, r, a, b) == plain);
      ++(plain ? clear : blocked);
    }
    REQUIRE(blocked > 100);  // both answers met often
    REQUIRE(clear > 100);
    // long segments (the edge grid's corridor): tangent to the piece's r-offset at a vertex, a
    // hair inside or outside, reaching far along it (they pass near many edges); long chords
    int long_blocked = 0, long_clear = 0;
    for (int k = 0; k < 1500; ++k) {
      const double r = 0.05 + unit(rnd);
      const std::size_t i = rnd() % piece.size();
      const Point v = piece[i], w = piece[(i + 1) % piece.size()];
      const double ex = w.x - v.x, ey = w.y - v.y, len = std::hypot(ex, ey);
      const double nx = ey / len, ny = -ex / len;  // outward (counter-clockwise piece)
      const double off = r * (1 + (k % 3 - 1) * 1e-12), reach = 30 * unit(rnd) + 0.1;
      const Point mid{v.x + nx * off, v.y + ny * off};
      Point a{mid.x - ex / len * reach, mid.y - ey / len * reach}, b{mid.x + ex / len * reach * unit(rnd), mid.y + ey / len * reach * unit(rnd)};
      if (k % 5 == 0) a = {piece[rnd() % piece.size()].x * 1.5, piece[rnd() % piece.size()].y * 1.5};  // a chord, or far past
      const bool plain = detail::segment_clears_piece(piece, r, a, b);
      REQUIRE(detail::segment_clears_piece(edges, r, a, b) == plain);
      ++(plain ? long_clear : long_blocked);
    }
    REQUIRE(long_blocked > 100);
    REQUIRE(long_clear > 100);
    // exactly r from a vertex straight out along an axis (the regular gon's vertex 0 is its
    // rightmost point, its edges turn back left): clear, and an ulp nearer blocked, both ways
    if (n != 500) {
      const Point v = piece[0];
      for (double r : {0.5, 0.25}) {
        const Point at{v.x + r, v.y}, nearer{std::nextafter(v.x + r, v.x), v.y};
        REQUIRE(detail::segment_clears_piece(piece, r, at, at) == detail::segment_clears_piece(edges, r, at, at));
        REQUIRE(detail::segment_clears_piece(piece, r, nearer, nearer) == detail::segment_clears_piece(edges, r, nearer, nearer));
        REQUIRE_FALSE(detail::segment_clears_piece(edges, r, nearer, nearer));
      }
    }
    // inside: a point deep inside is blocked; strictly_inside_convex agrees with the loop
    for (int k = 0; k < 2000; ++k) {
      const Point p{piece[rnd() % piece.size()].x * (0.5 + unit(rnd)), piece[rnd() % piece.size()].y * (0.5 + unit(rnd))};
      bool inside = true;
      for (std::size_t i = 0; i < piece.size(); ++i)
        inside = inside && orientation(piece[i], piece[(i + 1) % piece.size()], p) > 0;
      REQUIRE(detail::strictly_inside_convex(piece, p) == inside);
    }
  }
}

TEST_CASE("a convex polygon of many vertices is one cell whose tests answer exactly", "[cspace][disk]") {
  std::vector<Point> gon = regular_gon(20000, 1000, {0, 0});
  CSpaceOptions o;
  o.robot_radius = 1;
  const std::vector<Obstacle> obstacles{polygon_obstacle(gon)};
  const ConfigurationSpace cs(obstacles, o);
  REQUIRE(cs.cells().size() == 1);
  REQUIRE(cs.segment_free({-1500, 0}, {-1500, 1500}));
  REQUIRE_FALSE(cs.segment_free({-1500, 0}, {1500, 0}));
  REQUIRE_FALSE(cs.point_free({0, 0}));  // deep inside: no edge near, the bisection says inside
  REQUIRE(cs.point_free({1001 + 1e-9, 0}));
  REQUIRE_FALSE(cs.point_free({1001 - 1e-9, 0}));
}

namespace {

// An independent reference (long double): the shortest path from s to g over the top of the
// regular polygon grown by r is the boundary of the convex hull of s, g and the vertices'
// disks: the tangent from s to the first vertex it touches, the polygon's edges between (the
// common tangents of equal disks), an arc of r for every radian turned, the tangent to g.
long double over_the_top(const std::vector<Point>& v, long double r, Point s, Point g) {
  const std::size_t n = v.size();
  auto dist = [](Point p, Point q) { return std::hypot((long double)p.x - q.x, (long double)p.y - q.y); };
  std::size_t a = 0, b = 0;
  long double alpha = -INFINITY, beta = INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    const long double from_s = std::atan2((long double)v[i].y - s.y, (long double)v[i].x - s.x) + std::asin(r / dist(s, v[i]));
    // the direction of the last leg, towards g (v left of g: atan2 does not wrap)
    const long double from_g = std::atan2((long double)g.y - v[i].y, (long double)g.x - v[i].x) - std::asin(r / dist(g, v[i]));
    if (from_s > alpha) alpha = from_s, a = i;
    if (from_g < beta) beta = from_g, b = i;
  }
  long double length = std::sqrt(dist(s, v[a]) * dist(s, v[a]) - r * r) + std::sqrt(dist(g, v[b]) * dist(g, v[b]) - r * r);
  for (std::size_t i = a; i != b; i = (i + n - 1) % n) length += dist(v[i], v[(i + n - 1) % n]);  // clockwise
  return length + r * (alpha - beta);  // the turning, clockwise
}

}  // namespace

TEST_CASE("a route round a polygon of many vertices: bounds that hold its length, proven within 1e-11", "[cspace][disk]") {
  // 2,000 legs: a bound that grew with the whole length for every leg (4e-8 here) could not
  // prove the route within 1e-11; legs bounded on their own scale can
  const std::vector<Point> gon = regular_gon(8000, 1000, {0, 0});
  CSpaceOptions o;
  o.robot_radius = 1;
  const std::vector<Obstacle> obstacles{polygon_obstacle(gon)};
  const ConfigurationSpace cs(obstacles, o);
  const Point s{-1500, 0}, g{1500, 0};
  std::vector<Point> mirrored;  // (the route under the polygon: its mirror image, counter-clockwise)
  for (std::size_t i = gon.size(); i-- > 0;) mirrored.push_back({gon[i].x, -gon[i].y});
  const long double reference = std::min(over_the_top(gon, 1, s, g), over_the_top(mirrored, 1, s, g));
  const PlanResult r = VisibilityPlanner({1e-11}).plan({s, g, &cs});
  REQUIRE(r.status == PlanStatus::ok);
  REQUIRE(r.route_length);
  REQUIRE(r.route_length->lower <= reference);
  REQUIRE(reference <= r.route_length->upper);
  REQUIRE(r.route_length->upper - r.route_length->lower < 1e-10);
  REQUIRE(r.optimal);
  const ValidationResult v = validate_path({&obstacles, 1, std::nullopt, s, g}, r.path);
  REQUIRE(v.valid);
  REQUIRE(r.route_length->lower <= v.length);
  REQUIRE(v.length <= reference * (1 + 1e-11L));
}

TEST_CASE("the cells' edges near a box: every one within reach, through a large cell's edge grid too", "[cspace][disk]") {
  std::vector<Obstacle> obstacles{polygon_obstacle(regular_gon(3000, 50, {0, 0}))};
  for (int k = 0; k < 6; ++k)
    obstacles.push_back(polygon_obstacle({{60.0 + 4 * k, -2}, {62.0 + 4 * k, -2}, {62.0 + 4 * k, 1}, {60.0 + 4 * k, 1}}));
  CSpaceOptions o;
  o.robot_radius = 0.5;
  const ConfigurationSpace cs(obstacles, o);
  std::mt19937_64 rnd(33);
  std::uniform_real_distribution<double> at(-90, 90), size(0, 6), reach(0, 3);
  std::size_t reported_total = 0;
  for (int q = 0; q < 800; ++q) {
    const double x = q % 2 ? at(rnd) : 50 * std::cos(q), y = q % 2 ? at(rnd) / 8 : 50 * std::sin(q);
    const Box box{x, y, x + size(rnd), y + size(rnd)};
    const double e = q % 5 == 0 ? 0 : reach(rnd);
    std::vector<std::pair<Point, Point>> near;
    cs.cell_edges_near(box, e, near);
    std::set<std::pair<std::pair<double, double>, std::pair<double, double>>> got;
    for (const auto& [p, q2] : near) got.insert({{p.x, p.y}, {q2.x, q2.y}});
    for (const ConvexCell& c : cs.cells())
      for (std::size_t k = 0; k < c.vertices.size(); ++k) {
        const Point p = c.vertices[k], q2 = c.vertices[(k + 1) % c.vertices.size()];
        const bool within = std::max(p.x, q2.x) >= box.xmin - e && std::min(p.x, q2.x) <= box.xmax + e &&
                            std::max(p.y, q2.y) >= box.ymin - e && std::min(p.y, q2.y) <= box.ymax + e;
        if (within) REQUIRE(got.count({{p.x, p.y}, {q2.x, q2.y}}) == 1);
      }
    reported_total += near.size();
  }
  REQUIRE(reported_total > 1000);  // the queries met edges
}

TEST_CASE("pso runs no swarm on a guide of more bends than it can search, and keeps its time limit", "[cspace][disk]") {
  // round a 30,000-gon the coarse guide bends about 7,000 times: a swarm of as many dimensions
  // took seconds an iteration (and on a million vertices, minutes past its time limit)
  WorldOptions o;
  o.robot_radius = 1;
  const World world({make_polygon(regular_gon(30000, 1000, {0, 0}))}, o, {"gon"}, "gon");
  PlanTrace trace;
  SolveOptions options;
  options.parameters["clearance_weight"] = 1.0;  // a cost besides length: the swarm is not skipped for that
  options.trace = &trace;
  const Solution s = solve(world, {{-1500, 0}, {1500, 0}}, options);
  REQUIRE(s.status == SolveStatus::ok);
  REQUIRE(trace.swarm.skipped == SwarmSkip::long_guide);
  REQUIRE(trace.swarm.snapshots.empty());
  REQUIRE(trace.convergence.size() == 1);  // no iteration: the guide's cost alone
  REQUIRE(s.validation);
  REQUIRE(s.validation->valid);
  // a time limit reached once the guide is found: its path, status timeout
  SolveOptions limited;
  limited.parameters["clearance_weight"] = 1.0;
  limited.time_limit_ms = 1;
  const Solution t = solve(world, {{-1500, 0}, {1500, 0}}, limited);
  REQUIRE(t.status == SolveStatus::timeout);
}

namespace {

double distance_to_ring(const std::vector<Point>& ring, Point p) {
  double best = INFINITY;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point a = ring[i], b = ring[(i + 1) % ring.size()];
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double t = std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    best = std::min(best, std::hypot(p.x - a.x - t * ex, p.y - a.y - t * ey));
  }
  return best;
}

// The shoelace area of a curve ring's points (arcs by their three points: near the true area
// for small arcs).
double ring_area(const CurvedPath& ring) {
  double twice = 0;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i)
    twice += ring[i].p.x * ring[i + 1].p.y - ring[i + 1].p.x * ring[i].p.y;
  return twice / 2;
}

}  // namespace

TEST_CASE("a large convex polygon alone is drawn grown as its offset directly, as CGAL draws it", "[cspace][disk]") {
  const std::vector<Point> gon = regular_gon(400, 10, {0, 0});
  CSpaceOptions o;
  o.robot_radius = 0.5;
  // alone: drawn directly; beside a speck inside its grown box's corner (11 from the centre's
  // axis lines, 15.5 from the centre: the grown shapes stay apart), through CGAL
  const std::vector<Obstacle> alone{polygon_obstacle(gon)};
  const std::vector<Obstacle> beside{polygon_obstacle(gon), polygon_obstacle({{10.9, 10.9}, {11, 10.9}, {11, 11}})};
  const ConfigurationSpace direct(alone, o), through_cgal(beside, o);
  REQUIRE(direct.disk_union().size() == 1);
  REQUIRE(through_cgal.disk_union().size() == 2);
  const CurvedPath& a = direct.disk_union()[0].outer;
  const CurvedPath* b = &through_cgal.disk_union()[0].outer;
  if (through_cgal.disk_union()[1].outer.size() > b->size()) b = &through_cgal.disk_union()[1].outer;
  for (const CurvedPath* ring : {&a, b}) {
    REQUIRE(ring->front().p == ring->back().p);  // closed
    int arcs = 0;
    for (const CurveVertex& q : *ring) {
      arcs += q.arc_middle;
      const double d = distance_to_ring(gon, q.p);
      REQUIRE(d >= 0.5 * (1 - 1e-12));  // on the offset (CGAL's edges at most ~1e-10 farther out)
      REQUIRE(d <= 0.5 * (1 + 1e-8));
    }
    REQUIRE(arcs == 400);  // an arc at every vertex
  }
  REQUIRE(ring_area(a) > 0);
  REQUIRE(ring_area(a) == Approx(ring_area(*b)).epsilon(1e-9));
}
