// Internal: what every figure draws with (psoplan/io/svg.h's figures: the path figure in svg.cpp,
// the convergence plot in convergence_svg.cpp, the swarm in swarm_svg.cpp). Not installed.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "psoplan/geometry/predicates.h"
#include "psoplan/io/errors.h"
#include "psoplan/io/svg.h"

namespace psoplan::svg_drawing {


// Font sizes in px (96 per inch): 10 px is 7.5 pt, legible in an 85 mm column.
constexpr double kTickFont = 10, kLabelFont = 11, kTitleFont = 13, kLegendFont = 10;
constexpr const char* kFontFamily = "Helvetica, Arial, sans-serif";
// A plot is at most this many times as high as the width it may take: a tall world's plot is
// narrower instead (a 1 x 100 corridor would otherwise be 64,000 px high).
constexpr double kTallest = 1.5;

inline std::string escape(const std::string& s) {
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

inline std::string num(double v) {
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

inline DrawnArc drawn_arc(Point a, Point m, Point b) {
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
inline void for_each_piece(const CurvedPath& curve, F f) {
  for (std::size_t i = 0; i + 1 < curve.size();) {
    const bool arc = curve[i + 1].arc_middle && i + 2 < curve.size();
    f(curve[i].p, curve[i + 1].p, curve[arc ? i + 2 : i + 1].p, arc);
    i += arc ? 2 : 1;
  }
}

// The curve's vertices, and points along its arcs so that bulges stay in the window.
inline void extend_by_curve(Box& b, const CurvedPath& curve) {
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

inline const Colours& colours(Palette p) {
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
inline PathStyle path_style(Palette p, std::size_t k) {
  return {colours(p).paths[k % 8], kDashes[k % kDashes.size()], kMarks[k % kMarks.size()]};
}

inline std::string dash_attribute(const char* dash) {
  return *dash ? std::string(" stroke-dasharray=\"") + dash + "\"" : std::string();
}

// A marker of about 7 px centred on (x, y), in page coordinates.
inline std::string mark_svg(Mark m, double x, double y, const char* fill, double size = 3.5) {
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

inline std::string fixed_label(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", std::max(0, decimals), v);
  std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos) return "0";  // no "-0"
  return s;
}

inline double nice_step(double range, int target) {
  const double raw = range / std::max(1, target);
  const double p = std::pow(10, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw * 0.999) return m * p;
  return 10 * p;
}

// The multiples of `step` in [lo, hi], labelled to the step's decimals (empty when the step is
// below the coordinates' resolution).
inline std::vector<Tick> ticks_at_step(double lo, double hi, double step) {
  std::vector<Tick> out;
  const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
  if (!(last - first <= 60)) return out;
  const int decimals = static_cast<int>(std::max(0.0, -std::floor(std::log10(step) + 1e-9)));
  // by index: where a step is below an ulp of lo, first + 1 == first and a "++k" never ends
  for (int i = 0; i <= static_cast<int>(last - first); ++i) {
    const double v = (first + i) * step;
    if (out.empty() || v > out.back().value) out.push_back({v, fixed_label(v, decimals)});
  }
  return out;
}

inline int tick_count(double lo, double hi, double step) {
  return static_cast<int>(std::floor(hi / step + 1e-9) - std::ceil(lo / step - 1e-9)) + 1;
}

// The next smaller step of 1, 2, 5 x 10^k: 10 -> 5 -> 2 -> 1.
inline double smaller_step(double step) {
  const double p = std::pow(10, std::floor(std::log10(step) + 1e-9)), m = step / p;
  return m > 4.5 ? 2 * p : m > 1.5 ? p : 0.5 * p;
}

// One step for both axes of an equal-aspect plot `plot_w` x `plot_h` px: a tick about every
// 70 px along x and 55 px along y, the finer of the two, and fine enough for at least three
// labels on each axis.
inline double shared_step(const Box& w, double plot_w, double plot_h) {
  double step = std::min(nice_step(w.xmax - w.xmin, std::max(2, static_cast<int>(plot_w / 70))),
                         nice_step(w.ymax - w.ymin, std::max(2, static_cast<int>(plot_h / 55))));
  for (int i = 0; i < 12 && (tick_count(w.xmin, w.xmax, step) < 3 || tick_count(w.ymin, w.ymax, step) < 3); ++i)
    step = smaller_step(step);
  return step;
}

// ---- the path figure's layout ----

// DejaVu Sans's advance widths of ASCII 32 .. 126 in 1/1000 em (it is wider than Helvetica and
// Arial, so text measured with it fits with those too); any other character counts 1 em.
constexpr std::array<short, 95> kCharWidths{
    318, 401, 460, 838, 636, 950, 780, 275, 390, 390, 500, 838, 318, 361, 318, 337, 636, 636, 636, 636, 636, 636, 636, 636,
    636, 636, 337, 337, 838, 838, 838, 531, 1000, 684, 686, 698, 770, 632, 575, 775, 752, 295, 295, 656, 557, 863, 748, 787,
    603, 787, 695, 635, 611, 732, 684, 989, 685, 611, 685, 390, 337, 390, 838, 500, 500, 613, 635, 550, 635, 615, 352, 635,
    634, 278, 278, 579, 278, 974, 634, 612, 635, 635, 411, 521, 392, 634, 592, 818, 592, 592, 525, 636, 337, 636, 838};

// The layout's measure of text at a font size (px) since the first figures: 0.56 em a
// character. Positions follow it, so that figures that fit stay as they were.
inline double text_width(const std::string& s, double font) {
  std::size_t chars = 0;
  for (unsigned char c : s) chars += (c & 0xc0) != 0x80;  // UTF-8: count characters, not bytes
  return 0.56 * font * static_cast<double>(chars);
}

// Whether text fits is decided by the larger of that and the font's own widths, so that no
// text is under-measured (digits and capitals are wider than 0.56 em; bold about 7 % wider).
inline double fit_width(const std::string& s, double font, bool bold = false) {
  double ems = 0;
  for (unsigned char c : s)
    if ((c & 0xc0) != 0x80) ems += c >= 32 && c < 127 ? kCharWidths[c - 32] / 1000.0 : 1.0;
  return std::max(text_width(s, font), ems * (bold ? 1.07 : 1.0) * font);
}

// 6 pt at 96 px per inch: text shrinks to fit down to this size, and no further (then it is
// wrapped, and what still does not fit is cut with a warning).
constexpr double kMinFont = 8;

// Text fitted to a width: in lines, at a font size; `cut` when even kMinFont and `max_lines`
// lines could not hold it all and its end was replaced by "...".
struct FittedText {
  std::vector<std::string> lines;
  double font = 0;
  bool cut = false;
  double height(double leading = 1.2) const { return static_cast<double>(lines.size()) * font * leading; }
};

// Greedy word wrap at spaces; a word wider than the width stays whole on its own line.
inline std::vector<std::string> wrap_words(const std::string& text, double width, double font) {
  std::vector<std::string> lines;
  std::istringstream words(text);
  for (std::string word; words >> word;) {
    if (!lines.empty() && fit_width(lines.back() + " " + word, font) <= width) lines.back() += " " + word;
    else lines.push_back(word);
  }
  if (lines.empty()) lines.emplace_back();
  return lines;
}

// The text on one line at `font`, or a little smaller (down to 80 %, not below kMinFont), when it
// fits; else wrapped into at most `max_lines` lines, at `font` or smaller down to kMinFont; else
// at kMinFont cut to fit, marked `cut`.
inline FittedText fit_text(const std::string& text, double width, double font, int max_lines) {
  for (double f = font; f >= std::max(kMinFont, 0.8 * font) - 1e-9; f -= 0.5)
    if (fit_width(text, f) <= width) return {{text}, f, false};
  for (double f = font; f >= kMinFont - 1e-9; f -= 0.5) {
    std::vector<std::string> lines = wrap_words(text, width, f);
    bool fits = static_cast<int>(lines.size()) <= max_lines;
    for (const std::string& l : lines) fits = fits && fit_width(l, f) <= width;
    if (fits) return {lines, f, false};
  }
  // cut: fill the lines character by character (UTF-8 whole), the last ending in "..."
  FittedText t{{}, kMinFont, true};
  std::size_t at = 0;
  while (at < text.size() && static_cast<int>(t.lines.size()) < max_lines) {
    const bool last = static_cast<int>(t.lines.size()) + 1 == max_lines;
    std::string line;
    while (at < text.size()) {
      std::size_t next = at + 1;
      while (next < text.size() && (static_cast<unsigned char>(text[next]) & 0xc0) == 0x80) ++next;
      const std::string longer = line + text.substr(at, next - at);
      if (fit_width(last ? longer + "..." : longer, kMinFont) > width && !line.empty()) break;
      line = longer, at = next;
    }
    t.lines.push_back(last && at < text.size() ? line + "..." : line);
  }
  t.cut = at < text.size();
  return t;
}

// <text> elements for fitted lines: the first line's baseline at y, the others below it.
inline std::string text_lines_svg(const FittedText& t, double x, double y, const char* anchor, const std::string& extra = "") {
  std::string o;
  for (std::size_t i = 0; i < t.lines.size(); ++i)
    o += "<text x=\"" + num(x) + "\" y=\"" + num(y + static_cast<double>(i) * 1.2 * t.font) + "\"" +
         (*anchor ? std::string(" text-anchor=\"") + anchor + "\"" : std::string()) + extra + ">" + escape(t.lines[i]) + "</text>\n";
  return o;
}

struct LegendEntry {
  enum Kind { obstacle, cspace, path, start, goal, robot } kind;
  std::string text;
  std::size_t path_index = 0;
};

constexpr double kSwatch = 24, kSwatchGap = 5, kEntryGap = 14, kLegendRow = 15;

// The legend's rows when it may be `width` px wide: indices into the entries.
inline std::vector<std::vector<std::size_t>> legend_rows(const std::vector<LegendEntry>& entries, double width) {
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

inline double curve_length(const CurvedPath& curve) {
  double total = 0;
  for_each_piece(curve, [&](Point a, Point m, Point b, bool is_arc) {
    const DrawnArc arc = is_arc ? drawn_arc(a, m, b) : DrawnArc{};
    total += is_arc && !arc.degenerate ? arc.radius * std::abs(arc.sweep) : distance(a, b);
  });
  return total;
}

// Points along a path at evenly spaced fractions of its length (its markers' places).
inline std::vector<Point> points_along(const std::vector<Point>& path, int count) {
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
inline std::vector<Point> drawn_points(const FigurePath& p) {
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

// What the drawing code reads of a figure's problem: the world's obstacles, radius and bounds,
// and the endpoints given.
struct Scene {
  const std::vector<Obstacle>& obstacles;
  std::optional<Point> start, goal;
  std::optional<double> robot_radius;
  std::optional<Box> bounds;
  std::string name;
};
template <class F>
Scene scene_of(const F& f) {
  const World& w = *f.world;
  return {w.obstacles(), f.start, f.goal, w.robot_radius(), w.options().bounds, w.source()};
}

// The world window: the bounds, or everything drawn plus a 5 % margin; with crop, the paths
// (and start and goal) plus a margin of 8 % of their extent, at least three robot radii.
inline Box world_box(const Figure& f) {
  const Scene s = scene_of(f);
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

 private:
  Box w_;
  double left_, top_, scale_, width_, height_;
};


inline std::string length_text(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

// The width/height attributes: mm when the user asked for mm, else px.
inline std::string size_attributes(const FigureStyle& st, double width_px, double height_px) {
  const bool mm = (st.width && st.width->mm) || (!st.width && st.height && st.height->mm);
  if (!mm) return "width=\"" + num(width_px) + "\" height=\"" + num(height_px) + "\"";
  return "width=\"" + num(width_px * 25.4 / 96) + "mm\" height=\"" + num(height_px * 25.4 / 96) + "mm\"";
}

// The grid lines, the C-space (the true disk's curve polygons, or the k-gon's polygons) and the
// obstacles.
inline void draw_world(std::ostringstream& o, const Canvas& c, const Scene& s, const ConfigurationSpace* cspace,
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
  if (cspace && cspace->options().cspace == CSpaceModel::disk)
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

}  // namespace psoplan::svg_drawing
