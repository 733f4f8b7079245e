#include "psoplan/io/obstacle_file.h"

#include <cctype>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "psoplan/io/errors.h"
#include "psoplan/io/files.h"
#include "psoplan/io/geojson.h"
#include "psoplan/io/json_text.h"
#include "psoplan/io/wkt.h"

namespace psoplan {

FileKind kind_from_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".json") return FileKind::json;
  if (ext == ".geojson") return FileKind::geojson;
  if (ext == ".wkt") return FileKind::wkt;
  if (ext == ".csv") return FileKind::csv;
  return FileKind::other;
}

bool starts_like_json(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string::npos && (text[first] == '{' || text[first] == '[');
}

std::vector<Obstacle> read_obstacle_file(const std::string& path, std::vector<std::string>* names,
                                         std::vector<std::string>* warnings) {
  return parse_obstacle_file(path, read_text_file(path), names, warnings);
}

std::vector<Obstacle> parse_obstacle_file(const std::string& path, const std::string& text,
                                          std::vector<std::string>* names,
                                          std::vector<std::string>* warnings) {
  const FileKind kind = kind_from_extension(path);
  const bool json = starts_like_json(text);
  if (kind == FileKind::csv)
    throw InputError(path + ": a queries CSV is not an obstacle file (give it to psoplan batch)");
  if (kind == FileKind::wkt && json)
    throw InputError(path + ": the file is named .wkt but holds JSON (name a GeoJSON file .geojson, a scenario .json)");
  // a .geojson file that breaks as JSON: the GeoJSON reader names the break
  if (kind == FileKind::geojson && json && !nlohmann::json::accept(text))
    return parse_geojson_obstacles(path, text, names, warnings);
  if (kind == FileKind::geojson || kind == FileKind::json || json) {
    if (!is_geojson_text(text)) {
      if (kind == FileKind::geojson || !json)
        throw InputError(path + ": not GeoJSON (expected a FeatureCollection, Feature, Polygon or MultiPolygon object)");
      throw InputError(path + ": not an obstacle file: JSON that is not GeoJSON (a scenario cannot name another scenario)");
    }
    return parse_geojson_obstacles(path, text, names, warnings);
  }
  return parse_polygon_file(path, text, names, warnings);
}

}  // namespace psoplan
