// A convex polygon of many vertices (issue 32): the tangent search skips the tangents between
// non-neighbouring vertices (TangentGraph::refuses_tangent), and a segment test along the piece
// takes an edge's line as an exact separating line; both give the answers of the full tests.
#include <catch2/catch.hpp>
#include <cmath>

#include "psoplan/geometry.h"
#include "psoplan/search/graphs.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/search/tangent_graph.h"
#include "psoplan/planner/random.h"
#include "brute_partners.h"
#include "scene_helpers.h"

using namespace psoplan;
using namespace psoplan::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

Ring regular_gon(std::size_t n, double radius) {
  Ring ring;
  for (std::size_t k = 0; k < n; ++k)
    ring.push_back({radius * std::cos(2 * kPi * k / n), radius * std::sin(2 * kPi * k / n)});
  return ring;
}

ConfigurationSpace cspace_of(std::vector<Obstacle> obstacles, double r) {
  CSpaceOptions o;
  o.robot_radius = r;
  return ConfigurationSpace(std::move(obstacles), o);
}

// The leaves a search from (i, side) looks into (those may_hold_partners lets it reach).
std::vector<const TangentGraph::Region*> leaves_reached(const TangentGraph& graph, std::size_t i, int side) {
  std::vector<const TangentGraph::Region*> out;
  std::vector<std::uint32_t> open{0};
  while (!open.empty()) {
    const TangentGraph::Region& r = graph.regions()[open.back()];
    open.pop_back();
    if (!graph.may_hold_partners(i, side, r)) continue;
    if (r.leaf()) out.push_back(&r);
    for (std::uint32_t c : r.child)
      if (!r.leaf() && c != TangentGraph::kNoRegion) open.push_back(c);
  }
  return out;
}

bool holds(const TangentGraph& graph, const TangentGraph::Region& leaf, std::size_t circle) {
  for (std::uint32_t k = leaf.first; k < leaf.first + leaf.count; ++k)
    if (graph.region_circles()[k] == circle) return true;
  return false;
}

}  // namespace

TEST_CASE("a search from a vertex of a convex polygon of many vertices looks only into the regions of its "
          "neighbours",
          "[true disk]") {
  // before: every region ahead within reach of the tangent line (hundreds of vertices each way),
  // each of its circles' tangents computed and noted: n^2 work and memory round the polygon
  const std::size_t n = 20000;
  const ConfigurationSpace cs = cspace_of({polygon_obstacle(regular_gon(n, 1000))}, 1);
  const TangentGraph& graph = tangent_graph_of(cs);
  REQUIRE(graph.size() == n);  // every vertex convex, its circles in ring order
  std::size_t reached = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (int side : {-1, 1})
      for (const TangentGraph::Region* leaf : leaves_reached(graph, i, side)) {
        INFO("circle " << i << " side " << side);
        REQUIRE((holds(graph, *leaf, (i + 1) % n) || holds(graph, *leaf, (i + n - 1) % n)));
        reached += leaf->count;
      }
  std::size_t largest_leaf = 0;
  for (const TangentGraph::Region& r : graph.regions())
    if (r.leaf()) largest_leaf = std::max<std::size_t>(largest_leaf, r.count);
  REQUIRE(reached <= 2 * n * 2 * largest_leaf);  // at most two leaves a list: linear in n
  for (std::size_t i = 0; i < n; i += 997)
    for (int side : {-1, 1}) {
      INFO("circle " << i << " side " << side);
      REQUIRE(graph.partners(i, side) == brute_partners(graph, i, side));
      for (std::size_t j = 0; j < n; ++j) REQUIRE(graph.refuses_tangent(i, j) == (j != (i + 1) % n && j != (i + n - 1) % n));
    }
}

TEST_CASE("a convex ring refuses only tangents that tangent() refuses, and is no ring at its limits",
          "[true disk]") {
  Random rnd(32011);
  struct Case {
    const char* name;
    Ring ring;
    double r;
    bool ring_expected;
  };
  std::vector<Case> cases = {
      {"square", regular_gon(4, 10), 1, true},
      {"pentagon", regular_gon(5, 10), 0.5, true},
      {"50-gon", regular_gon(50, 10), 3, true},
      {"1000-gon", regular_gon(1000, 100), 0.01, true},
      // a tiny robot on a large polygon: opposite sides' inner tangents are not ruled out
      {"tiny robot", regular_gon(12, 1e6), 1e-6, false},
      // a nearly straight vertex: its cone is narrower than the cone test's slack can join
      {"nearly straight", {{0, 0}, {1, 1e-10}, {2, 0}, {2, 2}, {0, 2}}, 0.1, false},
  };
  for (int k = 0; k < 8; ++k) {  // random convex polygons of 4-40 vertices
    std::vector<double> angles;
    const int m = 4 + static_cast<int>(rnd.uniform(0, 37));
    for (int j = 0; j < m; ++j) angles.push_back(rnd.uniform(0, 2 * kPi));
    std::sort(angles.begin(), angles.end());
    Ring ring;
    for (double a : angles) ring.push_back({5 * std::cos(a), 5 * std::sin(a)});
    cases.push_back({"random", ring, rnd.uniform(0.01, 2), true});
  }
  for (const Case& c : cases) {
    std::vector<Obstacle> obstacles{polygon_obstacle(c.ring), circle_obstacle(40, 0, 1)};
    const ConfigurationSpace cs = cspace_of(obstacles, c.r);
    for (bool exact_radius : {false, true}) {
      const TangentGraph& graph = tangent_graph_of(cs, exact_radius);
      std::size_t refused = 0;
      for (std::size_t i = 0; i < graph.size(); ++i) {
        for (int side : {-1, 1}) {
          INFO(c.name << " circle " << i << " side " << side << " exact radius " << exact_radius);
          REQUIRE(graph.partners(i, side) == brute_partners(graph, i, side));
        }
        for (std::size_t j = 0; j < graph.size(); ++j) {
          if (!graph.refuses_tangent(i, j)) continue;
          ++refused;
          Tangent t;
          for (int side : {-1, 1})
            for (int side_j : {-1, 1}) REQUIRE_FALSE(disk_tangent(graph.circle(i), side, graph.circle(j), side_j, t));
        }
      }
      INFO(c.name);
      // a ring of m circles refuses m (m - 3) ordered pairs; no ring, none (a random polygon
      // may have a vertex too straight for it: then none too)
      if (!c.ring_expected) REQUIRE(refused == 0);
      if (c.ring_expected && std::string(c.name) != "random") REQUIRE(refused > 0);
    }
  }
}

TEST_CASE("a segment test on a convex piece of many edges gives the full test's answers along its edges",
          "[true disk]") {
  Random rnd(3211);
  const std::vector<Point> piece = regular_gon(3000, 100);  // counter-clockwise
  const detail::PieceEdges edges(piece);
  const std::size_t n = piece.size();
  int clear = 0, blocked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const std::size_t i = static_cast<std::size_t>(rnd.uniform(0, n)) % n, span = 1 + trial % 3;
    const Point c = piece[i], d = piece[(i + span) % n];
    const double dx = d.x - c.x, dy = d.y - c.y, l = std::hypot(dx, dy);
    const Point out{dy / l, -dx / l};  // outward normal of cd
    // offsets about r: some exactly r from the edge line's doubles, some a hair nearer or farther
    const double r = rnd.uniform(0.01, 2);
    const double offset = r * (trial % 5 == 0 ? 1 : 1 + rnd.uniform(-1, 1) * std::ldexp(1.0, -static_cast<int>(rnd.uniform(10, 50))));
    const double t0 = rnd.uniform(-0.5, 0.5), t1 = rnd.uniform(0.5, 1.5);
    Point a{c.x + t0 * dx + offset * out.x, c.y + t0 * dy + offset * out.y};
    Point b{c.x + t1 * dx + offset * out.x, c.y + t1 * dy + offset * out.y};
    if (trial % 2) std::swap(a, b);
    const bool full = detail::segment_clears_piece(piece, r, a, b);
    INFO("trial " << trial);
    REQUIRE(detail::segment_clears_piece(edges, r, a, b) == full);
    (full ? clear : blocked)++;
  }
  REQUIRE(clear > 300);
  REQUIRE(blocked > 300);
}
