#include "psoplan/figures/svg.h"

#include "motion_marks.h"
#include "svg_drawing.h"

namespace psoplan {
namespace {

using namespace svg_drawing;

std::string axis_name(const char* axis, const std::string& units) {
  return units.empty() ? std::string(axis) : std::string(axis) + " (" + units + ")";
}

// The axes, at one step on both (the plot has equal aspect), the tick labels at `font`; the y
// axis's name at `y_name_x`.
void axes(std::ostringstream& o, const Canvas& c, const std::string& units, double step, double font, double y_name_x) {
  const Box& w = c.world();
  o << "<g font-family=\"" << kFontFamily << "\" font-size=\"" << num(font) << "\" fill=\"#000000\">\n";
  const double bottom = c.top() + c.height();
  for (const Tick& t : ticks_at_step(w.xmin, w.xmax, step)) {
    const double X = c.X(t.value);
    o << "<line x1=\"" << num(X) << "\" y1=\"" << num(bottom) << "\" x2=\"" << num(X) << "\" y2=\"" << num(bottom + 4)
      << "\" stroke=\"#000000\"/>\n<text x=\"" << num(X) << "\" y=\"" << num(bottom + 4 + font)
      << "\" text-anchor=\"middle\">" << t.label << "</text>\n";
  }
  for (const Tick& t : ticks_at_step(w.ymin, w.ymax, step)) {
    const double Y = c.Y(t.value);
    o << "<line x1=\"" << num(c.left() - 4) << "\" y1=\"" << num(Y) << "\" x2=\"" << num(c.left()) << "\" y2=\""
      << num(Y) << "\" stroke=\"#000000\"/>\n<text x=\"" << num(c.left() - 6) << "\" y=\"" << num(Y + 0.35 * font)
      << "\" text-anchor=\"end\">" << t.label << "</text>\n";
  }
  o << "<text x=\"" << num(c.left() + c.width() / 2) << "\" y=\"" << num(bottom + 8 + kTickFont + kLabelFont)
    << "\" text-anchor=\"middle\" font-size=\"" << num(kLabelFont) << "\">" << escape(axis_name("x", units)) << "</text>\n";
  const double yl = c.top() + c.height() / 2;
  o << "<text x=\"" << num(y_name_x) << "\" y=\"" << num(yl) << "\" text-anchor=\"middle\" font-size=\"" << num(kLabelFont)
    << "\" transform=\"rotate(-90 " << num(y_name_x) << " " << num(yl) << ")\">" << escape(axis_name("y", units))
    << "</text>\n</g>\n";
}

// The tick font at which the x labels do not overlap (down to kMinFont), and whether they fit.
std::pair<double, bool> tick_font(const Canvas& c, double step) {
  double widest = 0;
  for (const Tick& t : ticks_at_step(c.world().xmin, c.world().xmax, step)) widest = std::max(widest, fit_width(t.label, 1));
  const double room = step * c.scale() - 4;  // 4 px between neighbouring labels
  if (widest * kTickFont <= room) return {kTickFont, true};
  const double font = std::max(kMinFont, std::floor(2 * room / widest) / 2);
  return {font, widest * font <= room && 1.2 * font <= step * c.scale()};
}

void start_goal_marker(std::ostringstream& o, double x, double y, bool start, const Colours& k) {
  o << mark_svg(start ? Mark::circle : Mark::square, x, y, start ? k.start : k.goal, 4.5);
}

// A legend entry placed on the page: its swatch's left, its first line's middle, its text.
struct PlacedEntry {
  std::size_t index;
  double x, y;
  FittedText text;
};

// An entry's swatch, kSwatch wide from x, centred on y.
void legend_swatch(std::ostringstream& o, const LegendEntry& e, double x, double y, Palette palette) {
  const Colours& k = colours(palette);
  const double mid = x + kSwatch / 2;
  switch (e.kind) {
    case LegendEntry::obstacle:
      o << "<rect x=\"" << num(x + 4) << "\" y=\"" << num(y - 5) << "\" width=\"" << num(kSwatch - 8)
        << "\" height=\"10\" fill=\"" << k.obstacle << "\"/>\n";
      break;
    case LegendEntry::mover:
      o << "<rect x=\"" << num(x + 4) << "\" y=\"" << num(y - 5) << "\" width=\"" << num(kSwatch - 8) << "\" height=\"10\" fill=\""
        << k.mover << "\" stroke=\"" << k.obstacle << "\" stroke-width=\"0.8\"/>\n";
      break;
    case LegendEntry::instant: {
      const PathStyle st = path_style(palette, e.path_index);
      o << "<rect x=\"" << num(x + 2) << "\" y=\"" << num(y - 5) << "\" width=\"" << num(kSwatch - 4) << "\" height=\"10\" fill=\"none\" stroke=\""
        << st.colour << "\" stroke-width=\"1.5\"" << dash_attribute(st.dash) << "/>\n" << mark_svg(st.mark, mid, y, st.colour, 3);
      break;
    }
    case LegendEntry::robot_at:
      o << "<circle cx=\"" << num(mid) << "\" cy=\"" << num(y) << "\" r=\"5\" fill=\"" << k.robot << "\" fill-opacity=\"0.35\" stroke=\""
        << k.robot << "\" stroke-width=\"1\"/>\n";
      break;
    case LegendEntry::trace:
      o << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + kSwatch) << "\" y2=\"" << num(y) << "\" stroke=\""
        << k.paths[0] << "\" stroke-width=\"2\" stroke-opacity=\"0.4\"/>\n";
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
    case LegendEntry::course:
      o << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + kSwatch) << "\" y2=\"" << num(y) << "\" stroke=\""
        << k.obstacle << "\" stroke-width=\"1\" stroke-dasharray=\"4 2\"/>\n<circle cx=\"" << num(x + 2) << "\" cy=\"" << num(y)
        << "\" r=\"2\" fill=\"" << k.obstacle << "\"/>\n<circle cx=\"" << num(x + kSwatch - 2) << "\" cy=\"" << num(y) << "\" r=\"2\" fill=\""
        << k.obstacle << "\"/>\n";
      break;
    case LegendEntry::clock:  // a dial with two hands
      o << "<circle cx=\"" << num(mid) << "\" cy=\"" << num(y) << "\" r=\"5.5\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1\"/>\n"
        << "<path d=\"M" << num(mid) << " " << num(y - 4) << " L" << num(mid) << " " << num(y) << " L" << num(mid + 3) << " " << num(y)
        << "\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1\"/>\n";
      break;
  }
}

void draw_legend(std::ostringstream& o, const std::vector<LegendEntry>& entries, const std::vector<PlacedEntry>& placed,
                 double font, Palette palette, const LegendTextDrawing& clock) {
  o << "<g font-family=\"" << kFontFamily << "\" font-size=\"" << num(font) << "\" fill=\"#000000\">\n";
  for (const PlacedEntry& p : placed) {
    const double x = p.x, y = p.y;
    legend_swatch(o, entries[p.index], x, y, palette);
    const std::string size = p.text.font != font ? " font-size=\"" + num(p.text.font) + "\"" : std::string();
    if (entries[p.index].kind == LegendEntry::clock && clock) clock(o, x + kSwatch + kSwatchGap, y + 0.35 * p.text.font, p.text.font);
    else o << text_lines_svg(p.text, x + kSwatch + kSwatchGap, y + 0.35 * p.text.font, "", size);
  }
  o << "</g>\n";
}

std::vector<LegendEntry> legend_entries(const Figure& f, const std::vector<TimedPath>& times) {
  const Scene s = scene_of(f);
  std::vector<LegendEntry> e;
  if (!s.obstacles.empty()) e.push_back({LegendEntry::obstacle, "obstacle"});
  if (f.world->has_motion()) e.push_back({LegendEntry::mover, "moving obstacle, at t = 0"});
  if (f.cspace) {
    const double r = f.cspace->options().robot_radius;
    e.push_back({LegendEntry::cspace, "C-space (grown by r = " + fixed_label(r, r >= 1 ? 2 : 3) + ")"});
  }
  for (std::size_t i = 0; i < f.paths.size(); ++i) {
    const FigurePath& p = f.paths[i];
    std::string text = p.label.empty() ? "path" : p.label;
    const double length = p.length ? *p.length : p.curve.empty() ? path_length(p.points) : curve_length(p.curve);
    if (i < times.size() && !times[i].empty()) text += ", arrival " + length_text(arrival_time(times[i])) + " s";
    else if (!p.points.empty() || !p.curve.empty()) text += ", length " + length_text(length);
    e.push_back({LegendEntry::path, text, i});
  }
  if (f.world->has_motion()) e.push_back({LegendEntry::course, "course of a moving obstacle, key times"});
  if (s.start) e.push_back({LegendEntry::start, "start (SP)"});
  if (s.goal) e.push_back({LegendEntry::goal, "goal (GP)"});
  if (s.start && s.robot_radius && *s.robot_radius > 0) e.push_back({LegendEntry::robot, "robot disk"});
  return e;
}

// ---- the layout: the plot as large as the page allows at equal aspect, centred; the legend
// below it (rows) or beside it (columns), whichever leaves the plot larger ----

double legend_row(double font) { return kLegendRow * font / kLegendFont; }
// An entry's width: as laid out (`fit` false: the advance to the next entry) or as measured to fit.
double entry_width(const FittedText& t, bool fit) {
  double w = 0;
  for (const std::string& line : t.lines) w = std::max(w, fit ? fit_width(line, t.font) : text_width(line, t.font));
  return kSwatch + kSwatchGap + w;
}

struct LegendBlock {
  std::vector<PlacedEntry> entries;  // relative to the block's top left
  double width = 0, height = 0, font = kLegendFont;
  bool cut = false;  // an entry's text was cut
};

// Rows, left to right, a new row when the next entry does not fit in `width` (an entry's text
// wraps to two lines when it alone is too wide); a row is as high as its tallest entry.
LegendBlock legend_rows(const std::vector<LegendEntry>& entries, double width, double font) {
  LegendBlock b;
  b.font = font;
  const double row = legend_row(font);
  double x = 0, y = 0;
  std::size_t lines = 1;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    FittedText t = fit_text(entries[i].text, width - kSwatch - kSwatchGap, font, 2);
    const double fit = entry_width(t, true), advance = std::max(entry_width(t, false), fit - kEntryGap / 2);
    if (x > 0 && x + fit > width) y += static_cast<double>(lines) * row, x = 0, lines = 1;
    b.cut = b.cut || t.cut;
    b.entries.push_back({i, x, y + row / 2, t});
    lines = std::max(lines, t.lines.size());
    b.width = std::max(b.width, x + fit);
    x += advance + kEntryGap;
  }
  b.height = entries.empty() ? 0 : y + static_cast<double>(lines) * row + 6;
  return b;
}

// Columns, filled top to bottom: each entry's text at most `max_text` wide (three lines).
LegendBlock legend_columns(const std::vector<LegendEntry>& entries, std::size_t columns, double max_text, double font) {
  LegendBlock b;
  b.font = font;
  const double row = legend_row(font);
  const std::size_t per_column = (entries.size() + columns - 1) / columns;
  double x = 0;
  for (std::size_t first = 0; first < entries.size(); first += per_column) {
    double y = 0, w = 0;
    for (std::size_t i = first; i < std::min(entries.size(), first + per_column); ++i) {
      FittedText t = fit_text(entries[i].text, max_text, font, 3);
      w = std::max(w, entry_width(t, true));
      b.cut = b.cut || t.cut;
      b.entries.push_back({i, x, y + row / 2, t});
      y += static_cast<double>(t.lines.size()) * row;
    }
    b.height = std::max(b.height, y);
    x += w + kEntryGap;
  }
  b.width = std::max(0.0, x - kEntryGap);
  return b;
}

struct Layout {
  double width = 0, height = 0;
  double left = 0, top = 0, plot_width = 0;  // the plot (its height: the window's aspect)
  double y_name_x = 0;                       // the y axis's name
  Box world;                                 // the window drawn: a crop widens to fill its room
  FittedText title;
  double title_x = 0;
  LegendBlock legend;
  double legend_left = 0, legend_top = 0;
};

// A crop's window widened (about its centre) to the aspect of its room: the plot fills it.
Box widen_to(const Box& b, double aspect) {
  const double cx = (b.xmin + b.xmax) / 2, cy = (b.ymin + b.ymax) / 2;
  double w = b.xmax - b.xmin, h = b.ymax - b.ymin;
  if (h / w > aspect) w = h / aspect;
  else h = w * aspect;
  return {cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2};
}

// The page's width and height both given: the legend below or beside, at the largest font
// (10 px down to 8 px) that leaves the plot at least 3/4 of its size without a legend.
void fit_to_page(Layout& l, const Figure& f, const std::vector<LegendEntry>& entries, double margin_left,
                 double right, double top, double below) {
  const Box& w = l.world;
  const double wx = w.xmax - w.xmin, wy = w.ymax - w.ymin;
  const double room_w = l.width - margin_left - right, room_h = l.height - top - below;
  auto scale = [&](double rw, double rh) { return rw > 0 && rh > 0 ? std::min(rw / wx, rh / wy) : 0.0; };
  struct Choice {
    double scale = -1, rw = 0, rh = 0;
    bool beside = false;
    LegendBlock legend;
  } best;
  // a legend whose text is whole beats one with a larger plot
  auto better = [](const Choice& a, const Choice& b) {
    return a.legend.cut != b.legend.cut ? !a.legend.cut : a.scale > b.scale;
  };
  const bool legend = f.style.legend && !entries.empty();
  for (double font : {kLegendFont, 9.0, kMinFont}) {
    Choice at;
    const LegendBlock rows = legend ? legend_rows(entries, room_w, font) : LegendBlock{};
    at = {scale(room_w, room_h - rows.height), room_w, room_h - rows.height, false, rows};
    // beside: in 1 to 3 columns, their text wrapped to a quarter to a half of the page's width
    for (std::size_t k = 1; legend && k <= 3; ++k)
      for (double share : {0.5, 0.4, 0.3, 0.25}) {
        LegendBlock cols = legend_columns(entries, k, share * l.width / static_cast<double>(k), font);
        if (cols.height > l.height - top - 10) continue;
        const double rw = room_w - cols.width - 16;
        const Choice beside{scale(rw, room_h), rw, room_h, true, cols};
        if (better(beside, at)) at = beside;
      }
    if (best.scale < 0 || better(at, best)) best = at;
    if (!at.legend.cut && at.scale >= 0.75 * scale(room_w, room_h)) {
      best = at;
      break;
    }
  }
  const double rw = std::max(best.rw, 10.0), rh = std::max(best.rh, 10.0);
  if (f.style.crop) l.world = widen_to(l.world, rh / rw);
  const double s = scale(rw, rh), plot_w = s * (l.world.xmax - l.world.xmin), plot_h = s * (l.world.ymax - l.world.ymin);
  l.plot_width = plot_w;
  l.legend = best.legend;
  if (best.beside) {
    l.left = margin_left + (rw - plot_w) / 2;
    l.top = top + (rh - plot_h) / 2;
    l.legend_left = l.left + plot_w + 16;
    l.legend_top = std::max(top, l.top + (plot_h - l.legend.height) / 2);
  } else {
    l.left = margin_left + (rw - plot_w) / 2;
    l.top = top + (rh - plot_h) / 2;
    l.legend_left = std::clamp(l.left + plot_w / 2 - l.legend.width / 2, margin_left, std::max(margin_left, l.width - right - l.legend.width));
    l.legend_top = l.top + plot_h + below;
  }
}

Layout layout(const Figure& f, const Box& world, const std::vector<LegendEntry>& entries, double y_label_width) {
  const FigureStyle& st = f.style;
  Layout l;
  l.world = world;
  const double margin_left = 6 + 1.2 * kLabelFont + y_label_width + 8, right = 12;
  const double below = 4 + kTickFont + 8 + kLabelFont + 8;  // tick labels and the x label
  const double aspect = (world.ymax - world.ymin) / (world.xmax - world.xmin);
  const bool titled = st.show_title && !f.title.empty();
  const bool legend = st.legend && !entries.empty();
  if (st.width || !st.height) {
    l.width = st.width ? st.width->px() : 640;
  } else {  // only the height: the width follows (the plot at its height, the legend in rows below)
    const double top = titled ? 10 + kTitleFont + 8 : 10;
    double plot_height = std::max(10.0, st.height->px() - top - below - 2 * kLegendRow - 6);
    l.width = margin_left + plot_height / aspect + right;
    const double legend_h = legend ? legend_rows(entries, std::max(l.width, 240.0) - margin_left - right, kLegendFont).height : 0;
    plot_height = std::max(10.0, st.height->px() - top - below - legend_h);
    l.width = std::max(margin_left + plot_height / aspect + right, 240.0);
  }
  if (titled) l.title = fit_text(f.title, l.width - 20, kTitleFont, 2);
  const double top = titled ? 10 + l.title.font + static_cast<double>(l.title.lines.size() - 1) * 1.2 * l.title.font + 8 : 10;
  if (st.height) {
    l.height = st.height->px();
    fit_to_page(l, f, entries, margin_left, right, top, below);
  } else {  // the height follows: the plot as wide as the page, at most 1.5 times as high as wide
    const double room_w = l.width - margin_left - right;
    double plot_w = std::max(10.0, room_w), plot_h = plot_w * aspect;
    if (plot_h > kTallest * plot_w) {
      plot_h = kTallest * plot_w;
      if (st.crop) l.world = widen_to(world, kTallest);
      else plot_w = plot_h / aspect;
    }
    if (legend) l.legend = legend_rows(entries, room_w, kLegendFont);
    l.plot_width = plot_w;
    l.left = margin_left + (room_w - plot_w) / 2;
    l.top = top;
    l.height = top + plot_h + below + l.legend.height;
    l.legend_left = margin_left;
    l.legend_top = top + plot_h + below;
  }
  l.y_name_x = l.left - margin_left + 4 + 0.8 * kLabelFont;
  // the title over the plot's middle, moved in where it would leave the page
  double widest = 0;
  for (const std::string& line : l.title.lines) widest = std::max(widest, fit_width(line, l.title.font));
  l.title_x = std::clamp(l.left + l.plot_width / 2, 10 + widest / 2, std::max(10 + widest / 2, l.width - 10 - widest / 2));
  return l;
}

}  // namespace

void svg_drawing::draw_path(std::ostringstream& o, const Canvas& c, const FigurePath& p, std::size_t index, Palette palette) {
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
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) return {};
  return ticks_at_step(lo, hi, nice_step(hi - lo, target));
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

namespace {

double widest_label(const std::vector<Tick>& ticks, double font) {
  double w = 0;
  for (const Tick& t : ticks) w = std::max(w, text_width(t.label, font));
  return w;
}

void endpoint_label(std::ostringstream& o, const Canvas& c, Point p, const char* text, const std::optional<EndpointLabel>& chosen) {
  const EndpointLabel l = chosen ? *chosen : endpoint_label_at(c, p, text);
  const double x = c.X(p.x), y = c.Y(p.y);
  const Point near{std::clamp(x, l.box.x0, l.box.x1), std::clamp(y, l.box.y0, l.box.y1)};
  if (std::hypot(near.x - x, near.y - y) > 14)  // moved away from its marker: a leader line to it
    o << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(near.x) << "\" y2=\"" << num(near.y)
      << "\" stroke=\"#000000\" stroke-width=\"0.6\"/>\n";
  o << "<text x=\"" << num(l.x) << "\" y=\"" << num(l.baseline) << "\"" << (l.end_anchor ? " text-anchor=\"end\"" : "")
    << " font-family=\"" << kFontFamily << "\" font-size=\"" << num(kLabelFont) << "\" font-weight=\"bold\">" << text << "</text>\n";
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

}  // namespace

std::string render_svg(const Figure& f, const std::vector<TimedPath>& times, std::vector<std::string>* warnings) {
  if (times.size() > f.paths.size())
    throw InputError("figure: " + std::to_string(times.size()) + " timed paths for " + std::to_string(f.paths.size()) + " paths");
  for (const TimedPath& t : times) check_timed_path(t);
  const Scene s = scene_of(f);
  const Colours& k = colours(f.style.palette);
  const bool moving = f.world->has_motion();
  EndpointLabels endpoints;  // (chosen as the plot is drawn, among moving obstacles)
  const PageDrawing plot = [&](std::ostringstream& o, const Canvas& c) {
    draw_world(o, c, s, f.cspace, f.grid, k);
    if (moving) draw_movers_at(o, c, *f.world, 0, k);
    for (std::size_t i = 0; i < f.paths.size(); ++i) draw_path(o, c, f.paths[i], i, f.style.palette);
    const bool disk = s.start && s.robot_radius && *s.robot_radius > 0;
    if (disk)
      o << "<circle cx=\"" << num(c.X(s.start->x)) << "\" cy=\"" << num(c.Y(s.start->y)) << "\" r=\""
        << num(*s.robot_radius * c.scale()) << "\" fill=\"none\" stroke=\"" << k.robot << "\" stroke-width=\"1\"/>\n";
    if (!moving) return;
    MarkedScene scene;  // the movers at t = 0, the paths and the robot disk: the labels avoid them
    for (const MovingObstacle& m : f.world->moving_obstacles()) scene.shapes.push_back(translated(m.shape, offset_at(m.motion, 0)));
    for (std::size_t i = 0; i < f.paths.size(); ++i) {
      scene.lines.push_back(drawn_points(f.paths[i]));
      if (i < times.size() && !times[i].empty()) scene.timed.push_back({&times[i], path_style(f.style.palette, i).colour});
    }
    if (disk) scene.add_disk(*s.start, *s.robot_radius);
    draw_motion_marks(o, c, f, k, scene, warnings, &endpoints);
  };
  return render_page(f, legend_entries(f, times), plot, warnings, nullptr, nullptr, &endpoints);
}

std::string render_svg(const Figure& f, std::vector<std::string>* warnings) { return render_svg(f, {}, warnings); }

Figure plan_figure(const World& world, const Query& query, const std::string& name, const Solution& sol, const FigureStyle& style) {
  const bool valid = sol.validation && sol.validation->valid;
  const bool timed = world.has_motion() && valid && !sol.timed_path.empty();  // (plan_figure_times' test)
  const std::string outcome = !valid ? "no path"
                              : timed ? "arrival " + length_text(arrival_time(sol.timed_path)) + " s (moving obstacles at t = 0)"
                                      : "length " + length_text(sol.validation->length);
  Figure f{&world, query.start, query.goal, &world.cspace(), nullptr, name + " \xE2\x80\x94 " + sol.planner + " planner, " + outcome,
           {}, style};
  if (!valid) return f;
  FigurePath path;
  path.label = sol.planner;
  path.points = sol.path;
  if (!sol.curve.empty()) path.curve = sol.curve;
  path.length = sol.validation->length;
  f.paths.push_back(std::move(path));
  return f;
}

std::vector<TimedPath> plan_figure_times(const Figure& f, const Solution& sol) {
  if (f.paths.empty() || !f.world->has_motion() || sol.timed_path.empty()) return {};
  return {sol.timed_path};
}

}  // namespace psoplan

namespace psoplan::svg_drawing {

// (Was render_svg's body: the path figures' bytes are as they were.)
std::string render_page(const Figure& f, const std::vector<LegendEntry>& entries, const PageDrawing& plot,
                        std::vector<std::string>* warnings, const PageDrawing& over, const LegendTextDrawing& clock,
                        const EndpointLabels* endpoints) {
  const Scene s = scene_of(f);
  const Palette palette = f.style.palette;
  const Colours& k = colours(palette);
  const Box world = world_box(f);
  double y_label_width = widest_label(nice_ticks(world.ymin, world.ymax, 8), kTickFont);
  Layout l = layout(f, world, entries, y_label_width);
  auto canvas = [&] { return Canvas(l.world, l.left, l.top, l.plot_width); };
  double step = shared_step(l.world, l.plot_width, canvas().height());
  // the y labels at the step chosen may be wider than assumed: lay out again with their width
  const double y_labels = widest_label(ticks_at_step(l.world.ymin, l.world.ymax, step), kTickFont);
  if (y_labels > y_label_width + 0.5) {
    l = layout(f, world, entries, y_labels);
    step = shared_step(l.world, l.plot_width, canvas().height());
  }
  const Canvas c = canvas();
  const auto [tick_size, ticks_fit] = tick_font(c, step);
  std::vector<std::string> notes;
  const std::string size = num(l.width) + " x " + num(l.height) + " px";
  if (l.title.cut) notes.push_back("the title " + quoted(f.title) + " does not fit on two lines of a " + size + " figure even at 6 pt: cut to " + quoted(l.title.lines.back()));
  for (const PlacedEntry& e : l.legend.entries)
    if (e.text.cut) notes.push_back("the legend entry " + quoted(entries[e.index].text) + " does not fit on two lines even at 6 pt: cut");
  if (!ticks_fit) notes.push_back("the x axis's tick labels overlap even at 6 pt: the plot is only " + num(c.width()) + " px wide");
  if (c.width() < 40 || c.height() < 40)
    notes.push_back("the plot is only " + num(c.width()) + " x " + num(c.height()) + " px in a " + size + " figure");
  // a C-space drawn otherwise than by the true disk (disk_union_warnings): said in the figure too
  const std::vector<std::string> drawn_otherwise =
      f.cspace && f.cspace->options().cspace == CSpaceModel::disk ? f.cspace->disk_union_warnings()
                                                                  : std::vector<std::string>();
  for (const std::string& w : drawn_otherwise) notes.push_back("the C-space: " + w);
  if (warnings) warnings->insert(warnings->end(), notes.begin(), notes.end());
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" " << size_attributes(f.style, l.width, l.height)
    << " viewBox=\"0 0 " << num(l.width) << " " << num(l.height) << "\">\n"
    << "<title>" << escape(f.title.empty() ? s.name : f.title) << "</title>\n"
    << "<defs><clipPath id=\"plot\"><rect x=\"" << num(c.left()) << "\" y=\"" << num(c.top()) << "\" width=\""
    << num(c.width()) << "\" height=\"" << num(c.height()) << "\"/></clipPath></defs>\n"
    << "<rect x=\"0\" y=\"0\" width=\"" << num(l.width) << "\" height=\"" << num(l.height) << "\" fill=\"#ffffff\"/>\n";
  if (f.style.show_title && !f.title.empty())
    o << text_lines_svg(l.title, l.title_x, 10 + l.title.font, "middle",
                        std::string(" font-family=\"") + kFontFamily + "\" font-size=\"" + num(l.title.font) + "\"");
  o << "<g clip-path=\"url(#plot)\">\n";
  plot(o, c);
  o << "</g>\n";
  const EndpointLabels chosen = endpoints ? *endpoints : EndpointLabels{};
  if (s.start) start_goal_marker(o, c.X(s.start->x), c.Y(s.start->y), true, k), endpoint_label(o, c, *s.start, "SP", chosen.start);
  if (s.goal) start_goal_marker(o, c.X(s.goal->x), c.Y(s.goal->y), false, k), endpoint_label(o, c, *s.goal, "GP", chosen.goal);
  o << "<rect x=\"" << num(c.left()) << "\" y=\"" << num(c.top()) << "\" width=\"" << num(c.width())
    << "\" height=\"" << num(c.height()) << "\" fill=\"none\" stroke=\"#000000\"/>\n";
  axes(o, c, f.style.units, step, tick_size, l.y_name_x);
  if (f.style.legend) {
    std::vector<PlacedEntry> placed = l.legend.entries;
    for (PlacedEntry& e : placed) e.x += l.legend_left, e.y += l.legend_top;
    draw_legend(o, entries, placed, l.legend.font, palette, clock);
  }
  if (over) over(o, c);
  for (std::size_t i = 0; i < drawn_otherwise.size(); ++i)
    o << "<text x=\"" << num(c.left() + 4) << "\" y=\"" << num(c.top() + 12 + 11 * i) << "\" font-family=\""
      << kFontFamily << "\" font-size=\"9\" fill=\"#d00000\">C-space: " << escape(drawn_otherwise[i]) << "</text>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace psoplan::svg_drawing
