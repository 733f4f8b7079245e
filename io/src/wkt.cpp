#include "psoplan/io/wkt.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "psoplan/geometry/polygon_validity.h"
#include "psoplan/io/errors.h"
#include "psoplan/io/files.h"

namespace psoplan {
namespace {

// A hand-written recursive-descent reader: CGAL's and Boost's WKT readers crash or loop on
// some malformed input, and accept NaN and unclosed rings silently.
class Reader {
 public:
  explicit Reader(std::string_view text) : s_(text) {}

  std::string keyword() {
    skip_space();
    std::size_t b = i_;
    while (i_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_]))) ++i_;
    if (b == i_) fail("expected a geometry keyword");
    std::string w(s_.substr(b, i_ - b));
    for (char& c : w) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return w;
  }

  void expect(char c) {
    skip_space();
    if (i_ >= s_.size() || s_[i_] != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }

  bool accept(char c) {
    skip_space();
    if (i_ < s_.size() && s_[i_] == c) return ++i_, true;
    return false;
  }

  bool peek_empty() {
    skip_space();
    std::size_t save = i_;
    if (i_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_]))) {
      if (keyword() == "EMPTY") return true;
    }
    i_ = save;
    return false;
  }

  double number() {
    skip_space();
    std::size_t b = i_;
    if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
    std::size_t digits = 0;
    while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_, ++digits;
    if (i_ < s_.size() && s_[i_] == '.') {
      ++i_;
      while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_, ++digits;
    }
    if (digits > 0 && i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      ++i_;
      if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
      std::size_t e = i_;
      while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
      if (e == i_) fail("malformed number");
    }
    if (digits == 0) {
      std::size_t e = i_;
      while (e < s_.size() && std::isalnum(static_cast<unsigned char>(s_[e]))) ++e;
      if (e > i_) fail("coordinate '" + std::string(s_.substr(b, e - b)) + "' is not a finite number");
      fail("expected a coordinate");
    }
    std::string token(s_.substr(b, i_ - b));
    errno = 0;
    double v = std::strtod(token.c_str(), nullptr);
    if (!std::isfinite(v)) fail("coordinate " + token + " is not a finite double");
    if (!acceptable_magnitude(v)) fail("coordinate " + token + " is larger in magnitude than 1e150");
    return v;
  }

  Point point() {
    Point p;
    p.x = number();
    p.y = number();
    return p;
  }

  // "(x y, x y, ...)"; a ring must be closed.
  std::vector<Point> point_list() {
    expect('(');
    std::vector<Point> pts{point()};
    while (accept(',')) pts.push_back(point());
    expect(')');
    return pts;
  }

  Ring ring() {
    std::size_t at = i_;
    std::vector<Point> pts = point_list();
    if (pts.front() != pts.back()) fail_at(at, "ring is not closed (first point differs from last)");
    pts.pop_back();
    return pts;
  }

  Polygon polygon_body() {
    if (peek_empty()) fail("empty polygon");
    expect('(');
    Polygon p;
    p.outer = ring();
    while (accept(',')) p.holes.push_back(ring());
    expect(')');
    return p;
  }

  std::vector<Polygon> polygonal(const std::string& kw) {
    if (kw == "POLYGON") return {polygon_body()};
    if (kw != "MULTIPOLYGON") fail("expected POLYGON or MULTIPOLYGON, found " + kw);
    if (peek_empty()) fail("empty multipolygon");
    expect('(');
    std::vector<Polygon> ps{polygon_body()};
    while (accept(',')) ps.push_back(polygon_body());
    expect(')');
    return ps;
  }

  void end() {
    skip_space();
    if (i_ < s_.size()) fail("unexpected text after the geometry");
  }

  [[noreturn]] void fail(const std::string& what) const { fail_at(i_, what); }
  [[noreturn]] void fail_at(std::size_t at, const std::string& what) const {
    throw WktError(what + " (at character " + std::to_string(at + 1) + ")");
  }

 private:
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  std::string_view s_;
  std::size_t i_ = 0;
};

std::string format_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void format_ring(std::ostringstream& o, const Ring& ring) {
  o << '(';
  for (std::size_t i = 0; i <= ring.size(); ++i) {
    const Point p = ring[i % ring.size()];
    o << (i ? ", " : "") << format_number(p.x) << ' ' << format_number(p.y);
  }
  o << ')';
}

}  // namespace

Obstacle polygon_obstacle(std::vector<Polygon> polygons, const std::string& where) {
  for (std::size_t j = 0; j < polygons.size(); ++j) {
    std::string fault = normalise_polygon(polygons[j]);
    if (!fault.empty())
      throw InputError(where + (polygons.size() > 1 ? ": polygon " + std::to_string(j) : "") +
                       ": " + fault);
  }
  std::string fault = multipolygon_fault(polygons);
  if (!fault.empty()) throw InputError(where + ": " + fault);
  Obstacle o;
  o.kind = Obstacle::Kind::polygons;
  o.polygons = std::move(polygons);
  return o;
}

std::vector<Polygon> parse_polygonal(std::string_view text) {
  Reader r(text);
  std::vector<Polygon> ps = r.polygonal(r.keyword());
  r.end();
  return ps;
}

std::vector<std::vector<Polygon>> parse_polygon_collection(std::string_view text) {
  Reader r(text);
  if (r.keyword() != "GEOMETRYCOLLECTION") r.fail_at(0, "expected GEOMETRYCOLLECTION");
  std::vector<std::vector<Polygon>> members;
  if (r.peek_empty()) return members;
  r.expect('(');
  do members.push_back(r.polygonal(r.keyword()));
  while (r.accept(','));
  r.expect(')');
  r.end();
  return members;
}

std::vector<Point> parse_linestring(std::string_view text) {
  Reader r(text);
  std::string kw = r.keyword();
  if (kw != "LINESTRING") r.fail_at(0, "expected LINESTRING, found " + kw);
  if (r.peek_empty()) r.fail("empty linestring");
  std::vector<Point> pts = r.point_list();
  r.end();
  if (pts.size() < 2) r.fail_at(0, "a path needs at least 2 points");
  return pts;
}

std::string format_linestring(const std::vector<Point>& path) {
  std::ostringstream o;
  o << "LINESTRING(";
  for (std::size_t i = 0; i < path.size(); ++i)
    o << (i ? ", " : "") << format_number(path[i].x) << ' ' << format_number(path[i].y);
  o << ")\n";
  return o.str();
}

std::string format_multipolygon(const std::vector<Polygon>& polygons) {
  std::ostringstream o;
  if (polygons.empty()) return "MULTIPOLYGON EMPTY\n";
  o << "MULTIPOLYGON(";
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    o << (i ? ", " : "") << '(';
    format_ring(o, polygons[i].outer);
    for (const Ring& h : polygons[i].holes) o << ", ", format_ring(o, h);
    o << ')';
  }
  o << ")\n";
  return o.str();
}

std::vector<Obstacle> read_polygon_file(const std::string& path, std::vector<std::string>* names) {
  return parse_polygon_file(path, read_text_file(path), names);
}

std::vector<Obstacle> parse_polygon_file(const std::string& path, const std::string& text,
                                         std::vector<std::string>* names) {
  std::vector<Obstacle> obstacles;
  std::size_t first = text.find_first_not_of(" \t\r\n");
  auto starts_collection = [&] {
    static const std::string kw = "GEOMETRYCOLLECTION";
    if (first == std::string::npos || text.size() < first + kw.size()) return false;
    for (std::size_t i = 0; i < kw.size(); ++i)
      if (std::toupper(static_cast<unsigned char>(text[first + i])) != kw[i]) return false;
    return true;
  };
  if (starts_collection()) {
    std::vector<std::vector<Polygon>> members;
    try {
      members = parse_polygon_collection(text);
    } catch (const WktError& e) {
      throw InputError(path + ": " + e.what());
    }
    for (std::size_t i = 0; i < members.size(); ++i) {
      obstacles.push_back(polygon_obstacle(members[i], path + ": obstacle " + std::to_string(i)));
      if (names) names->push_back(path + " member " + std::to_string(i));
    }
    return obstacles;
  }
  std::istringstream lines(text);
  std::string line;
  for (std::size_t number = 1; std::getline(lines, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = path + ":" + std::to_string(number) + ": obstacle " +
                              std::to_string(obstacles.size());
    try {
      obstacles.push_back(polygon_obstacle(parse_polygonal(line), where));
      if (names) names->push_back(path + ":" + std::to_string(number));
    } catch (const WktError& e) {
      throw InputError(where + ": " + e.what());
    }
  }
  if (obstacles.empty() && first != std::string::npos)
    throw InputError(path + ": no polygons found");
  if (first == std::string::npos) throw InputError(path + ": file is empty");
  return obstacles;
}

std::vector<Point> read_path_file(const std::string& path) {
  return parse_path_file(path, read_text_file(path));
}

std::vector<Point> parse_path_file(const std::string& path, const std::string& text) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(path + ": file is empty");
  try {
    return parse_linestring(text);
  } catch (const WktError& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace psoplan
