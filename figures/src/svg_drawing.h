// Internal: what every figure draws with (psoplan/figures/svg.h's figures: the path figure in svg.cpp,
// the convergence plot in convergence_svg.cpp, the swarm in swarm_svg.cpp). Not installed.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "psoplan/io/errors.h"
#include "psoplan/figures/svg.h"

namespace psoplan {

// The ticks of an axis over [lo, hi]: multiples of 1, 2 or 5 x 10^k, about `target` of them
// (at least two when the range allows), with labels printed to the step's decimals.
struct Tick {
  double value;
  std::string label;
};
std::vector<Tick> nice_ticks(double lo, double hi, int target = 6);
// On a log axis: powers of ten when the range spans a decade or more, else 1, 2, 5 x 10^k,
// else the linear ticks.
std::vector<Tick> nice_log_ticks(double lo, double hi, int target = 6);

}  // namespace psoplan

namespace psoplan::svg_drawing {


// Font sizes in px (96 per inch): 10 px is 7.5 pt, legible in an 85 mm column.
constexpr double kTickFont = 10, kLabelFont = 11, kTitleFont = 13, kLegendFont = 10;
constexpr const char* kFontFamily = "Helvetica, Arial, sans-serif";
// A plot is at most this many times as high as the width it may take: a tall world's plot is
// narrower instead (a 1 x 100 corridor would otherwise be 64,000 px high).
constexpr double kTallest = 1.5;

std::string escape(const std::string& s);

std::string num(double v);

// An arc of a curve as drawn (doubles are plenty for a picture): the circle through its three
// points, and the signed angle from its start to its end (> 0 counter-clockwise).
struct DrawnArc {
  Point c;
  double radius = 0, start = 0, sweep = 0;
  bool degenerate = false;  // collinear points: drawn as a straight line
};

DrawnArc drawn_arc(Point a, Point m, Point b);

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
void extend_by_curve(Box& b, const CurvedPath& curve);

// ---- palettes: a colour per role, and per path a colour, a dash and a marker ----

struct Colours {
  const char* obstacle;
  const char* cspace_fill;
  const char* cspace_stroke;
  const char* grid;
  const char* start;
  const char* goal;
  const char* robot;
  const char* mover;  // a moving obstacle (motion figures)
  std::array<const char*, 8> paths;
};

const Colours& colours(Palette p);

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
PathStyle path_style(Palette p, std::size_t k);

std::string dash_attribute(const char* dash);

// A marker of about 7 px centred on (x, y), in page coordinates.
std::string mark_svg(Mark m, double x, double y, const char* fill, double size = 3.5);

// ---- ticks ----

std::string fixed_label(double v, int decimals);

double nice_step(double range, int target);

// The multiples of `step` in [lo, hi], labelled to the step's decimals (empty when the step is
// below the coordinates' resolution).
std::vector<Tick> ticks_at_step(double lo, double hi, double step);

int tick_count(double lo, double hi, double step);

// The next smaller step of 1, 2, 5 x 10^k: 10 -> 5 -> 2 -> 1.
double smaller_step(double step);

// One step for both axes of an equal-aspect plot `plot_w` x `plot_h` px: a tick about every
// 70 px along x and 55 px along y, the finer of the two, and fine enough for at least three
// labels on each axis.
double shared_step(const Box& w, double plot_w, double plot_h);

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
double text_width(const std::string& s, double font);

// Whether text fits is decided by the larger of that and the font's own widths, so that no
// text is under-measured (digits and capitals are wider than 0.56 em; bold about 7 % wider).
double fit_width(const std::string& s, double font, bool bold = false);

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
std::vector<std::string> wrap_words(const std::string& text, double width, double font);

// The text on one line at `font`, or a little smaller (down to 80 %, not below kMinFont), when it
// fits; else wrapped into at most `max_lines` lines, at `font` or smaller down to kMinFont; else
// at kMinFont cut to fit, marked `cut`.
FittedText fit_text(const std::string& text, double width, double font, int max_lines);

// <text> elements for fitted lines: the first line's baseline at y, the others below it.
std::string text_lines_svg(const FittedText& t, double x, double y, const char* anchor, const std::string& extra = "");

struct LegendEntry {
  // mover: a moving obstacle; instant: an instant's outline (path_index: which instant, its
  // path_style); robot_at: the robot disk at a time; trace: a timed path, drawn faint; course: a
  // moving obstacle's course with its key times; clock: the animation's clock (its text the
  // widest it shows, drawn by render_page's `clock`)
  enum Kind { obstacle, cspace, path, start, goal, robot, mover, instant, robot_at, trace, course, clock } kind;
  std::string text;
  std::size_t path_index = 0;
};

constexpr double kSwatch = 24, kSwatchGap = 5, kEntryGap = 14, kLegendRow = 15;

// The legend's rows when it may be `width` px wide: indices into the entries.
std::vector<std::vector<std::size_t>> legend_rows(const std::vector<LegendEntry>& entries, double width);

double curve_length(const CurvedPath& curve);

// Points along a path at evenly spaced fractions of its length (its markers' places).
std::vector<Point> points_along(const std::vector<Point>& path, int count);

// A path's shape as drawn: the polyline, or the curve with its arcs cut into short chords.
std::vector<Point> drawn_points(const FigurePath& p);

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

// The world window: the bounds, or everything drawn plus a 5 % margin (on a world with moving
// obstacles, the bounds grown to hold each mover at each of its keys, when one leaves them); with crop, the paths
// (and start and goal) plus a margin of 8 % of their extent, at least three robot radii.
Box world_box(const Figure& f);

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

  std::string ring_path(const Ring& ring) const;
  // "M x y L x y A rx ry 0 large sweep x y ...". SVG's sweep flag 1 is the direction of
  // growing angles in page coordinates, whose y points down: clockwise as seen. The figure
  // shows the world y up, so a world arc drawn clockwise (sweep < 0) takes flag 1.
  std::string curve_path(const CurvedPath& curve) const;
  std::string polygon_path(const Polygon& p) const;
  // A closed curve ring: L for straight pieces, A (elliptical arc, here a circle) for arcs.
  std::string curve_ring_path(const CurvedPath& ring) const;
  std::string curve_polygon_path(const CurvePolygon& p) const;

 private:
  // " A rx ry 0 large sweep x y" for the arc from a through m to b (world coordinates). The
  // figure flips y, so a counter-clockwise arc in the world is drawn with sweep-flag 0.
  std::string arc(Point a, Point m, Point b) const;

 private:
  Box w_;
  double left_, top_, scale_, width_, height_;
};


std::string length_text(double v);

// The width/height attributes: mm when the user asked for mm, else px.
std::string size_attributes(const FigureStyle& st, double width_px, double height_px);

// A polyline stroked `width` px in `colour` (`extra`: more attributes, from a space).
std::string polyline_svg(const Canvas& c, const std::vector<Point>& path, const char* colour, double width,
                         const char* extra = "");
// A path of the path figure: its colour, dash and marker (path_style), 2 px, its vertices marked
// when asked (mark_vertices), four markers along it.
void draw_path(std::ostringstream& o, const Canvas& c, const FigurePath& p, std::size_t index, Palette palette);

// An obstacle's outline as a <circle> or one <path> per polygon, painted by `paint` (attributes,
// e.g. fill="#333333"); polygons fill by the even-odd rule (their holes).
std::string obstacle_svg(const Canvas& c, const Obstacle& ob, const std::string& paint);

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
  const std::string paint = std::string("fill=\"") + k.obstacle + "\"";
  for (const Obstacle& ob : s.obstacles) o << obstacle_svg(c, ob, paint);
}

// A rectangle on the page, in px (y down).
struct PageRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool overlaps(const PageRect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};
// The box a <text> covers: baseline y, anchored at x (its start, or its end), fit_width wide, from
// 0.8 font above the baseline (DejaVu's ascent is 0.76 em) to 0.25 below (its descent: 0.24).
PageRect text_box(const std::string& text, double x, double baseline, double font, bool end_anchor, bool bold = false);

// "SP" / "GP" beside its marker at p: above right, or mirrored where that would leave the plot.
struct EndpointLabel {
  double x, baseline;
  bool end_anchor;
  PageRect box;
};
EndpointLabel endpoint_label_at(const Canvas& c, Point p, const char* text);
// That place first, then above right, above left, below right, below left, beside and above and
// below the marker, farther and farther (7 px to 64 px).
std::vector<EndpointLabel> endpoint_label_places(const Canvas& c, Point p, const char* text);
// The places a figure chose for "SP" and "GP" as it drew its plot (a moving scene's: over no
// obstacle, mover or label), for render_page to draw them at; unset: endpoint_label_at's.
struct EndpointLabels {
  std::optional<EndpointLabel> start, goal;
};

// What a page draws in its plot (clipped to it) or over it (after the frame and the axes).
using PageDrawing = std::function<void(std::ostringstream&, const Canvas&)>;
// What stands in a legend entry's text place (the clock): drawn from x, on the baseline, at font.
using LegendTextDrawing = std::function<void(std::ostringstream&, double x, double baseline, double font)>;
// The path figure's page (render_svg's): the title, the plot drawn by `plot` inside the clip,
// the endpoints with their labels, the frame, the axes, the legend of `entries` (a clock entry's
// text drawn by `clock`), then `over`. The window and layout are the figure's (world_box, its
// paths and style).
std::string render_page(const Figure& f, const std::vector<LegendEntry>& entries, const PageDrawing& plot,
                        std::vector<std::string>* warnings, const PageDrawing& over = nullptr,
                        const LegendTextDrawing& clock = nullptr, const EndpointLabels* endpoints = nullptr);

// A timed path the figures can draw: finite numbers, times that never decrease (its validity is
// the judge's to say: a figure draws invalid paths too); InputError naming the point otherwise.
void check_timed_path(const TimedPath& path);

// The figure's moving obstacles (if any) where they are at time t, filled in the mover colour.
void draw_movers_at(std::ostringstream& o, const Canvas& c, const World& w, double t, const Colours& k);

}  // namespace psoplan::svg_drawing
