// Input as GIS tools write it: WKT with Z / M / ZM values, commented polygon files, files with
// many bad polygons (all reported at once), and GeoJSON obstacles.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "psoplan/io.h"
#include "temp_files.h"
#include "psoplan/io/geojson.h"

using namespace psoplan;

namespace {

using test::temp_file;

bool same_polygons(const std::vector<Polygon>& a, const std::vector<Polygon>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].outer != b[i].outer || a[i].holes.size() != b[i].holes.size()) return false;
    for (std::size_t j = 0; j < a[i].holes.size(); ++j)
      if (a[i].holes[j] != b[i].holes[j]) return false;
  }
  return true;
}

bool same_obstacles(const std::vector<Obstacle>& a, const std::vector<Obstacle>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_polygons(a[i].polygons, b[i].polygons)) return false;
  return true;
}

// The lines of an InputError's what(), or {} when `read` does not throw one.
template <class Read>
std::vector<std::string> error_lines(Read read) {
  try {
    read();
  } catch (const InputError& e) {
    std::vector<std::string> lines;
    std::istringstream in(e.what());
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    REQUIRE(std::string(e.what()).back() != '\n');
    return lines;
  }
  return {};
}

std::string polygon_file_error(const std::string& name, const std::string& text) {
  std::vector<std::string> lines = error_lines([&] { parse_polygon_file(name, text); });
  REQUIRE(lines.size() == 1);
  return lines[0];
}

std::string geojson_error(const std::string& text) {
  std::vector<std::string> lines = error_lines([&] { parse_geojson_obstacles("map.geojson", text); });
  REQUIRE(lines.size() == 1);
  return lines[0];
}

// A FeatureCollection holding one feature of the given geometry.
std::string collection_of(const std::string& geometry) {
  return R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {}, "geometry": )" +
         geometry + "}]}";
}

const std::string kSquareWithHole2D = "POLYGON((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 2 1, 2 2, 1 1))";

}  // namespace

TEST_CASE("WKT Z, M, ZM and untagged 3-D polygons read as their x, y, with one warning", "[gis][wkt]") {
  const std::vector<Polygon> flat = parse_polygonal(kSquareWithHole2D);
  std::vector<std::string> none;
  parse_polygonal(kSquareWithHole2D, &none);
  REQUIRE(none.empty());
  const std::vector<std::pair<std::string, std::string>> cases{
      {"POLYGON Z ((0 0 1, 4 0 2, 4 4 3, 0 4 4, 0 0 1), (1 1 0, 2 1 0, 2 2 0, 1 1 0))",
       "z coordinates ignored (POLYGON Z): psoplan plans in 2-D"},
      {"polygonz((0 0 1, 4 0 2, 4 4 3, 0 4 4, 0 0 1), (1 1 0, 2 1 0, 2 2 0, 1 1 0))",
       "z coordinates ignored (POLYGON Z): psoplan plans in 2-D"},
      {"Polygon M((0 0 0, 4 0 4, 4 4 8, 0 4 12, 0 0 16), (1 1 0, 2 1 1, 2 2 2, 1 1 3))",  // m need not close
       "m values ignored (POLYGON M): psoplan plans in 2-D"},
      {"POLYGONM((0 0 0, 4 0 4, 4 4 8, 0 4 12, 0 0 16), (1 1 0, 2 1 1, 2 2 2, 1 1 3))",
       "m values ignored (POLYGON M): psoplan plans in 2-D"},
      {"POLYGON ZM ((0 0 1 0, 4 0 2 1, 4 4 3 2, 0 4 4 3, 0 0 1 4), (1 1 0 0, 2 1 0 0, 2 2 0 0, 1 1 0 0))",
       "z coordinates and m values ignored (POLYGON ZM): psoplan plans in 2-D"},
      {"POLYGON((0 0 1, 4 0 2, 4 4 3, 0 4 4, 0 0 1), (1 1 0, 2 1 0, 2 2 0, 1 1 0))",  // old PostGIS / OGR
       "z coordinates ignored (POLYGON with 3 values per point): psoplan plans in 2-D"},
      {"POLYGON((0 0 1 0, 4 0 2 1, 4 4 3 2, 0 4 4 3, 0 0 1 4), (1 1 0 0, 2 1 0 0, 2 2 0 0, 1 1 0 0))",
       "z coordinates and m values ignored (POLYGON with 4 values per point): psoplan plans in 2-D"},
  };
  for (const auto& [text, warning] : cases) {
    CAPTURE(text);
    std::vector<std::string> warnings;
    REQUIRE(same_polygons(parse_polygonal(text, &warnings), flat));
    REQUIRE(warnings == std::vector<std::string>{warning});
  }
  std::vector<std::string> warnings;
  const std::vector<Polygon> multi =
      parse_polygonal("MULTIPOLYGON Z (((0 0 1, 1 0 1, 1 1 1, 0 0 1)), ((5 5 2, 6 5 2, 6 6 2, 5 5 2)))", &warnings);
  REQUIRE(same_polygons(multi, parse_polygonal("MULTIPOLYGON(((0 0, 1 0, 1 1, 0 0)), ((5 5, 6 5, 6 6, 5 5)))")));
  REQUIRE(warnings == std::vector<std::string>{"z coordinates ignored (MULTIPOLYGON Z): psoplan plans in 2-D"});
}

TEST_CASE("GEOMETRYCOLLECTION members and LINESTRING paths may carry z too", "[gis][wkt]") {
  std::vector<std::string> warnings;
  const auto members = parse_polygon_collection(
      "GEOMETRYCOLLECTION Z (POLYGON ((0 0 1, 1 0 1, 1 1 1, 0 0 1)), POLYGON Z ((5 5 0, 6 5 0, 6 6 0, 5 5 0)))", &warnings);
  REQUIRE(members.size() == 2);
  REQUIRE(same_polygons(members[1], parse_polygonal("POLYGON((5 5, 6 5, 6 6, 5 5))")));
  REQUIRE(warnings == std::vector<std::string>{
                          "z coordinates ignored (POLYGON Z in member 0 and 1 more member): psoplan plans in 2-D"});
  REQUIRE_THROWS_WITH(parse_polygon_collection("GEOMETRYCOLLECTION Z (POLYGON M ((0 0 1, 1 0 1, 1 1 1, 0 0 1)))"),
                      Catch::Contains("POLYGON M member in a GEOMETRYCOLLECTION Z"));
  REQUIRE_THROWS_WITH(parse_polygon_collection("GEOMETRYCOLLECTION Z (POLYGON ((0 0, 1 0, 1 1, 0 0)))"),
                      Catch::Contains("expected 3 (x y z) for POLYGON Z"));  // the member inherits the tag

  warnings.clear();
  REQUIRE(parse_linestring("LINESTRING Z (0 0 5, 1.5 -2e-3 6)", &warnings) == parse_linestring("LINESTRING(0 0, 1.5 -2e-3)"));
  REQUIRE(warnings == std::vector<std::string>{"z coordinates ignored (LINESTRING Z): psoplan plans in 2-D"});
  warnings.clear();
  REQUIRE(parse_path_file("p.wkt", "LINESTRING(0 0 5, 1 1 6)\n", &warnings).size() == 2);
  REQUIRE(warnings ==
          std::vector<std::string>{"p.wkt: z coordinates ignored (LINESTRING with 3 values per point): psoplan plans in 2-D"});
  warnings.clear();
  REQUIRE(read_path_file(temp_file("path3d.wkt", "LINESTRINGZM(0 0 1 2, 1 1 1 2)"), &warnings).size() == 2);
  REQUIRE(warnings.size() == 1);
  REQUIRE_THAT(warnings[0], Catch::EndsWith("path3d.wkt: z coordinates and m values ignored (LINESTRING ZM): psoplan plans in 2-D"));
  REQUIRE_THROWS_WITH(parse_linestring("LINESTRING Z (0 0, 1 1)"), Catch::Contains("point has 2 values, expected 3"));
}

TEST_CASE("the tag fixes the values per point, and z and m must be finite", "[gis][wkt]") {
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON Z ((0 0, 1 0, 1 1, 0 0))"),
                      Catch::Contains("point has 2 values, expected 3 (x y z) for POLYGON Z"));
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON Z ((0 0 0, 1 0 0, 1 1, 0 0 0))"),
                      Catch::Contains("point has 2 values, expected 3 (x y z) for POLYGON Z (at character 27)"));
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON M ((0 0 1 2, 1 0 1 2, 1 1 1 2, 0 0 1 2))"),
                      Catch::Contains("point has 4 values, expected 3 (x y m) for POLYGON M"));
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON ZM ((0 0 1, 1 0 1, 1 1 1, 0 0 1))"),
                      Catch::Contains("point has 3 values, expected 4 (x y z m) for POLYGON ZM"));
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON((0 0 1, 1 0 1, 1 1, 0 0 1))"),
                      Catch::Contains("point has 2 values, expected 3 as the first point has"));
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON((0 0 1 2 3, 1 0 1 2 3, 1 1 1 2 3, 0 0 1 2 3))"),
                      Catch::Contains("more than 4 values"));

  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON Z ((0 0 nan, 1 0 0, 1 1 0, 0 0 nan))"),
                      Catch::Contains("z value 'nan' is not a finite number"));
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON((0 0 0, 1 0 inf, 1 1 0, 0 0 0))"),
                      Catch::Contains("z value 'inf' is not a finite number"));
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON Z ((0 0 1e309, 1 0 0, 1 1 0, 0 0 1e309))"),
                      Catch::Contains("z value 1e309 is not a finite double"));
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON ZM ((0 0 0 NaN, 1 0 0 0, 1 1 0 0, 0 0 0 NaN))"),
                      Catch::Contains("m value 'NaN' is not a finite number"));
  // x and y keep every check of 2-D input; a z, which is dropped, need only be finite
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON Z ((0 0 0, 1e151 0 0, 1 1 0, 0 0 0))"),
                      Catch::Contains("coordinate 1e151 is larger in magnitude than 1e150"));
  REQUIRE(parse_polygonal("POLYGON Z ((0 0 1e200, 1 0 0, 1 1 0, 0 0 1e200))").size() == 1);
  // a ring is closed in 3-D or not at all; m (a measure along the ring) may differ
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON Z ((0 0 0, 1 0 0, 1 1 0, 0 0 5))"),
                      Catch::Contains("ring is not closed (first point differs from last in z)"));
  REQUIRE_THROWS_WITH(parse_polygonal("POLYGON((0 0 0, 1 0 0, 1 1 0, 0 0 5))"), Catch::Contains("in z"));
  REQUIRE(parse_polygonal("POLYGON M ((0 0 0, 1 0 1, 1 1 2, 0 0 3))").size() == 1);
  REQUIRE_THROWS_WITH(parse_polygonal("POINT Z (1 2 3)"), Catch::Contains("expected POLYGON or MULTIPOLYGON, found POINT"));
}

TEST_CASE("a polygon file warns once about z, naming its lines", "[gis][wkt]") {
  const std::string text =
      "# exported from PostGIS\n"
      "POLYGON((0 0, 1 0, 1 1, 0 0))\n"
      "POLYGON Z ((5 5 0, 6 5 0, 6 6 0, 5 5 0))\n"
      "POLYGON Z ((8 8 1, 9 8 1, 9 9 1, 8 8 1))\n"
      "MULTIPOLYGON Z (((20 20 1, 21 20 1, 21 21 1, 20 20 1)))\n";
  std::vector<std::string> names, warnings;
  const std::vector<Obstacle> o = read_polygon_file(temp_file("obs3d.wkt", text), &names, &warnings);
  REQUIRE(o.size() == 4);
  REQUIRE(same_polygons(o[1].polygons, parse_polygonal("POLYGON((5 5, 6 5, 6 6, 5 5))")));
  REQUIRE(warnings.size() == 1);
  REQUIRE_THAT(warnings[0], Catch::EndsWith(
                                "obs3d.wkt: z coordinates ignored (POLYGON Z at line 3 and 2 more lines): psoplan plans in 2-D"));
  REQUIRE_THAT(names[3], Catch::EndsWith("obs3d.wkt:5"));
  warnings.clear();
  parse_polygon_file("flat.wkt", "POLYGON((0 0, 1 0, 1 1, 0 0))\n", nullptr, &warnings);
  REQUIRE(warnings.empty());
  parse_polygon_file("gc.wkt", "GEOMETRYCOLLECTION(POLYGON((0 0, 1 0, 1 1, 0 0)), POLYGON Z ((5 5 0, 6 5 0, 6 6 0, 5 5 0)))",
                     nullptr, &warnings);
  REQUIRE(warnings == std::vector<std::string>{"gc.wkt: z coordinates ignored (POLYGON Z in member 1): psoplan plans in 2-D"});
}

TEST_CASE("polygon files: '#' comment lines are skipped and still counted", "[gis][wkt]") {
  std::vector<std::string> names;
  const std::vector<Obstacle> o = parse_polygon_file(
      "c.wkt", "# obstacles\nPOLYGON((0 0, 1 0, 1 1, 0 0))\n   # an indented comment, POLYGON((\n\nPOLYGON((5 5, 6 5, 6 6, 5 5))\n",
      &names);
  REQUIRE(o.size() == 2);
  REQUIRE(names == std::vector<std::string>{"c.wkt:2", "c.wkt:5"});
  REQUIRE_THAT(polygon_file_error("c.wkt", "POLYGON((0 0, 1 0, 1 1, 0 0))\n  # note\n\nPOLYGON((5 5, 6 5, 6 6))\n"),
               Catch::StartsWith("c.wkt:4: obstacle 1: ring is not closed"));
  REQUIRE(polygon_file_error("only.wkt", "# nothing here\n#\n") == "only.wkt: no polygons found");
  // a '#' after a geometry is not a comment: text the reader does not understand
  REQUIRE_THAT(polygon_file_error("t.wkt", "POLYGON((0 0, 1 0, 1 1, 0 0)) # square\n"),
               Catch::Contains("t.wkt:1: obstacle 0: unexpected text after the geometry"));
  // a collection may span lines, comments among them; offsets in messages stay the file's
  const std::string gc = "# exported by hand\nGEOMETRYCOLLECTION(POLYGON((0 0, 1 0, 1 1, 0 0)),\n# the second\nPOLYGON((5 5, 6 5, 6 6, 5 5)))\n";
  REQUIRE(parse_polygon_file("gc.wkt", gc).size() == 2);
  REQUIRE_THAT(polygon_file_error("gc.wkt", "# x\nGEOMETRYCOLLECTION(POLYGON((0 0, 1 0, 1 1)))"),
               Catch::Contains("ring is not closed (first point differs from last) (at character 32)"));
}

TEST_CASE("a polygon file reports every bad polygon in one error", "[gis][wkt]") {
  const std::string three =
      "POLYGON((0 0, 1 0, 1 1, 0 0))\n"
      "POLYGON((0 0, 1 1, 1 0, 0 1, 0 0))\n"
      "POLYGON((5 5, 6 5, 6 6))\n"
      "\n"
      "POLYGON((0 0, nan 0, 1 1, 0 0))\n"
      "POLYGON((7 7, 8 7, 8 8, 7 7))\n";
  const std::string path = temp_file("bad3.wkt", three);
  const std::vector<std::string> lines = error_lines([&] { read_polygon_file(path); });
  REQUIRE(lines.size() == 3);
  REQUIRE_THAT(lines[0], Catch::EndsWith("bad3.wkt:2: obstacle 1: outer ring is self-intersecting (edges 0 and 2)"));
  REQUIRE_THAT(lines[1], Catch::Contains("bad3.wkt:3: obstacle 2: ring is not closed"));
  REQUIRE_THAT(lines[2], Catch::Contains("bad3.wkt:5: obstacle 3: coordinate 'nan' is not a finite number"));

  std::string many;
  for (int i = 0; i < 25; ++i) many += "POLYGON((0 0, 1 0, 1 1))\n";
  const std::vector<std::string> listed = error_lines([&] { parse_polygon_file("bad25.wkt", many); });
  REQUIRE(listed.size() == 21);
  REQUIRE_THAT(listed[19], Catch::StartsWith("bad25.wkt:20: obstacle 19: ring is not closed"));
  REQUIRE(listed[20] == "bad25.wkt: ... and 5 more bad polygons");

  // a collection's members are each validated and reported; a syntax error stops it
  const std::vector<std::string> members = error_lines([&] {
    parse_polygon_file("gc.wkt", "GEOMETRYCOLLECTION(POLYGON((0 0, 1 1, 1 0, 0 1, 0 0)), POLYGON((0 0, 1 0, 1 1, 0 0)),"
                                 " POLYGON((3 3, 4 4, 4 3, 3 4, 3 3)))");
  });
  REQUIRE(members == std::vector<std::string>{"gc.wkt: obstacle 0: outer ring is self-intersecting (edges 0 and 2)",
                                              "gc.wkt: obstacle 2: outer ring is self-intersecting (edges 0 and 2)"});
  REQUIRE(error_lines([&] { parse_polygon_file("gc.wkt", "GEOMETRYCOLLECTION(POLYGON((0 0, 1 0, 1 1)), POLYGON((x)))"); })
              .size() == 1);
}

TEST_CASE("GeoJSON: each Polygon or MultiPolygon feature is one obstacle, read as the same WKT", "[gis][geojson]") {
  const std::string wkt =
      "POLYGON((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 1 2, 2.1 2, 2.1 1, 1 1))\n"
      "MULTIPOLYGON(((10 10, 11 10, 11 11.3, 10 10)), ((20 20, 21 20, 21 21, 20 20)))\n";
  const std::string geojson = R"({"type": "FeatureCollection", "name": "walls", "bbox": [0, 0, 21, 21],
    "features": [
      {"type": "Feature", "id": 7, "properties": {"height": 3},
       "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]],
                                                       [[1, 1], [1, 2], [2.1, 2], [2.1, 1], [1, 1]]]}},
      {"type": "Feature", "properties": null, "geometry": {"type": "MultiPolygon", "coordinates": [
        [[[10, 10], [11, 10], [11, 11.3], [10, 10]]], [[[20, 20], [21, 20], [21, 21], [20, 20]]]]}}]})";
  std::vector<std::string> names, warnings;
  const std::vector<Obstacle> o = parse_geojson_obstacles("map.geojson", geojson, &names, &warnings);
  REQUIRE(o.size() == 2);
  REQUIRE(o[0].polygons[0].holes.size() == 1);
  REQUIRE(o[1].polygons.size() == 2);
  REQUIRE(same_obstacles(o, parse_polygon_file("same.wkt", wkt)));
  REQUIRE(names == std::vector<std::string>{"map.geojson features[0]", "map.geojson features[1]"});
  REQUIRE(warnings.empty());  // foreign members and properties are fine

  names.clear();
  const std::string bare = R"({"type": "Polygon", "coordinates": [[[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]]]})";
  REQUIRE(same_obstacles(read_geojson_obstacles(temp_file("bare.geojson", bare), &names),
                         parse_polygon_file("sq.wkt", "POLYGON((0 0, 4 0, 4 4, 0 4, 0 0))")));
  REQUIRE_THAT(names.at(0), Catch::EndsWith("bare.geojson"));
  const std::string feature = R"({"type": "Feature", "properties": {}, "geometry": )" + bare + "}";
  REQUIRE(parse_geojson_obstacles("f.geojson", feature).size() == 1);
}

TEST_CASE("GeoJSON: what is not a polygon obstacle is an error naming the element", "[gis][geojson]") {
  const std::string square = R"([[[0, 0], [1, 0], [1, 1], [0, 0]]])";
  const std::string line = R"({"type": "Feature", "properties": {}, "geometry": {"type": "LineString", "coordinates": [[0, 0], [1, 1]]}})";
  REQUIRE(geojson_error(R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": )" +
                        square + "}}, " + line + "]}") ==
          "map.geojson: features[1]: geometry type LineString is not an obstacle (expected Polygon or MultiPolygon)");
  REQUIRE(geojson_error(R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {}, "geometry": null}]})") ==
          "map.geojson: features[0]: geometry is null (a feature without a shape cannot be an obstacle)");
  REQUIRE(geojson_error(collection_of(R"({"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 1]]]})")) ==
          "map.geojson: features[0].geometry.coordinates[0]: ring is not closed (first position differs from last)");
  REQUIRE(geojson_error(collection_of(R"({"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [0, 0]]]})")) ==
          "map.geojson: features[0].geometry.coordinates[0]: ring has 3 positions, at least 4 needed (the first repeated as the last)");
  REQUIRE(geojson_error(collection_of(R"({"type": "Polygon", "coordinates": [[[0, 0], ["NaN", 0], [1, 1], [0, 0]]]})")) ==
          "map.geojson: features[0].geometry.coordinates[0][1][0]: expected a number, found string");
  REQUIRE(geojson_error(collection_of(R"({"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1, 1e200], [0, 0]]]})")) ==
          "map.geojson: features[0].geometry.coordinates[0][2][1]: number is larger in magnitude than 1e150");
  REQUIRE_THAT(geojson_error(collection_of(R"({"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1, 1e309], [0, 0]]]})")),
               Catch::StartsWith("map.geojson: not valid JSON: number overflow"));
  REQUIRE(geojson_error(collection_of(R"({"type": "Polygon", "coordinates": [[[0, 0], [1], [1, 1], [0, 0]]]})")) ==
          "map.geojson: features[0].geometry.coordinates[0][1]: expected a position [x, y] (an array of 2 or more numbers)");
  REQUIRE(geojson_error(collection_of(R"({"type": "Polygon"})")) == "map.geojson: features[0].geometry: missing \"coordinates\"");
  REQUIRE(geojson_error(collection_of(R"({"type": "MultiPolygon", "coordinates": []})")) ==
          "map.geojson: features[0].geometry.coordinates: empty MultiPolygon");
  REQUIRE(geojson_error(collection_of(R"({"type": "Polygon", "coordinates": [[[0, 0], [1, 1], [1, 0], [0, 1], [0, 0]]]})")) ==
          "map.geojson: features[0]: outer ring is self-intersecting (edges 0 and 2)");
  REQUIRE_THAT(geojson_error(collection_of(R"({"type": "MultiPolygon", "coordinates": [[[[0, 0], [2, 0], [2, 2], [0, 0]]], [[[1, 0.5], [3, 0.5], [3, 3], [1, 0.5]]]]})")),
               Catch::StartsWith("map.geojson: features[0]: ") && Catch::Contains("overlap"));
  REQUIRE(geojson_error(R"({"type": "FeatureCollection", "features": []})") == "map.geojson: no polygons found");
  REQUIRE(geojson_error(R"({"type": "FeatureCollection"})") == "map.geojson: top level: missing \"features\"");
  REQUIRE(geojson_error(R"({"type": "FeatureCollection", "features": {}})") ==
          "map.geojson: features: expected an array of Features, found object");
  REQUIRE(geojson_error(R"({"type": "FeatureCollection", "features": [)" + square + "]}") ==
          "map.geojson: features[0]: expected a Feature object, found array");
  REQUIRE(geojson_error(R"({"type": "FeatureCollection", "features": [{"type": "Polygon", "coordinates": )" + square + "}]}") ==
          "map.geojson: features[0]: expected a Feature, found type Polygon");
  REQUIRE(geojson_error(R"({"type": "LineString", "coordinates": [[0, 0], [1, 1]]})") ==
          "map.geojson: top level: geometry type LineString is not an obstacle (expected Polygon or MultiPolygon)");
  REQUIRE(geojson_error("{\"type\": \"Topo\\nlogy\"}") ==
          "map.geojson: top level: type \"Topo\\nlogy\" is not a GeoJSON type (expected FeatureCollection, Feature, Polygon or MultiPolygon)");
  REQUIRE_THAT(geojson_error("POLYGON((0 0, 1 0, 1 1, 0 0))"), Catch::StartsWith("map.geojson: not valid JSON: "));
  REQUIRE(geojson_error("[1, 2]") == "map.geojson: top level: expected a GeoJSON object, found array");

  // every bad feature is reported, each on its line
  const std::string bad3 = R"({"type": "FeatureCollection", "features": [)" + line + ", " + line +
                           R"(, {"type": "Feature", "geometry": null}]})";
  const std::vector<std::string> lines = error_lines([&] { parse_geojson_obstacles("map.geojson", bad3); });
  REQUIRE(lines.size() == 3);
  REQUIRE_THAT(lines[1], Catch::StartsWith("map.geojson: features[1]: geometry type LineString"));
  REQUIRE_THAT(lines[2], Catch::StartsWith("map.geojson: features[2]: geometry is null"));
}

TEST_CASE("GeoJSON: elevations and a crs are ignored with one warning each", "[gis][geojson]") {
  const std::string text = R"({"type": "FeatureCollection", "features": [
      {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [[[0, 0, 5], [1, 0, 5], [1, 1, 5], [0, 0, 5]]]}},
      {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [[[5, 5], [6, 5], [6, 6], [5, 5]]]}},
      {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [[[8, 8, 1, 7], [9, 8], [9, 9], [8, 8, 1, 7]]]}}]})";
  std::vector<std::string> warnings;
  const std::vector<Obstacle> o = parse_geojson_obstacles("e.geojson", text, nullptr, &warnings);
  REQUIRE(same_obstacles(o, parse_polygon_file("e.wkt", "POLYGON((0 0, 1 0, 1 1, 0 0))\nPOLYGON((5 5, 6 5, 6 6, 5 5))\n"
                                                        "POLYGON((8 8, 9 8, 9 9, 8 8))\n")));
  REQUIRE(warnings == std::vector<std::string>{
                          "e.geojson: elevation values ignored (features[0] and 1 more feature): psoplan plans in 2-D"});
  // RFC 7946: first and last position hold identical values, elevation too
  REQUIRE_THAT(geojson_error(collection_of(R"({"type": "Polygon", "coordinates": [[[0, 0, 1], [1, 0], [1, 1], [0, 0, 2]]]})")),
               Catch::Contains("coordinates[0]: ring is not closed"));
  REQUIRE_THAT(geojson_error(collection_of(R"({"type": "Polygon", "coordinates": [[[0, 0, "x"], [1, 0], [1, 1], [0, 0]]]})")),
               Catch::Contains("coordinates[0][0][2]: expected a number, found string"));

  warnings.clear();
  const std::string crs = R"({"type": "FeatureCollection", "crs": {"type": "name", "properties": {"name": "EPSG:3857"}},
      "features": [{"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 0]]]}}]})";
  REQUIRE(parse_geojson_obstacles("crs.geojson", crs, nullptr, &warnings).size() == 1);
  REQUIRE(warnings == std::vector<std::string>{
                          "crs.geojson: \"crs\" member ignored: psoplan takes the coordinates as plane x, y, as written"});
}

TEST_CASE("is_geojson_text tells GeoJSON from scenarios and from text that is not JSON", "[gis][geojson]") {
  REQUIRE(is_geojson_text(R"({"type": "FeatureCollection", "features": []})"));
  REQUIRE(is_geojson_text(R"({"type": "Feature", "geometry": null, "properties": {}})"));
  REQUIRE(is_geojson_text(R"({"coordinates": [[[0, 0], [1, 0], [1, 1], [0, 0]]], "type": "Polygon"})"));
  REQUIRE(is_geojson_text(R"( {"type": "MultiPolygon", "coordinates": []} )"));
  REQUIRE(is_geojson_text(R"({"type": "LineString", "coordinates": [[0, 0], [1, 1]]})"));  // GeoJSON, of the wrong kind
  REQUIRE(is_geojson_text(R"({"type": "GeometryCollection", "geometries": []})"));
  REQUIRE(is_geojson_text(R"({"type": "Point", "coordinates": [0, 0]})"));
  // broken after the type: GeoJSON, so the GeoJSON reader names the fault
  REQUIRE(is_geojson_text(R"({"type": "Polygon", "coordinates": [[[1e309, 0]]]})"));

  REQUIRE_FALSE(is_geojson_text(R"({"start": [0, 0], "goal": [1, 1], "robot_radius": 0.1, "obstacles": []})"));
  REQUIRE_FALSE(is_geojson_text(R"({"obstacles": [{"type": "Polygon"}], "properties": {"type": "Feature"}})"));
  REQUIRE_FALSE(is_geojson_text(R"([{"type": "Polygon", "coordinates": []}])"));
  REQUIRE_FALSE(is_geojson_text(R"({"type": "Topology"})"));
  REQUIRE_FALSE(is_geojson_text(R"({"type": 3})"));
  REQUIRE_FALSE(is_geojson_text("POLYGON((0 0, 1 0, 1 1, 0 0))"));
  REQUIRE_FALSE(is_geojson_text("{ nope"));
  REQUIRE_FALSE(is_geojson_text(""));
  REQUIRE_FALSE(is_geojson_text(std::string("{\"type\": \"Poly\0gon\"}", 20)));
}
