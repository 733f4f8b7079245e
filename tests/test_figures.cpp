// Figures: nice ticks, lengths in px and mm, the legend, the palette's dashes and markers,
// cropping, and the convergence plot's honest flat series, optimum line and many runs.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "psoplan/geometry.h"
#include "psoplan/io.h"
#include "psoplan/figures/svg.h"
#include "psoplan/io/world_io.h"
#include "psoplan/planner.h"
#include "svg_drawing.h"

using namespace psoplan;

namespace {

// Is the step m * 10^k with m in {1, 2, 5}?
bool nice(double step) {
  const double k = std::floor(std::log10(step) + 1e-9), m = step / std::pow(10, k);
  return std::abs(m - 1) < 1e-5 || std::abs(m - 2) < 1e-5 || std::abs(m - 5) < 1e-5;  // (rounding far from 0)
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Two squares (or none), a robot of radius 0.2 from (0, 0) to (10, 0).
Problem two_squares(std::optional<Box> bounds = std::nullopt, bool squares = true) {
  std::vector<Obstacle> obstacles;
  for (double x : {4.0, 40.0}) {  // the second far away: a crop leaves it out
    Obstacle o;
    o.polygons.push_back({{{x, -1}, {x + 2, -1}, {x + 2, 1}, {x, 1}}, {}});
    if (squares) obstacles.push_back(o);
  }
  WorldOptions options;
  options.robot_radius = 0.2;
  options.bounds = bounds;
  return Problem(World(std::move(obstacles), options, {}, "squares"), "squares", Point{0, 0}, Point{10, 0});
}

}  // namespace

TEST_CASE("nice ticks: 1, 2 or 5 times a power of ten, inside the range, labelled to the step", "[figures]") {
  const std::vector<std::pair<double, double>> ranges{{0, 10},        {-3.7, 12.2},   {1e-6, 3e-6},   {1e6, 1e6 + 3},
                                                      {0.1, 0.13},    {-250, -10},    {512.66, 513.2}, {1, 100},
                                                      {17.1032, 16.6572 + 1}, {-0.5, 0.5}};
  for (const auto& [lo, hi] : ranges) {
    INFO(lo << " .. " << hi);
    const std::vector<Tick> t = nice_ticks(lo, hi, 6);
    REQUIRE(t.size() >= 2);
    REQUIRE(t.size() <= 13);
    const double step = t[1].value - t[0].value;
    REQUIRE(nice(step));
    for (std::size_t i = 0; i < t.size(); ++i) {
      REQUIRE(t[i].value >= lo - 1e-9 * step);
      REQUIRE(t[i].value <= hi + 1e-9 * step);
      if (i) REQUIRE(t[i].value - t[i - 1].value == Approx(step).epsilon(1e-6));
      // the label says the value, to the step's decimals, and no more digits than that
      REQUIRE(std::stod(t[i].label) == Approx(t[i].value).margin(step * 1e-6));
      const std::size_t dot = t[i].label.find('.');
      const int decimals = dot == std::string::npos ? 0 : static_cast<int>(t[i].label.size() - dot - 1);
      REQUIRE(decimals <= std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9))));
    }
  }
  REQUIRE(nice_ticks(0, 10, 6).front().label == "0");
  REQUIRE(nice_ticks(-1, 1, 4)[1].label != "-0");
  REQUIRE(nice_ticks(5, 5).empty());
}

TEST_CASE("nice log ticks: decades across a decade or more, else 1, 2, 5 x 10^k", "[figures]") {
  std::vector<double> v;
  for (const Tick& t : nice_log_ticks(1, 1000)) v.push_back(t.value);
  REQUIRE(v == std::vector<double>{1, 10, 100, 1000});
  v.clear();
  for (const Tick& t : nice_log_ticks(1.5, 7)) v.push_back(t.value);
  REQUIRE(v == std::vector<double>{2, 5});
  REQUIRE(nice_log_ticks(4.33499, 43.3499).size() >= 2);  // the old axis labelled its ends only
  REQUIRE(nice_log_ticks(1e-8, 1e8).size() <= 9);
  REQUIRE(nice_log_ticks(0, 1).empty());
}

TEST_CASE("figure lengths: mm, px or a bare number, and anything else is refused", "[figures]") {
  const FigureLength mm = parse_figure_length("85mm", "--width");
  REQUIRE(mm.mm);
  REQUIRE(mm.px() == Approx(85 * 96 / 25.4));
  REQUIRE(parse_figure_length("600px", "--width").px() == 600);
  REQUIRE(parse_figure_length("600", "--width").px() == 600);
  for (const char* bad : {"", "85 mm", "85cm", "mm", "-5", "0", "1e9", "nan", "5mmx"}) {
    INFO(bad);
    REQUIRE_THROWS_AS(parse_figure_length(bad, "--width"), InputError);
  }
  REQUIRE(palette_from_string("okabe-ito") == Palette::okabe_ito);
  REQUIRE(palette_from_string("grayscale") == Palette::grayscale);
  REQUIRE_FALSE(palette_from_string("viridis"));
}

TEST_CASE("path figure: a legend entry per path with its length, each path its own dash and marker", "[figures]") {
  const Problem s = two_squares();
  Figure f{&s.world, s.start, s.goal, nullptr, nullptr, "three paths", {}, {}};
  f.paths.push_back({"paper", {{0, 0}, {3, 2}, {7, 2}, {10, 0}}, {}, {}, false});
  f.paths.push_back({"pso", {{0, 0}, {3, -2}, {7, -2}, {10, 0}}, {}, 12.5, false});
  f.paths.push_back({"RRT*", {{0, 0}, {4, 3}, {10, 0}}, {}, {}, false});
  for (Palette p : {Palette::okabe_ito, Palette::grayscale, Palette::classic}) {
    f.style.palette = p;
    const std::string svg = render_svg(f);
    INFO(to_string(p));
    REQUIRE(svg.find(">paper, length " + std::to_string(path_length(f.paths[0].points)).substr(0, 6)) != std::string::npos);
    REQUIRE(svg.find(">pso, length 12.5000<") != std::string::npos);  // a given length is shown as given
    REQUIRE(svg.find(">RRT*, length ") != std::string::npos);
    for (const char* entry : {">obstacle<", ">start (SP)<", ">goal (GP)<", ">robot disk<"}) REQUIRE(svg.find(entry) != std::string::npos);
    // three polylines: solid, and two different dash patterns (legible in black and white)
    std::set<std::string> dashes;
    std::regex line("<polyline[^>]*>"), dash("stroke-dasharray=\"([^\"]*)\"");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), line); it != std::sregex_iterator(); ++it) {
      const std::string element = it->str();
      std::smatch m;
      dashes.insert(std::regex_search(element, m, dash) ? m[1].str() : "solid");
    }
    REQUIRE(dashes.size() == 3);
  }
  f.style.legend = false;
  REQUIRE(render_svg(f).find(">pso, length") == std::string::npos);
}

TEST_CASE("path figure: title, size in mm, crop", "[figures]") {
  const Problem s = two_squares();
  Figure f{&s.world, s.start, s.goal, nullptr, nullptr, "A title", {}, {}};
  f.paths.push_back({"p", {{0, 0}, {5, 2}, {10, 0}}, {}, {}, false});
  REQUIRE(count(render_svg(f), ">A title<") == 2);  // <title> and the drawn title
  f.style.show_title = false;
  REQUIRE(count(render_svg(f), ">A title<") == 1);  // <title> only
  f.style.width = parse_figure_length("85mm", "--width");
  const std::string mm = render_svg(f);
  REQUIRE(mm.find("width=\"85.00mm\"") != std::string::npos);
  REQUIRE(std::regex_search(mm, std::regex("height=\"[0-9.]+mm\"")));
  REQUIRE(mm.find("viewBox=\"0 0 321.26 ") != std::string::npos);  // user units: px at 96 per inch
  // uncropped, the far square stretches the window to x = 42 and beyond; cropped, it stops near 10
  f.style.width.reset();
  auto ticks_reach = [&](const std::string& svg) {
    double last = -1e9;
    std::regex label("text-anchor=\"middle\">(-?[0-9.]+)</text>");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), label); it != std::sregex_iterator(); ++it)
      last = std::max(last, std::stod((*it)[1].str()));
    return last;
  };
  REQUIRE(ticks_reach(render_svg(f)) >= 40);
  f.style.crop = true;
  REQUIRE(ticks_reach(render_svg(f)) <= 12);
  f.paths.clear();
  f.start.reset(), f.goal.reset();
  REQUIRE_THROWS_AS(render_svg(f), InputError);  // nothing to crop to
}

TEST_CASE("convergence plot: a flat series in a labelled narrow window, the optimum dashed, many runs with their median", "[figures]") {
  ConvergenceFigure c;
  c.title = "flat";
  c.runs = {std::vector<double>(30, 17.1032)};
  std::string svg = render_convergence_svg(c);
  REQUIRE(svg.find("flat: every iteration at 17.1032") != std::string::npos);
  // the window is narrow (0.1 %), and its ticks are nice numbers near the value
  std::regex tick("text-anchor=\"end\">([0-9.]+)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), tick); it != std::sregex_iterator(); ++it)
    REQUIRE(std::abs(std::stod((*it)[1].str()) - 17.1032) < 0.02);
  c.runs = {{20, 15, 12, 11, 10.5}, {22, 14, 13, 10.8, 10.4}, {19, 16, 11, 10.9, 10.2}};
  c.optimum = 10;
  svg = render_convergence_svg(c);
  REQUIRE(svg.find("flat:") == std::string::npos);
  REQUIRE(svg.find(">3 runs<") != std::string::npos);
  REQUIRE(svg.find(">median<") != std::string::npos);
  REQUIRE(svg.find(">optimum 10.0000<") != std::string::npos);
  REQUIRE(count(svg, "<polyline") == 4);  // three runs and the median
  REQUIRE(count(svg, "stroke-dasharray=\"6 3\"") == 2);  // the optimum line and its legend swatch
  c.log_scale = true;
  REQUIRE(render_convergence_svg(c).find("(log scale)") != std::string::npos);
  c.runs = {{}};
  REQUIRE(render_convergence_svg(c).find("no PSO iterations ran") != std::string::npos);
}

TEST_CASE("swarm trace: recording changes no plan, and the paper's planner is traced line by line", "[figures]") {
  const Problem s = two_squares(Box{-1, -5, 11, 5});
  const World& world = s.world;
  for (const char* planner : {"paper", "pso"}) {
    INFO(planner);
    SolveOptions o;
    o.planner = planner;
    o.parameters = {{"particles", std::int64_t{30}}, {"iterations", std::int64_t{12}}};
    if (std::string(planner) == "paper") o.parameters["waypoints"] = std::int64_t{5};
    else o.parameters["clearance_weight"] = 2.0;  // so that the swarm runs
    const Solution plain = solve(world, s.query(), o);
    PlanTrace trace;
    trace.record_swarm = true;
    trace.swarm.keep = 7;
    o.trace = &trace;
    const Solution traced = solve(world, s.query(), o);
    INFO(traced.reason);
    REQUIRE(traced.ok());
    REQUIRE(plain.path == traced.path);
    REQUIRE(plain.evaluations == traced.evaluations);
    REQUIRE_FALSE(trace.swarm.snapshots.empty());
    for (const SwarmSnapshot& shot : trace.swarm.snapshots) {
      REQUIRE(shot.particles.size() == 7);
      REQUIRE(shot.iteration < 12);
      REQUIRE_FALSE(shot.best.empty());
      REQUIRE(shot.best.front() == *s.start);
    }
    if (std::string(planner) == "paper") {
      REQUIRE(trace.swarm.per_line);
      REQUIRE(trace.swarm.snapshots.size() == 5 * 12);  // every line, every iteration
      // each particle lies on its stage's grid line, and the path so far ends at that line's gbest
      for (const SwarmSnapshot& shot : trace.swarm.snapshots) {
        const GridLine& line = trace.grid_lines[shot.stage];
        for (const auto& p : shot.particles) {
          REQUIRE(p.size() == 1);
          const double along = (p[0].x - line.origin.x) * line.direction.y - (p[0].y - line.origin.y) * line.direction.x;
          REQUIRE(std::abs(along) < 1e-9);
        }
        REQUIRE(shot.best.size() == static_cast<std::size_t>(shot.stage) + 2);
      }
      // the last snapshot of each line's gbest is the plan's waypoint on it
      REQUIRE(trace.swarm.snapshots.back().best.back() == traced.path[traced.path.size() - 2]);
    } else {
      REQUIRE_FALSE(trace.swarm.per_line);
      for (const SwarmSnapshot& shot : trace.swarm.snapshots) REQUIRE(shot.best.back() == *s.goal);
    }
    SwarmFigure f{&world, s.start, s.goal, &world.cspace(), &trace.swarm, nullptr, "swarm", {}};
    const std::string strip = render_swarm_strip(f), animation = render_swarm_animation(f);
    REQUIRE(count(strip, ">iteration ") == 3);  // 0, 5 and the last (11): 20 is past it
    REQUIRE(strip.find(">iteration 11 (the last)<") != std::string::npos);
    REQUIRE(count(animation, "<animate ") >= 2);
    REQUIRE(count(animation, "<g visibility=\"visible\">") == 1);  // the still picture: the last frame
  }
  SwarmTrace none;
  SwarmFigure f{&world, s.start, s.goal, &world.cspace(), &none, nullptr, "swarm", {}};
  REQUIRE(render_swarm_strip(f).find("no swarm ran") != std::string::npos);
}

// ---- the layout at given sizes: what a figure for print must hold ----
namespace {

struct DrawnText {
  double x, y, font;
  std::string anchor, text;
  bool rotated;
};

struct Drawn {
  double width = 0, height = 0;
  double plot_x = 0, plot_y = 0, plot_w = 0, plot_h = 0;
  std::vector<DrawnText> texts;
};

double attribute(const std::string& element, const std::string& name, double otherwise = std::nan("")) {
  std::smatch m;
  if (std::regex_search(element, m, std::regex("\\s" + name + "=\"([-0-9.]+)")) && m[1].length()) return std::stod(m[1].str());
  return otherwise;
}

// Every text of a page with its font size (a page without a plot too).
std::vector<DrawnText> parse_texts(const std::string& svg) {
  std::vector<DrawnText> texts;
  std::vector<double> group_font{16};
  const std::regex token("<g[^>]*>|</g>|<text([^>]*)>([^<]*)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), token); it != std::sregex_iterator(); ++it) {
    const std::string t = it->str();
    if (t.rfind("<g", 0) == 0) group_font.push_back(attribute(t, "font-size", group_font.back()));
    else if (t == "</g>") group_font.pop_back();
    else {
      const std::string a = (*it)[1].str();
      std::smatch anchor;
      texts.push_back({attribute(a, "x"), attribute(a, "y"), attribute(a, "font-size", group_font.back()),
                       std::regex_search(a, anchor, std::regex("text-anchor=\"(\\w+)\"")) ? anchor[1].str() : "start",
                       (*it)[2].str(), a.find("rotate(") != std::string::npos});
    }
  }
  return texts;
}

// The page, the plot's clip rectangle and every text with its font size (its own or its group's).
Drawn parse(const std::string& svg) {
  Drawn d;
  std::smatch m;
  REQUIRE(std::regex_search(svg, m, std::regex("viewBox=\"0 0 ([0-9.]+) ([0-9.]+)\"")));
  d.width = std::stod(m[1].str()), d.height = std::stod(m[2].str());
  REQUIRE(std::regex_search(svg, m, std::regex("<clipPath id=\"plot\"><rect([^>]*)>")));
  d.plot_x = attribute(m[1].str(), "x"), d.plot_y = attribute(m[1].str(), "y");
  d.plot_w = attribute(m[1].str(), "width"), d.plot_h = attribute(m[1].str(), "height");
  d.texts = parse_texts(svg);
  return d;
}

// A text's box on the page, measured with the font's own widths (DejaVu Sans, the widest of
// the three fonts a figure names).
Box text_box(const DrawnText& t) {
  const double w = svg_drawing::fit_width(t.text, t.font, t.text == "SP" || t.text == "GP");  // (the bold ones)
  if (t.rotated) return {t.x - t.font, t.y - w / 2, t.x + 0.3 * t.font, t.y + w / 2};
  const double left = t.anchor == "middle" ? t.x - w / 2 : t.anchor == "end" ? t.x - w : t.x;
  return {left, t.y - 0.8 * t.font, left + w, t.y + 0.25 * t.font};
}

bool is_number(const std::string& s) { return std::regex_match(s, std::regex("-?[0-9]+(\\.[0-9]+)?")); }

// Checks every property a figure at a given size must have; `aspect` the window's (0: a crop's,
// not known here: then the ticks' spacing shows it).
void check_layout(const std::string& svg, double aspect) {
  const Drawn d = parse(svg);
  INFO("page " << d.width << " x " << d.height << ", plot " << d.plot_x << ", " << d.plot_y << ", " << d.plot_w << " x " << d.plot_h);
  // the plot inside the page, filling it in at least one direction
  REQUIRE(d.plot_x >= 0);
  REQUIRE(d.plot_y >= 0);
  REQUIRE(d.plot_x + d.plot_w <= d.width);
  REQUIRE(d.plot_y + d.plot_h <= d.height);
  REQUIRE(std::max(d.plot_w / d.width, d.plot_h / d.height) >= 0.5);
  if (aspect > 0) REQUIRE(d.plot_h / d.plot_w == Approx(aspect).epsilon(0.01));
  // no text outside the page; what is drawn is centred across it
  Box content{d.plot_x, d.plot_y, d.plot_x + d.plot_w, d.plot_y + d.plot_h};
  for (const DrawnText& t : d.texts) {
    const Box b = text_box(t);
    INFO("text \"" << t.text << "\" at " << t.x << ", " << t.y << ", " << t.font << " px");
    REQUIRE(b.xmin >= -0.5);
    REQUIRE(b.xmax <= d.width + 0.5);
    REQUIRE(b.ymin >= -0.5);
    REQUIRE(b.ymax <= d.height + 0.5);
    REQUIRE(t.font >= 8 - 1e-9);  // 6 pt
    if (!t.rotated && t.font < 12.5) extend(content, Point{b.xmin, b.ymin}), extend(content, Point{b.xmax, b.ymax});
  }
  REQUIRE(std::abs(content.xmin - (d.width - content.xmax)) <= 24);
  // at least 3 tick labels on each axis, one step on both, as many px per step on both
  std::vector<std::pair<double, double>> x_ticks, y_ticks;  // value, page position
  for (const DrawnText& t : d.texts) {
    if (!is_number(t.text)) continue;
    if (t.anchor == "middle" && t.y > d.plot_y + d.plot_h) x_ticks.push_back({std::stod(t.text), t.x});
    if (t.anchor == "end" && t.x < d.plot_x) y_ticks.push_back({std::stod(t.text), t.y});
  }
  REQUIRE(x_ticks.size() >= 3);
  REQUIRE(y_ticks.size() >= 3);
  const double x_step = x_ticks[1].first - x_ticks[0].first, y_step = y_ticks[1].first - y_ticks[0].first;
  REQUIRE(nice(x_step));
  REQUIRE(x_step == Approx(y_step));
  const double x_px = x_ticks[1].second - x_ticks[0].second, y_px = y_ticks[0].second - y_ticks[1].second;
  REQUIRE(x_px == Approx(y_px).margin(0.05));
}

Problem env(const std::string& name) {
  Problem s = load_problem(std::string(PSOPLAN_DATA_DIR) + "/" + name + ".json");
  return s;
}

}  // namespace

TEST_CASE("figures at given sizes: the plot fills the page at equal aspect, centred, ticks on both axes, no text outside", "[figures]") {
  const Problem s4 = env("env4"), s1 = env("env1");
  const World &w4 = s4.world, &w1 = s1.world;
  const Solution p4 = solve(w4, s4.query()), p1 = solve(w1, s1.query());
  REQUIRE(p4.ok());
  REQUIRE(p1.ok());
  const std::string title60 = "env1 at 85 mm: three planners compared on the same map, seed";  // 60 characters
  const std::string label60 = "pso with a smoothness weight of 0.3, the smoothest path found";
  REQUIRE(title60.size() == 60);
  struct Case {
    const char* name;
    const Problem* s;
    const World* w;
    const Solution* p;
    const char *width, *height;
    bool crop;
    std::string title, label;
  };
  const std::vector<Case> cases{
      {"85 x 50 mm", &s4, &w4, &p4, "85mm", "50mm", false, "env4 (85 x 50 mm)", "pso"},
      {"170 x 80 mm", &s4, &w4, &p4, "170mm", "80mm", false, "env4 (170 x 80 mm)", "pso"},
      {"600 px crop", &s1, &w1, &p1, "600px", nullptr, true, "env1", "pso"},
      {"85 mm crop", &s4, &w4, &p4, "85mm", nullptr, true, "env4", "pso"},
      {"85 mm, a 60-character title and label", &s1, &w1, &p1, "85mm", nullptr, false, title60, label60},
      {"85 x 50 mm, a 60-character title and label", &s1, &w1, &p1, "85mm", "50mm", false, title60, label60},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    Figure f{c.w, c.s->start, c.s->goal, &c.w->cspace(), nullptr, c.title, {}, {}};
    f.paths.push_back({c.label, c.p->path, {}, c.p->validation->length, false});
    f.style.width = parse_figure_length(c.width, "--width");
    if (c.height) f.style.height = parse_figure_length(c.height, "--height");
    f.style.crop = c.crop;
    std::vector<std::string> warnings;
    const std::string svg = render_svg(f, &warnings);
    const Box& b = *c.w->options().bounds;
    check_layout(svg, c.crop ? 0 : (b.ymax - b.ymin) / (b.xmax - b.xmin));
    INFO(svg);
    for (const std::string& w : warnings) INFO(w);
    REQUIRE(warnings.empty());
    // the whole title and the path's length are drawn (wrapped, maybe smaller: not cut)
    std::string drawn;
    for (const DrawnText& t : parse(svg).texts) drawn += t.text + " ";
    std::istringstream words(c.title + " " + c.label + ", length " + std::to_string(c.p->validation->length).substr(0, 7));
    for (std::string word; words >> word;) REQUIRE(drawn.find(word) != std::string::npos);
  }
}

TEST_CASE("figures: text that cannot fit even at 6 pt is cut with a warning, never silently", "[figures]") {
  const Problem s = two_squares();
  Figure f{&s.world, s.start, s.goal, nullptr, nullptr, std::string(150, 'W'), {}, {}};
  f.paths.push_back({std::string(120, 'M'), {{0, 0}, {5, 2}, {10, 0}}, {}, {}, false});
  f.style.width = parse_figure_length("85mm", "--width");
  std::vector<std::string> warnings;
  const std::string svg = render_svg(f, &warnings);
  for (const std::string& w : warnings) INFO(w);
  REQUIRE(warnings.size() >= 2);
  REQUIRE(warnings[0].find("the title") != std::string::npos);
  REQUIRE(warnings[1].find("the legend entry") != std::string::npos);
  REQUIRE(svg.find("...</text>") != std::string::npos);
  const Drawn d = parse(svg);
  for (const DrawnText& t : d.texts) {
    INFO(t.text);
    REQUIRE(text_box(t).xmax <= d.width + 0.5);
    REQUIRE(text_box(t).xmin >= -0.5);
  }
}

TEST_CASE("swarm figures of a run without a swarm say why, and warn", "[figures]") {
  const Problem s = two_squares(Box{-1, -5, 11, 5}), straight = two_squares(Box{-1, -5, 11, 5}, false);
  for (const Problem* scenario : {&s, &straight}) {
    const World& world = scenario->world;
    SolveOptions o;  // pso, only length counts: the guide is optimal (a straight line: trivially)
    PlanTrace trace;
    trace.record_swarm = true;
    o.trace = &trace;
    REQUIRE(solve(world, scenario->query(), o).ok());
    REQUIRE(trace.swarm.snapshots.empty());
    const bool is_straight = scenario == &straight;
    REQUIRE(trace.swarm.skipped == (is_straight ? SwarmSkip::straight_guide : SwarmSkip::optimal_guide));
    SwarmFigure f{&world, scenario->start, scenario->goal, &world.cspace(), &trace.swarm, nullptr, "swarm", {}};
    f.style.width = parse_figure_length("85mm", "--width");
    for (int strip = 0; strip < 2; ++strip) {
      std::vector<std::string> warnings;
      const std::string svg = strip ? render_swarm_strip(f, &warnings) : render_swarm_animation(f, &warnings);
      REQUIRE(warnings.size() == 1);
      const std::string why = is_straight ? "straight line" : "proven optimal";
      REQUIRE(warnings[0].find("no swarm ran: ") == 0);
      REQUIRE(warnings[0].find(why) != std::string::npos);
      REQUIRE(svg.find(why) != std::string::npos);
      for (const DrawnText& t : parse_texts(svg)) REQUIRE(text_box(t).xmax <= 85 * 96 / 25.4 + 0.5);  // wrapped to the page
    }
  }
  // with a cost besides length the swarm runs: no warning
  const World& world = s.world;
  SolveOptions o;
  o.parameters = {{"clearance_weight", 2.0}, {"iterations", std::int64_t{5}}};
  PlanTrace trace;
  trace.record_swarm = true;
  o.trace = &trace;
  REQUIRE(solve(world, s.query(), o).ok());
  REQUIRE(trace.swarm.skipped == SwarmSkip::none);
  std::vector<std::string> warnings;
  render_swarm_strip(SwarmFigure{&world, s.start, s.goal, &world.cspace(), &trace.swarm, nullptr, "swarm", {}}, &warnings);
  REQUIRE(warnings.empty());
}
