// The convergence plot: one run or many, an honest flat window, the optimum dashed.
#include "psoplan/io/svg.h"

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

}  // namespace

std::string render_convergence_svg(const ConvergenceFigure& f, std::vector<std::string>* warnings) {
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
  if (have && !log && !flat)  // at least three labels
    for (double step = yticks.size() > 1 ? yticks[1].value - yticks[0].value : hi - lo; yticks.size() < 3;)
      yticks = ticks_at_step(lo, hi, step = smaller_step(step));
  double y_label_width = 0;
  for (const Tick& t : yticks) y_label_width = std::max(y_label_width, text_width(t.label, kTickFont));
  const FittedText title = titled ? fit_text(f.title, W - 20, kTitleFont, 2) : FittedText{};
  const double L = 6 + 1.2 * kLabelFont + y_label_width + 8, R = 14;
  const double T = titled ? 10 + title.font + static_cast<double>(title.lines.size() - 1) * 1.2 * title.font + 8 : 12;
  const bool many = f.runs.size() > 1;
  // the legend, under the axis label: in rows that fit the page
  std::vector<std::pair<std::string, int>> items;  // text, 0 run / 1 median / 2 optimum / 3 flat
  if (many) items.push_back({std::to_string(f.runs.size()) + " runs", 0}), items.push_back({"median", 1});
  else items.push_back({"best cost", 1});
  if (f.optimum && usable(*f.optimum)) items.push_back({"optimum " + length_text(*f.optimum), 2});
  if (flat) items.push_back({"flat: every iteration at " + length_text(flat_value) + " (window \xC2\xB1" "0.1 %)", 3});
  struct Placed {
    double x, row;  // the swatch's left, the row (from 0)
    FittedText text;
    int kind;
  };
  std::vector<Placed> legend;
  double rows = 0;
  if (have) {
    double x = L, row = 0, lines = 1;
    for (const auto& [text, kind] : items) {
      const double swatch = kind <= 2 ? kSwatch + kSwatchGap : 0;
      FittedText t = fit_text(text, W - L - 6 - swatch, kLegendFont, 2);
      double w = 0;
      for (const std::string& line : t.lines) w = std::max(w, fit_width(line, t.font));
      if (x > L && x + swatch + w > W - 6) row += lines, x = L, lines = 1;
      legend.push_back({x, row, t, kind});
      lines = std::max(lines, static_cast<double>(t.lines.size()));
      x += swatch + std::max(text_width(text, kLegendFont), w - kEntryGap / 2) + kEntryGap;
    }
    rows = row + lines;
  }
  const double B = 4 + kTickFont + 8 + kLabelFont + 8 + rows * kLegendRow + 4;
  const double pw = W - L - R, ph = H - T - B;
  if (warnings) {
    if (title.cut) warnings->push_back("the title \"" + f.title + "\" does not fit on two lines even at 6 pt: cut");
    for (const Placed& p : legend)
      if (p.text.cut) warnings->push_back("a legend entry does not fit on two lines even at 6 pt: cut");
    if (pw < 40 || ph < 40) warnings->push_back("the plot is only " + num(pw) + " x " + num(ph) + " px");
  }
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" "
    << size_attributes(st, W, H) << " viewBox=\"0 0 " << num(W) << " " << num(H) << "\">\n<title>" << escape(f.title)
    << "</title>\n<rect width=\"" << num(W) << "\" height=\"" << num(H) << "\" fill=\"#ffffff\"/>\n";
  if (titled) {  // over the plot's middle, moved in where it would leave the page
    double widest = 0;
    for (const std::string& line : title.lines) widest = std::max(widest, fit_width(line, title.font));
    const double x = std::clamp(L + pw / 2, 10 + widest / 2, std::max(10 + widest / 2, W - 10 - widest / 2));
    o << text_lines_svg(title, x, 10 + title.font, "middle",
                        std::string(" font-family=\"") + kFontFamily + "\" font-size=\"" + num(title.font) + "\"");
  }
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
  auto whole = [](const std::vector<Tick>& t) { return std::count_if(t.begin(), t.end(), [](const Tick& x) { return x.value == std::floor(x.value); }); };
  // at least three labels where there are three iterations: a finer whole step
  for (double step = xticks.size() > 1 ? xticks[1].value - xticks[0].value : n; n >= 3 && whole(xticks) < 3 && step > 1;)
    xticks = ticks_at_step(1, n, step = std::max(1.0, smaller_step(step)));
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
  o << "<g font-family=\"" << kFontFamily << "\" font-size=\"" << num(kLegendFont) << "\" fill=\"#000000\">\n";
  for (const Placed& p : legend) {
    const double y = H - 4 - (rows - p.row - 0.5) * kLegendRow;
    double x = p.x;
    if (p.kind <= 2) {
      const char* colour = p.kind == 0 ? run_colour : p.kind == 1 ? k.paths[0] : "#000000";
      o << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + kSwatch) << "\" y2=\"" << num(y) << "\" stroke=\""
        << colour << "\" stroke-width=\"" << (p.kind == 0 ? "0.8" : "2") << "\"" << (p.kind == 2 ? " stroke-dasharray=\"6 3\"" : "") << "/>\n";
      x += kSwatch + kSwatchGap;
    }
    const std::string size = p.text.font != kLegendFont ? " font-size=\"" + num(p.text.font) + "\"" : std::string();
    o << text_lines_svg(p.text, x, y + 0.35 * p.text.font, "", size);
  }
  o << "</g>\n</svg>\n";
  return o.str();
}

}  // namespace psoplan
