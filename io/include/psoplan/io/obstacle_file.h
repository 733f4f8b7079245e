#pragma once
// An obstacle file: a WKT polygon file or a GeoJSON file, told apart by content and checked
// against its extension (a file whose content contradicts its name is an error that says so).
#include <string>
#include <vector>

#include "psoplan/geometry/primitives.h"

namespace psoplan {

enum class FileKind { json, geojson, wkt, csv, other };

// What the extension promises: .json, .geojson, .wkt, .csv (case-insensitive), else other.
FileKind kind_from_extension(const std::string& path);

// The obstacles of a polygon file (WKT) or a GeoJSON file. .geojson must hold GeoJSON; .wkt
// must not hold JSON; .json must be GeoJSON here (a scenario is not an obstacle file); other
// names are read by content. Throws InputError; `names` receives one name per obstacle and
// `warnings` what was read but ignored (z coordinates, a GeoJSON crs).
std::vector<Obstacle> read_obstacle_file(const std::string& path, std::vector<std::string>* names,
                                         std::vector<std::string>* warnings);
std::vector<Obstacle> parse_obstacle_file(const std::string& path, const std::string& text,
                                          std::vector<std::string>* names,
                                          std::vector<std::string>* warnings);

}  // namespace psoplan
