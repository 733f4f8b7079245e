#include "psoplan/io/geojson.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>

#include "psoplan/io/errors.h"
#include "psoplan/io/files.h"
#include "psoplan/io/wkt.h"

namespace psoplan {
namespace {
using nlohmann::json;

bool is_geometry_type(const std::string& t) {
  return t == "Polygon" || t == "MultiPolygon" || t == "Point" || t == "MultiPoint" ||
         t == "LineString" || t == "MultiLineString" || t == "GeometryCollection";
}

bool is_geojson_type(const std::string& t) {
  return t == "FeatureCollection" || t == "Feature" || is_geometry_type(t);
}

// Streams the JSON up to the top-level object's "type" string and stops there: the answer is
// known without building the document, and also when the text breaks further on.
class TopLevelType final : public nlohmann::json_sax<json> {
 public:
  bool object = false;
  std::string type;

  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool string(string_t& s) override {
    if (depth_ != 1 || key_ != "type") return true;
    type = s;
    return false;
  }
  bool start_object(std::size_t) override {
    object = object || depth_ == 0;
    return ++depth_, true;
  }
  bool key(string_t& k) override {
    if (depth_ == 1) key_ = k;
    return true;
  }
  bool end_object() override { return --depth_, true; }
  bool start_array(std::size_t) override { return ++depth_, true; }
  bool end_array() override { return --depth_, true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;
  }

 private:
  std::size_t depth_ = 0;
  std::string key_;  // the top-level object's member being read
};

[[noreturn]] void bad(const std::string& file, const std::string& element, const std::string& fault) {
  throw InputError(file + ": " + element + ": " + fault);
}

// A "type" from the file as a message shows it: a GeoJSON type as is; anything else quoted,
// escaped (it may hold a newline, and a message is one line) and cut short.
std::string shown_type(const std::string& t) {
  if (is_geojson_type(t)) return t;
  const std::string quoted = json(t).dump(-1, ' ', true);
  return quoted.size() > 40 ? quoted.substr(0, 36) + "...\"" : quoted;
}

std::string member(const std::string& element, const std::string& key) {
  return element.empty() ? key : element + "." + key;
}

std::string item(const std::string& element, std::size_t i) {
  return element + "[" + std::to_string(i) + "]";
}

// The "type" of what should be a GeoJSON object (`expected` says which kind, for messages).
std::string type_of(const json& o, const std::string& file, const std::string& element,
                    const std::string& expected) {
  if (!o.is_object()) bad(file, element, "expected " + expected + ", found " + o.type_name());
  const auto t = o.find("type");
  if (t == o.end()) bad(file, element, "missing \"type\"");
  if (!t->is_string()) bad(file, element, "\"type\" is not a string");
  return t->get<std::string>();
}

json parse_json(const std::string& path, const std::string& text) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // parse errors, and numbers that overflow a double
    const std::string what = e.what();
    throw InputError(path + ": not valid JSON: " + what.substr(what.find(']') + 2));
  }
}

// One GeoJSON file being read: what it gave so far, what was wrong, what was ignored.
struct GeoJsonFile {
  explicit GeoJsonFile(const std::string& p) : path(p), faults(p) {}
  std::string path;
  std::vector<Obstacle> obstacles;
  std::vector<std::string> names;
  FaultList faults;
  bool crs = false;
  bool elevation = false;           // in the obstacle being read
  std::string elevation_at;         // the first obstacle that had one
  std::size_t elevation_more = 0;   // further obstacles that had one

  // Reads one obstacle; a fault is kept for the report and the reading goes on.
  template <class Read>
  void add(const std::string& name, const std::string& label, Read read) {
    elevation = false;
    try {
      obstacles.push_back(read());
      names.push_back(name);
    } catch (const InputError& e) {
      faults.add(e.what());
      return;
    }
    if (elevation && elevation_at.empty()) elevation_at = label;
    else if (elevation) ++elevation_more;
  }

  // RFC 7946 dropped "crs"; an old file may still name one, which psoplan cannot apply.
  void note_crs(const json& object) { crs = crs || object.contains("crs"); }
};

double number(const json& v, const std::string& file, const std::string& element) {
  if (!v.is_number()) bad(file, element, "expected a number, found " + std::string(v.type_name()));
  const double d = v.get<double>();
  if (!std::isfinite(d)) bad(file, element, "number is not finite");
  return d;
}

// All the values of a position, elevation too (a ring's closure compares them all). x and y
// must be within 1e150, as everywhere in psoplan.
std::vector<double> position(const json& p, GeoJsonFile& f, const std::string& element) {
  if (!p.is_array() || p.size() < 2)
    bad(f.path, element, "expected a position [x, y] (an array of 2 or more numbers)");
  std::vector<double> values;
  for (std::size_t i = 0; i < p.size(); ++i) values.push_back(number(p[i], f.path, item(element, i)));
  for (std::size_t i = 0; i < 2; ++i)
    if (!acceptable_magnitude(values[i]))
      bad(f.path, item(element, i), "number is larger in magnitude than 1e150");
  f.elevation = f.elevation || values.size() > 2;
  return values;
}

// RFC 7946 3.1.6: 4 or more positions, the first and last identical; the closing position is
// dropped, as the WKT reader drops the closing point.
Ring ring(const json& r, GeoJsonFile& f, const std::string& element) {
  if (!r.is_array()) bad(f.path, element, "expected a linear ring (an array of positions)");
  if (r.size() < 4)
    bad(f.path, element, "ring has " + std::to_string(r.size()) +
                             " positions, at least 4 needed (the first repeated as the last)");
  const std::vector<double> first = position(r[0], f, item(element, 0));
  Ring points{{first[0], first[1]}};
  std::vector<double> p;
  for (std::size_t i = 1; i < r.size(); ++i) {
    p = position(r[i], f, item(element, i));
    points.push_back({p[0], p[1]});
  }
  if (p != first) bad(f.path, element, "ring is not closed (first position differs from last)");
  points.pop_back();
  return points;
}

Polygon polygon(const json& rings, GeoJsonFile& f, const std::string& element) {
  if (!rings.is_array()) bad(f.path, element, "expected an array of linear rings");
  if (rings.empty()) bad(f.path, element, "empty Polygon (no rings)");
  Polygon p;
  p.outer = ring(rings[0], f, item(element, 0));
  for (std::size_t i = 1; i < rings.size(); ++i) p.holes.push_back(ring(rings[i], f, item(element, i)));
  return p;
}

std::vector<Polygon> polygons(const json& g, const std::string& type, GeoJsonFile& f,
                              const std::string& element, const std::string& label) {
  const auto c = g.find("coordinates");
  if (c == g.end()) bad(f.path, element.empty() ? label : element, "missing \"coordinates\"");
  const std::string at = member(element, "coordinates");
  if (type == "Polygon") return {polygon(*c, f, at)};
  if (!c->is_array()) bad(f.path, at, "expected an array of polygons");
  if (c->empty()) bad(f.path, at, "empty MultiPolygon");
  std::vector<Polygon> ps;
  for (std::size_t i = 0; i < c->size(); ++i) ps.push_back(polygon((*c)[i], f, item(at, i)));
  return ps;
}

// `element`: where the geometry is ("features[3].geometry", "geometry", or "" at the top);
// `label`: the obstacle, as its faults are reported ("features[3]", "top level").
Obstacle geometry_obstacle(const json& g, GeoJsonFile& f, const std::string& element,
                           const std::string& label) {
  const std::string type = type_of(g, f.path, element.empty() ? label : element, "a geometry object");
  f.note_crs(g);
  if (type != "Polygon" && type != "MultiPolygon")
    bad(f.path, label, "geometry type " + shown_type(type) + " is not an obstacle (expected Polygon or MultiPolygon)");
  return polygon_obstacle(polygons(g, type, f, element, label), f.path + ": " + label);
}

// `element`: "features[3]", or "" for a Feature at the top.
Obstacle feature_obstacle(const json& feature, GeoJsonFile& f, const std::string& element) {
  const std::string label = element.empty() ? "top level" : element;
  const std::string type = type_of(feature, f.path, label, "a Feature object");
  if (type != "Feature") bad(f.path, label, "expected a Feature, found type " + shown_type(type));
  f.note_crs(feature);
  const auto g = feature.find("geometry");
  if (g == feature.end()) bad(f.path, label, "missing \"geometry\"");
  if (g->is_null()) bad(f.path, label, "geometry is null (a feature without a shape cannot be an obstacle)");
  return geometry_obstacle(*g, f, member(element, "geometry"), label);
}

void read_features(const json& doc, GeoJsonFile& f) {
  const auto features = doc.find("features");
  if (features == doc.end()) bad(f.path, "top level", "missing \"features\"");
  if (!features->is_array())
    bad(f.path, "features", "expected an array of Features, found " + std::string(features->type_name()));
  for (std::size_t i = 0; i < features->size(); ++i) {
    const std::string element = item("features", i);
    f.add(f.path + " " + element, element, [&] { return feature_obstacle((*features)[i], f, element); });
  }
}

void read_document(const json& doc, GeoJsonFile& f) {
  const std::string type = type_of(doc, f.path, "top level", "a GeoJSON object");
  f.note_crs(doc);
  if (type == "FeatureCollection") return read_features(doc, f);
  if (type == "Feature") return f.add(f.path, "top level", [&] { return feature_obstacle(doc, f, ""); });
  if (is_geometry_type(type))
    return f.add(f.path, "top level", [&] { return geometry_obstacle(doc, f, "", "top level"); });
  bad(f.path, "top level", "type " + shown_type(type) +
                               " is not a GeoJSON type (expected FeatureCollection, Feature, Polygon or MultiPolygon)");
}

void warn(const GeoJsonFile& f, std::vector<std::string>& warnings) {
  if (!f.elevation_at.empty()) {
    const std::size_t more = f.elevation_more;
    warnings.push_back(f.path + ": elevation values ignored (" + f.elevation_at +
                       (more ? " and " + std::to_string(more) + " more feature" + (more > 1 ? "s" : "") : "") +
                       "): psoplan plans in 2-D");
  }
  if (f.crs)
    warnings.push_back(f.path + ": \"crs\" member ignored: psoplan takes the coordinates as plane x, y, as written");
}

}  // namespace

bool is_geojson_text(const std::string& text) {
  TopLevelType sax;
  try {
    json::sax_parse(text, &sax);  // a parse error comes to sax.parse_error(), not as a throw
  } catch (const json::exception&) {  // the contract is never to throw, whatever the library does
  }
  return sax.object && is_geojson_type(sax.type);
}

std::vector<Obstacle> parse_geojson_obstacles(const std::string& path, const std::string& text,
                                              std::vector<std::string>* names,
                                              std::vector<std::string>* warnings) {
  GeoJsonFile f(path);
  read_document(parse_json(path, text), f);
  f.faults.throw_if_any();
  if (f.obstacles.empty()) throw InputError(path + ": no polygons found");
  if (names) names->insert(names->end(), f.names.begin(), f.names.end());
  if (warnings) warn(f, *warnings);
  return std::move(f.obstacles);
}

std::vector<Obstacle> read_geojson_obstacles(const std::string& path, std::vector<std::string>* names,
                                             std::vector<std::string>* warnings) {
  return parse_geojson_obstacles(path, read_text_file(path), names, warnings);
}

}  // namespace psoplan
