#include "scenario_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "psoplan/geometry/polygon_validity.h"
#include "psoplan/geometry/world.h"
#include "psoplan/io/errors.h"
#include "psoplan/io/files.h"
#include "psoplan/io/geojson.h"
#include "psoplan/io/json_text.h"
#include "psoplan/io/obstacle_file.h"
#include "psoplan/io/suggest.h"
#include "psoplan/io/wkt.h"

namespace psoplan {
namespace {
using nlohmann::json;

[[noreturn]] void bad(const std::string& file, const std::string& element, const std::string& fault) {
  throw InputError(file + ": " + element + ": " + fault);
}

double finite_number(const json& v, const std::string& file, const std::string& element) {
  if (!v.is_number()) bad(file, element, "expected a number, found " + std::string(v.type_name()));
  double d = v.get<double>();
  if (!std::isfinite(d)) bad(file, element, "number is not finite");
  if (!acceptable_magnitude(d)) bad(file, element, "number is larger in magnitude than 1e150");
  return d;
}

std::vector<double> numbers(const json& v, std::size_t count, const std::string& file,
                            const std::string& element) {
  if (!v.is_array() || v.size() != count)
    bad(file, element, "expected an array of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i)
    out.push_back(finite_number(v[i], file, element + "[" + std::to_string(i) + "]"));
  return out;
}

Point point(const json& v, const std::string& file, const std::string& element) {
  std::vector<double> xy = numbers(v, 2, file, element);
  return {xy[0], xy[1]};
}

Obstacle obstacle_item(const json& item, const std::string& file, const std::string& element,
                       std::vector<std::string>& warnings) {
  if (item.is_string()) {
    try {
      std::vector<std::string> ignored;
      Obstacle o = polygon_obstacle(parse_polygonal(item.get<std::string>(), &ignored), file + ": " + element);
      for (const std::string& w : ignored) warnings.push_back(file + ": " + element + ": " + w);
      return o;
    } catch (const WktError& e) {
      bad(file, element, e.what());
    }
  }
  if (item.is_object() && item.size() == 1 && item.contains("circle")) {
    std::vector<double> c = numbers(item["circle"], 3, file, element + ".circle");
    if (!(c[2] > 0)) bad(file, element + ".circle", "radius must be > 0");
    Obstacle o;
    o.kind = Obstacle::Kind::circle;
    o.circle = {{c[0], c[1]}, c[2]};
    return o;
  }
  bad(file, element, "expected a WKT string or {\"circle\": [x, y, R]}");
}

// True when the text begins with a WKT geometry keyword (a polygon file under a .json name).
bool starts_like_wkt(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  std::string word;
  for (std::size_t i = first; i < text.size() && std::isalpha(static_cast<unsigned char>(text[i])); ++i)
    word += static_cast<char>(std::toupper(static_cast<unsigned char>(text[i])));
  return word == "POLYGON" || word == "MULTIPOLYGON" || word == "GEOMETRYCOLLECTION";
}

ScenarioFile from_json(const std::string& path, const std::string& text) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // parse errors, and numbers that overflow a double
    std::string what = e.what();
    throw InputError(path + ": not valid JSON: " + what.substr(what.find(']') + 2) +
                     (starts_like_wkt(text) ? " (the file holds WKT: name a polygon file .wkt)" : ""));
  }
  if (!doc.is_object()) bad(path, "top level", "expected a JSON object");
  static const std::vector<std::string> known{"name", "start", "goal", "robot_radius", "bounds", "obstacles"};
  ScenarioFile s;
  for (const auto& [key, value] : doc.items())
    if (std::find(known.begin(), known.end(), key) == known.end())
      s.warnings.push_back(path + ": unknown field \"" + key + "\" ignored" + did_you_mean(key, known));
  s.source = path;
  s.name = std::filesystem::path(path).stem().string();
  if (doc.contains("name")) {
    if (!doc["name"].is_string()) bad(path, "name", "expected a string");
    s.name = doc["name"].get<std::string>();
  }
  if (doc.contains("start")) s.start = point(doc["start"], path, "start");
  if (doc.contains("goal")) s.goal = point(doc["goal"], path, "goal");
  if (doc.contains("robot_radius")) s.robot_radius = finite_number(doc["robot_radius"], path, "robot_radius");
  if (doc.contains("bounds")) {
    std::vector<double> b = numbers(doc["bounds"], 4, path, "bounds");
    if (!(b[0] < b[2] && b[1] < b[3])) bad(path, "bounds", "expected [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax");
    s.bounds = Box{b[0], b[1], b[2], b[3]};
  }
  // Without the field a typo ("obstacle") or a foreign file would plan through every wall.
  if (!doc.contains("obstacles")) {
    for (const auto& [key, value] : doc.items())
      if (closest_match(key, known) == "obstacles")
        bad(path, "obstacles", "missing (found \"" + key + "\": did you mean \"obstacles\"?)");
    bad(path, "obstacles", "missing (write \"obstacles\": [] for a scene without obstacles)");
  }
  const json& obstacles = doc["obstacles"];
  if (obstacles.is_string()) {
    std::filesystem::path file = std::filesystem::path(path).parent_path() / obstacles.get<std::string>();
    try {
      s.obstacles_file = file.lexically_normal().string();
      s.obstacles = read_obstacle_file(s.obstacles_file, &s.obstacle_names, &s.warnings);
    } catch (const InputError& e) {  // one line per bad polygon, each under this scenario
      std::istringstream lines(e.what());
      std::string message;
      for (std::string line; std::getline(lines, line);)
        message += (message.empty() ? "" : "\n") + path + ": obstacles: " + line;
      throw InputError(message);
    }
    return s;
  }
  if (!obstacles.is_array()) bad(path, "obstacles", "expected a list or the name of a polygon file");
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    s.obstacle_names.push_back("obstacles[" + std::to_string(i) + "]");
    s.obstacles.push_back(obstacle_item(obstacles[i], path, s.obstacle_names.back(), s.warnings));
  }
  return s;
}

}  // namespace

ScenarioFile parse_scenario_file(const std::string& path, const std::string& text) {
  std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) throw InputError(path + ": file is empty");
  if (text.find('\0') != std::string::npos)
    throw InputError(path + ": contains a NUL byte at offset " + std::to_string(text.find('\0')) + " (not a text file)");
  const FileKind kind = kind_from_extension(path);
  if (kind == FileKind::csv)
    throw InputError(path + ": a queries CSV holds many queries: plan them with psoplan batch");
  // A .json file is a scenario (or GeoJSON) whatever it starts with: "not valid JSON" says
  // more than a WKT error. A .wkt or .geojson file, or one that is not JSON, is obstacles only.
  const bool json_text = starts_like_json(text);
  const bool obstacles_only = kind == FileKind::wkt || kind == FileKind::geojson ||
                              (kind != FileKind::json && !json_text) || is_geojson_text(text);
  if (!obstacles_only) return from_json(path, text);
  ScenarioFile s;
  s.source = path;
  s.name = std::filesystem::path(path).stem().string();
  s.obstacles_file = path;
  s.obstacles = parse_obstacle_file(path, text, &s.obstacle_names, &s.warnings);
  return s;
}

}  // namespace psoplan
