#pragma once
// GeoJSON (RFC 7946) obstacles. Each Polygon or MultiPolygon is one obstacle, checked as the
// same WKT POLYGON or MULTIPOLYGON would be (see polygon_obstacle in wkt.h). Coordinates are
// taken as plane x, y as written; an elevation (a position's further values) is ignored.
#include <string>
#include <vector>

#include "psoplan/geometry/primitives.h"

namespace psoplan {

// True when the text is a JSON object whose "type" is a GeoJSON object type (FeatureCollection,
// Feature, or a geometry type, including those that are not obstacles), so that a GeoJSON file
// of the wrong kind gets a GeoJSON message rather than a scenario's. Also true when the text
// breaks as JSON (a syntax error, a number beyond a double) after such a top-level "type" has
// been read: the GeoJSON reader then names the break. Never throws.
bool is_geojson_text(const std::string& text);

// A FeatureCollection of Polygon / MultiPolygon features, one Feature, or one bare Polygon or
// MultiPolygon geometry. Throws InputError; its what() has one line per bad feature,
// "<path>: features[3]: <fault>" (up to 20, then "<path>: ... and N more bad polygons"; see
// FaultList in wkt.h). `names` (optional) receives "<path> features[<i>]" per obstacle, or
// "<path>" for a lone Feature or geometry; `warnings` (optional) one line when elevations were
// ignored and one when a "crs" member was. Both are only written when the file reads.
std::vector<Obstacle> parse_geojson_obstacles(const std::string& path, const std::string& text,
                                              std::vector<std::string>* names = nullptr,
                                              std::vector<std::string>* warnings = nullptr);
// The same on the file at `path` (read with read_text_file).
std::vector<Obstacle> read_geojson_obstacles(const std::string& path,
                                             std::vector<std::string>* names = nullptr,
                                             std::vector<std::string>* warnings = nullptr);

}  // namespace psoplan
