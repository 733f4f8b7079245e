#include "psoplan/io/svg.h"

#include <algorithm>
#include <array>
#include <limits>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "psoplan/geometry/predicates.h"
#include "psoplan/io/errors.h"

namespace psoplan {
namespace {

// Font sizes in px (96 per inch): 10 px is 7.5 pt, legible in an 85 mm column.
constexpr double kTickFont = 10, kLabelFont = 11, kTitleFont = 13, kLegendFont = 10;
constexpr const char* kFontFamily = "Helvetica, Arial, sans-serif";

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') o += '?';
    else o += c;
  }
  return o;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// An arc of a curve as drawn (doubles are plenty for a picture): the circle through its three
// points, and the signed angle from its start to its end (> 0 counter-clockwise).
struct DrawnArc {
  Point c;
  double radius = 0, start = 0, sweep = 0;
  bool degenerate = false;  // collinear points: drawn as a straight line
};

DrawnArc drawn_arc(Point a, Point m, Point b) {
  DrawnArc arc;
  const int turn = orientation(a, m, b);
  // the circumcentre, relative to a
  const double mx = m.x - a.x, my = m.y - a.y, bx = b.x - a.x, by = b.y - a.y;
  const double d = 2 * (mx * by - my * bx);
  if (turn == 0 || d == 0) return arc.degenerate = true, arc;
  const double m2 = mx * mx + my * my, b2 = bx * bx + by * by;
  arc.c = {a.x + (by * m2 - my * b2) / d, a.y + (mx * b2 - bx * m2) / d};
  arc.radius = distance(arc.c, a);
  arc.start = std::atan2(a.y - arc.c.y, a.x - arc.c.x);
  double sweep = std::atan2(b.y - arc.c.y, b.x - arc.c.x) - arc.start;
  if (turn > 0 && sweep <= 0) sweep += 2 * M_PI;
  if (turn < 0 && sweep >= 0) sweep -= 2 * M_PI;
  arc.sweep = sweep;
  return arc;
}

// Calls f(a, m, b, is_arc) for each piece of the curve: (a, -, b) for a segment.
template <class F>
void for_each_piece(const CurvedPath& curve, F f) {
  for (std::size_t i = 0; i + 1 < curve.size();) {
    const bool arc = curve[i + 1].arc_middle && i + 2 < curve.size();
    f(curve[i].p, curve[i + 1].p, curve[arc ? i + 2 : i + 1].p, arc);
    i += arc ? 2 : 1;
  }
}

// The curve's vertices, and points along its arcs so that bulges stay in the window.
void extend_by_curve(Box& b, const CurvedPath& curve) {
  for (const CurveVertex& v : curve) extend(b, v.p);
  for_each_piece(curve, [&](Point a, Point m, Point e, bool is_arc) {
    if (!is_arc) return;
    const DrawnArc arc = drawn_arc(a, m, e);
    if (arc.degenerate) return;
    for (int k = 1; k < 32; ++k) {
      const double t = arc.start + arc.sweep * k / 32;
      extend(b, Point{arc.c.x + arc.radius * std::cos(t), arc.c.y + arc.radius * std::sin(t)});
    }
  });
}

// ---- palettes: a colour per role, and per path a colour, a dash and a marker ----

struct Colours {
  const char* obstacle;
  const char* cspace_fill;
  const char* cspace_stroke;
  const char* grid;
  const char* start;
  const char* goal;
  const char* robot;
  std::array<const char*, 8> paths;
};

const Colours& colours(Palette p) {
  static const Colours okabe_ito{"#333333", "#dddddd", "#666666", "#56b4e9", "#e69f00", "#56b4e9", "#009e73",
                                 {"#d55e00", "#0072b2", "#009e73", "#cc79a7", "#e69f00", "#56b4e9", "#000000", "#f0e442"}};
  static const Colours grayscale{"#333333", "#e4e4e4", "#777777", "#aaaaaa", "#ffffff", "#000000", "#000000",
                                 {"#000000", "#000000", "#444444", "#000000", "#444444", "#000000", "#444444", "#000000"}};
  static const Colours classic{"#222222", "#d9d9d9", "#555555", "#8fb3d9", "#1a9641", "#2c7bb6", "#1a9641",
                               {"#d7191c", "#2c7bb6", "#1a9641", "#cc79a7", "#e69f00", "#56b4e9", "#000000", "#f0e442"}};
  switch (p) {
    case Palette::grayscale: return grayscale;
    case Palette::classic: return classic;
    case Palette::okabe_ito: break;
  }
  return okabe_ito;
}

// Dashes and markers tell the paths apart without colour.
constexpr std::array<const char*, 6> kDashes{"", "7 3", "2 2.5", "9 3 2 3", "4 2", "12 3 3 3"};
enum class Mark { circle, square, triangle, diamond, cross, triangle_down };
constexpr std::array<Mark, 6> kMarks{Mark::circle, Mark::square, Mark::triangle, Mark::diamond, Mark::cross,
                                     Mark::triangle_down};

struct PathStyle {
  const char* colour;
  const char* dash;
  Mark mark;
};
PathStyle path_style(Palette p, std::size_t k) {
  return {colours(p).paths[k % 8], kDashes[k % kDashes.size()], kMarks[k % kMarks.size()]};
}

std::string dash_attribute(const char* dash) {
  return *dash ? std::string(" stroke-dasharray=\"") + dash + "\"" : std::string();
}

// A marker of about 7 px centred on (x, y), in page coordinates.
std::string mark_svg(Mark m, double x, double y, const char* fill, double size = 3.5) {
  const double h = size;
  std::ostringstream o;
  auto at = [&](double dx, double dy) { return num(x + dx) + " " + num(y + dy); };
  switch (m) {
    case Mark::circle:
      o << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"" << num(h) << "\"";
      break;
    case Mark::square:
      o << "<rect x=\"" << num(x - h) << "\" y=\"" << num(y - h) << "\" width=\"" << num(2 * h) << "\" height=\"" << num(2 * h) << "\"";
      break;
    case Mark::triangle:
      o << "<path d=\"M" << at(0, -1.2 * h) << " L" << at(1.1 * h, 0.8 * h) << " L" << at(-1.1 * h, 0.8 * h) << " Z\"";
      break;
    case Mark::triangle_down:
      o << "<path d=\"M" << at(0, 1.2 * h) << " L" << at(1.1 * h, -0.8 * h) << " L" << at(-1.1 * h, -0.8 * h) << " Z\"";
      break;
    case Mark::diamond:
      o << "<path d=\"M" << at(0, -1.3 * h) << " L" << at(1.3 * h, 0) << " L" << at(0, 1.3 * h) << " L" << at(-1.3 * h, 0) << " Z\"";
      break;
    case Mark::cross:
      o << "<path d=\"M" << at(-h, -h) << " L" << at(h, h) << " M" << at(-h, h) << " L" << at(h, -h)
        << "\" stroke=\"" << fill << "\" stroke-width=\"1.6\" fill=\"none\"/>\n";
      return o.str();
  }
  o << " fill=\"" << fill << "\" stroke=\"#000000\" stroke-width=\"0.6\"/>\n";
  return o.str();
}

// ---- ticks ----

std::string fixed_label(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", std::max(0, decimals), v);
  std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos) return "0";  // no "-0"
  return s;
}

double nice_step(double range, int target) {
  const double raw = range / std::max(1, target);
  const double p = std::pow(10, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw * 0.999) return m * p;
  return 10 * p;
}

// ---- the path figure's layout ----

double text_width(const std::string& s, double font) {
  std::size_t chars = 0;
  for (unsigned char c : s) chars += (c & 0xc0) != 0x80;  // UTF-8: count characters, not bytes
  return 0.56 * font * static_cast<double>(chars);
}

struct LegendEntry {
  enum Kind { obstacle, cspace, path, start, goal, robot } kind;
  std::string text;
  std::size_t path_index = 0;
};

constexpr double kSwatch = 24, kSwatchGap = 5, kEntryGap = 14, kLegendRow = 15;

// The legend's rows when it may be `width` px wide: indices into the entries.
std::vector<std::vector<std::size_t>> legend_rows(const std::vector<LegendEntry>& entries, double width) {
  std::vector<std::vector<std::size_t>> rows;
  double x = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double w = kSwatch + kSwatchGap + text_width(entries[i].text, kLegendFont);
    if (rows.empty() || (x > 0 && x + w > width)) rows.emplace_back(), x = 0;
    rows.back().push_back(i);
    x += w + kEntryGap;
  }
  return rows;
}

double curve_length(const CurvedPath& curve) {
  double total = 0;
  for_each_piece(curve, [&](Point a, Point m, Point b, bool is_arc) {
    const DrawnArc arc = is_arc ? drawn_arc(a, m, b) : DrawnArc{};
    total += is_arc && !arc.degenerate ? arc.radius * std::abs(arc.sweep) : distance(a, b);
  });
  return total;
}

// Points along a path at evenly spaced fractions of its length (its markers' places).
std::vector<Point> points_along(const std::vector<Point>& path, int count) {
  std::vector<Point> out;
  const double total = path_length(path);
  if (path.size() < 2 || !(total > 0)) return out;
  double walked = 0;
  std::size_t i = 0;
  for (int k = 1; k <= count; ++k) {
    const double want = total * k / (count + 1);
    while (i + 1 < path.size() && walked + distance(path[i], path[i + 1]) < want) walked += distance(path[i], path[i + 1]), ++i;
    if (i + 1 >= path.size()) break;
    const double seg = distance(path[i], path[i + 1]), t = seg > 0 ? (want - walked) / seg : 0;
    out.push_back({path[i].x + t * (path[i + 1].x - path[i].x), path[i].y + t * (path[i + 1].y - path[i].y)});
  }
  return out;
}

// A path's shape as drawn: the polyline, or the curve with its arcs cut into short chords.
std::vector<Point> drawn_points(const FigurePath& p) {
  if (p.curve.empty()) return p.points;
  std::vector<Point> out{p.curve.front().p};
  for_each_piece(p.curve, [&](Point a, Point m, Point b, bool is_arc) {
    const DrawnArc arc = is_arc ? drawn_arc(a, m, b) : DrawnArc{};
    if (is_arc && !arc.degenerate)
      for (int k = 1; k < 16; ++k) {
        const double t = arc.start + arc.sweep * k / 16;
        out.push_back({arc.c.x + arc.radius * std::cos(t), arc.c.y + arc.radius * std::sin(t)});
      }
    out.push_back(b);
  });
  return out;
}

// The world window: the bounds, or everything drawn plus a 5 % margin; with crop, the paths
// (and start and goal) plus a margin of 8 % of their extent, at least three robot radii.
Box world_box(const Figure& f) {
  const Scenario& s = *f.scenario;
  if (f.style.crop) {
    Box b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (const FigurePath& p : f.paths)
      for (Point q : drawn_points(p)) extend(b, q);
    if (s.start) extend(b, *s.start);
    if (s.goal) extend(b, *s.goal);
    if (!(b.xmin <= b.xmax)) throw InputError("--crop: there is no path to crop to");
    const double r = s.robot_radius.value_or(0);
    const double m = std::max({0.08 * std::max(b.xmax - b.xmin, b.ymax - b.ymin), 3 * r, 1e-9});
    return {b.xmin - m, b.ymin - m, b.xmax + m, b.ymax + m};
  }
  if (s.bounds) return *s.bounds;
  Point seed = s.start ? *s.start : Point{0, 0};
  Box b{seed.x, seed.y, seed.x, seed.y};
  if (s.goal) extend(b, *s.goal);
  for (const Obstacle& o : s.obstacles) extend(b, o);
  if (f.cspace && f.cspace->extent()) extend(b, *f.cspace->extent());
  for (const FigurePath& p : f.paths) {
    if (!p.curve.empty()) extend_by_curve(b, p.curve);
    for (Point q : p.points) extend(b, q);
  }
  double m = 0.05 * std::max({b.xmax - b.xmin, b.ymax - b.ymin, 1e-9});
  return {b.xmin - m, b.ymin - m, b.xmax + m, b.ymax + m};
}

class Canvas {
 public:
  // The world box drawn `plot_width` px wide from (left, top), at equal aspect.
  Canvas(const Box& world, double left, double top, double plot_width) : w_(world), left_(left), top_(top) {
    const double sx = w_.xmax - w_.xmin, sy = w_.ymax - w_.ymin;
    scale_ = plot_width / sx;
    width_ = plot_width;
    height_ = sy * scale_;
  }
  double X(double x) const { return left_ + (x - w_.xmin) * scale_; }
  double Y(double y) const { return top_ + (w_.ymax - y) * scale_; }  // y points up
  double left() const { return left_; }
  double top() const { return top_; }
  double scale() const { return scale_; }
  double width() const { return width_; }
  double height() const { return height_; }
  const Box& world() const { return w_; }

  std::string ring_path(const Ring& ring) const {
    std::string d;
    for (std::size_t i = 0; i < ring.size(); ++i)
      d += (i ? " L" : "M") + num(X(ring[i].x)) + " " + num(Y(ring[i].y));
    return d + " Z ";
  }
  // "M x y L x y A rx ry 0 large sweep x y ...". SVG's sweep flag 1 is the direction of
  // growing angles in page coordinates, whose y points down: clockwise as seen. The figure
  // shows the world y up, so a world arc drawn clockwise (sweep < 0) takes flag 1.
  std::string curve_path(const CurvedPath& curve) const {
    std::string d = "M" + num(X(curve[0].p.x)) + " " + num(Y(curve[0].p.y));
    for_each_piece(curve, [&](Point a, Point m, Point b, bool is_arc) {
      const std::string to = num(X(b.x)) + " " + num(Y(b.y));
      const DrawnArc arc = is_arc ? drawn_arc(a, m, b) : DrawnArc{};
      if (!is_arc || arc.degenerate) {
        d += " L" + to;
        return;
      }
      const std::string r = num(arc.radius * scale_);
      d += " A" + r + " " + r + " 0 " + (std::abs(arc.sweep) > M_PI ? "1 " : "0 ") + (arc.sweep < 0 ? "1 " : "0 ") + to;
    });
    return d;
  }
  std::string polygon_path(const Polygon& p) const {
    std::string d = ring_path(p.outer);
    for (const Ring& h : p.holes) d += ring_path(h);
    return d;
  }
  // A closed curve ring: L for straight pieces, A (elliptical arc, here a circle) for arcs.
  std::string curve_ring_path(const CurvedPath& ring) const {
    std::string d;
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point p = ring[i].p;
      if (i == 0) {
        d += "M" + num(X(p.x)) + " " + num(Y(p.y));
      } else if (ring[i].arc_middle && i + 1 < n) {
        d += arc(ring[i - 1].p, p, ring[i + 1].p);
        ++i;
      } else {
        d += " L" + num(X(p.x)) + " " + num(Y(p.y));
      }
    }
    return d + " Z ";
  }
  std::string curve_polygon_path(const CurvePolygon& p) const {
    std::string d = curve_ring_path(p.outer);
    for (const CurvedPath& h : p.holes) d += curve_ring_path(h);
    return d;
  }

 private:
  // " A rx ry 0 large sweep x y" for the arc from a through m to b (world coordinates). The
  // figure flips y, so a counter-clockwise arc in the world is drawn with sweep-flag 0.
  std::string arc(Point a, Point m, Point b) const {
    const double ax = X(a.x), ay = Y(a.y), mx = X(m.x), my = Y(m.y), bx = X(b.x), by = Y(b.y);
    const double cross = (mx - ax) * (by - ay) - (my - ay) * (bx - ax);  // in screen coordinates
    const std::string to = num(bx) + " " + num(by);
    if (cross == 0) return " L" + to;
    // circumcentre of the three screen points, relative to a
    const double px = mx - ax, py = my - ay, qx = bx - ax, qy = by - ay;
    const double d = 2 * cross, p2 = px * px + py * py, q2 = qx * qx + qy * qy;
    const double cx = ax + (qy * p2 - py * q2) / d, cy = ay + (px * q2 - qx * p2) / d;
    const double radius = std::hypot(ax - cx, ay - cy);
    // the arc is large when the centre lies on the middle point's side of the chord
    const double side_m = (bx - ax) * (my - ay) - (by - ay) * (mx - ax);
    const double side_c = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    const bool large = side_m * side_c > 0;
    // screen y points down: a positive cross product here turns clockwise on the page, which
    // is SVG's positive-angle direction (sweep-flag 1)
    const bool sweep = cross > 0;
    return " A" + num(radius) + " " + num(radius) + " 0 " + (large ? "1 " : "0 ") + (sweep ? "1 " : "0 ") + to;
  }

 public:

 private:
  Box w_;
  double left_, top_, scale_, width_, height_;
};

std::string axis_name(const char* axis, const std::string& units) {
  return units.empty() ? std::string(axis) : std::string(axis) + " (" + units + ")";
}

void axes(std::ostringstream& o, const Canvas& c, const std::string& units) {
  const Box& w = c.world();
  o << "<g font-family=\"" << kFontFamily << "\" font-size=\"" << num(kTickFont) << "\" fill=\"#000000\">\n";
  const double bottom = c.top() + c.height();
  for (const Tick& t : nice_ticks(w.xmin, w.xmax, std::max(2, static_cast<int>(c.width() / 70)))) {
    const double X = c.X(t.value);
    o << "<line x1=\"" << num(X) << "\" y1=\"" << num(bottom) << "\" x2=\"" << num(X) << "\" y2=\"" << num(bottom + 4)
      << "\" stroke=\"#000000\"/>\n<text x=\"" << num(X) << "\" y=\"" << num(bottom + 4 + kTickFont)
      << "\" text-anchor=\"middle\">" << t.label << "</text>\n";
  }
  for (const Tick& t : nice_ticks(w.ymin, w.ymax, std::max(2, static_cast<int>(c.height() / 55)))) {
    const double Y = c.Y(t.value);
    o << "<line x1=\"" << num(c.left() - 4) << "\" y1=\"" << num(Y) << "\" x2=\"" << num(c.left()) << "\" y2=\""
      << num(Y) << "\" stroke=\"#000000\"/>\n<text x=\"" << num(c.left() - 6) << "\" y=\"" << num(Y + 0.35 * kTickFont)
      << "\" text-anchor=\"end\">" << t.label << "</text>\n";
  }
  o << "<text x=\"" << num(c.left() + c.width() / 2) << "\" y=\"" << num(bottom + 8 + kTickFont + kLabelFont)
    << "\" text-anchor=\"middle\" font-size=\"" << num(kLabelFont) << "\">" << escape(axis_name("x", units)) << "</text>\n";
  const double yl = c.top() + c.height() / 2, xl = 4 + 0.8 * kLabelFont;
  o << "<text x=\"" << num(xl) << "\" y=\"" << num(yl) << "\" text-anchor=\"middle\" font-size=\"" << num(kLabelFont)
    << "\" transform=\"rotate(-90 " << num(xl) << " " << num(yl) << ")\">" << escape(axis_name("y", units))
    << "</text>\n</g>\n";
}

void start_goal_marker(std::ostringstream& o, double x, double y, bool start, const Colours& k) {
  o << mark_svg(start ? Mark::circle : Mark::square, x, y, start ? k.start : k.goal, 4.5);
}

void draw_legend(std::ostringstream& o, const std::vector<LegendEntry>& entries,
                 const std::vector<std::vector<std::size_t>>& rows, double left, double top, Palette palette) {
  const Colours& k = colours(palette);
  o << "<g font-family=\"" << kFontFamily << "\" font-size=\"" << num(kLegendFont) << "\" fill=\"#000000\">\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double x = left;
    const double y = top + r * kLegendRow + kLegendRow / 2;  // the row's middle
    for (std::size_t i : rows[r]) {
      const LegendEntry& e = entries[i];
      const double mid = x + kSwatch / 2;
      switch (e.kind) {
        case LegendEntry::obstacle:
          o << "<rect x=\"" << num(x + 4) << "\" y=\"" << num(y - 5) << "\" width=\"" << num(kSwatch - 8)
            << "\" height=\"10\" fill=\"" << k.obstacle << "\"/>\n";
          break;
        case LegendEntry::cspace:
          o << "<rect x=\"" << num(x + 4) << "\" y=\"" << num(y - 5) << "\" width=\"" << num(kSwatch - 8) << "\" height=\"10\" fill=\""
            << k.cspace_fill << "\" stroke=\"" << k.cspace_stroke << "\" stroke-width=\"1\" stroke-dasharray=\"3 2\"/>\n";
          break;
        case LegendEntry::path: {
          const PathStyle st = path_style(palette, e.path_index);
          o << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + kSwatch) << "\" y2=\"" << num(y)
            << "\" stroke=\"" << st.colour << "\" stroke-width=\"2\"" << dash_attribute(st.dash) << "/>\n"
            << mark_svg(st.mark, mid, y, st.colour, 3);
          break;
        }
        case LegendEntry::start: start_goal_marker(o, mid, y, true, k); break;
        case LegendEntry::goal: start_goal_marker(o, mid, y, false, k); break;
        case LegendEntry::robot:
          o << "<circle cx=\"" << num(mid) << "\" cy=\"" << num(y) << "\" r=\"5\" fill=\"none\" stroke=\"" << k.robot
            << "\" stroke-width=\"1\"/>\n";
          break;
      }
      o << "<text x=\"" << num(x + kSwatch + kSwatchGap) << "\" y=\"" << num(y + 0.35 * kLegendFont) << "\">"
        << escape(e.text) << "</text>\n";
      x += kSwatch + kSwatchGap + text_width(e.text, kLegendFont) + kEntryGap;
    }
  }
  o << "</g>\n";
}

std::string length_text(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

std::vector<LegendEntry> legend_entries(const Figure& f) {
  const Scenario& s = *f.scenario;
  std::vector<LegendEntry> e;
  if (!s.obstacles.empty()) e.push_back({LegendEntry::obstacle, "obstacle"});
  if (f.cspace) {
    const double r = f.cspace->options().robot_radius;
    e.push_back({LegendEntry::cspace, "C-space (grown by r = " + fixed_label(r, r >= 1 ? 2 : 3) + ")"});
  }
  for (std::size_t i = 0; i < f.paths.size(); ++i) {
    const FigurePath& p = f.paths[i];
    std::string text = p.label.empty() ? "path" : p.label;
    const double length = p.length ? *p.length : p.curve.empty() ? path_length(p.points) : curve_length(p.curve);
    if (!p.points.empty() || !p.curve.empty()) text += ", length " + length_text(length);
    e.push_back({LegendEntry::path, text, i});
  }
  if (s.start) e.push_back({LegendEntry::start, "start (SP)"});
  if (s.goal) e.push_back({LegendEntry::goal, "goal (GP)"});
  if (s.start && s.robot_radius && *s.robot_radius > 0) e.push_back({LegendEntry::robot, "robot disk"});
  return e;
}

// The figure's size: the plot at equal aspect, the margins, the title and the legend.
struct Layout {
  double width = 0, height = 0, left = 0, top = 0, plot_width = 0, legend_top = 0;
  std::vector<std::vector<std::size_t>> legend;
};

Layout layout(const Figure& f, const Box& world, const std::vector<LegendEntry>& entries, double y_label_width) {
  const FigureStyle& st = f.style;
  Layout l;
  l.left = 6 + 1.2 * kLabelFont + y_label_width + 8;
  const double right = 12;
  l.top = st.show_title && !f.title.empty() ? 10 + kTitleFont + 8 : 10;
  const double below = 4 + kTickFont + 8 + kLabelFont + 8;  // tick labels and the x label
  const double aspect = (world.ymax - world.ymin) / (world.xmax - world.xmin);
  auto legend_height = [&](double width) {
    if (!st.legend || entries.empty()) return 0.0;
    return legend_rows(entries, width - l.left - right).size() * kLegendRow + 6;
  };
  if (st.width || !st.height) {
    l.width = st.width ? st.width->px() : 640;
    l.plot_width = std::max(10.0, l.width - l.left - right);
    const double legend = legend_height(l.width);
    double plot_height = l.plot_width * aspect;
    if (st.height) {  // both given: the plot shrinks to fit, at equal aspect
      l.height = st.height->px();
      const double room = std::max(10.0, l.height - l.top - below - legend);
      if (plot_height > room) plot_height = room, l.plot_width = room / aspect;
    } else {
      l.height = l.top + plot_height + below + legend;
    }
    l.legend_top = l.top + plot_height + below;
  } else {  // only the height: the width follows
    l.height = st.height->px();
    double plot_height = std::max(10.0, l.height - l.top - below - 2 * kLegendRow - 6);
    l.plot_width = plot_height / aspect;
    l.width = l.left + l.plot_width + right;
    const double legend = legend_height(std::max(l.width, 240.0));
    plot_height = std::max(10.0, l.height - l.top - below - legend);
    l.plot_width = plot_height / aspect;
    l.width = std::max(l.left + l.plot_width + right, 240.0);
    l.legend_top = l.top + plot_height + below;
  }
  if (st.legend) l.legend = legend_rows(entries, l.width - l.left - right);
  return l;
}

// The width/height attributes: mm when the user asked for mm, else px.
std::string size_attributes(const FigureStyle& st, double width_px, double height_px) {
  const bool mm = (st.width && st.width->mm) || (!st.width && st.height && st.height->mm);
  if (!mm) return "width=\"" + num(width_px) + "\" height=\"" + num(height_px) + "\"";
  return "width=\"" + num(width_px * 25.4 / 96) + "mm\" height=\"" + num(height_px * 25.4 / 96) + "mm\"";
}

void draw_path(std::ostringstream& o, const Canvas& c, const FigurePath& p, std::size_t index, Palette palette) {
  const PathStyle st = path_style(palette, index);
  const std::string stroke = std::string(" fill=\"none\" stroke=\"") + st.colour +
                             "\" stroke-width=\"2\" stroke-linejoin=\"round\" stroke-linecap=\"round\"" + dash_attribute(st.dash);
  if (!p.curve.empty()) {
    o << "<path" << stroke << " d=\"" << c.curve_path(p.curve) << "\"/>\n";
  } else if (!p.points.empty()) {
    o << "<polyline" << stroke << " points=\"";
    for (Point q : p.points) o << num(c.X(q.x)) << "," << num(c.Y(q.y)) << " ";
    o << "\"/>\n";
  }
  if (p.mark_vertices)
    for (Point q : p.points) o << "<circle cx=\"" << num(c.X(q.x)) << "\" cy=\"" << num(c.Y(q.y)) << "\" r=\"2.4\" fill=\"" << st.colour << "\"/>\n";
  for (Point q : points_along(drawn_points(p), 4)) o << mark_svg(st.mark, c.X(q.x), c.Y(q.y), st.colour, 3);
}

// The grid lines, the C-space (the true disk's curve polygons, or the k-gon's polygons) and the
// obstacles.
void draw_world(std::ostringstream& o, const Canvas& c, const Scenario& s, const ConfigurationSpace* cspace,
                const std::vector<GridLine>* grid, const Colours& k) {
  if (grid)
    for (const GridLine& g : *grid) {
      if (!(g.lo <= g.hi)) continue;
      Point a = g.at(g.lo), b = g.at(g.hi);
      o << "<line x1=\"" << num(c.X(a.x)) << "\" y1=\"" << num(c.Y(a.y)) << "\" x2=\"" << num(c.X(b.x))
        << "\" y2=\"" << num(c.Y(b.y)) << "\" stroke=\"" << k.grid << "\" stroke-width=\"0.5\"/>\n";
    }
  const std::string cspace_style = std::string("\" fill=\"") + k.cspace_fill + "\" fill-rule=\"evenodd\" stroke=\"" +
                                   k.cspace_stroke + "\" stroke-width=\"1\" stroke-dasharray=\"4 3\"/>\n";
  if (cspace && cspace->options().model == CSpaceModel::disk)
    for (const CurvePolygon& p : cspace->disk_union()) o << "<path d=\"" << c.curve_polygon_path(p) << cspace_style;
  else if (cspace)
    for (const Polygon& p : cspace->exact_union()) o << "<path d=\"" << c.polygon_path(p) << cspace_style;
  for (const Obstacle& ob : s.obstacles) {
    if (ob.kind == Obstacle::Kind::circle) {
      o << "<circle cx=\"" << num(c.X(ob.circle.center.x)) << "\" cy=\"" << num(c.Y(ob.circle.center.y))
        << "\" r=\"" << num(ob.circle.radius * c.scale()) << "\" fill=\"" << k.obstacle << "\"/>\n";
      continue;
    }
    for (const Polygon& p : ob.polygons)
      o << "<path d=\"" << c.polygon_path(p) << "\" fill=\"" << k.obstacle << "\" fill-rule=\"evenodd\"/>\n";
  }
}

}  // namespace

const char* to_string(Palette p) {
  switch (p) {
    case Palette::grayscale: return "grayscale";
    case Palette::classic: return "classic";
    case Palette::okabe_ito: break;
  }
  return "okabe-ito";
}

std::optional<Palette> palette_from_string(const std::string& name) {
  for (Palette p : {Palette::okabe_ito, Palette::grayscale, Palette::classic})
    if (name == to_string(p)) return p;
  return std::nullopt;
}

FigureLength parse_figure_length(const std::string& text, const std::string& what) {
  FigureLength l;
  std::string number = text;
  if (text.size() > 2 && text.compare(text.size() - 2, 2, "mm") == 0) number = text.substr(0, text.size() - 2), l.mm = true;
  else if (text.size() > 2 && text.compare(text.size() - 2, 2, "px") == 0) number = text.substr(0, text.size() - 2);
  char* end = nullptr;
  l.value = std::strtod(number.c_str(), &end);
  if (number.empty() || end != number.c_str() + number.size() || !std::isfinite(l.value))
    throw InputError(what + ": '" + text + "' is not a length (give e.g. 85mm, 600px or 600)");
  if (!(l.px() >= 20 && l.px() <= 20000))
    throw InputError(what + ": " + text + " is outside 20 px .. 20000 px");
  return l;
}

std::vector<Tick> nice_ticks(double lo, double hi, int target) {
  std::vector<Tick> out;
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) return out;
  double step = nice_step(hi - lo, target);
  const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
  if (last - first > 60) return out;  // a step below the coordinates' resolution
  const int decimals = static_cast<int>(std::max(0.0, -std::floor(std::log10(step) + 1e-9)));
  // by index: where a step is below an ulp of lo, first + 1 == first and a "++k" never ends
  for (int i = 0; i <= static_cast<int>(last - first); ++i) {
    const double v = (first + i) * step;
    if (out.empty() || v > out.back().value) out.push_back({v, fixed_label(v, decimals)});
  }
  return out;
}

std::vector<Tick> nice_log_ticks(double lo, double hi, int target) {
  std::vector<Tick> out;
  if (!(lo > 0 && lo < hi) || !std::isfinite(hi)) return out;
  const double a = std::log10(lo), b = std::log10(hi);
  auto label = [](double v, int k) {
    char buf[48];
    if (k >= -4 && k <= 5) return fixed_label(v, std::max(0, -k));
    std::snprintf(buf, sizeof buf, "%.0e", v);
    return std::string(buf);
  };
  if (b - a >= 1) {
    const int kmin = static_cast<int>(std::ceil(a - 1e-9)), kmax = static_cast<int>(std::floor(b + 1e-9));
    const int every = std::max(1, (kmax - kmin + target) / std::max(1, target));
    for (int k = kmin; k <= kmax; k += every) out.push_back({std::pow(10.0, k), label(std::pow(10.0, k), k)});
    return out;
  }
  for (int k = static_cast<int>(std::floor(a)) - 1; k <= static_cast<int>(std::ceil(b)); ++k)
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, k);
      if (v >= lo * (1 - 1e-12) && v <= hi * (1 + 1e-12)) out.push_back({v, label(v, k)});
    }
  if (out.size() >= 2) return out;
  return nice_ticks(lo, hi, target);
}

std::string render_svg(const Figure& f) {
  const Scenario& s = *f.scenario;
  const Palette palette = f.style.palette;
  const Colours& k = colours(palette);
  const Box world = world_box(f);
  const std::vector<LegendEntry> entries = legend_entries(f);
  double y_label_width = 0;
  for (const Tick& t : nice_ticks(world.ymin, world.ymax, 8)) y_label_width = std::max(y_label_width, text_width(t.label, kTickFont));
  const Layout l = layout(f, world, entries, y_label_width);
  const Canvas c(world, l.left, l.top, l.plot_width);
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" " << size_attributes(f.style, l.width, l.height)
    << " viewBox=\"0 0 " << num(l.width) << " " << num(l.height) << "\">\n"
    << "<title>" << escape(f.title.empty() ? s.name : f.title) << "</title>\n"
    << "<defs><clipPath id=\"plot\"><rect x=\"" << num(c.left()) << "\" y=\"" << num(c.top()) << "\" width=\""
    << num(c.width()) << "\" height=\"" << num(c.height()) << "\"/></clipPath></defs>\n"
    << "<rect x=\"0\" y=\"0\" width=\"" << num(l.width) << "\" height=\"" << num(l.height) << "\" fill=\"#ffffff\"/>\n";
  if (f.style.show_title && !f.title.empty())
    o << "<text x=\"" << num(c.left() + c.width() / 2) << "\" y=\"" << num(10 + kTitleFont) << "\" text-anchor=\"middle\" font-family=\""
      << kFontFamily << "\" font-size=\"" << num(kTitleFont) << "\">" << escape(f.title) << "</text>\n";
  o << "<g clip-path=\"url(#plot)\">\n";
  draw_world(o, c, s, f.cspace, f.grid, k);
  for (std::size_t i = 0; i < f.paths.size(); ++i) draw_path(o, c, f.paths[i], i, palette);
  if (s.start && s.robot_radius && *s.robot_radius > 0)
    o << "<circle cx=\"" << num(c.X(s.start->x)) << "\" cy=\"" << num(c.Y(s.start->y)) << "\" r=\""
      << num(*s.robot_radius * c.scale()) << "\" fill=\"none\" stroke=\"" << k.robot << "\" stroke-width=\"1\"/>\n";
  auto label = [&](Point p, const char* text, bool start) {
    start_goal_marker(o, c.X(p.x), c.Y(p.y), start, k);
    o << "<text x=\"" << num(c.X(p.x) + 7) << "\" y=\"" << num(c.Y(p.y) - 7) << "\" font-family=\"" << kFontFamily
      << "\" font-size=\"" << num(kLabelFont) << "\" font-weight=\"bold\">" << text << "</text>\n";
  };
  o << "</g>\n";
  if (s.start) label(*s.start, "SP", true);
  if (s.goal) label(*s.goal, "GP", false);
  o << "<rect x=\"" << num(c.left()) << "\" y=\"" << num(c.top()) << "\" width=\"" << num(c.width())
    << "\" height=\"" << num(c.height()) << "\" fill=\"none\" stroke=\"#000000\"/>\n";
  axes(o, c, f.style.units);
  if (f.style.legend) draw_legend(o, entries, l.legend, c.left(), l.legend_top, palette);
  o << "</svg>\n";
  return o.str();
}

namespace {

// Per iteration, the median of the runs that have a finite value there (a run that stopped
// early keeps its last value).
std::vector<double> median_series(const std::vector<std::vector<double>>& runs) {
  std::size_t n = 0;
  for (const auto& r : runs) n = std::max(n, r.size());
  std::vector<double> out(n, std::nan(""));
  std::vector<double> at;
  for (std::size_t i = 0; i < n; ++i) {
    at.clear();
    for (const auto& r : runs)
      if (!r.empty() && std::isfinite(r[std::min(i, r.size() - 1)])) at.push_back(r[std::min(i, r.size() - 1)]);
    if (at.empty()) continue;
    std::sort(at.begin(), at.end());
    out[i] = at.size() % 2 ? at[at.size() / 2] : (at[at.size() / 2 - 1] + at[at.size() / 2]) / 2;
  }
  return out;
}

}  // namespace

std::string render_convergence_svg(const ConvergenceFigure& f) {
  const FigureStyle& st = f.style;
  const double W = st.width ? st.width->px() : 640, H = st.height ? st.height->px() : W * 0.6;
  const bool log = f.log_scale;
  auto usable = [&](double v) { return std::isfinite(v) && (!log || v > 0); };
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::size_t iterations = 0;
  for (const auto& r : f.runs) {
    iterations = std::max(iterations, r.size());
    for (double v : r)
      if (usable(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  const bool have = std::isfinite(lo);
  if (have && f.optimum && usable(*f.optimum)) lo = std::min(lo, *f.optimum), hi = std::max(hi, *f.optimum);
  // A flat series gets a narrow window around its value, and says so: no invented range.
  const bool flat = have && hi - lo <= 1e-9 * std::max(std::abs(hi), 1e-300);
  const double flat_value = hi;
  if (flat) {
    const double v = hi, half = std::max(std::abs(v) * 1e-3, 1e-12);
    lo = log ? v / (1 + 1e-3) : v - half;
    hi = log ? v * (1 + 1e-3) : v + half;
  } else if (have) {  // a little air above and below
    if (log) {
      const double a = std::log10(lo), b = std::log10(hi), m = 0.04 * (b - a);
      lo = std::pow(10, a - m), hi = std::pow(10, b + m);
    } else {
      const double m = 0.04 * (hi - lo);
      lo -= m, hi += m;
    }
  }
  const Colours& k = colours(st.palette);
  const bool titled = st.show_title && !f.title.empty();
  std::vector<Tick> yticks = !have ? std::vector<Tick>{} : log ? nice_log_ticks(lo, hi, 5) : nice_ticks(lo, hi, 5);
  double y_label_width = 0;
  for (const Tick& t : yticks) y_label_width = std::max(y_label_width, text_width(t.label, kTickFont));
  const double L = 6 + 1.2 * kLabelFont + y_label_width + 8, R = 14, T = titled ? 10 + kTitleFont + 8 : 12;
  const bool many = f.runs.size() > 1;
  const int legend_rows = have ? 1 : 0;
  const double B = 4 + kTickFont + 8 + kLabelFont + 8 + legend_rows * kLegendRow + 4;
  const double pw = W - L - R, ph = H - T - B;
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" "
    << size_attributes(st, W, H) << " viewBox=\"0 0 " << num(W) << " " << num(H) << "\">\n<title>" << escape(f.title)
    << "</title>\n<rect width=\"" << num(W) << "\" height=\"" << num(H) << "\" fill=\"#ffffff\"/>\n";
  if (titled)
    o << "<text x=\"" << num(L + pw / 2) << "\" y=\"" << num(10 + kTitleFont) << "\" text-anchor=\"middle\" font-family=\""
      << kFontFamily << "\" font-size=\"" << num(kTitleFont) << "\">" << escape(f.title) << "</text>\n";
  o << "<rect x=\"" << num(L) << "\" y=\"" << num(T) << "\" width=\"" << num(pw) << "\" height=\"" << num(ph)
    << "\" fill=\"none\" stroke=\"#000000\"/>\n";
  o << "<g font-family=\"" << kFontFamily << "\" font-size=\"" << num(kTickFont) << "\" fill=\"#000000\">\n";
  const double yl = T + ph / 2, xl = 4 + 0.8 * kLabelFont;
  o << "<text x=\"" << num(L + pw / 2) << "\" y=\"" << num(T + ph + 8 + kTickFont + kLabelFont) << "\" text-anchor=\"middle\" font-size=\""
    << num(kLabelFont) << "\">iteration</text>\n<text x=\"" << num(xl) << "\" y=\"" << num(yl) << "\" text-anchor=\"middle\" font-size=\""
    << num(kLabelFont) << "\" transform=\"rotate(-90 " << num(xl) << " " << num(yl) << ")\">best cost"
    << (log ? " (log scale)" : "") << "</text>\n";
  if (!have) {
    o << "<text x=\"" << num(L + pw / 2) << "\" y=\"" << num(T + ph / 2) << "\" text-anchor=\"middle\">"
      << (iterations == 0 ? "no PSO iterations ran: the guide route needed no search" : "no feasible particle")
      << "</text>\n</g>\n</svg>\n";
    return o.str();
  }
  auto fy = [&](double v) { return log ? std::log10(v) : v; };
  const double flo = fy(lo), fhi = fy(hi);
  const double n = static_cast<double>(std::max<std::size_t>(iterations, 2));
  auto X = [&](double iteration) { return L + (iteration - 1) / (n - 1) * pw; };  // iterations count from 1
  auto Y = [&](double v) { return T + (fhi - fy(v)) / (fhi - flo) * ph; };
  for (const Tick& t : yticks) {
    const double y = Y(t.value);
    o << "<line x1=\"" << num(L - 4) << "\" y1=\"" << num(y) << "\" x2=\"" << num(L) << "\" y2=\"" << num(y)
      << "\" stroke=\"#000000\"/><text x=\"" << num(L - 6) << "\" y=\"" << num(y + 0.35 * kTickFont) << "\" text-anchor=\"end\">"
      << t.label << "</text>\n";
  }
  std::vector<Tick> xticks = nice_ticks(1, n, std::max(2, static_cast<int>(pw / 80)));
  if (n - 1 < 2) xticks = {{1, "1"}, {n, fixed_label(n, 0)}};
  for (const Tick& t : xticks) {
    if (t.value != std::floor(t.value)) continue;  // iterations are whole
    o << "<line x1=\"" << num(X(t.value)) << "\" y1=\"" << num(T + ph) << "\" x2=\"" << num(X(t.value)) << "\" y2=\""
      << num(T + ph + 4) << "\" stroke=\"#000000\"/><text x=\"" << num(X(t.value)) << "\" y=\"" << num(T + ph + 4 + kTickFont)
      << "\" text-anchor=\"middle\">" << t.label << "</text>\n";
  }
  o << "</g>\n";
  auto polyline = [&](const std::vector<double>& series, const char* colour, double width, const char* extra) {
    o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << num(width) << "\"" << extra << " points=\"";
    for (std::size_t i = 0; i < series.size(); ++i)
      if (usable(series[i])) o << num(X(static_cast<double>(i + 1))) << "," << num(Y(series[i])) << " ";
    if (series.size() == 1 && usable(series[0])) o << num(X(n)) << "," << num(Y(series[0])) << " ";  // one value: a level line
    o << "\"/>\n";
  };
  const char* run_colour = many ? k.paths[1] : k.paths[0];
  for (const auto& r : f.runs) polyline(r, run_colour, many ? 0.8 : 2, many ? " stroke-opacity=\"0.55\"" : "");
  if (many) polyline(median_series(f.runs), k.paths[0], 2.4, "");
  if (f.optimum && usable(*f.optimum))
    o << "<line x1=\"" << num(L) << "\" y1=\"" << num(Y(*f.optimum)) << "\" x2=\"" << num(L + pw) << "\" y2=\"" << num(Y(*f.optimum))
      << "\" stroke=\"#000000\" stroke-width=\"1.2\" stroke-dasharray=\"6 3\"/>\n";
  // the legend, under the axis label
  std::vector<std::pair<std::string, int>> items;  // text, 0 run / 1 median / 2 optimum
  if (many) items.push_back({std::to_string(f.runs.size()) + " runs", 0}), items.push_back({"median", 1});
  else items.push_back({"best cost", 1});
  if (f.optimum && usable(*f.optimum)) items.push_back({"optimum " + length_text(*f.optimum), 2});
  if (flat) items.push_back({"flat: every iteration at " + length_text(flat_value) + " (window \xC2\xB1" "0.1 %)", 3});
  double x = L;
  const double y = H - 4 - kLegendRow / 2;
  o << "<g font-family=\"" << kFontFamily << "\" font-size=\"" << num(kLegendFont) << "\" fill=\"#000000\">\n";
  for (const auto& [text, kind] : items) {
    if (kind <= 2) {
      const char* colour = kind == 0 ? run_colour : kind == 1 ? k.paths[0] : "#000000";
      o << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + kSwatch) << "\" y2=\"" << num(y) << "\" stroke=\""
        << colour << "\" stroke-width=\"" << (kind == 0 ? "0.8" : "2") << "\"" << (kind == 2 ? " stroke-dasharray=\"6 3\"" : "") << "/>\n";
      x += kSwatch + kSwatchGap;
    }
    o << "<text x=\"" << num(x) << "\" y=\"" << num(y + 0.35 * kLegendFont) << "\">" << escape(text) << "</text>\n";
    x += text_width(text, kLegendFont) + kEntryGap;
  }
  o << "</g>\n</svg>\n";
  return o.str();
}

}  // namespace psoplan

namespace psoplan {
namespace {

// The trace's stages (grid lines; pso has one) and, per stage, its snapshots by iteration.
struct TraceIndex {
  int stages = 0, last_iteration = 0;
  std::vector<std::vector<const SwarmSnapshot*>> by_stage;  // [stage][iteration order]
  explicit TraceIndex(const SwarmTrace& t) {
    for (const SwarmSnapshot& s : t.snapshots) stages = std::max(stages, s.stage + 1), last_iteration = std::max(last_iteration, s.iteration);
    by_stage.resize(stages);
    for (const SwarmSnapshot& s : t.snapshots) by_stage[s.stage].push_back(&s);
  }
  // The stage's snapshot at the iteration, or its last before it (a stage that stopped early).
  const SwarmSnapshot* at(int stage, int iteration) const {
    const SwarmSnapshot* best = nullptr;
    for (const SwarmSnapshot* s : by_stage[stage])
      if (s->iteration <= iteration) best = s;
    return best;
  }
};

std::string polyline_svg(const Canvas& c, const std::vector<Point>& path, const char* colour, double width,
                         const char* extra = "") {
  std::ostringstream o;
  o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << num(width)
    << "\" stroke-linejoin=\"round\"" << extra << " points=\"";
  for (Point p : path) o << num(c.X(p.x)) << "," << num(c.Y(p.y)) << " ";
  o << "\"/>\n";
  return o.str();
}

// One picture of the swarm: pso's particles (thin paths) and gbest (bold); the paper's
// particles (dots on their lines) and the path so far to gbest (bold).
void draw_swarm(std::ostringstream& o, const Canvas& c, const std::vector<const SwarmSnapshot*>& shots,
                const std::vector<Point>& best, const Colours& k, bool points) {
  for (const SwarmSnapshot* s : shots)
    for (const std::vector<Point>& p : s->particles) {
      if (points)
        for (Point q : p) o << "<circle cx=\"" << num(c.X(q.x)) << "\" cy=\"" << num(c.Y(q.y)) << "\" r=\"2\" fill=\"" << k.paths[1] << "\"/>\n";
      else
        o << polyline_svg(c, p, k.paths[1], 0.8, " stroke-opacity=\"0.6\"");
    }
  o << polyline_svg(c, best, k.paths[0], 2.2);
}

void draw_endpoints(std::ostringstream& o, const Canvas& c, const Scenario& s, const Colours& k) {
  if (s.start) o << mark_svg(Mark::circle, c.X(s.start->x), c.Y(s.start->y), k.start, 4);
  if (s.goal) o << mark_svg(Mark::square, c.X(s.goal->x), c.Y(s.goal->y), k.goal, 4);
}

// The paper's path at an iteration: start, each line's gbest then, goal.
std::vector<Point> paper_path_at(const TraceIndex& t, int iteration, const Scenario& s) {
  std::vector<Point> path;
  if (s.start) path.push_back(*s.start);
  for (int stage = 0; stage < t.stages; ++stage)
    if (const SwarmSnapshot* shot = t.at(stage, iteration))
      if (!shot->best.empty()) path.push_back(shot->best.back());
  if (s.goal) path.push_back(*s.goal);
  return path;
}

void swarm_legend(std::ostringstream& o, double x, double y, const Colours& k, const SwarmTrace& t, bool points,
                  const std::string& best) {
  o << "<g font-family=\"" << kFontFamily << "\" font-size=\"" << num(kLegendFont) << "\" fill=\"#000000\">\n";
  const std::string kept = "particles (the first " + std::to_string(t.keep) + ")";
  if (points) o << "<circle cx=\"" << num(x + kSwatch / 2) << "\" cy=\"" << num(y) << "\" r=\"2.5\" fill=\"" << k.paths[1] << "\"/>\n";
  else o << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + kSwatch) << "\" y2=\"" << num(y) << "\" stroke=\"" << k.paths[1] << "\"/>\n";
  o << "<text x=\"" << num(x + kSwatch + kSwatchGap) << "\" y=\"" << num(y + 0.35 * kLegendFont) << "\">" << escape(kept) << "</text>\n";
  x += kSwatch + kSwatchGap + text_width(kept, kLegendFont) + kEntryGap;
  o << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + kSwatch) << "\" y2=\"" << num(y) << "\" stroke=\""
    << k.paths[0] << "\" stroke-width=\"2.2\"/>\n<text x=\"" << num(x + kSwatch + kSwatchGap) << "\" y=\"" << num(y + 0.35 * kLegendFont)
    << "\">" << best << "</text>\n</g>\n";
}

std::string svg_open(const FigureStyle& st, double W, double H, const std::string& title) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" "
    << size_attributes(st, W, H) << " viewBox=\"0 0 " << num(W) << " " << num(H) << "\">\n<title>" << escape(title)
    << "</title>\n<rect width=\"" << num(W) << "\" height=\"" << num(H) << "\" fill=\"#ffffff\"/>\n";
  if (st.show_title && !title.empty())
    o << "<text x=\"" << num(W / 2) << "\" y=\"" << num(10 + kTitleFont) << "\" text-anchor=\"middle\" font-family=\""
      << kFontFamily << "\" font-size=\"" << num(kTitleFont) << "\">" << escape(title) << "</text>\n";
  return o.str();
}

std::string no_swarm_note(double x, double y) {
  return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" text-anchor=\"middle\" font-family=\"" + kFontFamily +
         "\" font-size=\"" + num(kLabelFont) +
         "\">no swarm ran: the guide is proven optimal (pso's --swarm-on-optimal-guide runs it anyway)</text>\n";
}

Box swarm_world(const SwarmFigure& f) {
  Figure plain{f.scenario, f.cspace, nullptr, "", {}, f.style};
  if (f.style.crop)
    for (const SwarmSnapshot& s : f.trace->snapshots) {
      plain.paths.push_back({"", s.best, {}, {}, false});
      for (const auto& p : s.particles) plain.paths.push_back({"", p, {}, {}, false});
    }
  return world_box(plain);
}

}  // namespace

std::string render_swarm_strip(const SwarmFigure& f) {
  const Scenario& s = *f.scenario;
  const SwarmTrace& trace = *f.trace;
  const Colours& k = colours(f.style.palette);
  const TraceIndex t(trace);
  const bool paper = trace.per_line;
  std::vector<int> iterations;
  for (int it : {0, 5, 20, t.last_iteration})
    if (it <= t.last_iteration && (iterations.empty() || it > iterations.back())) iterations.push_back(it);
  const Box world = swarm_world(f);
  const double W = f.style.width ? f.style.width->px() : 640, gap = 12, margin = 10;
  const int columns = iterations.size() > 1 ? 2 : 1, rows = static_cast<int>((iterations.size() + 1) / 2);
  const double panel = (W - 2 * margin - (columns - 1) * gap) / columns;
  const double panel_h = panel * (world.ymax - world.ymin) / (world.xmax - world.xmin);
  const double top = f.style.show_title && !f.title.empty() ? 10 + kTitleFont + 8 : 10, label = kLabelFont + 6;
  const double H = top + rows * (label + panel_h + gap) + kLegendRow + 8;
  std::ostringstream o;
  o << svg_open(f.style, W, H, f.title);
  if (trace.snapshots.empty()) {
    o << no_swarm_note(W / 2, top + 40) << "</svg>\n";
    return o.str();
  }
  for (std::size_t p = 0; p < iterations.size(); ++p) {
    const double x0 = margin + (p % 2) * (panel + gap), y0 = top + (p / 2) * (label + panel_h + gap);
    const Canvas c(world, x0, y0 + label, panel);
    const std::string clip = "panel" + std::to_string(p);
    o << "<defs><clipPath id=\"" << clip << "\"><rect x=\"" << num(c.left()) << "\" y=\"" << num(c.top()) << "\" width=\"" << num(c.width())
      << "\" height=\"" << num(c.height()) << "\"/></clipPath></defs>\n";
    o << "<text x=\"" << num(x0) << "\" y=\"" << num(y0 + kLabelFont) << "\" font-family=\"" << kFontFamily << "\" font-size=\""
      << num(kLabelFont) << "\">iteration " << iterations[p] << (iterations[p] == t.last_iteration ? " (the last)" : "") << "</text>\n";
    o << "<g clip-path=\"url(#" << clip << ")\">\n";
    draw_world(o, c, s, f.cspace, f.grid, k);
    std::vector<const SwarmSnapshot*> shots;
    for (int stage = 0; stage < t.stages; ++stage)
      if (const SwarmSnapshot* shot = t.at(stage, iterations[p])) shots.push_back(shot);
    draw_swarm(o, c, shots, paper ? paper_path_at(t, iterations[p], s) : shots.front()->best, k, paper);
    draw_endpoints(o, c, s, k);
    o << "</g>\n<rect x=\"" << num(c.left()) << "\" y=\"" << num(c.top()) << "\" width=\"" << num(c.width()) << "\" height=\""
      << num(c.height()) << "\" fill=\"none\" stroke=\"#000000\"/>\n";
  }
  swarm_legend(o, margin, H - 4 - kLegendRow / 2, k, trace, paper, paper ? "gbest of each line, joined" : "gbest");
  o << "</svg>\n";
  return o.str();
}

std::string render_swarm_animation(const SwarmFigure& f) {
  const Scenario& s = *f.scenario;
  const SwarmTrace& trace = *f.trace;
  const Colours& k = colours(f.style.palette);
  const TraceIndex t(trace);
  const bool paper = trace.per_line;
  // the frames: pso every iteration (at most 100, evenly); the paper's planner, line by line,
  // iterations 0, 5, 20 and the last of each
  std::vector<const SwarmSnapshot*> frames;
  if (paper) {
    for (int stage = 0; stage < t.stages; ++stage)
      for (const SwarmSnapshot* shot : t.by_stage[stage])
        if (shot->iteration == 0 || shot->iteration == 5 || shot->iteration == 20 || shot == t.by_stage[stage].back())
          frames.push_back(shot);
  } else if (!trace.snapshots.empty()) {
    const std::size_t n = trace.snapshots.size(), every = (n + 99) / 100;
    for (std::size_t i = 0; i < n; i += every) frames.push_back(&trace.snapshots[i]);
    if (frames.back() != &trace.snapshots.back()) frames.push_back(&trace.snapshots.back());
  }
  const Box world = swarm_world(f);
  const double W = f.style.width ? f.style.width->px() : 640, margin = 10;
  const double top = f.style.show_title && !f.title.empty() ? 10 + kTitleFont + 8 : 10, counter = kLabelFont + 6;
  const Canvas c(world, margin, top + counter, W - 2 * margin);
  const double H = c.top() + c.height() + 8 + kLegendRow + 6;
  std::ostringstream o;
  o << svg_open(f.style, W, H, f.title);
  if (frames.empty()) {
    o << no_swarm_note(W / 2, top + 40) << "</svg>\n";
    return o.str();
  }
  o << "<defs><clipPath id=\"plot\"><rect x=\"" << num(c.left()) << "\" y=\"" << num(c.top()) << "\" width=\"" << num(c.width())
    << "\" height=\"" << num(c.height()) << "\"/></clipPath></defs>\n<g clip-path=\"url(#plot)\">\n";
  draw_world(o, c, s, f.cspace, f.grid, k);
  o << "</g>\n";
  const double step = paper ? 0.08 : 0.15, total = step * frames.size();
  char dur[32];
  std::snprintf(dur, sizeof dur, "%.2fs", total);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const SwarmSnapshot& shot = *frames[i];
    const bool last = i + 1 == frames.size();
    // shown from i/F to (i+1)/F of each loop; the last frame is the still picture
    char key[96];
    std::snprintf(key, sizeof key, "0;%.6f;%.6f", static_cast<double>(i) / frames.size(), static_cast<double>(i + 1) / frames.size());
    o << "<g visibility=\"" << (last ? "visible" : "hidden") << "\">\n<animate attributeName=\"visibility\" values=\"hidden;visible;hidden\" keyTimes=\""
      << key << "\" calcMode=\"discrete\" dur=\"" << dur << "\" repeatCount=\"indefinite\"/>\n";
    o << "<g clip-path=\"url(#plot)\">\n";
    draw_swarm(o, c, {&shot}, shot.best, k, paper);
    draw_endpoints(o, c, s, k);
    o << "</g>\n<text x=\"" << num(margin) << "\" y=\"" << num(top + kLabelFont) << "\" font-family=\"" << kFontFamily
      << "\" font-size=\"" << num(kLabelFont) << "\">";
    if (paper) o << "grid line " << shot.stage + 1 << " of " << t.stages << ", ";
    o << "iteration " << shot.iteration << " of " << t.last_iteration << "</text>\n</g>\n";
  }
  o << "<rect x=\"" << num(c.left()) << "\" y=\"" << num(c.top()) << "\" width=\"" << num(c.width()) << "\" height=\"" << num(c.height())
    << "\" fill=\"none\" stroke=\"#000000\"/>\n";
  swarm_legend(o, margin, H - 4 - kLegendRow / 2, k, trace, paper, paper ? "the path so far, to this line's gbest" : "gbest");
  o << "</svg>\n";
  return o.str();
}

}  // namespace psoplan
