#include "psoplan/io/svg.h"

#include "svg_drawing.h"

namespace psoplan {
namespace {

using namespace svg_drawing;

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
    } else {  // a tall world: the plot at most 1.5 times as high as wide, narrower instead
      if (plot_height > kTallest * l.plot_width) plot_height = kTallest * l.plot_width, l.plot_width = plot_height / aspect;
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

}  // namespace psoplan
