// Fuzz target: the WKT readers (paths, curves, polygons, collections, polygon files). Errors must be
// WktError/InputError; a path that reads must write back and read again bit for bit.
#include <cstddef>
#include <cstdint>
#include <string>

#include "psoplan/io.h"

using namespace psoplan;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<Point> path = parse_path_file("fuzz.wkt", text);
    if (parse_linestring(format_linestring(path)) != path) __builtin_trap();  // round trip
  } catch (const InputError&) {
  } catch (const WktError&) {
  }
  try {  // curves too: a curve that reads writes back and reads again, vertex for vertex
    const CurvedPath curve = parse_curve_file("fuzz.wkt", text);
    const CurvedPath again = parse_curve_file("fuzz.wkt", format_curve(curve));
    if (again.size() != curve.size()) __builtin_trap();
    for (std::size_t i = 0; i < curve.size(); ++i)
      if (again[i].p != curve[i].p || again[i].arc_middle != curve[i].arc_middle) __builtin_trap();
  } catch (const InputError&) {
  }
  try {
    (void)parse_polygon_file("fuzz.wkt", text);
  } catch (const InputError&) {
  }
  try {
    std::vector<Polygon> polygons = parse_polygonal(text);
    (void)polygon_obstacle(polygons, "fuzz");
  } catch (const InputError&) {
  } catch (const WktError&) {
  }
  return 0;
}
