// The convergence plot: one run or many, an honest flat window, the optimum dashed.
#include "psoplan/figures/svg.h"

#include "svg_drawing.h"

namespace psoplan {
using namespace svg_drawing;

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

bool usable(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }

// The values drawn: their range with a little air, or a narrow window around a flat series.
struct ValueWindow {
  double lo = 0, hi = 0;
  bool have = false;  // a finite (on a log axis: positive) value to draw
  bool flat = false;
  double flat_value = 0;
  std::size_t iterations = 0;
};

ValueWindow value_window(const ConvergenceFigure& f) {
  const bool log = f.log_scale;
  ValueWindow w;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& r : f.runs) {
    w.iterations = std::max(w.iterations, r.size());
    for (double v : r)
      if (usable(v, log)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  w.have = std::isfinite(lo);
  if (w.have && f.optimum && usable(*f.optimum, log)) lo = std::min(lo, *f.optimum), hi = std::max(hi, *f.optimum);
  // A flat series gets a narrow window around its value, and says so: no invented range.
  w.flat = w.have && hi - lo <= 1e-9 * std::max(std::abs(hi), 1e-300);
  w.flat_value = hi;
  if (w.flat) {
    const double v = hi, half = std::max(std::abs(v) * 1e-3, 1e-12);
    lo = log ? v / (1 + 1e-3) : v - half;
    hi = log ? v * (1 + 1e-3) : v + half;
  } else if (w.have) {  // a little air above and below
    if (log) {
      const double a = std::log10(lo), b = std::log10(hi), m = 0.04 * (b - a);
      lo = std::pow(10, a - m), hi = std::pow(10, b + m);
    } else {
      const double m = 0.04 * (hi - lo);
      lo -= m, hi += m;
    }
  }
  w.lo = lo, w.hi = hi;
  return w;
}

std::vector<Tick> value_ticks(const ValueWindow& v, bool log) {
  std::vector<Tick> yticks = !v.have ? std::vector<Tick>{} : log ? nice_log_ticks(v.lo, v.hi, 5) : nice_ticks(v.lo, v.hi, 5);
  if (v.have && !log && !v.flat)  // at least three labels
    for (double step = yticks.size() > 1 ? yticks[1].value - yticks[0].value : v.hi - v.lo; yticks.size() < 3;)
      yticks = ticks_at_step(v.lo, v.hi, step = smaller_step(step));
  return yticks;
}

// The legend, under the axis label: in rows that fit the page.
enum class Entry { run, median, optimum, flat };
struct Placed {
  double x, row;  // the swatch's left, the row (from 0)
  FittedText text;
  Entry kind;
};
struct Legend {
  std::vector<Placed> entries;
  double rows = 0;
};

std::vector<std::pair<std::string, Entry>> legend_items(const ConvergenceFigure& f, const ValueWindow& v) {
  std::vector<std::pair<std::string, Entry>> items;
  if (f.runs.size() > 1) items.push_back({std::to_string(f.runs.size()) + " runs", Entry::run}), items.push_back({"median", Entry::median});
  else items.push_back({"best cost", Entry::median});
  if (f.optimum && usable(*f.optimum, f.log_scale)) items.push_back({"optimum " + length_text(*f.optimum), Entry::optimum});
  if (v.flat) items.push_back({"flat: every iteration at " + length_text(v.flat_value) + " (window \xC2\xB1" "0.1 %)", Entry::flat});
  return items;
}

Legend place_legend(const std::vector<std::pair<std::string, Entry>>& items, double L, double W) {
  Legend legend;
  double x = L, row = 0, lines = 1;
  for (const auto& [text, kind] : items) {
    const double swatch = kind != Entry::flat ? kSwatch + kSwatchGap : 0;
    FittedText t = fit_text(text, W - L - 6 - swatch, kLegendFont, 2);
    double w = 0;
    for (const std::string& line : t.lines) w = std::max(w, fit_width(line, t.font));
    if (x > L && x + swatch + w > W - 6) row += lines, x = L, lines = 1;
    legend.entries.push_back({x, row, t, kind});
    lines = std::max(lines, static_cast<double>(t.lines.size()));
    x += swatch + std::max(text_width(text, kLegendFont), w - kEntryGap / 2) + kEntryGap;
  }
  legend.rows = row + lines;
  return legend;
}

// The page: W x H, the plot pw x ph at (L, T); X and Y map an iteration and a value onto it.
struct Plot {
  double W, H, L, T, pw, ph;
  bool log;
  double lo, hi, n;  // the value window, the iterations (at least 2)
  double fy(double v) const { return log ? std::log10(v) : v; }
  double X(double iteration) const { return L + (iteration - 1) / (n - 1) * pw; }  // iterations count from 1
  double Y(double v) const { return T + (fy(hi) - fy(v)) / (fy(hi) - fy(lo)) * ph; }
};

void draw_page(std::ostringstream& o, const ConvergenceFigure& f, const Plot& p, bool titled, const FittedText& title) {
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" "
    << size_attributes(f.style, p.W, p.H) << " viewBox=\"0 0 " << num(p.W) << " " << num(p.H) << "\">\n<title>" << escape(f.title)
    << "</title>\n<rect width=\"" << num(p.W) << "\" height=\"" << num(p.H) << "\" fill=\"#ffffff\"/>\n";
  if (titled) {  // over the plot's middle, moved in where it would leave the page
    double widest = 0;
    for (const std::string& line : title.lines) widest = std::max(widest, fit_width(line, title.font));
    const double x = std::clamp(p.L + p.pw / 2, 10 + widest / 2, std::max(10 + widest / 2, p.W - 10 - widest / 2));
    o << text_lines_svg(title, x, 10 + title.font, "middle",
                        std::string(" font-family=\"") + kFontFamily + "\" font-size=\"" + num(title.font) + "\"");
  }
  o << "<rect x=\"" << num(p.L) << "\" y=\"" << num(p.T) << "\" width=\"" << num(p.pw) << "\" height=\"" << num(p.ph)
    << "\" fill=\"none\" stroke=\"#000000\"/>\n";
  o << "<g font-family=\"" << kFontFamily << "\" font-size=\"" << num(kTickFont) << "\" fill=\"#000000\">\n";
  const double yl = p.T + p.ph / 2, xl = 4 + 0.8 * kLabelFont;
  o << "<text x=\"" << num(p.L + p.pw / 2) << "\" y=\"" << num(p.T + p.ph + 8 + kTickFont + kLabelFont) << "\" text-anchor=\"middle\" font-size=\""
    << num(kLabelFont) << "\">iteration</text>\n<text x=\"" << num(xl) << "\" y=\"" << num(yl) << "\" text-anchor=\"middle\" font-size=\""
    << num(kLabelFont) << "\" transform=\"rotate(-90 " << num(xl) << " " << num(yl) << ")\">best cost"
    << (p.log ? " (log scale)" : "") << "</text>\n";
}

void draw_ticks(std::ostringstream& o, const Plot& p, const std::vector<Tick>& yticks) {
  for (const Tick& t : yticks) {
    const double y = p.Y(t.value);
    o << "<line x1=\"" << num(p.L - 4) << "\" y1=\"" << num(y) << "\" x2=\"" << num(p.L) << "\" y2=\"" << num(y)
      << "\" stroke=\"#000000\"/><text x=\"" << num(p.L - 6) << "\" y=\"" << num(y + 0.35 * kTickFont) << "\" text-anchor=\"end\">"
      << t.label << "</text>\n";
  }
  const double n = p.n;
  std::vector<Tick> xticks = nice_ticks(1, n, std::max(2, static_cast<int>(p.pw / 80)));
  auto whole = [](const std::vector<Tick>& t) { return std::count_if(t.begin(), t.end(), [](const Tick& x) { return x.value == std::floor(x.value); }); };
  // at least three labels where there are three iterations: a finer whole step
  for (double step = xticks.size() > 1 ? xticks[1].value - xticks[0].value : n; n >= 3 && whole(xticks) < 3 && step > 1;)
    xticks = ticks_at_step(1, n, step = std::max(1.0, smaller_step(step)));
  if (n - 1 < 2) xticks = {{1, "1"}, {n, fixed_label(n, 0)}};
  for (const Tick& t : xticks) {
    if (t.value != std::floor(t.value)) continue;  // iterations are whole
    o << "<line x1=\"" << num(p.X(t.value)) << "\" y1=\"" << num(p.T + p.ph) << "\" x2=\"" << num(p.X(t.value)) << "\" y2=\""
      << num(p.T + p.ph + 4) << "\" stroke=\"#000000\"/><text x=\"" << num(p.X(t.value)) << "\" y=\"" << num(p.T + p.ph + 4 + kTickFont)
      << "\" text-anchor=\"middle\">" << t.label << "</text>\n";
  }
  o << "</g>\n";
}

// Each run thin (many) or bold (one), their median bold, the optimum dashed.
void draw_series(std::ostringstream& o, const ConvergenceFigure& f, const Plot& p, const char* run_colour, const char* median_colour) {
  auto polyline = [&](const std::vector<double>& series, const char* colour, double width, const char* extra) {
    o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << num(width) << "\"" << extra << " points=\"";
    for (std::size_t i = 0; i < series.size(); ++i)
      if (usable(series[i], p.log)) o << num(p.X(static_cast<double>(i + 1))) << "," << num(p.Y(series[i])) << " ";
    if (series.size() == 1 && usable(series[0], p.log)) o << num(p.X(p.n)) << "," << num(p.Y(series[0])) << " ";  // one value: a level line
    o << "\"/>\n";
  };
  const bool many = f.runs.size() > 1;
  for (const auto& r : f.runs) polyline(r, run_colour, many ? 0.8 : 2, many ? " stroke-opacity=\"0.55\"" : "");
  if (many) polyline(median_series(f.runs), median_colour, 2.4, "");
  if (f.optimum && usable(*f.optimum, p.log))
    o << "<line x1=\"" << num(p.L) << "\" y1=\"" << num(p.Y(*f.optimum)) << "\" x2=\"" << num(p.L + p.pw) << "\" y2=\"" << num(p.Y(*f.optimum))
      << "\" stroke=\"#000000\" stroke-width=\"1.2\" stroke-dasharray=\"6 3\"/>\n";
}

void draw_legend(std::ostringstream& o, const Legend& legend, double H, const char* run_colour, const char* median_colour) {
  o << "<g font-family=\"" << kFontFamily << "\" font-size=\"" << num(kLegendFont) << "\" fill=\"#000000\">\n";
  for (const Placed& p : legend.entries) {
    const double y = H - 4 - (legend.rows - p.row - 0.5) * kLegendRow;
    double x = p.x;
    if (p.kind != Entry::flat) {
      const char* colour = p.kind == Entry::run ? run_colour : p.kind == Entry::median ? median_colour : "#000000";
      o << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + kSwatch) << "\" y2=\"" << num(y) << "\" stroke=\""
        << colour << "\" stroke-width=\"" << (p.kind == Entry::run ? "0.8" : "2") << "\""
        << (p.kind == Entry::optimum ? " stroke-dasharray=\"6 3\"" : "") << "/>\n";
      x += kSwatch + kSwatchGap;
    }
    const std::string size = p.text.font != kLegendFont ? " font-size=\"" + num(p.text.font) + "\"" : std::string();
    o << text_lines_svg(p.text, x, y + 0.35 * p.text.font, "", size);
  }
  o << "</g>\n</svg>\n";
}

}  // namespace

std::string render_convergence_svg(const ConvergenceFigure& f, std::vector<std::string>* warnings) {
  const FigureStyle& st = f.style;
  const double W = st.width ? st.width->px() : 640, H = st.height ? st.height->px() : W * 0.6;
  const ValueWindow v = value_window(f);
  const std::vector<Tick> yticks = value_ticks(v, f.log_scale);
  double y_label_width = 0;
  for (const Tick& t : yticks) y_label_width = std::max(y_label_width, text_width(t.label, kTickFont));
  const bool titled = st.show_title && !f.title.empty();
  const FittedText title = titled ? fit_text(f.title, W - 20, kTitleFont, 2) : FittedText{};
  const double L = 6 + 1.2 * kLabelFont + y_label_width + 8, R = 14;
  const double T = titled ? 10 + title.font + static_cast<double>(title.lines.size() - 1) * 1.2 * title.font + 8 : 12;
  const Legend legend = v.have ? place_legend(legend_items(f, v), L, W) : Legend{};
  const double B = 4 + kTickFont + 8 + kLabelFont + 8 + legend.rows * kLegendRow + 4;
  const double n = static_cast<double>(std::max<std::size_t>(v.iterations, 2));
  const Plot plot{W, H, L, T, W - L - R, H - T - B, f.log_scale, v.lo, v.hi, n};
  if (warnings) {
    if (title.cut) warnings->push_back("the title \"" + f.title + "\" does not fit on two lines even at 6 pt: cut");
    for (const Placed& p : legend.entries)
      if (p.text.cut) warnings->push_back("a legend entry does not fit on two lines even at 6 pt: cut");
    if (plot.pw < 40 || plot.ph < 40) warnings->push_back("the plot is only " + num(plot.pw) + " x " + num(plot.ph) + " px");
  }
  std::ostringstream o;
  draw_page(o, f, plot, titled, title);
  if (!v.have) {
    o << "<text x=\"" << num(L + plot.pw / 2) << "\" y=\"" << num(T + plot.ph / 2) << "\" text-anchor=\"middle\">"
      << (v.iterations == 0 ? "no PSO iterations ran: the guide route needed no search" : "no feasible particle")
      << "</text>\n</g>\n</svg>\n";
    return o.str();
  }
  const Colours& k = colours(st.palette);
  const char* run_colour = f.runs.size() > 1 ? k.paths[1] : k.paths[0];
  draw_ticks(o, plot, yticks);
  draw_series(o, f, plot, run_colour, k.paths[0]);
  draw_legend(o, legend, H, run_colour, k.paths[0]);
  return o.str();
}

}  // namespace psoplan
