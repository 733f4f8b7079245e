// The bitangent corner graph: complete (the k-d pruning drops no pair), exact, and the same
// whatever earlier queries or other threads left in it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <thread>

#include "psoplan/geometry.h"
#include "psoplan/search/corner_graph.h"
#include "psoplan/search/graphs.h"
#include "psoplan/geometry/predicates.h"
#include "psoplan/planner.h"
#include "psoplan/planner/planner.h"
#include "psoplan/planner/random.h"
#include "psoplan/planner/visibility_planner.h"
#include "scene_helpers.h"

using namespace psoplan;
using namespace psoplan::test;

namespace {

std::vector<Obstacle> random_scene(Random& rnd, int count) { return random_obstacles(rnd, count, 1.5, 8.5, 0.3, 1.0); }

// The reference: the tangency condition written again, over every pair.
bool tangent(const ConfigurationSpace::Corner& v, Point w) {
  for (const auto& [prev, next] : v.neighbours)
    if (orientation_exact(v.p, w, prev) * orientation_exact(v.p, w, next) < 0) return false;
  return true;
}

// The reference for a touching corner, written again: on (or at a vertex of) the closed cells of
// two obstacles, by exact orientations against each cell's edges (counter-clockwise).
bool touching(const ConfigurationSpace& cs, Point p) {
  std::optional<std::size_t> first;
  for (const ConvexCell& c : cs.cells()) {
    bool on = c.vertices.size() >= 3;
    for (std::size_t k = 0; on && k < c.vertices.size(); ++k)
      on = orientation_exact(c.vertices[k], c.vertices[(k + 1) % c.vertices.size()], p) >= 0;
    if (!on) continue;
    if (!first) first = c.obstacle;
    else if (*first != c.obstacle) return true;
  }
  return false;
}

// ... and at a touching corner: the direction to w strictly inside none of its cells' angles.
bool leaves_freely(const ConfigurationSpace::Corner& v, Point w) {
  for (const auto& [prev, next] : v.neighbours) {
    const int s = orientation_exact(v.p, prev, next);
    const bool inside = s != 0 && orientation_exact(v.p, prev, w) * s > 0 && orientation_exact(v.p, next, w) * s < 0;
    if (inside) return false;
  }
  return true;
}

ConfigurationSpace make_cspace(const std::vector<Obstacle>& obs, int sides, CSpaceModel model = CSpaceModel::disk,
                               double r = 0.1) {
  CSpaceOptions o;
  o.cspace = model;
  o.robot_radius = r;
  o.disk_sides = sides;
  o.bounds = Box{0, 0, 10, 10};
  return ConfigurationSpace(obs, o);
}

}  // namespace

// Unit squares at random cells of a 6 x 6 grid, as separate obstacles: neighbours share edges
// and corners (for a point robot, seams and touching points).
std::vector<Obstacle> touching_squares(Random& rnd) {
  std::vector<Obstacle> out;
  for (int i = 1; i < 7; ++i)
    for (int j = 1; j < 7; ++j)
      if (rnd.uniform(0, 1) < 0.4) out.push_back(make_polygon({{1.0 * i, 1.0 * j}, {i + 1.0, 1.0 * j}, {i + 1.0, j + 1.0}, {1.0 * i, j + 1.0}}));
  return out;
}

TEST_CASE("corner graph: partners are exactly the bitangent pairs, symmetric", "[visibility]") {
  Random rnd(7);
  long long touching_seen = 0;
  for (int scene = 0; scene < 9; ++scene) {
    // the K-gon and a point robot among squares that touch (their corners' path is the optimum
    // claimed: touching corners pair with every corner their line leaves freely), and the true
    // disk's cells (sipp's graph: the bitangent rule everywhere)
    const bool squares = scene >= 6, kgon = !squares && scene % 3 != 0;
    const std::vector<Obstacle> obs = squares ? touching_squares(rnd) : random_scene(rnd, 9);
    ConfigurationSpace cs = squares ? make_cspace(obs, 32, CSpaceModel::disk, 0)
                                    : make_cspace(obs, scene % 2 ? 8 : 32, kgon ? CSpaceModel::kgon : CSpaceModel::disk);
    const bool claims = kgon || squares;
    const auto& corners = cs.corners();
    const CornerGraph& graph = corner_graph_of(cs);
    REQUIRE(graph.size() == corners.size());
    long long pairs = 0;
    std::vector<char> touches;
    for (const ConfigurationSpace::Corner& c : corners) touches.push_back(claims && touching(cs, c.p));
    touching_seen += std::count(touches.begin(), touches.end(), 1);
    auto tangent_at = [&](std::size_t v, Point w) {
      return touches[v] ? leaves_freely(corners[v], w) : tangent(corners[v], w);
    };
    for (std::size_t u = 0; u < corners.size(); ++u) {
      std::vector<std::uint32_t> expected;
      for (std::size_t w = 0; w < corners.size(); ++w)
        if (w != u && tangent_at(u, corners[w].p) && tangent_at(w, corners[u].p))
          expected.push_back(static_cast<std::uint32_t>(w));
      INFO("scene " << scene << " corner " << u);
      REQUIRE(graph.partners(u) == expected);
      pairs += static_cast<long long>(expected.size());
    }
    REQUIRE(pairs > 0);
  }
  REQUIRE(touching_seen > 20);
}

TEST_CASE("a point robot among squares that touch: the corners' optimum is a brute-force visibility graph's, proven",
          "[visibility][door]") {
  // the reference: every vertex of every square, every pair the exact segment test finds free
  // (no tangency rule), Dijkstra
  Random rnd(11);
  for (int scene = 0; scene < 4; ++scene) {
    const std::vector<Obstacle> obs = touching_squares(rnd);
    WorldOptions o;
    o.robot_radius = 0;
    const World world(obs, o);
    const Query q{{0.5, 0.5}, {7.5, 7.5}};
    std::vector<Point> nodes{q.start, q.goal};
    for (const Obstacle& ob : obs)
      for (Point v : ob.polygons[0].outer)
        if (std::find(nodes.begin(), nodes.end(), v) == nodes.end()) nodes.push_back(v);
    std::vector<double> best(nodes.size(), INFINITY);
    std::vector<char> done(nodes.size(), 0);
    best[0] = 0;
    for (;;) {
      std::size_t u = nodes.size();
      for (std::size_t i = 0; i < nodes.size(); ++i)
        if (!done[i] && best[i] < INFINITY && (u == nodes.size() || best[i] < best[u])) u = i;
      if (u == nodes.size() || u == 1) break;
      done[u] = 1;
      for (std::size_t w = 0; w < nodes.size(); ++w)
        if (!done[w] && world.cspace().segment_free(nodes[u], nodes[w]))
          best[w] = std::min(best[w], best[u] + distance(nodes[u], nodes[w]));
    }
    SolveOptions visibility;
    visibility.planner = "visibility";
    const Solution s = solve(world, q, visibility);
    INFO("scene " << scene);
    REQUIRE(s.ok());
    REQUIRE(s.optimal_proven);
    REQUIRE(std::abs(path_length(s.path) - best[1]) <= 1e-12 * best[1]);
  }
}

TEST_CASE("corner graph: edge answers are the exact segment test, asked once or twice", "[visibility]") {
  Random rnd(8);
  const std::vector<Obstacle> obs = random_scene(rnd, 9);
  ConfigurationSpace cs = make_cspace(obs, 16);
  const CornerGraph& graph = corner_graph_of(cs);
  int free = 0, blocked = 0;
  for (std::size_t u = 0; u < graph.size(); u += 3) {
    const auto& partners = graph.partners(u);
    for (std::size_t k = 0; k < partners.size(); ++k) {
      const bool expected = cs.segment_free(graph.point(u), graph.point(partners[k]));
      REQUIRE(graph.visible(u, k) == expected);
      REQUIRE(graph.visible(u, k) == expected);  // now from the cache
      (expected ? free : blocked)++;
    }
  }
  REQUIRE(free > 0);
  REQUIRE(blocked > 0);
}

TEST_CASE("visibility: paths do not depend on what earlier queries or other threads cached",
          "[visibility]") {
  Random rnd(9);
  const std::vector<Obstacle> obs = random_scene(rnd, 12);
  std::vector<std::pair<Point, Point>> queries;
  for (int i = 0; i < 16; ++i)
    queries.push_back({{rnd.uniform(0.2, 9.8), rnd.uniform(0.2, 9.8)}, {rnd.uniform(0.2, 9.8), rnd.uniform(0.2, 9.8)}});
  // each query alone, on a fresh C-space
  std::vector<PlanResult> alone;
  for (const auto& [s, g] : queries) {
    ConfigurationSpace fresh = make_cspace(obs, 32);
    alone.push_back(VisibilityPlanner().plan({s, g, &fresh}));
  }
  // all on one shared C-space, two threads, in opposite orders
  ConfigurationSpace shared = make_cspace(obs, 32);
  std::vector<PlanResult> forward(queries.size()), backward(queries.size());
  std::thread t1([&] {
    for (std::size_t i = 0; i < queries.size(); ++i)
      forward[i] = VisibilityPlanner().plan({queries[i].first, queries[i].second, &shared});
  });
  std::thread t2([&] {
    for (std::size_t i = queries.size(); i-- > 0;)
      backward[i] = VisibilityPlanner().plan({queries[i].first, queries[i].second, &shared});
  });
  t1.join();
  t2.join();
  int solved = 0;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    INFO("query " << i);
    REQUIRE(forward[i].status == alone[i].status);
    REQUIRE(backward[i].status == alone[i].status);
    REQUIRE(forward[i].path == alone[i].path);
    REQUIRE(backward[i].path == alone[i].path);
    solved += alone[i].status == PlanStatus::ok;
  }
  REQUIRE(solved >= 4);
}
