#pragma once
// A strict WKT reader for the geometries psoplan uses, and round-trip exact writers.
// Coordinates are read to the nearest double and written with %.17g, which reads back equal.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "psoplan/geometry/primitives.h"

namespace psoplan {

struct WktError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One POLYGON or MULTIPOLYGON (rings as written: closure checked, then dropped; not yet
// normalised). GEOMETRYCOLLECTION is rejected here; see parse_polygon_collection.
std::vector<Polygon> parse_polygonal(std::string_view text);
// A GEOMETRYCOLLECTION of POLYGON/MULTIPOLYGON members, one member per entry.
std::vector<std::vector<Polygon>> parse_polygon_collection(std::string_view text);
// One LINESTRING with at least two points.
std::vector<Point> parse_linestring(std::string_view text);

std::string format_linestring(const std::vector<Point>& path);
std::string format_multipolygon(const std::vector<Polygon>& polygons);

// Normalises every member and checks them together (see multipolygon_fault); throws
// InputError("<where>: <fault>").
Obstacle polygon_obstacle(std::vector<Polygon> polygons, const std::string& where);

// A polygon file: one POLYGON or MULTIPOLYGON per non-blank line, or one GEOMETRYCOLLECTION.
// Each line (member) is one obstacle, validated and normalised. Throws InputError
// "<path>:<line>: <fault>" (or "<path>: member <i>: <fault>").
// `names` (optional) receives "<path>:<line>" (or "<path> member <i>") per obstacle.
std::vector<Obstacle> read_polygon_file(const std::string& path,
                                        std::vector<std::string>* names = nullptr);
// A path file holding one LINESTRING. Throws InputError.
std::vector<Point> read_path_file(const std::string& path);

// The same two readers on text already read; `path` only names it in messages (fuzzers, tests).
std::vector<Obstacle> parse_polygon_file(const std::string& path, const std::string& text,
                                         std::vector<std::string>* names = nullptr);
std::vector<Point> parse_path_file(const std::string& path, const std::string& text);

}  // namespace psoplan
