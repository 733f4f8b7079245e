#pragma once
// A strict WKT reader for the geometries psoplan uses, and round-trip exact writers.
// Coordinates are read to the nearest double and written with %.17g, which reads back equal.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "psoplan/geometry/motion.h"
#include "psoplan/geometry/primitives.h"

namespace psoplan {

struct WktError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Z, M and ZM geometry ("POLYGON Z (...)", EWKT's "POLYGONZ (...)", or untagged with 3 or 4
// values per point as old PostGIS/OGR write it) is read as its x and y: psoplan plans in 2-D.
// The tag fixes the values per point (Z, M: 3; ZM: 4); untagged, the first point does. The
// other values must still be finite. What was ignored is reported as ONE line appended to
// `warnings` (when given) per call, e.g. "z coordinates ignored (POLYGON Z): psoplan plans in
// 2-D"; the file readers prefix "<path>: " and say on which lines.

// One POLYGON or MULTIPOLYGON (rings as written: closure checked, then dropped; not yet
// normalised). GEOMETRYCOLLECTION is rejected here; see parse_polygon_collection.
std::vector<Polygon> parse_polygonal(std::string_view text,
                                     std::vector<std::string>* warnings = nullptr);
// A GEOMETRYCOLLECTION of POLYGON/MULTIPOLYGON members, one member per entry. A member without
// a tag takes the collection's; one with a different tag is an error.
std::vector<std::vector<Polygon>> parse_polygon_collection(std::string_view text,
                                                           std::vector<std::string>* warnings = nullptr);
// One LINESTRING with at least two points.
std::vector<Point> parse_linestring(std::string_view text, std::vector<std::string>* warnings = nullptr);

std::string format_linestring(const std::vector<Point>& path);
// A timed path (motion.h) as LINESTRING M (x y t, ...), the OGC measure coordinate holding the
// time; every number %.17g (reads back bit for bit).
std::string format_timed_linestring(const TimedPath& path);
// One LINESTRING M (or EWKT's LINESTRINGM) with at least two points: its m values are the
// times, finite and within 1e150 like the coordinates (their order is the validator's to
// judge). Anything else, a LINESTRING without M included, is a WktError.
TimedPath parse_timed_linestring(std::string_view text);
// Whether the text's geometry is a LINESTRING M, from its keyword and tag alone: which reader
// a path file needs (parse_timed_path_file, or parse_curve_file for any other path).
bool is_timed_path_text(std::string_view text);
// A curve with arcs as COMPOUNDCURVE((x y, x y), CIRCULARSTRING(x y, x y, x y), ...): runs of
// straight segments as "(...)" members, runs of arcs as CIRCULARSTRING members; one without
// arcs as LINESTRING. Throws std::invalid_argument for a curve with a bad arc (curve_fault).
std::string format_curve(const CurvedPath& path);
std::string format_multipolygon(const std::vector<Polygon>& polygons);
// Curve polygons as ISO SQL/MM WKT, as PostGIS and GDAL read it: MULTISURFACE(CURVEPOLYGON(
// COMPOUNDCURVE((x y, x y), CIRCULARSTRING(x y, x y, x y), ...), <holes>), ...), each ring a
// COMPOUNDCURVE of straight runs and arc runs; "MULTISURFACE EMPTY" for none. 17 digits.
std::string format_curve_polygons(const std::vector<CurvePolygon>& polygons);

// Normalises every member and checks them together (see multipolygon_fault); throws
// InputError("<where>: <fault>").
Obstacle polygon_obstacle(std::vector<Polygon> polygons, const std::string& where);

// The faults of one input file, gathered so that one run shows them all rather than one per
// run: the first 20 lines as given, then "<path>: ... and N more bad polygons".
class FaultList {
 public:
  static constexpr std::size_t kListed = 20;
  explicit FaultList(std::string path) : path_(std::move(path)) {}
  void add(std::string fault);
  bool empty() const { return listed_.empty(); }
  // When any fault was added: throws one InputError whose what() is the lines joined by '\n'.
  void throw_if_any() const;

 private:
  std::string path_;
  std::vector<std::string> listed_;
  std::size_t more_ = 0;
};

// A polygon file: one POLYGON or MULTIPOLYGON per line, or one GEOMETRYCOLLECTION; blank lines
// and lines whose first non-blank character is '#' (comments) are skipped, and still counted.
// Each line (member) is one obstacle, validated and normalised. Every bad polygon is reported:
// throws one InputError whose what() has one line per fault, "<path>:<line>: obstacle <k>:
// <fault>" (or "<path>: obstacle <k>: <fault>" for a member), k counting bad polygons too;
// see FaultList. A GEOMETRYCOLLECTION that does not parse stops at its first syntax error.
// `names` (optional) receives "<path>:<line>" (or "<path> member <i>") per obstacle;
// `warnings` (optional) at most one line, "<path>: z coordinates ignored (POLYGON Z at line 3
// and 11 more lines): psoplan plans in 2-D". Both are only written when the file reads.
std::vector<Obstacle> read_polygon_file(const std::string& path,
                                        std::vector<std::string>* names = nullptr,
                                        std::vector<std::string>* warnings = nullptr);
// A path file holding one LINESTRING. Throws InputError; `warnings` as for polygon files.
std::vector<Point> read_path_file(const std::string& path, std::vector<std::string>* warnings = nullptr);

// A path file holding one LINESTRING M: a timed path. Throws InputError "<path>: <fault>".
TimedPath read_timed_path_file(const std::string& path);
TimedPath parse_timed_path_file(const std::string& path, const std::string& text);

// A path file holding a LINESTRING, a CIRCULARSTRING (an odd number >= 3 of points) or a
// COMPOUNDCURVE of "(...)" and CIRCULARSTRING(...) members, each starting exactly where the
// one before ends. An arc through repeated or collinear points is an error,
// "<path>: piece N: <fault>". Throws InputError; `warnings` as for polygon files.
CurvedPath read_curve_file(const std::string& path, std::vector<std::string>* warnings = nullptr);
CurvedPath parse_curve_file(const std::string& path, const std::string& text,
                            std::vector<std::string>* warnings = nullptr);

// The same two readers on text already read; `path` only names it in messages (fuzzers, tests).
std::vector<Obstacle> parse_polygon_file(const std::string& path, const std::string& text,
                                         std::vector<std::string>* names = nullptr,
                                         std::vector<std::string>* warnings = nullptr);
std::vector<Point> parse_path_file(const std::string& path, const std::string& text,
                                   std::vector<std::string>* warnings = nullptr);

}  // namespace psoplan
