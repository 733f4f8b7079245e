// Reading scenarios, polygon files and paths: strict, with one-line errors naming the fault.
#include <catch2/catch.hpp>
#include <cstring>
#include <random>
#include <cstdio>
#include <fstream>

#include "psoplan/geometry.h"
#include "psoplan/io.h"
#include "temp_files.h"
#include "psoplan/io/suggest.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/polygon_validity.h"
#include "psoplan/geometry/predicates.h"

using namespace psoplan;

namespace {

using test::temp_file;

// What a figure reads: the file alone, nothing required of it.
LoadOptions as_read() {
  LoadOptions o;
  o.needs = FileNeeds::nothing;
  return o;
}

std::string load_error(const std::string& name, const std::string& content) {
  std::string path = temp_file(name, content);
  try {
    load_problem(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

double signed_area(const Ring& r) {
  double a = 0;
  for (std::size_t i = 0; i < r.size(); ++i)
    a += r[i].x * r[(i + 1) % r.size()].y - r[(i + 1) % r.size()].x * r[i].y;
  return a / 2;
}

}  // namespace

TEST_CASE("WKT polygons: rings must be closed, finite, simple", "[wkt]") {
  REQUIRE(parse_polygonal("POLYGON((0 0, 1 0, 1 1, 0 0))").size() == 1);
  REQUIRE(parse_polygonal(" polygon ( (0 0,1 0,1 1,0 0) , (0.1 0.1, 0.2 0.1, 0.2 0.2, 0.1 0.1)) ")[0].holes.size() == 1);
  REQUIRE(parse_polygonal("MULTIPOLYGON(((0 0, 1 0, 1 1, 0 0)), ((5 5, 6 5, 6 6, 5 5)))").size() == 2);
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON((0 0, 1 0, 1 1))"), Catch::Contains("not closed"));
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON((0 0, nan 0, 1 1, 0 0))"), Catch::Contains("not a finite"));
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON((0 0, 1e309 0, 1 1, 0 0))"), Catch::Contains("not a finite"));
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON EMPTY"), Catch::Contains("empty"));
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON(())"), Catch::Contains("coordinate"));
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON((0 0, 1 0, 1 1, 0 0)) x"), Catch::Contains("unexpected"));
  REQUIRE_THROWS_WITH(parse_polygonal("LINESTRING(0 0, 1 1)"), Catch::Contains("expected POLYGON"));
  // untagged, the first point fixes the values per point (3-D is read as x, y: tests/test_gis_input.cpp)
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON((0 0 0, 1 0, 1 1 0, 0 0 0))"), Catch::Contains("point has 2 values, expected 3"));
  REQUIRE_THROWS(parse_polygonal(""));
  REQUIRE_THROWS(parse_polygonal("POLYGON((0 0, 1 0, 1 1, 0 0)"));
}

TEST_CASE("polygon validity: self-intersections, holes, orientation, duplicates", "[wkt]") {
  Polygon bowtie{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}, {}};
  REQUIRE_THAT(normalise_polygon(bowtie), Catch::Contains("self-intersecting"));
  Polygon spike{{{0, 0}, {2, 0}, {1, 0}, {1, 1}}, {}};
  REQUIRE_FALSE(normalise_polygon(spike).empty());
  Polygon two{{{0, 0}, {1, 1}, {0, 0}, {1, 1}}, {}};
  REQUIRE_THAT(normalise_polygon(two), Catch::Contains("fewer than 3"));
  Polygon hole_out{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{{2, 2}, {3, 2}, {3, 3}}}};
  REQUIRE_THAT(normalise_polygon(hole_out), Catch::Contains("outside"));
  Polygon hole_cross{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {5, 1}, {1, 3}}}};
  REQUIRE_THAT(normalise_polygon(hole_cross), Catch::Contains("cross"));
  Polygon hole_touch{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{0, 2}, {2, 1}, {2, 3}}, {{2, 3}, {2.5, 1}, {3, 2}}}};
  REQUIRE(normalise_polygon(hole_touch).empty());  // rings may touch at points (OGC)
  Polygon hole_edge{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {2, 1}, {2, 2}}, {{2, 1}, {3, 1}, {2, 2}}}};
  REQUIRE_THAT(normalise_polygon(hole_edge), Catch::Contains("share a piece of edge"));
  Polygon cw{{{0, 0}, {0, 1}, {1, 1}, {1, 0}, {1, 0}, {0, 0}}, {{{0.2, 0.2}, {0.8, 0.2}, {0.5, 0.8}}}};
  REQUIRE(normalise_polygon(cw).empty());
  REQUIRE(cw.outer.size() == 4);  // the repeated vertex is dropped
  REQUIRE(signed_area(cw.outer) > 0);     // shell now counter-clockwise
  REQUIRE(signed_area(cw.holes[0]) < 0);  // hole clockwise
  Polygon collinear{{{0, 0}, {1, 0}, {2, 0}, {2, 1}}, {}};
  REQUIRE(normalise_polygon(collinear).empty());
}

TEST_CASE("multipolygon members may touch at points but not overlap or share edges", "[wkt]") {
  auto members = [](std::vector<Ring> rings) {
    std::vector<Polygon> ps;
    for (Ring& r : rings) {
      Polygon p{r, {}};
      REQUIRE(normalise_polygon(p).empty());
      ps.push_back(p);
    }
    return ps;
  };
  REQUIRE(multipolygon_fault(members({{{0, 0}, {1, 0}, {1, 1}}, {{1, 1}, {2, 1}, {2, 2}}})).empty());
  REQUIRE_THAT(multipolygon_fault(members({{{0, 0}, {1, 0}, {1, 2}, {0, 2}}, {{1, 0}, {2, 0}, {2, 2}, {1, 2}}})),
               Catch::Contains("share a piece of edge"));
  REQUIRE_THAT(multipolygon_fault(members({{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {{1, 1}, {3, 1}, {3, 3}}})),
               Catch::Contains("overlap"));
  REQUIRE_THAT(multipolygon_fault(members({{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{1, 1}, {2, 1}, {2, 2}}})),
               Catch::Contains("overlap"));  // one inside the other
}

TEST_CASE("LINESTRING paths", "[wkt]") {
  std::vector<Point> p = parse_linestring("LINESTRING(0 0, 1.5 -2e-3)");
  REQUIRE(p.size() == 2);
  REQUIRE(p[1].y == -2e-3);
  REQUIRE_THROWS_WITH(parse_linestring("LINESTRING(0 0)"), Catch::Contains("at least 2"));
  REQUIRE_THROWS_WITH(parse_linestring("POLYGON((0 0, 1 0, 1 1, 0 0))"), Catch::Contains("expected LINESTRING"));
  REQUIRE_THROWS(parse_linestring("LINESTRING(0 0, 1)"));
}

TEST_CASE("WKT output reads back bit for bit", "[wkt]") {
  std::vector<Point> path{{0.1, 1.0 / 3}, {1e-300, -7.123456789012345e22}, {std::nextafter(1.0, 2.0), 5}};
  REQUIRE(parse_linestring(format_linestring(path)) == path);
  Polygon poly{{{0, 0}, {0.3, 0}, {0.3, 1.0 / 7}}, {}};
  std::vector<Polygon> back = parse_polygonal(format_multipolygon({poly}));
  REQUIRE(back[0].outer == poly.outer);
}

TEST_CASE("scenario JSON: fields, types and positions are checked", "[scenario]") {
  const std::string good = R"J({"name": "t", "start": [0, 0], "goal": [5, 5], "robot_radius": 0.2,
    "bounds": [-1, -1, 6, 6],
    "obstacles": ["POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))", {"circle": [4, 3, 0.5]}]})J";
  const Problem s = load_problem(temp_file("good.json", good));
  REQUIRE(s.world.obstacles().size() == 2);
  REQUIRE(s.world.obstacles()[1].kind == Obstacle::Kind::circle);
  REQUIRE(s.world.options().bounds->xmax == 6);
  REQUIRE(s.warnings.empty());
  const Problem extra = parse_problem("extra.json", R"J({"obstacles": [], "start": [0, 0], "goal": [1, 1], "robot_radius": 0, "colour": 3})J");
  REQUIRE(extra.warnings.size() == 1);
  REQUIRE_THAT(extra.warnings[0], Catch::Contains("extra.json: unknown field \"colour\" ignored"));

  REQUIRE_THAT(load_error("notjson.json", "{ nope"), Catch::Contains("not valid JSON"));
  REQUIRE_THAT(load_error("nostart.json", R"J({"obstacles": [], "goal": [1, 1], "robot_radius": 0.1})J"),
               Catch::Contains("start: missing"));
  REQUIRE_THAT(load_error("badtype.json", R"J({"obstacles": [], "start": "0,0", "goal": [1, 1], "robot_radius": 0.1})J"),
               Catch::Contains("start: expected an array of 2 numbers"));
  REQUIRE_THAT(load_error("negr.json", R"J({"obstacles": [], "start": [0, 0], "goal": [1, 1], "robot_radius": -1})J"),
               Catch::Contains("robot_radius"));
  REQUIRE_THAT(load_error("bowtie.json", R"J({"start": [0, 0], "goal": [9, 9], "robot_radius": 0.1,
      "obstacles": ["POLYGON((0 0, 1 0, 1 1, 0 0))", "POLYGON((3 3, 4 4, 4 3, 3 4, 3 3))"]})J"),
               Catch::Contains("obstacles[1]: outer ring is self-intersecting"));
  REQUIRE_THAT(load_error("inside.json", R"J({"start": [1.5, 1.5], "goal": [9, 9], "robot_radius": 0.1,
      "obstacles": ["POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))"]})J"),
               Catch::Contains("start: (1.5, 1.5) is closer than the robot radius to obstacle 0"));
  REQUIRE_THAT(load_error("oob.json", R"J({"obstacles": [], "start": [0, 0], "goal": [1, 1], "robot_radius": 0.5,
      "bounds": [0, 0, 5, 5]})J"), Catch::Contains("outside the bounds"));
  REQUIRE_THAT(load_error("circle.json", R"J({"start": [0, 0], "goal": [1, 1], "robot_radius": 0.5,
      "obstacles": [{"circle": [3, 3]}]})J"), Catch::Contains("obstacles[0].circle"));
  REQUIRE_THAT(load_error("missingfile.json", R"J({"start": [0, 0], "goal": [1, 1], "robot_radius": 0.5,
      "obstacles": "no_such_file.wkt"})J"), Catch::Contains("no_such_file.wkt: cannot read file"));
  REQUIRE_THAT(load_error("empty.json", ""), Catch::Contains("file is empty"));
}

TEST_CASE("polygon files: one obstacle per line, or one GEOMETRYCOLLECTION", "[scenario]") {
  std::string lines = temp_file("obs.wkt", "POLYGON((0 0, 1 0, 1 1, 0 0))\n\nMULTIPOLYGON(((5 5, 6 5, 6 6, 5 5)), ((8 8, 9 8, 9 9, 8 8)))\n");
  std::vector<Obstacle> o = read_polygon_file(lines);
  REQUIRE(o.size() == 2);
  REQUIRE(o[1].polygons.size() == 2);
  std::string gc = temp_file("gc.wkt", "GEOMETRYCOLLECTION(POLYGON((0 0, 1 0, 1 1, 0 0)), POLYGON((5 5, 6 5, 6 6, 5 5)))");
  REQUIRE(read_polygon_file(gc).size() == 2);
  std::string bad = temp_file("bad.wkt", "POLYGON((0 0, 1 0, 1 1, 0 0))\nPOLYGON((0 0, 1 0, 1 1))\n");
  REQUIRE_THROWS_WITH(read_polygon_file(bad), Catch::Contains("bad.wkt:2: obstacle 1: ring is not closed"));
  LoadOptions ov;
  ov.overrides.start = Point{-1, -1};
  ov.overrides.goal = Point{10, 10};
  ov.overrides.robot_radius = 0.1;
  const Problem s = load_problem(lines, ov);
  REQUIRE(s.start->x == -1);
}

TEST_CASE("a scenario names its obstacles, and a misspelt field names the closest known one", "[scenario]") {
  // the field left out, or misspelt, used to plan the straight segment through every wall
  REQUIRE_THAT(load_error("noobs.json", R"J({"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1})J"),
               Catch::Contains("noobs.json: obstacles: missing"));
  const std::string typo = temp_file("typo.json", R"J({"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1,
    "obstacle": ["POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))"]})J");
  REQUIRE_THROWS_WITH(load_problem(typo), Catch::Contains("obstacles: missing"));
  const Problem s = parse_problem("t.json", R"J({"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1,
    "obstacles": [], "robot_raduis": 1, "robot_radius_m": 2, "colour": 3})J");
  REQUIRE(s.world.obstacles().empty());  // [] still means none
  REQUIRE(s.warnings.size() == 3);
  REQUIRE_THAT(s.warnings[0], Catch::Contains("unknown field \"colour\" ignored") && !Catch::Contains("did you mean"));
  // JSON keys come sorted: colour, robot_radius_m, robot_raduis
  REQUIRE_THAT(s.warnings[1], Catch::Contains("\"robot_radius_m\" ignored (did you mean \"robot_radius\"?)"));
  REQUIRE_THAT(s.warnings[2], Catch::Contains("\"robot_raduis\" ignored (did you mean \"robot_radius\"?)"));
  REQUIRE(closest_match("obstacle", {"name", "start", "obstacles"}) == "obstacles");
  REQUIRE(closest_match("--planer", {"--planner", "--seed"}) == "--planner");
  REQUIRE(closest_match("xyz", {"plan", "batch"}).empty());
}

TEST_CASE("a file whose content contradicts its extension is an error that says so", "[scenario]") {
  const std::string scenario = R"J({"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1, "obstacles": []})J";
  REQUIRE_THROWS_WITH(parse_problem("s.wkt", scenario, as_read()), Catch::Contains("s.wkt: the file is named .wkt but holds JSON"));
  REQUIRE_THROWS_WITH(parse_problem("s.geojson", scenario, as_read()), Catch::Contains("s.geojson: not GeoJSON"));
  REQUIRE_THROWS_WITH(parse_problem("p.json", "POLYGON((1 1, 2 1, 2 2, 1 1))", as_read()),
                      Catch::Contains("not valid JSON") && Catch::Contains("holds WKT"));
  REQUIRE_THROWS_WITH(parse_problem("q.csv", "obstacles,start_x\n", as_read()), Catch::Contains("psoplan batch"));
  // a scenario that names a scenario instead of an obstacle file
  temp_file("other.json", scenario);
  REQUIRE_THROWS_WITH(load_problem(temp_file("names.json", R"J({"start": [0, 0], "goal": [3, 3],
    "robot_radius": 0.1, "obstacles": "other.json"})J")), Catch::Contains("not an obstacle file"));
}

TEST_CASE("GeoJSON given as a scenario is read as its obstacles", "[scenario][geojson]") {
  const std::string fc = R"J({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},
    "geometry": {"type": "Polygon", "coordinates": [[[1, 1], [2, 1], [2, 2], [1, 2], [1, 1]]]}}]})J";
  for (const char* name : {"map.geojson", "map.json", "map"}) {
    const Problem s = parse_problem(name, fc, as_read());
    REQUIRE(s.world.obstacles().size() == 1);
    REQUIRE_THROWS_WITH(parse_problem(name, fc), Catch::Contains("start: missing"));
    LoadOptions o;
    o.overrides.start = Point{0, 0};
    o.overrides.goal = Point{3, 3};
    o.overrides.robot_radius = 0.1;
    const Problem t = parse_problem(name, fc, o);
    const ValidationResult straight = validate_path({&t.world.obstacles(), 0.1, std::nullopt, {0, 0}, {3, 3}}, {{0, 0}, {3, 3}});
    REQUIRE_FALSE(straight.valid);  // the wall is there
  }
}

TEST_CASE("WKT numbers are printf %.17g character for character", "[io][wkt]") {
  // format_linestring prints with std::to_chars: the same text as printf's %.17g, on doubles
  // of every magnitude (random bit patterns: subnormals, huge, negative, integers)
  std::mt19937_64 bits(25);
  std::vector<Point> path;
  for (int i = 0; i < 4000; ++i) {
    double v;
    const std::uint64_t b = bits();
    std::memcpy(&v, &b, sizeof v);
    if (!std::isfinite(v)) v = static_cast<double>(b % 100000) / 8;  // integers and dyadics too
    path.push_back({v, i % 7 == 0 ? -0.0 : std::ldexp(1.0, i % 60 - 30) / 3});
  }
  std::string expected = "LINESTRING(";
  for (std::size_t i = 0; i < path.size(); ++i) {
    char x[40], y[40];
    std::snprintf(x, sizeof x, "%.17g", path[i].x);
    std::snprintf(y, sizeof y, "%.17g", path[i].y);
    expected += (i ? ", " : "") + std::string(x) + " " + y;
  }
  REQUIRE(format_linestring(path) == expected + ")\n");
}
