// Figures of moving scenes (issue 24): the scene at one time, the instants side by side in one
// plot, and the animation (SMIL). Each is the path figure's page (render_page) around its plot.
#include "psoplan/figures/svg.h"

#include "motion_marks.h"
#include "svg_drawing.h"

namespace psoplan {
using namespace svg_drawing;
namespace {

std::string shortest(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

double last_key_time(const World& w) {
  double last = 0;
  for (const MovingObstacle& m : w.moving_obstacles()) last = std::max(last, motion_end(m.motion));
  return last;
}

constexpr const char* kCourseEntry = "course of a moving obstacle, key times";

std::string path_text(const MotionFigure& f) {
  return (f.path_label.empty() ? std::string("path") : f.path_label) + ", arrival " + length_text(arrival_time(f.path)) + " s";
}

// The page's figure: the world, the endpoints, the title and style, and the path's points (for
// the window and --crop).
Figure page_of(const MotionFigure& f) {
  check_timed_path(f.path);
  Figure page{f.world, f.start, f.goal, nullptr, nullptr, f.title, {}, f.style};
  if (!f.path.empty()) page.paths.push_back({path_text(f), timed_points(f.path), {}, {}, false});
  return page;
}

// The legend: the static obstacles, the figure's own entries, the movers' courses, start and goal.
std::vector<LegendEntry> legend_of(const MotionFigure& f, const std::vector<LegendEntry>& own) {
  std::vector<LegendEntry> e;
  if (!f.world->obstacles().empty()) e.push_back({LegendEntry::obstacle, "obstacle"});
  e.insert(e.end(), own.begin(), own.end());
  if (f.world->has_motion()) e.push_back({LegendEntry::course, kCourseEntry});
  if (f.start) e.push_back({LegendEntry::start, "start (SP)"});
  if (f.goal) e.push_back({LegendEntry::goal, "goal (GP)"});
  return e;
}

void draw_statics(std::ostringstream& o, const Canvas& c, const Figure& page, const Colours& k) {
  draw_world(o, c, scene_of(page), nullptr, nullptr, k);
}

// The robot disk's radius as drawn: a dot when the robot is a point.
double robot_px(const MotionFigure& f, const Canvas& c) { return std::max(f.world->robot_radius() * c.scale(), 2.0); }

// The robot disk at time t, for the labels to avoid.
void add_robot_at(MarkedScene& scene, const MotionFigure& f, const Canvas& c, double t) {
  if (!f.path.empty()) scene.add_disk(position_at(f.path, t), robot_px(f, c) / c.scale());
}

// What a figure draws of the movers at t (filled, or outlined), for the labels to avoid.
void add_movers_at(MarkedScene& scene, const World& w, double t) {
  for (const MovingObstacle& m : w.moving_obstacles()) scene.shapes.push_back(translated(m.shape, offset_at(m.motion, t)));
}

// The path (its line, and its stops labelled with their times in the path's colour).
void add_path(MarkedScene& scene, const MotionFigure& f, const Colours& k) {
  if (f.path.empty()) return;
  scene.lines.push_back(timed_points(f.path));
  scene.timed.push_back({&f.path, k.paths[0]});
}

void draw_trace(std::ostringstream& o, const Canvas& c, const MotionFigure& f, const Colours& k) {
  if (!f.path.empty()) o << polyline_svg(c, timed_points(f.path), k.paths[0], 2, " stroke-opacity=\"0.4\" stroke-linecap=\"round\"");
}

}  // namespace

// A path the figures can draw: finite numbers, times that never decrease (its validity is the
// judge's to say: a figure draws invalid paths too).
void svg_drawing::check_timed_path(const TimedPath& path) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    const TimedPoint& p = path[i];
    const std::string at = "path: point " + std::to_string(i) + ": ";
    if (!acceptable_magnitude(p.x) || !acceptable_magnitude(p.y))
      throw InputError(at + "not a finite number of magnitude at most 1e150");
    if (!acceptable_time(p.t))  // the library's one limit on times (motion.h): a plan's are within it
      throw InputError(at + "time is not a finite number of magnitude at most 1e300");
    if (i > 0 && p.t < path[i - 1].t)
      throw InputError(at + "t = " + shortest(p.t) + " comes before the previous point's " + shortest(path[i - 1].t) +
                       " (t never decreases)");
  }
}

double motion_figure_span(const MotionFigure& f) {
  const double keys = last_key_time(*f.world), arrival = arrival_time(f.path);
  if (f.path.empty() || !(arrival > 0)) return keys;
  return keys > arrival ? std::min(keys, 2 * arrival) : arrival;
}

double motion_instants_span(const MotionFigure& f) {
  const double arrival = arrival_time(f.path);
  return !f.path.empty() && arrival > 0 ? arrival : last_key_time(*f.world);
}

std::vector<double> motion_instants(double span, int count) {
  if (count < 1 || count > kMaxInstants)
    throw InputError("instants: " + std::to_string(count) + " is not a count from 1 to " + std::to_string(kMaxInstants));
  std::vector<double> times;
  for (int i = 0; i < count; ++i) times.push_back(count == 1 ? 0 : span * i / (count - 1));
  return times;
}

std::string render_motion_at(const MotionFigure& f, double t, std::vector<std::string>* warnings) {
  if (!acceptable_time(t) || t < 0)
    throw InputError("time: " + shortest(t) + " is not a time >= 0 (a finite number of seconds, at most 1e300)");
  const Figure page = page_of(f);
  const Colours& k = colours(f.style.palette);
  const std::string at = "at t = " + shortest(t) + " s";
  const bool robot = !f.path.empty();
  std::vector<LegendEntry> own;
  if (f.world->has_motion()) own.push_back({LegendEntry::mover, "moving obstacle " + at});
  if (robot) own.push_back({LegendEntry::path, path_text(f)}), own.push_back({LegendEntry::robot_at, "robot " + at});
  EndpointLabels endpoints;  // (chosen as the plot is drawn)
  const PageDrawing plot = [&](std::ostringstream& o, const Canvas& c) {
    draw_statics(o, c, page, k);
    draw_movers_at(o, c, *f.world, t, k);
    MarkedScene scene;
    add_movers_at(scene, *f.world, t);
    if (robot) {
      draw_path(o, c, page.paths.front(), 0, f.style.palette);
      const Point p = position_at(f.path, t);
      o << "<circle cx=\"" << num(c.X(p.x)) << "\" cy=\"" << num(c.Y(p.y)) << "\" r=\"" << num(robot_px(f, c)) << "\" fill=\""
        << k.robot << "\" fill-opacity=\"0.35\" stroke=\"" << k.robot << "\" stroke-width=\"1.2\"/>\n";
      add_robot_at(scene, f, c, t);
      add_path(scene, f, k);
    }
    draw_motion_marks(o, c, page, k, scene, warnings, &endpoints);
  };
  return render_page(page, legend_of(f, own), plot, warnings, nullptr, nullptr, &endpoints);
}

namespace {

// The instants' labels "t = ...", to the decimals their spacing needs.
std::vector<std::string> instant_labels(const std::vector<double>& times) {
  const double spacing = times.size() > 1 ? times[1] - times[0] : 0;
  const int decimals = spacing > 0 ? std::clamp(1 - static_cast<int>(std::floor(std::log10(spacing))), 0, 6) : 0;
  std::vector<std::string> labels;
  for (double t : times) labels.push_back("t = " + fixed_label(t, decimals) + " s");
  return labels;
}

// Instant i: each moving obstacle's outline and the robot disk (its centre marked), in the
// instant's colour, dash and marker.
void draw_instant(std::ostringstream& o, const Canvas& c, const MotionFigure& f, double t, std::size_t i) {
  const PathStyle st = path_style(f.style.palette, i);
  const std::string paint = std::string("fill=\"none\" stroke=\"") + st.colour + "\" stroke-width=\"1.5\"" + dash_attribute(st.dash);
  for (const MovingObstacle& m : f.world->moving_obstacles())
    o << obstacle_svg(c, translated(m.shape, offset_at(m.motion, t)), paint);
  if (f.path.empty()) return;
  const Point p = position_at(f.path, t);
  o << "<circle cx=\"" << num(c.X(p.x)) << "\" cy=\"" << num(c.Y(p.y)) << "\" r=\"" << num(robot_px(f, c)) << "\" " << paint << "/>\n"
    << mark_svg(st.mark, c.X(p.x), c.Y(p.y), st.colour, 3);
}

}  // namespace

std::string render_motion_instants(const MotionFigure& f, int instants, std::vector<std::string>* warnings) {
  const std::vector<double> times = motion_instants(motion_instants_span(f), instants);
  const Figure page = page_of(f);
  const Colours& k = colours(f.style.palette);
  std::vector<LegendEntry> own;
  if (!f.path.empty()) own.push_back({LegendEntry::trace, path_text(f)});
  const std::vector<std::string> labels = instant_labels(times);
  for (std::size_t i = 0; i < times.size(); ++i) own.push_back({LegendEntry::instant, labels[i], i});
  EndpointLabels endpoints;  // (chosen as the plot is drawn)
  const PageDrawing plot = [&](std::ostringstream& o, const Canvas& c) {
    draw_statics(o, c, page, k);
    draw_trace(o, c, f, k);
    MarkedScene scene;
    for (std::size_t i = 0; i < times.size(); ++i) {
      draw_instant(o, c, f, times[i], i);
      add_movers_at(scene, *f.world, times[i]);
      add_robot_at(scene, f, c, times[i]);
    }
    add_path(scene, f, k);
    draw_motion_marks(o, c, page, k, scene, warnings, &endpoints);
  };
  return render_page(page, legend_of(f, own), plot, warnings, nullptr, nullptr, &endpoints);
}

namespace {

// The animation's clock: the scene's span plays in real time, in 2 s to 60 s, then holds 1 s.
struct Timing {
  double span = 0, play = 0, loop = 0;  // scene seconds; seconds on screen
  explicit Timing(double scene) : span(scene), play(std::clamp(scene, 2.0, 60.0)), loop(play + 1) {}
  // Where scene time t falls in the loop, 0 .. 1.
  double at(double t) const { return span > 0 ? std::min(t, span) / span * play / loop : 0; }
  std::string dur() const { return fixed_label(loop, 3) + "s"; }
};

std::string key_time(double k) {
  std::string s = fixed_label(k, 6);
  if (s.find('.') != std::string::npos) s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  return s;
}

// A place over time (a motion's offsets as x, y; a path's points), held before its first time and
// after its last: its values at 0, at each of its times inside the span, and at the span's end.
std::vector<TimedPoint> keys_over(const TimedPath& track, double span) {
  std::vector<TimedPoint> keys;
  auto add = [&](double t) {
    const Point p = position_at(track, t);
    keys.push_back({p.x, p.y, t});
  };
  add(0);
  for (const TimedPoint& q : track)
    if (q.t > 0 && q.t < span) keys.push_back(q);
  if (span > 0) add(span);
  return keys;
}

// <animateTransform> translating through the keys (in px, by `to_px`), the last held to the end
// of the loop; and the translation at t = 0 for the element's own transform.
template <class ToPx>
std::string translate_animation(const std::vector<TimedPoint>& keys, const Timing& tm, ToPx to_px) {
  std::string values, times;
  auto add = [&](const TimedPoint& q, double k) {
    const Point p = to_px(q);
    values += (values.empty() ? "" : ";") + num(p.x) + " " + num(p.y);
    times += (times.empty() ? "" : ";") + key_time(k);
  };
  for (const TimedPoint& q : keys) add(q, tm.at(q.t));
  add(keys.back(), 1);
  const Point first = to_px(keys.front());
  return "<g transform=\"translate(" + num(first.x) + " " + num(first.y) + ")\">\n" +
         "<animateTransform attributeName=\"transform\" type=\"translate\" values=\"" + values + "\" keyTimes=\"" + times +
         "\" dur=\"" + tm.dur() + "\" repeatCount=\"indefinite\"/>\n";
}

void animate_movers(std::ostringstream& o, const Canvas& c, const World& w, const Timing& tm, const Colours& k) {
  const std::string paint = std::string("fill=\"") + k.mover + "\" stroke=\"" + k.obstacle + "\" stroke-width=\"0.8\"";
  auto to_px = [&](const TimedPoint& q) { return Point{q.x * c.scale() + 0.0, -q.y * c.scale() + 0.0}; };  // y up (+ 0: no -0)
  for (const MovingObstacle& m : w.moving_obstacles()) {
    TimedPath track;
    for (const MotionKey& key : m.motion) track.push_back({key.dx, key.dy, key.t});
    o << translate_animation(keys_over(track, tm.span), tm, to_px) << obstacle_svg(c, m.shape, paint) << "</g>\n";
  }
}

void animate_robot(std::ostringstream& o, const Canvas& c, const MotionFigure& f, const Timing& tm, const Colours& k) {
  if (f.path.empty()) return;
  auto to_px = [&](const TimedPoint& q) { return Point{c.X(q.x), c.Y(q.y)}; };
  o << translate_animation(keys_over(f.path, tm.span), tm, to_px) << "<circle cx=\"0\" cy=\"0\" r=\"" << num(robot_px(f, c))
    << "\" fill=\"" << k.robot << "\" fill-opacity=\"0.35\" stroke=\"" << k.robot << "\" stroke-width=\"1.2\"/>\n</g>\n";
}

// The clock, in the legend (over nothing drawn): one text per tick (0.1 s, or coarser so that
// there are at most about 200), each visible from its time to the next.
struct Clock {
  explicit Clock(const Timing& timing)
      : tm(timing),
        step(tm.span >= 2 ? std::max(0.1, nice_step(tm.span, 200)) : tm.span > 0 ? nice_step(tm.span, 20) : 1),
        decimals(static_cast<int>(std::max(0.0, -std::floor(std::log10(step) + 1e-9)))),
        ticks(static_cast<int>(std::floor(tm.span / step + 1e-9)) + 1) {}
  std::string label(int j) const { return "t = " + fixed_label(j * step, decimals) + " s"; }
  std::string widest() const { return label(ticks - 1); }
  void draw(std::ostringstream& o, double x, double baseline, double font) const;
  const Timing& tm;
  double step;
  int decimals, ticks;
};

void Clock::draw(std::ostringstream& o, double x, double baseline, double font) const {
  o << "<g font-family=\"" << kFontFamily << "\" font-size=\"" << num(font) << "\" fill=\"#000000\">\n";
  for (int j = 0; j < ticks; ++j) {
    const std::string from = key_time(tm.at(j * step)), to = j + 1 < ticks ? key_time(tm.at((j + 1) * step)) : "1";
    const bool first = j == 0, last = j + 1 == ticks;
    const std::string values = first && last ? "visible;visible" : first ? "visible;hidden" : last ? "hidden;visible" : "hidden;visible;hidden";
    const std::string times = first ? "0;" + to : last ? "0;" + from : "0;" + from + ";" + to;
    o << "<text x=\"" << num(x) << "\" y=\"" << num(baseline) << "\" visibility=\"" << (first ? "visible" : "hidden")
      << "\">" << label(j) << "<animate attributeName=\"visibility\" values=\"" << values
      << "\" keyTimes=\"" << times << "\" calcMode=\"discrete\" dur=\"" << tm.dur() << "\" repeatCount=\"indefinite\"/></text>\n";
  }
  o << "</g>\n";
}

// The animation's plot: the statics, the path faint, the courses and their labels (placed to
// cover nothing in the frame a viewer without animation shows: t = 0), the movers and the robot.
PageDrawing plot_of_animation(const MotionFigure& f, const Figure& page, const Timing& tm, std::vector<std::string>* warnings,
                              EndpointLabels* endpoints) {
  return [&f, &page, tm, warnings, endpoints](std::ostringstream& o, const Canvas& c) {
    const Colours& k = colours(f.style.palette);
    draw_statics(o, c, page, k);
    draw_trace(o, c, f, k);
    MarkedScene scene;
    add_movers_at(scene, *f.world, 0);
    add_robot_at(scene, f, c, 0);
    add_path(scene, f, k);
    draw_motion_marks(o, c, page, k, scene, warnings, endpoints);
    animate_movers(o, c, *f.world, tm, k);
    animate_robot(o, c, f, tm, k);
  };
}

LegendTextDrawing clock_drawing(const Clock& clock) {
  return [&clock](std::ostringstream& o, double x, double baseline, double font) { clock.draw(o, x, baseline, font); };
}

}  // namespace

std::string render_motion_animation(const MotionFigure& f, std::vector<std::string>* warnings) {
  const Figure page = page_of(f);
  const Timing tm(motion_figure_span(f));
  const Clock clock(tm);
  std::vector<LegendEntry> own{{LegendEntry::clock, clock.widest()}};
  EndpointLabels endpoints;  // (chosen as the plot is drawn)
  if (!f.style.legend) {  // the clock is the legend: nothing else
    Figure bare = page;
    bare.style.legend = true;
    return render_page(bare, own, plot_of_animation(f, page, tm, warnings, &endpoints), warnings, nullptr, clock_drawing(clock),
                       &endpoints);
  }
  if (f.world->has_motion()) own.push_back({LegendEntry::mover, "moving obstacle"});
  if (!f.path.empty()) own.push_back({LegendEntry::trace, path_text(f)}), own.push_back({LegendEntry::robot_at, "robot"});
  return render_page(page, legend_of(f, own), plot_of_animation(f, page, tm, warnings, &endpoints), warnings, nullptr,
                     clock_drawing(clock), &endpoints);
}

}  // namespace psoplan
