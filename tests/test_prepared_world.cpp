// Prepared worlds: the C-space read back is the one built, and a file is refused for any
// other world or when damaged.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "psoplan/geometry.h"
#include "psoplan/search/graphs.h"
#include "psoplan/io/errors.h"
#include "psoplan/io/prepared_world.h"
#include "psoplan/planner.h"
#include "scene_helpers.h"

using namespace psoplan;
using namespace psoplan::test;

namespace {

std::vector<Obstacle> scene() {
  return {polygon_obstacle({{1, 1}, {3, 1.2}, {2.5, 3}, {1.2, 2.6}}),
          polygon_obstacle({{4, 0}, {6, 0}, {6, 4}, {5.5, 4}, {5.5, 0.5}, {4, 0.5}}),  // not convex: pieces
          circle_obstacle(3, 5, 0.7)};
}

World world(double r, CSpaceModel model = CSpaceModel::disk, int sides = 32, std::vector<Obstacle> obs = scene()) {
  WorldOptions o;
  o.robot_radius = r;
  o.cspace = model;
  o.disk_sides = sides;
  o.bounds = Box{-1, -1, 8, 7};
  return World(std::move(obs), o);
}

std::string message_of(World& w, const std::string& bytes) {
  try {
    load_prepared_world_bytes(w, bytes, "w.world");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a prepared world's C-space is the built one, cell for cell, and plans the same paths", "[prepared]") {
  for (double r : {0.0, 0.15}) {  // r = 0 has seams
    for (CSpaceModel model : {CSpaceModel::disk, CSpaceModel::kgon}) {
      World built = world(r, model), loaded = world(r, model);
      load_prepared_world_bytes(loaded, prepared_world_bytes(built), "w.world");
      const auto &a = built.cspace().cells(), &b = loaded.cspace().cells();
      INFO("r " << r << " model " << to_string(model));
      REQUIRE(a.size() == b.size());
      for (std::size_t i = 0; i < a.size(); ++i) {
        REQUIRE(a[i].vertices == b[i].vertices);
        REQUIRE(a[i].piece == b[i].piece);
        REQUIRE(a[i].obstacle == b[i].obstacle);
        REQUIRE(std::memcmp(&a[i].box, &b[i].box, sizeof(Box)) == 0);
      }
      REQUIRE(loaded.cspace().cells_bytes() == built.cspace().cells_bytes());
      for (const char* planner : {"visibility", "pso"}) {
        SolveOptions how;
        how.planner = planner;
        for (Query q : {Query{{0, 0}, {7, 6}}, Query{{0, 6}, {7, 0.2}}, Query{{3.2, 1.9}, {6.8, 2}}}) {
          const Solution x = solve(built, q, how), y = solve(loaded, q, how);
          REQUIRE(x.status == y.status);
          REQUIRE(x.path == y.path);
        }
      }
      // the seams too: a point robot's segment along a partition diagonal is blocked either way
      REQUIRE(built.cspace().segment_free({4.2, 0.2}, {5.8, 3.8}) == loaded.cspace().segment_free({4.2, 0.2}, {5.8, 3.8}));
    }
  }
}

TEST_CASE("a prepared world is refused for another world, another version, and when damaged", "[prepared]") {
  World w = world(0.15);
  const std::string bytes = prepared_world_bytes(w);
  {
    World other = world(0.2);
    REQUIRE(message_of(other, bytes) ==
            "w.world: world: made for radius 0.15, this world's is 0.2; prepare it again for this world");
  }
  {
    World other = world(0.15, CSpaceModel::disk, 16);
    REQUIRE(message_of(other, bytes).find("w.world: world: made with 32 disk sides, this world has 16") == 0);
  }
  {
    World other = world(0.15, CSpaceModel::kgon);
    REQUIRE(message_of(other, bytes).find("w.world: world: made for cspace disk, this world's is kgon") == 0);
    // in the caller's words when it gives them (the CLI's flag)
    REQUIRE_THROWS_WITH(load_prepared_world_bytes(other, bytes, "w.world", "--cspace"),
                        Catch::StartsWith("w.world: world: made for --cspace disk, this world's is kgon"));
  }
  {
    std::vector<Obstacle> moved = scene();  // one vertex an ulp away
    moved[0].polygons[0].outer[0].x = std::nextafter(moved[0].polygons[0].outer[0].x, 2.0);
    World other = world(0.15, CSpaceModel::disk, 32, moved);
    REQUIRE(message_of(other, bytes) ==
            "w.world: world: made from other obstacles: this world's obstacle 0 is not the file's; prepare it again "
            "for this world");
    // the obstacles are named before the radius, which differs too
    World another = world(0.2, CSpaceModel::disk, 32, moved);
    REQUIRE(message_of(another, bytes).find("w.world: world: made from other obstacles: this world's obstacle 0") == 0);
  }
  {
    std::vector<Obstacle> fewer = scene();
    fewer.pop_back();
    World other = world(0.15, CSpaceModel::disk, 32, fewer);
    REQUIRE(message_of(other, bytes).find("w.world: world: made from 3 obstacles, this world has 2") == 0);
    World another = world(0.2, CSpaceModel::disk, 32, fewer);  // the count first, not the radius
    REQUIRE(message_of(another, bytes).find("w.world: world: made from 3 obstacles, this world has 2") == 0);
  }
  {
    World same = world(0.15);
    std::string damaged = bytes;
    damaged[damaged.size() - 3] ^= 1;
    REQUIRE(message_of(same, damaged) == "w.world: file: checksum mismatch (the file is damaged)");
    REQUIRE(message_of(same, bytes.substr(0, bytes.size() - 8)).find("w.world: payload: ") == 0);
    REQUIRE(message_of(same, bytes.substr(0, 40)) == "w.world: header: truncated");
    REQUIRE(message_of(same, "POLYGON((0 0, 1 0, 1 1, 0 0))").find("w.world: header: not a psoplan prepared world") == 0);
    std::string later = bytes;
    later[std::string("psoplan prepared world\n").size() + 4] = 1;  // the version field
    REQUIRE(message_of(same, later).find("w.world: version: 1, this psoplan reads version " +
                                         std::to_string(kPreparedWorldVersion)) == 0);
    // refused above, so its C-space is still to come: the file is taken now
    REQUIRE(message_of(same, bytes).empty());
  }
  {
    World built = world(0.15);
    built.cspace();
    REQUIRE(message_of(built, bytes) == "w.world: world: this world's C-space was built already");
  }
}

// A world built from the obstacles (its searches test tangents lazily, region by region) and
// one loaded from its prepared bytes (every free tangent known, all offered at once).
struct BuiltAndLoaded {
  World built, loaded;
  BuiltAndLoaded(const std::vector<Obstacle>& obs, const WorldOptions& o) : built(obs, o), loaded(obs, o) {
    load_prepared_world_bytes(loaded, prepared_world_bytes(built), "w.world");
    REQUIRE(tangent_graph_of(loaded.cspace()).free_tangents(0, 1) != nullptr);  // searched as prepared
    REQUIRE(tangent_graph_of(built.cspace()).free_tangents(0, 1) == nullptr);   // searched lazily
  }
  // Both plan each query (visibility): the same status and path; how many were ok.
  template <class MakeQuery>
  int same_routes(int queries, MakeQuery make) {
    SolveOptions how;
    how.planner = "visibility";
    int ok = 0;
    for (int k = 0; k < queries; ++k) {
      const Query q = make(k);
      const Solution x = solve(built, q, how), y = solve(loaded, q, how);
      REQUIRE(x.status == y.status);
      REQUIRE(x.path == y.path);
      if (!x.ok()) continue;
      ++ok;
      REQUIRE(x.validation->valid);
      REQUIRE(y.validation->valid);
      REQUIRE(x.optimal_length == y.optimal_length);
    }
    return ok;
  }
};

TEST_CASE("a prepared world's tested tangents: the same routes, no tangent tested again", "[prepared]") {
  Random rnd(5);
  WorldOptions o;
  o.robot_radius = 0.1;
  BuiltAndLoaded worlds(random_obstacles(rnd, 25, 1, 19, 0.3, 1.2), o);
  const int ok = worlds.same_routes(60, [&](int) {
    return Query{{rnd.uniform(0, 20), rnd.uniform(0, 20)}, {rnd.uniform(0, 20), rnd.uniform(0, 20)}};
  });
  REQUIRE(ok > 20);
}

TEST_CASE("searched region by region (no prepared world) and with every free tangent offered at once: the same "
          "routes, on a field whose regions nest four deep", "[prepared][true disk]") {
  Random rnd(8);
  WorldOptions o;
  o.robot_radius = 0.15;
  BuiltAndLoaded worlds(random_obstacles(rnd, 400, 1, 79, 0.3, 1.1), o);
  int depth = 0;  // the region tree's, from the root to its deepest leaf
  const std::vector<TangentGraph::Region>& regions = tangent_graph_of(worlds.built.cspace()).regions();
  std::vector<std::pair<std::uint32_t, int>> open{{0, 0}};
  while (!open.empty()) {
    const auto [r, d] = open.back();
    open.pop_back();
    depth = std::max(depth, d);
    for (std::uint32_t c : regions[r].child)
      if (c != TangentGraph::kNoRegion) open.push_back({c, d + 1});
  }
  REQUIRE(depth >= 4);
  const int ok = worlds.same_routes(30, [&](int k) {
    // long queries across the field and short ones inside it
    const double reach = k % 2 ? 80 : 12;
    const Point a{rnd.uniform(0, 80), rnd.uniform(0, 80)};
    return Query{a, {std::clamp(a.x + rnd.uniform(-reach, reach), 0.0, 80.0),
                     std::clamp(a.y + rnd.uniform(-reach, reach), 0.0, 80.0)}};
  });
  REQUIRE(ok > 15);
}

TEST_CASE("tangent ids that name no tangent of the graph are refused", "[prepared]") {
  World w = world(0.15);
  std::string bytes = prepared_tangents_bytes(w.cspace(), 1);
  REQUIRE(bytes.size() > 12);
  ConfigurationSpace fine = ConfigurationSpace::from_cells_bytes(w.obstacles(), w.cspace_options(), w.cspace().cells_bytes());
  REQUIRE_NOTHROW(adopt_prepared_tangents(fine, bytes));
  // the last list's last id made another circle's
  const std::uint32_t bogus = 0xfffffff0u;
  std::memcpy(bytes.data() + bytes.size() - 4, &bogus, 4);
  ConfigurationSpace damaged = ConfigurationSpace::from_cells_bytes(w.obstacles(), w.cspace_options(), w.cspace().cells_bytes());
  REQUIRE_THROWS_AS(adopt_prepared_tangents(damaged, bytes), std::invalid_argument);
  REQUIRE_THROWS_AS(adopt_prepared_tangents(damaged, bytes.substr(0, bytes.size() - 2)), std::invalid_argument);
  // a list count no bytes could hold is refused before anything is allocated for it
  std::string huge = bytes;
  const std::uint32_t lists = 0xffffffffu;
  std::memcpy(huge.data(), &lists, 4);
  REQUIRE_THROWS_AS(adopt_prepared_tangents(damaged, huge), std::invalid_argument);
  // the k-gon model searches no tangents: nothing to keep
  REQUIRE(prepared_tangents_bytes(world(0.15, CSpaceModel::kgon).cspace(), 1).empty());
}
