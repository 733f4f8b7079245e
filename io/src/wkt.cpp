#include "psoplan/io/wkt.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "psoplan/geometry/motion.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/polygon_validity.h"
#include "psoplan/io/errors.h"
#include "psoplan/io/files.h"

namespace psoplan {
namespace {

// A geometry keyword and its dimension tag: "POLYGON Z (...)", or EWKT's "POLYGONZ (...)".
struct Header {
  std::string kw;   // without the tag
  std::string tag;  // "", "Z", "M" or "ZM"
};

bool is_tag(const std::string& word) { return word == "Z" || word == "M" || word == "ZM"; }

// What a reading left out to stay in 2-D, gathered so that a call or a file warns once.
struct Dropped {
  bool z = false, m = false;
  std::string form;       // the first geometry that had them: "POLYGON Z", "POLYGON with 3 values per point"
  std::size_t first = 0;  // where it was: its line, or its member
  std::size_t more = 0;   // how many further lines or members had them

  void note(bool has_z, bool has_m, const std::string& geometry, std::size_t at) {
    if (!has_z && !has_m) return;
    if (form.empty()) form = geometry, first = at;
    else ++more;
    z = z || has_z;
    m = m || has_m;
  }
  void note(const Dropped& line, std::size_t number) {
    if (line.any()) note(line.z, line.m, line.form, number);
  }
  bool any() const { return !form.empty(); }
  // `unit`: "line" or "member" to say where; "" for a single geometry.
  std::string fault(const std::string& unit) const {
    std::string where = form;
    if (!unit.empty()) {
      where += (unit == "line" ? " at line " : " in member ") + std::to_string(first);
      if (more) where += " and " + std::to_string(more) + " more " + unit + (more > 1 ? "s" : "");
    }
    const char* what = z && m ? "z coordinates and m values" : z ? "z coordinates" : "m values";
    return std::string(what) + " ignored (" + where + "): psoplan plans in 2-D";
  }
};

// A point as read. z (0 when there is none) is kept only to check that a ring closes in 3-D
// too: a ring whose last point is above its first is not closed, whatever its shadow does.
// m (0 when there is none) is a timed path's time.
struct Vertex {
  Point p;
  double z = 0, m = 0;
};

std::vector<Point> points_of(const std::vector<Vertex>& vertices) {
  std::vector<Point> points;
  points.reserve(vertices.size());
  for (const Vertex& v : vertices) points.push_back(v.p);
  return points;
}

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

  // A keyword with its tag, if any. Only the keywords psoplan reads lose a glued-on tag, so an
  // unknown "POINTZ" is named as written in the error.
  Header header() {
    Header h{keyword(), ""};
    for (const char* name : {"MULTIPOLYGON", "POLYGON", "LINESTRING", "GEOMETRYCOLLECTION", "COMPOUNDCURVE", "CIRCULARSTRING"}) {
      const std::string base = name;
      if (h.kw.size() > base.size() && h.kw.compare(0, base.size(), base) == 0 && is_tag(h.kw.substr(base.size())))
        return {base, h.kw.substr(base.size())};
    }
    skip_space();
    const std::size_t save = i_;
    if (i_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_]))) {
      std::string word = keyword();
      if (is_tag(word)) return {h.kw, word};
    }
    i_ = save;  // "EMPTY", or not ours to read here
    return h;
  }

  // A collection member's header: without a tag it takes the collection's.
  Header member_header(const std::string& collection_tag) {
    Header h = header();
    if (h.tag.empty()) h.tag = collection_tag;
    else if (!collection_tag.empty() && h.tag != collection_tag)
      fail(h.kw + " " + h.tag + " member in a GEOMETRYCOLLECTION " + collection_tag);
    return h;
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

  // A number as written; `what` names it in messages. x and y must be within 1e150 as
  // everywhere in psoplan, a timed path's times within 1e300 as every time (motion.h); z and m,
  // which are dropped, need only be finite.
  enum class Limit { finite, coordinate, time };
  double number(const std::string& what, Limit limit) {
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
      if (e > i_) fail(what + " '" + std::string(s_.substr(b, e - b)) + "' is not a finite number");
      fail("expected a " + what);
    }
    std::string token(s_.substr(b, i_ - b));
    errno = 0;
    double v = std::strtod(token.c_str(), nullptr);
    if (!std::isfinite(v)) fail(what + " " + token + " is not a finite double");
    if (limit == Limit::coordinate && !acceptable_magnitude(v)) fail(what + " " + token + " is larger in magnitude than 1e150");
    if (limit == Limit::time && !acceptable_time(v)) fail(what + " " + token + " is larger in magnitude than 1e300");
    return v;
  }

  // "x y", then the z and/or m values the geometry's tag (or first point) says it has.
  Vertex point() {
    skip_space();
    const std::size_t at = i_;
    Vertex v;
    v.p.x = number("coordinate", Limit::coordinate);
    v.p.y = number("coordinate", Limit::coordinate);
    double extra[2] = {0, 0};
    std::size_t n = 2;
    for (; more_values(); ++n) {
      if (n == 4) fail_at(at, "point has more than 4 values (x y z m at most)");
      extra[n - 2] = timed_ ? number("time", Limit::time) : number(n == 2 && tag_ != "M" ? "z value" : "m value", Limit::finite);
    }
    check_value_count(n, at);
    if (has_z()) v.z = extra[0];
    if (has_m()) v.m = tag_ == "M" ? extra[0] : extra[1];
    return v;
  }

  // "(x y, x y, ...)"
  std::vector<Vertex> vertex_list() {
    expect('(');
    std::vector<Vertex> vs{point()};
    while (accept(',')) vs.push_back(point());
    expect(')');
    return vs;
  }

  // A ring must be closed.
  Ring ring() {
    std::size_t at = i_;
    std::vector<Vertex> vs = vertex_list();
    if (vs.front().p != vs.back().p) fail_at(at, "ring is not closed (first point differs from last)");
    if (vs.front().z != vs.back().z) fail_at(at, "ring is not closed (first point differs from last in z)");
    vs.pop_back();
    return points_of(vs);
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

  std::vector<Polygon> multipolygon_body() {
    if (peek_empty()) fail("empty multipolygon");
    expect('(');
    std::vector<Polygon> ps{polygon_body()};
    while (accept(',')) ps.push_back(polygon_body());
    expect(')');
    return ps;
  }

  std::vector<Polygon> polygonal(const Header& h) {
    begin(h);
    std::vector<Polygon> ps;
    if (h.kw == "POLYGON") ps.push_back(polygon_body());
    else if (h.kw == "MULTIPOLYGON") ps = multipolygon_body();
    else fail("expected POLYGON or MULTIPOLYGON, found " + h.kw);
    finish();
    return ps;
  }

  std::vector<Point> linestring(const Header& h) {
    if (h.kw != "LINESTRING") fail_at(0, "expected LINESTRING, found " + h.kw);
    begin(h);
    if (peek_empty()) fail("empty linestring");
    std::vector<Point> pts = points_of(vertex_list());
    finish();
    return pts;
  }

  // A LINESTRING M: its m values are the times (within 1e300: motion.h).
  TimedPath timed_linestring(const Header& h) {
    if (h.kw != "LINESTRING" || h.tag != "M")
      fail_at(0, "expected LINESTRING M (x y t, ...), found " + h.kw + (h.tag.empty() ? "" : " " + h.tag));
    begin(h);
    timed_ = true;
    if (peek_empty()) fail("empty linestring");
    TimedPath path;
    for (const Vertex& v : vertex_list()) path.push_back({v.p.x, v.p.y, v.m});
    return path;
  }

  // A LINESTRING, a CIRCULARSTRING (its points 1, 3, ... are arc middles), or a
  // COMPOUNDCURVE of "(...)" and CIRCULARSTRING(...) members, each starting where the one
  // before ends.
  CurvedPath curve(const Header& h) {
    if (h.kw != "LINESTRING" && h.kw != "CIRCULARSTRING" && h.kw != "COMPOUNDCURVE")
      fail_at(0, "expected LINESTRING, CIRCULARSTRING or COMPOUNDCURVE, found " + h.kw);
    begin(h);
    if (peek_empty()) fail("empty curve");
    CurvedPath out;
    if (h.kw == "LINESTRING") append(out, vertex_list(), false, i_, 0);
    else if (h.kw == "CIRCULARSTRING") append(out, circular_list(), true, i_, 0);
    else compound_body(out);
    finish();
    return out;
  }

  void end() {
    skip_space();
    if (i_ < s_.size()) fail("unexpected text after the geometry");
  }

  const Dropped& dropped() const { return dropped_; }

  [[noreturn]] void fail(const std::string& what) const { fail_at(i_, what); }
  [[noreturn]] void fail_at(std::size_t at, const std::string& what) const {
    throw WktError(what + " (at character " + std::to_string(at + 1) + ")");
  }

 private:
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }

  // A CIRCULARSTRING's points: one arc is three, each further arc two more.
  std::vector<Vertex> circular_list() {
    skip_space();
    const std::size_t at = i_;
    std::vector<Vertex> vs = vertex_list();
    if (vs.size() < 3 || vs.size() % 2 == 0)
      fail_at(at, "a CIRCULARSTRING needs an odd number of points, at least 3 (found " + std::to_string(vs.size()) + ")");
    return vs;
  }

  void compound_body(CurvedPath& out) {
    expect('(');
    std::size_t member = 0;
    do {
      skip_space();
      const std::size_t at = i_;
      if (i_ < s_.size() && s_[i_] == '(') {
        std::vector<Vertex> vs = vertex_list();
        if (vs.size() < 2) fail_at(at, "a straight member needs at least 2 points");
        append(out, vs, false, at, member++);
        continue;
      }
      const Header m = header();
      if (m.kw != "CIRCULARSTRING") fail_at(at, "expected '(' or CIRCULARSTRING in a COMPOUNDCURVE, found " + m.kw);
      if (!m.tag.empty() && m.tag != tag_)
        fail_at(at, "CIRCULARSTRING " + m.tag + " member in a COMPOUNDCURVE" + (tag_.empty() ? "" : " " + tag_));
      append(out, circular_list(), true, at, member++);
    } while (accept(','));
    expect(')');
  }

  // Adds a member's points; after the first member, its first point must be the last one so
  // far (z too), and is not repeated.
  void append(CurvedPath& out, const std::vector<Vertex>& vs, bool arcs, std::size_t at, std::size_t member) {
    std::size_t k = 0;
    if (!out.empty()) {
      if (vs.front().p != out.back().p || vs.front().z != last_z_)
        fail_at(at, "member " + std::to_string(member) + " does not start where member " + std::to_string(member - 1) +
                        " ends");
      k = 1;
    }
    for (; k < vs.size(); ++k) out.push_back({vs[k].p, arcs && k % 2 == 1});
    last_z_ = vs.back().z;
  }

  // Another value of the current point follows (not its end, nor the list's).
  bool more_values() {
    skip_space();
    return i_ < s_.size() && s_[i_] != ',' && s_[i_] != ')';
  }

  // A geometry starts: its tag fixes the values per point, or else its first point will.
  void begin(const Header& h) {
    kw_ = h.kw;
    tag_ = h.tag;
    values_ = tag_.empty() ? 0 : tag_ == "ZM" ? 4 : 3;
  }

  // A geometry ends: note what its points carried beyond x and y.
  void finish() {
    const std::string form = tag_.empty() ? kw_ + " with " + std::to_string(values_) + " values per point"
                                          : kw_ + " " + tag_;
    dropped_.note(has_z(), has_m(), form, geometries_++);
  }

  // Every point of a geometry has as many values as its tag says, or as its first point has.
  void check_value_count(std::size_t n, std::size_t at) {
    if (values_ == 0) values_ = n;
    if (n == values_) return;
    const std::string layout = tag_ == "M" ? "x y m" : tag_ == "Z" ? "x y z" : "x y z m";
    fail_at(at, "point has " + std::to_string(n) + " values, expected " + std::to_string(values_) +
                    (tag_.empty() ? " as the first point has" : " (" + layout + ") for " + kw_ + " " + tag_));
  }

  // Untagged, a third value is z (as old PostGIS and OGR write 3-D) and a fourth m.
  bool has_z() const { return tag_ == "Z" || tag_ == "ZM" || (tag_.empty() && values_ >= 3); }
  bool has_m() const { return tag_ == "M" || tag_ == "ZM" || (tag_.empty() && values_ == 4); }

  std::string_view s_;
  std::size_t i_ = 0;
  std::string kw_, tag_;     // the geometry being read
  std::size_t values_ = 0;   // per point in it; 0 until its first point when untagged
  std::size_t geometries_ = 0;
  double last_z_ = 0;  // a curve's last point's z, to check that the next member starts there
  bool timed_ = false;  // a timed path: the m values are times, kept
  Dropped dropped_;
};

// %.17g (every double round-trips), by std::to_chars: the same characters as printf's (the
// standard defines it so), several times faster on paths of thousands of vertices.
void append_number(std::string& out, double v) {
  char buf[40];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
  out.append(buf, r.ptr);
}

std::string format_number(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

void format_ring(std::ostringstream& o, const Ring& ring) {
  o << '(';
  for (std::size_t i = 0; i <= ring.size(); ++i) {
    const Point p = ring[i % ring.size()];
    o << (i ? ", " : "") << format_number(p.x) << ' ' << format_number(p.y);
  }
  o << ')';
}

void format_point(std::ostringstream& o, Point p) { o << format_number(p.x) << ' ' << format_number(p.y); }

// A curve's members, as COMPOUNDCURVE holds them: each run of arcs as CIRCULARSTRING(start,
// middle, end, middle, end, ...), each run of straight segments as (x y, ...), each run starting
// where the last ended.
void format_curve_members(std::ostringstream& o, const CurvedPath& path) {
  for (std::size_t i = 0; i + 1 < path.size();) {
    const bool arcs = path[i + 1].arc_middle;
    std::size_t j = i;
    while (j + 1 < path.size() && path[j + 1].arc_middle == arcs) j += arcs ? 2 : 1;
    o << (i ? ", " : "") << (arcs ? "CIRCULARSTRING(" : "(");
    for (std::size_t k = i; k <= j && k < path.size(); ++k) o << (k > i ? ", " : ""), format_point(o, path[k].p);
    o << ')';
    i = j;
  }
}

void format_curve_ring(std::ostringstream& o, const CurvedPath& ring) {
  o << "COMPOUNDCURVE(";
  format_curve_members(o, ring);
  o << ')';
}

std::vector<Polygon> read_polygonal(std::string_view text, Dropped& dropped) {
  Reader r(text);
  std::vector<Polygon> ps = r.polygonal(r.header());
  r.end();
  dropped = r.dropped();
  return ps;
}

std::vector<std::vector<Polygon>> read_collection(std::string_view text, Dropped& dropped) {
  Reader r(text);
  const Header collection = r.header();
  if (collection.kw != "GEOMETRYCOLLECTION") r.fail_at(0, "expected GEOMETRYCOLLECTION");
  std::vector<std::vector<Polygon>> members;
  if (!r.peek_empty()) {
    r.expect('(');
    do members.push_back(r.polygonal(r.member_header(collection.tag)));
    while (r.accept(','));
    r.expect(')');
  }
  r.end();
  dropped = r.dropped();
  return members;
}

std::vector<Point> read_linestring(std::string_view text, Dropped& dropped) {
  Reader r(text);
  std::vector<Point> pts = r.linestring(r.header());
  r.end();
  if (pts.size() < 2) r.fail_at(0, "a path needs at least 2 points");
  dropped = r.dropped();
  return pts;
}

void warn(const Dropped& dropped, const std::string& unit, const std::string& prefix,
          std::vector<std::string>* warnings) {
  if (warnings && dropped.any()) warnings->push_back(prefix + dropped.fault(unit));
}

// One polygon file being read: what it gave so far, and what was wrong with it.
struct PolygonFile {
  explicit PolygonFile(const std::string& p) : path(p), faults(p) {}
  std::string path;
  std::vector<Obstacle> obstacles;
  std::vector<std::string> names;
  FaultList faults;
  Dropped dropped;

  // Validates one obstacle; a fault is kept for the report and the reading goes on.
  void add(std::vector<Polygon> polygons, const std::string& where, std::string name) {
    try {
      obstacles.push_back(polygon_obstacle(std::move(polygons), where));
      names.push_back(std::move(name));
    } catch (const InputError& e) {
      faults.add(e.what());
    }
  }
};

// The text with each comment line ('#' its first non-blank character) turned to spaces, so
// that line numbers and the character offsets in messages stay those of the file.
std::string blank_comments(std::string text) {
  for (std::size_t b = 0; b < text.size();) {
    const std::size_t e = std::min(text.find('\n', b), text.size());
    const std::size_t first = text.find_first_not_of(" \t\r", b);
    if (first < e && text[first] == '#') std::fill(text.begin() + first, text.begin() + e, ' ');
    b = e + 1;
  }
  return text;
}

bool starts_with_collection(const std::string& text) {
  static const std::string kw = "GEOMETRYCOLLECTION";
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || text.size() < first + kw.size()) return false;
  for (std::size_t i = 0; i < kw.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(text[first + i])) != kw[i]) return false;
  return true;
}

// A syntax error stops the collection (nothing after it can be trusted to be where it seems);
// the members that parse are each validated.
void read_collection_file(PolygonFile& f, const std::string& text) {
  std::vector<std::vector<Polygon>> members;
  try {
    members = read_collection(text, f.dropped);
  } catch (const WktError& e) {
    throw InputError(f.path + ": " + e.what());
  }
  for (std::size_t i = 0; i < members.size(); ++i)
    f.add(std::move(members[i]), f.path + ": obstacle " + std::to_string(i), f.path + " member " + std::to_string(i));
}

// Obstacle k is the k-th polygon line, bad ones counted, so a message names the line's place
// whether or not the lines before it were good.
void read_line_file(PolygonFile& f, const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  std::size_t index = 0;
  for (std::size_t number = 1; std::getline(lines, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string at = f.path + ":" + std::to_string(number);
    const std::string where = at + ": obstacle " + std::to_string(index++);
    try {
      Dropped dropped;
      std::vector<Polygon> polygons = read_polygonal(line, dropped);
      f.dropped.note(dropped, number);
      f.add(std::move(polygons), where, at);
    } catch (const WktError& e) {
      f.faults.add(where + ": " + e.what());
    }
  }
}

}  // namespace

void FaultList::add(std::string fault) {
  if (listed_.size() < kListed) listed_.push_back(std::move(fault));
  else ++more_;
}

void FaultList::throw_if_any() const {
  if (listed_.empty()) return;
  std::string all = listed_[0];
  for (std::size_t i = 1; i < listed_.size(); ++i) all += "\n" + listed_[i];
  if (more_) all += "\n" + path_ + ": ... and " + std::to_string(more_) + " more bad polygon" + (more_ > 1 ? "s" : "");
  throw InputError(all);
}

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

std::vector<Polygon> parse_polygonal(std::string_view text, std::vector<std::string>* warnings) {
  Dropped dropped;
  std::vector<Polygon> ps = read_polygonal(text, dropped);
  warn(dropped, "", "", warnings);
  return ps;
}

std::vector<std::vector<Polygon>> parse_polygon_collection(std::string_view text,
                                                           std::vector<std::string>* warnings) {
  Dropped dropped;
  std::vector<std::vector<Polygon>> members = read_collection(text, dropped);
  warn(dropped, "member", "", warnings);
  return members;
}

std::vector<Point> parse_linestring(std::string_view text, std::vector<std::string>* warnings) {
  Dropped dropped;
  std::vector<Point> pts = read_linestring(text, dropped);
  warn(dropped, "", "", warnings);
  return pts;
}

std::string format_linestring(const std::vector<Point>& path) {
  std::string o = "LINESTRING(";
  o.reserve(24 * path.size() + 16);
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i) o += ", ";
    append_number(o, path[i].x);
    o += ' ';
    append_number(o, path[i].y);
  }
  o += ")\n";
  return o;
}

std::string format_timed_linestring(const TimedPath& path) {
  std::ostringstream o;
  o << "LINESTRING M (";
  for (std::size_t i = 0; i < path.size(); ++i)
    o << (i ? ", " : "") << format_number(path[i].x) << ' ' << format_number(path[i].y) << ' ' << format_number(path[i].t);
  o << ")\n";
  return o.str();
}

TimedPath parse_timed_linestring(std::string_view text) {
  Reader r(text);
  TimedPath path = r.timed_linestring(r.header());
  r.end();
  if (path.size() < 2) r.fail_at(0, "a path needs at least 2 points");
  return path;
}

bool is_timed_path_text(std::string_view text) {
  try {
    Reader r(text);
    const Header h = r.header();
    return h.kw == "LINESTRING" && h.tag == "M";
  } catch (const WktError&) {
    return false;
  }
}

std::string format_curve(const CurvedPath& path) {
  if (!has_arc(path)) return format_linestring(curve_points(path));
  const std::string fault = curve_fault(path);
  if (!fault.empty()) throw std::invalid_argument("format_curve: " + fault);
  std::ostringstream o;
  o << "COMPOUNDCURVE(";
  format_curve_members(o, path);
  o << ")\n";
  return o.str();
}

namespace {

// A collection of polygons: KEYWORD(MEMBER(outer, hole, ...), ...), or KEYWORD EMPTY.
template <class P, class WriteRing>
std::string format_polygons(const char* keyword, const char* member, const std::vector<P>& polygons,
                            WriteRing write_ring) {
  if (polygons.empty()) return std::string(keyword) + " EMPTY\n";
  std::ostringstream o;
  o << keyword << '(';
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    o << (i ? ", " : "") << member;
    write_ring(o, polygons[i].outer);
    for (const auto& h : polygons[i].holes) o << ", ", write_ring(o, h);
    o << ')';
  }
  o << ")\n";
  return o.str();
}

}  // namespace

std::string format_curve_polygons(const std::vector<CurvePolygon>& polygons) {
  return format_polygons("MULTISURFACE", "CURVEPOLYGON(", polygons, format_curve_ring);
}

std::string format_multipolygon(const std::vector<Polygon>& polygons) {
  return format_polygons("MULTIPOLYGON", "(", polygons, format_ring);
}

std::vector<Obstacle> read_polygon_file(const std::string& path, std::vector<std::string>* names,
                                        std::vector<std::string>* warnings) {
  return parse_polygon_file(path, read_text_file(path), names, warnings);
}

std::vector<Obstacle> parse_polygon_file(const std::string& path, const std::string& text,
                                         std::vector<std::string>* names,
                                         std::vector<std::string>* warnings) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path + ": file is empty");
  const std::string body = blank_comments(text);
  const bool collection = starts_with_collection(body);
  PolygonFile f(path);
  if (collection) read_collection_file(f, body);
  else read_line_file(f, body);
  f.faults.throw_if_any();
  if (f.obstacles.empty()) throw InputError(path + ": no polygons found");
  if (names) names->insert(names->end(), f.names.begin(), f.names.end());
  warn(f.dropped, collection ? "member" : "line", path + ": ", warnings);
  return std::move(f.obstacles);
}

std::vector<Point> read_path_file(const std::string& path, std::vector<std::string>* warnings) {
  return parse_path_file(path, read_text_file(path), warnings);
}

std::vector<Point> parse_path_file(const std::string& path, const std::string& text,
                                   std::vector<std::string>* warnings) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(path + ": file is empty");
  try {
    Dropped dropped;
    std::vector<Point> pts = read_linestring(text, dropped);
    warn(dropped, "", path + ": ", warnings);
    return pts;
  } catch (const WktError& e) {
    throw InputError(path + ": " + e.what());
  }
}

TimedPath read_timed_path_file(const std::string& path) { return parse_timed_path_file(path, read_text_file(path)); }

TimedPath parse_timed_path_file(const std::string& path, const std::string& text) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path + ": file is empty");
  try {
    return parse_timed_linestring(text);
  } catch (const WktError& e) {
    throw InputError(path + ": " + e.what());
  }
}

CurvedPath read_curve_file(const std::string& path, std::vector<std::string>* warnings) {
  return parse_curve_file(path, read_text_file(path), warnings);
}

CurvedPath parse_curve_file(const std::string& path, const std::string& text, std::vector<std::string>* warnings) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path + ": file is empty");
  CurvedPath curve;
  try {
    Reader r(text);
    curve = r.curve(r.header());
    r.end();
    if (curve.size() < 2) r.fail_at(0, "a path needs at least 2 points");
    warn(r.dropped(), "", path + ": ", warnings);
  } catch (const WktError& e) {
    throw InputError(path + ": " + e.what());
  }
  const std::string fault = curve_fault(curve);
  if (!fault.empty()) throw InputError(path + ": " + fault);
  return curve;
}

}  // namespace psoplan
