// One load function for every file that holds a world: a scenario JSON, a WKT polygon file and
// a GeoJSON file of the same obstacles give the same World and the same query, and a bad
// endpoint is reported once, naming the file.
#include <catch2/catch.hpp>
#include <cstdio>
#include <sstream>

#include "psoplan/io.h"
#include "temp_files.h"

using namespace psoplan;

namespace {

using test::temp_file;

const char* const kScenario = R"J({"name": "three", "start": [0, 0], "goal": [10, 6], "robot_radius": 0.25,
  "obstacles": ["POLYGON((1 1, 4 1, 4 4, 1 4, 1 1), (2 2, 2 3, 3 3, 3 2, 2 2))",
                "POLYGON((6 0, 9 0, 9 5, 8 5, 8 1, 6 1, 6 0))",
                "MULTIPOLYGON(((1 6, 2 6, 2 7, 1 6)), ((4 6, 5 6, 5 7, 4 6)))"]})J";

std::string number(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// A GeoJSON ring: the points and the first again.
std::string ring_json(const Ring& ring) {
  std::string out = "[";
  for (std::size_t i = 0; i <= ring.size(); ++i) {
    const Point p = ring[i % ring.size()];
    out += (i ? ", [" : "[") + number(p.x) + ", " + number(p.y) + "]";
  }
  return out + "]";
}

// The world's obstacles as a GeoJSON FeatureCollection: a Polygon or MultiPolygon feature each.
std::string geojson_of(const World& world) {
  std::string features;
  for (const Obstacle& o : world.obstacles()) {
    std::string polygons;
    for (const Polygon& p : o.polygons) {
      std::string rings = ring_json(p.outer);
      for (const Ring& h : p.holes) rings += ", " + ring_json(h);
      polygons += (polygons.empty() ? "[" : ", [") + rings + "]";
    }
    features += std::string(features.empty() ? "" : ", ") +
                R"({"type": "Feature", "properties": {}, "geometry": {"type": "MultiPolygon", "coordinates": [)" +
                polygons + "]}}";
  }
  return R"({"type": "FeatureCollection", "features": [)" + features + "]}";
}

// The world's obstacles as a polygon file: one MULTIPOLYGON line each.
std::string wkt_of(const World& world) {
  std::string out;
  for (const Obstacle& o : world.obstacles()) out += format_multipolygon(o.polygons) + "\n";
  return out;
}

}  // namespace

TEST_CASE("load_problem reads a scenario, its WKT export and a GeoJSON of the same obstacles into the same world and query", "[problem]") {
  const Problem scenario = load_problem(temp_file("three.json", kScenario));
  REQUIRE(scenario.world.obstacles().size() == 3);
  REQUIRE(scenario.name == "three");
  REQUIRE(scenario.from_scenario);
  // the obstacle files hold no start, goal or radius: the caller gives them, as the CLI's flags do
  LoadOptions given;
  given.overrides.start = Point{0, 0};
  given.overrides.goal = Point{10, 6};
  given.overrides.robot_radius = 0.25;
  const Problem wkt = load_problem(temp_file("three.wkt", wkt_of(scenario.world)), given);
  const Problem geojson = load_problem(temp_file("three.geojson", geojson_of(scenario.world)), given);
  for (const Problem* p : {&wkt, &geojson}) {
    INFO(p->world.source());
    REQUIRE_FALSE(p->from_scenario);
    REQUIRE(p->obstacles_file == p->world.source());
    REQUIRE(p->world.obstacles().size() == 3);
    REQUIRE(p->world.fingerprint() == scenario.world.fingerprint());  // obstacles bit for bit, radius, bounds, model
    REQUIRE(p->query().start == scenario.query().start);
    REQUIRE(p->query().goal == scenario.query().goal);
  }
  // without the overrides an obstacle file poses no query: it says so, naming the file and the field
  REQUIRE_THROWS_WITH(load_problem(wkt.world.source()), wkt.world.source() + ": start: missing (give it in the scenario or in LoadOptions::overrides.start)");
  LoadOptions figure;
  figure.needs = FileNeeds::nothing;
  const Problem drawn = load_problem(geojson.world.source(), figure);
  REQUIRE_FALSE(drawn.radius_given);
  REQUIRE_FALSE(drawn.start);
  REQUIRE_THROWS_WITH(drawn.query(), Catch::Contains("three.geojson: start: missing"));
}

TEST_CASE("load_problem reports a start inside an obstacle once, naming the file, whichever file holds the world", "[problem]") {
  const Problem scenario = load_problem(temp_file("three-ok.json", kScenario));
  const std::string bad_json = temp_file("three-bad.json", std::string(kScenario).replace(std::string(kScenario).find("[0, 0]"), 6, "[1.5, 1.5]"));
  const std::string bad_wkt = temp_file("three-bad.wkt", wkt_of(scenario.world));
  const std::string bad_geojson = temp_file("three-bad.geojson", geojson_of(scenario.world));
  LoadOptions inside;
  inside.overrides.start = Point{1.5, 1.5};  // in the square, outside its hole
  inside.overrides.goal = Point{10, 6};
  inside.overrides.robot_radius = 0.25;
  for (const auto& [file, options] : {std::pair{bad_json, LoadOptions{}}, std::pair{bad_wkt, inside}, std::pair{bad_geojson, inside}}) {
    INFO(file);
    // the world's own verdict on the point (World::endpoint_fault), its obstacle named as in this file
    LoadOptions no_start = options;
    no_start.overrides.start = Point{0, 0};
    const std::string fault = load_problem(file, no_start).world.endpoint_fault({1.5, 1.5});
    REQUIRE_FALSE(fault.empty());
    std::string message;
    try {
      load_problem(file, options);
    } catch (const InputError& e) {
      message = e.what();
    }
    REQUIRE(message == file + ": start: " + fault);  // one line, once, the file named
    REQUIRE_THAT(message, Catch::Contains("is closer than the robot radius to obstacle 0 ("));
  }
}
