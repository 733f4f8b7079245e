// The swarm at work: an animated SVG and small multiples, from a planner's SwarmTrace.
#include "psoplan/figures/svg.h"

#include "svg_drawing.h"

namespace psoplan {
using namespace svg_drawing;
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

void draw_endpoints(std::ostringstream& o, const Canvas& c, const Scene& s, const Colours& k) {
  if (s.start) o << mark_svg(Mark::circle, c.X(s.start->x), c.Y(s.start->y), k.start, 4);
  if (s.goal) o << mark_svg(Mark::square, c.X(s.goal->x), c.Y(s.goal->y), k.goal, 4);
}

// The paper's path at an iteration: start, each line's gbest then, goal.
std::vector<Point> paper_path_at(const TraceIndex& t, int iteration, const Scene& s) {
  std::vector<Point> path;
  if (s.start) path.push_back(*s.start);
  for (int stage = 0; stage < t.stages; ++stage)
    if (const SwarmSnapshot* shot = t.at(stage, iteration))
      if (!shot->best.empty()) path.push_back(shot->best.back());
  if (s.goal) path.push_back(*s.goal);
  return path;
}

// The legend's two entries: on one row, or the second on a row of its own when the page is
// too narrow for both (`rows` says which, from swarm_legend_rows).
std::string kept_text(const SwarmTrace& t) { return "particles (the first " + std::to_string(t.keep) + ")"; }
int swarm_legend_rows(double x, double W, const SwarmTrace& t, const std::string& best) {
  const double first = kSwatch + kSwatchGap + text_width(kept_text(t), kLegendFont) + kEntryGap;
  return x + first + kSwatch + kSwatchGap + fit_width(best, kLegendFont) > W - 6 ? 2 : 1;
}

// `y`: the middle of the legend's last row.
void swarm_legend(std::ostringstream& o, double x, double y, const Colours& k, const SwarmTrace& t, bool points,
                  const std::string& best, int rows) {
  o << "<g font-family=\"" << kFontFamily << "\" font-size=\"" << num(kLegendFont) << "\" fill=\"#000000\">\n";
  const std::string kept = kept_text(t);
  const double x0 = x;
  if (rows > 1) y -= kLegendRow;
  if (points) o << "<circle cx=\"" << num(x + kSwatch / 2) << "\" cy=\"" << num(y) << "\" r=\"2.5\" fill=\"" << k.paths[1] << "\"/>\n";
  else o << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + kSwatch) << "\" y2=\"" << num(y) << "\" stroke=\"" << k.paths[1] << "\"/>\n";
  o << "<text x=\"" << num(x + kSwatch + kSwatchGap) << "\" y=\"" << num(y + 0.35 * kLegendFont) << "\">" << escape(kept) << "</text>\n";
  if (rows > 1) x = x0, y += kLegendRow;
  else x += kSwatch + kSwatchGap + text_width(kept, kLegendFont) + kEntryGap;
  o << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + kSwatch) << "\" y2=\"" << num(y) << "\" stroke=\""
    << k.paths[0] << "\" stroke-width=\"2.2\"/>\n<text x=\"" << num(x + kSwatch + kSwatchGap) << "\" y=\"" << num(y + 0.35 * kLegendFont)
    << "\">" << best << "</text>\n</g>\n";
}

// The title, fitted to the page (a warning when it is cut), and the page's top below it.
FittedText swarm_title(const SwarmFigure& f, double W, std::vector<std::string>* warnings) {
  if (!f.style.show_title || f.title.empty()) return {};
  FittedText t = fit_text(f.title, W - 20, kTitleFont, 2);
  if (t.cut && warnings) warnings->push_back("the title \"" + f.title + "\" does not fit on two lines even at 6 pt: cut");
  return t;
}
double below_title(const FittedText& t) {
  return t.lines.empty() ? 10 : 10 + t.font + static_cast<double>(t.lines.size() - 1) * 1.2 * t.font + 8;
}

std::string svg_open(const FigureStyle& st, double W, double H, const std::string& title, const FittedText& drawn) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" "
    << size_attributes(st, W, H) << " viewBox=\"0 0 " << num(W) << " " << num(H) << "\">\n<title>" << escape(title)
    << "</title>\n<rect width=\"" << num(W) << "\" height=\"" << num(H) << "\" fill=\"#ffffff\"/>\n";
  o << text_lines_svg(drawn, W / 2, 10 + drawn.font, "middle",
                      std::string(" font-family=\"") + kFontFamily + "\" font-size=\"" + num(drawn.font) + "\"");
  return o.str();
}

// Why the trace holds no swarm, for the figure's note and its warning.
std::string no_swarm_reason(const SwarmTrace& t) {
  switch (t.skipped) {
    case SwarmSkip::optimal_guide: return "no swarm ran: the guide is proven optimal (pso's --swarm-on-optimal-guide runs it anyway)";
    case SwarmSkip::straight_guide:
      return "no swarm ran: only length counts and the straight line from start to goal is free, the shortest path";
    case SwarmSkip::long_guide:
      return "no swarm ran: the guide bends more than " + std::to_string(kMaxSwarmLines) +
             " times (a polygon of many vertices), more grid lines than a swarm can search; the path is the guide's";
    case SwarmSkip::none: break;
  }
  return "no swarm ran: the planner recorded no iteration";
}

// The page of a trace without a swarm: its reason, centred, wrapped to the page.
std::string no_swarm_page(const SwarmTrace& t, double width, double top, std::vector<std::string>* warnings) {
  const FittedText note = fit_text(no_swarm_reason(t), width - 20, kLabelFont, 3);
  if (warnings) warnings->push_back(no_swarm_reason(t) + "; the figure shows only this note");
  return text_lines_svg(note, width / 2, top + 40, "middle",
                        std::string(" font-family=\"") + kFontFamily + "\" font-size=\"" + num(note.font) + "\"") + "</svg>\n";
}

Box swarm_world(const SwarmFigure& f) {
  Figure plain{f.world, f.start, f.goal, f.cspace, nullptr, "", {}, f.style};
  if (f.style.crop)
    for (const SwarmSnapshot& s : f.trace->snapshots) {
      plain.paths.push_back({"", s.best, {}, {}, false});
      for (const auto& p : s.particles) plain.paths.push_back({"", p, {}, {}, false});
    }
  return world_box(plain);
}

// The frames: pso every iteration (at most 100, evenly); the paper's planner, line by line,
// iterations 0, 5, 20 and the last of each.
std::vector<const SwarmSnapshot*> animation_frames(const SwarmTrace& trace, const TraceIndex& t) {
  std::vector<const SwarmSnapshot*> frames;
  if (trace.per_line) {
    for (int stage = 0; stage < t.stages; ++stage)
      for (const SwarmSnapshot* shot : t.by_stage[stage])
        if (shot->iteration == 0 || shot->iteration == 5 || shot->iteration == 20 || shot == t.by_stage[stage].back())
          frames.push_back(shot);
  } else if (!trace.snapshots.empty()) {
    const std::size_t n = trace.snapshots.size(), every = (n + 99) / 100;
    for (std::size_t i = 0; i < n; i += every) frames.push_back(&trace.snapshots[i]);
    if (frames.back() != &trace.snapshots.back()) frames.push_back(&trace.snapshots.back());
  }
  return frames;
}

// Each frame a group shown in its share of the loop, with its counter at `counter`.
void draw_frames(std::ostringstream& o, const Canvas& c, const std::vector<const SwarmSnapshot*>& frames, const TraceIndex& t,
                 const SwarmFigure& f, const Colours& k, Point counter) {
  const Scene s = scene_of(f);  // once: every frame draws the same endpoints
  const bool paper = f.trace->per_line;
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
    o << "</g>\n<text x=\"" << num(counter.x) << "\" y=\"" << num(counter.y) << "\" font-family=\"" << kFontFamily
      << "\" font-size=\"" << num(kLabelFont) << "\">";
    if (paper) o << "grid line " << shot.stage + 1 << " of " << t.stages << ", ";
    o << "iteration " << shot.iteration << " of " << t.last_iteration << "</text>\n</g>\n";
  }
}

}  // namespace

std::string render_swarm_strip(const SwarmFigure& f, std::vector<std::string>* warnings) {
  const Scene s = scene_of(f);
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
  const double aspect = (world.ymax - world.ymin) / (world.xmax - world.xmin);
  const double panel_h = std::min(panel * aspect, kTallest * panel), panel_w = panel_h / aspect;
  const FittedText title = swarm_title(f, W, warnings);
  const double top = below_title(title), label = kLabelFont + 6;
  const std::string best = paper ? "gbest of each line, joined" : "gbest";
  const int legend_rows = swarm_legend_rows(margin, W, trace, best);
  const double H = top + rows * (label + panel_h + gap) + legend_rows * kLegendRow + 8;
  std::ostringstream o;
  o << svg_open(f.style, W, H, f.title, title);
  if (trace.snapshots.empty()) {
    o << no_swarm_page(trace, W, top, warnings);
    return o.str();
  }
  for (std::size_t p = 0; p < iterations.size(); ++p) {
    const double x0 = margin + (p % 2) * (panel + gap), y0 = top + (p / 2) * (label + panel_h + gap);
    const Canvas c(world, x0, y0 + label, panel_w);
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
  swarm_legend(o, margin, H - 4 - kLegendRow / 2, k, trace, paper, best, legend_rows);
  o << "</svg>\n";
  return o.str();
}

std::string render_swarm_animation(const SwarmFigure& f, std::vector<std::string>* warnings) {
  const Scene s = scene_of(f);
  const SwarmTrace& trace = *f.trace;
  const Colours& k = colours(f.style.palette);
  const TraceIndex t(trace);
  const bool paper = trace.per_line;
  const std::vector<const SwarmSnapshot*> frames = animation_frames(trace, t);
  const Box world = swarm_world(f);
  const double W = f.style.width ? f.style.width->px() : 640, margin = 10;
  const FittedText title = swarm_title(f, W, warnings);
  const double top = below_title(title), counter = kLabelFont + 6;
  const std::string best = paper ? "the path so far, to this line's gbest" : "gbest";
  const int legend_rows = swarm_legend_rows(margin, W, trace, best);
  const double aspect = (world.ymax - world.ymin) / (world.xmax - world.xmin);
  const Canvas c(world, margin, top + counter, std::min(W - 2 * margin, kTallest * (W - 2 * margin) / aspect));
  const double H = c.top() + c.height() + 8 + legend_rows * kLegendRow + 6;
  std::ostringstream o;
  o << svg_open(f.style, W, H, f.title, title);
  if (frames.empty()) {
    o << no_swarm_page(trace, W, top, warnings);
    return o.str();
  }
  o << "<defs><clipPath id=\"plot\"><rect x=\"" << num(c.left()) << "\" y=\"" << num(c.top()) << "\" width=\"" << num(c.width())
    << "\" height=\"" << num(c.height()) << "\"/></clipPath></defs>\n<g clip-path=\"url(#plot)\">\n";
  draw_world(o, c, s, f.cspace, f.grid, k);
  o << "</g>\n";
  draw_frames(o, c, frames, t, f, k, {margin, top + kLabelFont});
  o << "<rect x=\"" << num(c.left()) << "\" y=\"" << num(c.top()) << "\" width=\"" << num(c.width()) << "\" height=\"" << num(c.height())
    << "\" fill=\"none\" stroke=\"#000000\"/>\n";
  swarm_legend(o, margin, H - 4 - kLegendRow / 2, k, trace, paper, best, legend_rows);
  o << "</svg>\n";
  return o.str();
}

}  // namespace psoplan

