#include "scenario_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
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
#include "psoplan/io/world_io.h"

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

Obstacle wkt_obstacle(const json& text, const std::string& file, const std::string& element,
                      std::vector<std::string>& warnings) {
  if (!text.is_string()) bad(file, element, "expected a WKT string, found " + std::string(text.type_name()));
  try {
    std::vector<std::string> ignored;
    Obstacle o = polygon_obstacle(parse_polygonal(text.get<std::string>(), &ignored), file + ": " + element);
    for (const std::string& w : ignored) warnings.push_back(file + ": " + element + ": " + w);
    return o;
  } catch (const WktError& e) {
    bad(file, element, e.what());
  }
}

Obstacle circle_obstacle(const json& value, const std::string& file, const std::string& element) {
  std::vector<double> c = numbers(value, 3, file, element);
  if (!(c[2] > 0)) bad(file, element, "radius must be > 0");
  Obstacle o;
  o.kind = Obstacle::Kind::circle;
  o.circle = {{c[0], c[1]}, c[2]};
  return o;
}

// `element` names the obstacle ("obstacles[3]"); its keys are "obstacles[3].motion[2]".
Motion motion_of(const json& value, const std::string& file, const std::string& element) {
  const std::string at = element + ".motion";
  if (!value.is_array()) bad(file, at, "expected a list of [t, dx, dy], found " + std::string(value.type_name()));
  Motion motion;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string key = at + "[" + std::to_string(i) + "]";
    if (!value[i].is_array() || value[i].size() != 3) bad(file, key, "expected [t, dx, dy] (an array of 3 numbers)");
    const std::vector<double> k = numbers(value[i], 3, file, key);
    motion.push_back({k[0], k[1], k[2]});
  }
  // motion_fault names the key as "motion[2]: ..." (empty, not finite, times not increasing)
  if (const std::string fault = motion_fault(motion); !fault.empty()) throw InputError(file + ": " + element + "." + fault);
  return motion;
}

// An obstacle as the list holds it: its shape, its motion when it moves, its "name" if given.
struct ObstacleItem {
  Obstacle shape;
  std::optional<Motion> motion;
  std::string name;
};

std::string obstacle_name(const json& value, const std::string& file, const std::string& element) {
  if (!value.is_string() || value.get<std::string>().empty())
    bad(file, element, "expected a non-empty string, found " +
                           std::string(value.is_string() ? "\"\"" : value.type_name()));
  return value.get<std::string>();
}

// A WKT string, or an object: {"wkt": ...} or {"circle": [x, y, R]}, either with a "motion"
// and a "name".
ObstacleItem obstacle_item(const json& item, const std::string& file, const std::string& element,
                           std::vector<std::string>& warnings) {
  if (item.is_string()) return {wkt_obstacle(item, file, element, warnings), std::nullopt, ""};
  if (!item.is_object()) bad(file, element, "expected a WKT string or {\"circle\": [x, y, R]}");
  static const std::vector<std::string> keys{"wkt", "circle", "motion", "name"};
  for (const auto& [key, value] : item.items())
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      bad(file, element, "unknown key \"" + key + "\"" + did_you_mean(key, keys) +
                             " (an obstacle object has \"wkt\" or \"circle\", \"motion\" if it moves, "
                             "and optionally \"name\")");
  const bool wkt = item.contains("wkt");
  if (wkt == item.contains("circle"))
    bad(file, element, wkt ? "has both \"wkt\" and \"circle\" (give one)" : "expected a WKT string or {\"circle\": [x, y, R]}");
  ObstacleItem o;
  o.shape = wkt ? wkt_obstacle(item["wkt"], file, element + ".wkt", warnings)
                : circle_obstacle(item["circle"], file, element + ".circle");
  if (item.contains("motion")) o.motion = motion_of(item["motion"], file, element);
  if (item.contains("name")) o.name = obstacle_name(item["name"], file, element + ".name");
  return o;
}

// True when the text begins with a WKT geometry keyword (a polygon file under a .json name).
bool starts_like_wkt(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  std::string word;
  for (std::size_t i = first; i < text.size() && std::isalpha(static_cast<unsigned char>(text[i])); ++i)
    word += static_cast<char>(std::toupper(static_cast<unsigned char>(text[i])));
  return word == "POLYGON" || word == "MULTIPOLYGON" || word == "GEOMETRYCOLLECTION";
}

void read_obstacles(const json& obstacles, const std::string& path, ScenarioFile& s);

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
  static const std::vector<std::string> known{"name", "start", "goal", "robot_radius", "robot_speed", "after_arrival", "bounds", "obstacles"};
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
  if (doc.contains("robot_speed")) s.robot_speed = finite_number(doc["robot_speed"], path, "robot_speed");
  if (doc.contains("after_arrival")) {
    const json& a = doc["after_arrival"];
    s.after_arrival = a.is_string() ? after_arrival_from(a.get<std::string>()) : std::nullopt;
    if (!s.after_arrival) bad(path, "after_arrival", "expected \"stay\" or \"leave\", found " + a.dump());
  }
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
  read_obstacles(doc["obstacles"], path, s);
  return s;
}

}  // namespace

namespace {
// The OGC geometry keywords: a string of an obstacles list that begins with one as a word is WKT
// (bad WKT is then named as such, not as a missing file).
const std::set<std::string> kWktGeometries{
    "POINT",        "LINESTRING",    "POLYGON",       "MULTIPOINT",   "MULTILINESTRING",   "MULTIPOLYGON",
    "GEOMETRYCOLLECTION", "CIRCULARSTRING", "COMPOUNDCURVE", "CURVEPOLYGON", "MULTICURVE", "MULTISURFACE",
    "TRIANGLE",     "TIN",           "POLYHEDRALSURFACE"};
}  // namespace

bool names_a_file(const std::string& text) {
  if (text.find('(') != std::string::npos) return false;
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return false;
  std::size_t end = first;
  while (end < text.size() && std::isalpha(static_cast<unsigned char>(text[end]))) ++end;
  const bool word_ends = end == text.size() || std::isspace(static_cast<unsigned char>(text[end]));
  std::string word = text.substr(first, end - first);
  for (char& c : word) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const char* tag : {"ZM", "Z", "M"})  // POLYGONZ, LINESTRINGM: the older tagged spellings
    if (word.size() > std::strlen(tag) && word.compare(word.size() - std::strlen(tag), std::string::npos, tag) == 0 &&
        kWktGeometries.count(word.substr(0, word.size() - std::strlen(tag))))
      word.resize(word.size() - std::strlen(tag));
  return !(word_ends && kWktGeometries.count(word));  // "POLYGON EMPTY", "LINESTRING EMPTY": WKT
}

namespace {

// A file a scenario names: relative to the scenario's folder.
std::string beside(const std::string& scenario, const std::string& name) {
  return (std::filesystem::path(scenario).parent_path() / name).lexically_normal().string();
}

// The static obstacles of a polygon or GeoJSON file the scenario names (relative to its
// folder), appended; a bad polygon is one line each, under the scenario and `element`.
void read_named_file(const std::string& name, const std::string& path, const std::string& element,
                     ScenarioFile& s) {
  const std::string file = beside(path, name);
  if (file == std::filesystem::path(path).lexically_normal().string())
    bad(path, element, "names the scenario itself");
  try {
    std::vector<Obstacle> obstacles = read_obstacle_file(file, &s.obstacle_names, &s.warnings);
    for (Obstacle& o : obstacles) s.obstacles.push_back(std::move(o));
  } catch (const InputError& e) {
    std::istringstream lines(e.what());
    std::string message;
    for (std::string line; std::getline(lines, line);)
      message += (message.empty() ? "" : "\n") + path + ": " + element + ": " + line;
    throw InputError(message);
  }
  s.named_files.push_back(file);
}

// The scenario's "obstacles": the name of a polygon file, or a list of items: WKT strings,
// names of polygon / GeoJSON files (static), and obstacle objects, static or moving.
void read_obstacles(const json& obstacles, const std::string& path, ScenarioFile& s) {
  if (obstacles.is_string()) {
    read_named_file(obstacles.get<std::string>(), path, "obstacles", s);
    s.obstacles_file = s.named_files.front();
    return;
  }
  if (!obstacles.is_array()) bad(path, "obstacles", "expected a list or the name of a polygon file");
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const std::string element = "obstacles[" + std::to_string(i) + "]";
    if (obstacles[i].is_string() && names_a_file(obstacles[i].get<std::string>())) {
      read_named_file(obstacles[i].get<std::string>(), path, element, s);
      continue;
    }
    ObstacleItem o = obstacle_item(obstacles[i], path, element, s.warnings);
    const std::string name = o.name.empty() ? element : o.name;
    if (o.motion) {
      s.moving.push_back({std::move(o.shape), std::move(*o.motion), name});
      s.moving_elements.push_back(element);
      continue;
    }
    s.obstacle_names.push_back(name);
    s.obstacles.push_back(std::move(o.shape));
  }
}

}  // namespace

std::vector<std::string> files_named_in(const std::string& path, const std::string& text) {
  const json doc = json::parse(text, nullptr, false);
  if (!doc.is_object() || !doc.contains("obstacles")) return {};
  const json& obstacles = doc["obstacles"];
  std::vector<std::string> names;
  if (obstacles.is_string()) names.push_back(obstacles.get<std::string>());
  if (obstacles.is_array())
    for (const json& item : obstacles)
      if (item.is_string() && names_a_file(item.get<std::string>())) names.push_back(item.get<std::string>());
  std::vector<std::string> files;
  for (const std::string& name : names)
    files.push_back(beside(path, name));
  return files;
}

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
