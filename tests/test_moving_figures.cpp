// Figures of moving scenes: the animation's tracks are the motions' keys and the path's points
// (held before and after, at key times in [0, 1] that never decrease), the clock, the instants'
// outlines where the motions put them, the scene at one time, valid SVG 1.1, and the static path
// figure of a world without motion as it was. Issue 32 (18): each mover's course with its key
// times, a timed plan's path figure titled by arrival, labels and the clock over nothing drawn,
// the window holding every mover at every key beyond the bounds.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "psoplan/figures/svg.h"
#include "psoplan/io/errors.h"
#include "psoplan/planner/solve.h"
#include "scene_helpers.h"
#include "svg_drawing.h"
#include "temp_files.h"

namespace psoplan {
namespace {

using test::circle_obstacle;
using test::square_obstacle;

// A wall, a circle that crosses y = 0 from t = 2 to t = 6 (held before and after), and a box that
// rises from t = 0 to 3 and stands from 3 to 8.
World crossing_world() {
  WorldOptions o;
  o.robot_radius = 0.5;
  o.robot_speed = 1;
  std::vector<MovingObstacle> movers{{circle_obstacle(5, -3, 1), {{2, 0, 0}, {6, 0, 6}}, "obstacles[1]"},
                                     {square_obstacle(7, -4, 8, -3), {{0, 0, 0}, {3, 0, 2}, {8, 0, 2}}, "obstacles[2]"}};
  return World({square_obstacle(2, 2, 3, 3)}, o, {}, "crossing", std::move(movers));
}

// Waits at the start for 1.5 s, then straight to (10, 0) at speed 1.
const TimedPath kPath{{0, 0, 0}, {0, 0, 1.5}, {10, 0, 11.5}};

MotionFigure figure_of(const World& w, TimedPath path = kPath) {
  MotionFigure f;
  f.world = &w;
  f.start = Point{0, 0};
  f.goal = Point{10, 0};
  f.path = std::move(path);
  f.title = "crossing";
  return f;
}

std::vector<std::string> all(const std::string& text, const std::string& pattern, int group = 0) {
  std::vector<std::string> out;
  const std::regex re(pattern);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[group].str());
  return out;
}

std::vector<double> numbers(const std::string& text) {
  std::vector<double> out;
  for (const std::string& n : all(text, "-?[0-9]+(\\.[0-9]+)?")) out.push_back(std::stod(n));
  return out;
}

struct Track {
  std::vector<Point> values;
  std::vector<double> times;
};

// Each <animateTransform>'s values (px) and key times, in the document's order.
std::vector<Track> tracks(const std::string& svg) {
  std::vector<Track> out;
  for (const std::string& e : all(svg, "<animateTransform[^>]*>")) {
    Track t;
    std::smatch m;
    REQUIRE(std::regex_search(e, m, std::regex("values=\"([^\"]*)\"")));
    const std::vector<double> v = numbers(m[1].str());
    REQUIRE(v.size() % 2 == 0);
    for (std::size_t i = 0; i < v.size(); i += 2) t.values.push_back({v[i], v[i + 1]});
    REQUIRE(std::regex_search(e, m, std::regex("keyTimes=\"([^\"]*)\"")));
    t.times = numbers(m[1].str());
    REQUIRE(e.find("repeatCount=\"indefinite\"") != std::string::npos);
    out.push_back(t);
  }
  return out;
}

// Valid SVG 1.1 by the W3C DTD, as tests/figures/check_figures.sh checks every figure.
void require_valid_svg(const std::string& svg, const std::string& name) {
  const std::string dtd = "/usr/share/xml/w3c-sgml-lib/schema/dtd/REC-SVG11-20110816/svg11.dtd";
  REQUIRE(std::system("command -v xmllint >/dev/null 2>&1") == 0);  // tools/setup.sh installs both
  REQUIRE(std::ifstream(dtd).good());
  const std::string file = test::temp_file("moving_figures_" + name + ".svg", svg);
  REQUIRE(std::system(("xmllint --noout --dtdvalid " + dtd + " " + file).c_str()) == 0);
}

// A length in px against the world's times the scale read from a drawn radius (px to 0.01: the
// scale to a relative 1e-4).
Approx near(double px) { return Approx(px).epsilon(2e-4).margin(0.011); }

// The px per world unit, from a circle drawn of world radius `radius` with fill or stroke `paint`.
double scale_from(const std::string& svg, const std::string& paint, double radius) {
  const std::vector<std::string> r = all(svg, "<circle [^>]*r=\"([0-9.]+)\" " + paint, 1);
  REQUIRE(!r.empty());
  return std::stod(r.front()) / radius;
}

// ---- issue 32 (18): courses, labels, the clock, the window ----

// The plot's rectangle (its clip path), in px.
svg_drawing::PageRect plot_rect(const std::string& svg) {
  std::smatch m;
  REQUIRE(std::regex_search(svg, m, std::regex("<clipPath id=\"plot\"><rect x=\"([^\"]*)\" y=\"([^\"]*)\" width=\"([^\"]*)\" "
                                               "height=\"([^\"]*)\"")));
  const double x = std::stod(m[1]), y = std::stod(m[2]);
  return {x, y, x + std::stod(m[3]), y + std::stod(m[4])};
}

// A text of the plot: its content and the box it covers (svg_drawing::text_box, the figures'
// measure of text).
struct PlacedText {
  std::string text;
  svg_drawing::PageRect box;
};

// The time labels (class="time-label") and the endpoints' labels (SP, GP: bold), in px.
std::vector<PlacedText> plot_labels(const std::string& svg) {
  std::vector<PlacedText> out;
  const std::regex text("<text ([^>]*)>([^<]*)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator(); ++it) {
    const std::string attributes = " " + (*it)[1].str(), content = (*it)[2].str();
    const bool time = attributes.find("class=\"time-label\"") != std::string::npos;
    const bool endpoint = attributes.find("font-weight=\"bold\"") != std::string::npos;
    if (!time && !endpoint) continue;
    auto attribute = [&](const std::string& name) {
      std::smatch m;
      REQUIRE(std::regex_search(attributes, m, std::regex(" " + name + "=\"([^\"]*)\"")));
      return m[1].str();
    };
    const bool end = attributes.find("text-anchor=\"end\"") != std::string::npos;
    out.push_back({content, svg_drawing::text_box(content, std::stod(attribute("x")), std::stod(attribute("y")),
                                                  std::stod(attribute("font-size")), end, endpoint)});
  }
  return out;
}

std::vector<std::string> time_labels(const std::string& svg) { return all(svg, "class=\"time-label\"[^>]*>([^<]*)<", 1); }

// World to page, read off the figure: the start marker's place (a circle) and the goal's (a
// square), the first of each (the legend's come later); start and goal on one horizontal line.
struct PageMap {
  Point start_px, start;
  double scale;
  Point at(Point p) const { return {start_px.x + (p.x - start.x) * scale, start_px.y - (p.y - start.y) * scale}; }
};
PageMap page_map(const std::string& svg, Point start, Point goal) {
  const std::vector<std::string> sp = all(svg, "<circle cx=\"[^\"]*\" cy=\"[^\"]*\" r=\"4.50\" fill=\"#e69f00\"");
  const std::vector<std::string> gp = all(svg, "<rect x=\"[^\"]*\" y=\"[^\"]*\" width=\"9.00\" height=\"9.00\" fill=\"#56b4e9\"");
  REQUIRE(!sp.empty());
  REQUIRE(!gp.empty());
  const std::vector<double> a = numbers(sp.front()), b = numbers(gp.front());
  REQUIRE(start.y == goal.y);
  return {{a[0], a[1]}, start, (b[0] + 4.5 - a[0]) / (goal.x - start.x)};
}

// Does the box meet the shape (a circle, or a polygon's outer ring: these tests' are boxes)?
bool meets(const svg_drawing::PageRect& r, const Obstacle& shape, const PageMap& m) {
  if (shape.kind == Obstacle::Kind::circle) {
    const Point c = m.at(shape.circle.center);
    const double dx = std::clamp(c.x, r.x0, r.x1) - c.x, dy = std::clamp(c.y, r.y0, r.y1) - c.y;
    return std::hypot(dx, dy) < shape.circle.radius * m.scale;
  }
  Box b{HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  extend(b, shape);
  const Point lo = m.at({b.xmin, b.ymax}), hi = m.at({b.xmax, b.ymin});
  return r.overlaps({lo.x, lo.y, hi.x, hi.y});
}

// A crowded scene: a static circle and two boxes, a circle mover that crosses, holds and turns, a box
// whose keys lie 0.3 apart (their labels cannot all sit beside them), a small circle close by.
World crowded_world() {
  WorldOptions o;
  o.robot_radius = 0.4;
  o.robot_speed = 1;
  std::vector<MovingObstacle> movers{
      {circle_obstacle(1, 8, 0.5), {{0, 0, 0}, {4, 6, 0}, {6, 6, 0}, {9, 6, -6}}, "obstacles[2]"},
      {square_obstacle(8, 8, 9, 9), {{0, 0, 0}, {1, 0, -0.3}, {2, 0, -0.6}, {3, 0, -0.9}, {4, 0, -1.2}}, "obstacles[3]"},
      {circle_obstacle(4.5, 1, 0.3), {{0, 0, 0}, {5, 0.2, 0}}, "obstacles[4]"}};
  // (and a box where "SP" would go, above right of the start)
  return World({circle_obstacle(5, 5, 1), square_obstacle(2, 2, 3, 3), square_obstacle(0.45, 0.25, 1.2, 0.9)}, o, {}, "crowded",
               std::move(movers));
}

}  // namespace

TEST_CASE("the animation translates each moving obstacle through its keys, held before the first and after the last") {
  const World w = crossing_world();
  const MotionFigure f = figure_of(w);
  REQUIRE(motion_figure_span(f) == 11.5);
  const std::string svg = render_motion_animation(f);
  const std::vector<Track> t = tracks(svg);
  REQUIRE(t.size() == 3);  // the two movers, then the robot
  for (const Track& track : t) {
    REQUIRE(track.values.size() == track.times.size());
    REQUIRE(track.times.front() == 0);
    REQUIRE(track.times.back() == 1);
    for (std::size_t i = 1; i < track.times.size(); ++i) REQUIRE(track.times[i] >= track.times[i - 1]);
  }
  // 11.5 s in real time, then a hold of 1 s: scene time t at t / 12.5 of the loop
  REQUIRE(svg.find("dur=\"12.500s\"") != std::string::npos);
  const double s = scale_from(svg, "fill=\"#cc79a7\"", 1);  // the circle as written, radius 1
  // the circle: (0, 0) held from 0 to its first key at 2, then up by 6 by t = 6, held to the end
  const Track& circle = t[0];
  REQUIRE(circle.times == std::vector<double>{0, 0.16, 0.48, 0.92, 1});
  REQUIRE(circle.values[0].x == circle.values[1].x);
  REQUIRE(circle.values[0].y == circle.values[1].y);
  REQUIRE(circle.values[2].y - circle.values[1].y == near(-6 * s));  // y up in the world
  for (std::size_t i = 3; i < circle.values.size(); ++i) REQUIRE(circle.values[i].y == circle.values[2].y);
  // the box: keys at 0, 3 and 8, then held from 8 on
  const Track& box = t[1];
  REQUIRE(box.times == std::vector<double>{0, 0.24, 0.64, 0.92, 1});
  REQUIRE(box.values[1].y == near(-2 * s));
  REQUIRE(box.values[2].y == box.values[1].y);
  REQUIRE(box.values.back().y == box.values[1].y);
  for (const Point& v : box.values) REQUIRE(v.x == 0);
}

TEST_CASE("the animation moves the robot disk through the path's points at their times, a wait as two keys at one place") {
  const World w = crossing_world();
  const std::string svg = render_motion_animation(figure_of(w));
  const Track robot = tracks(svg).back();
  REQUIRE(robot.values.size() == kPath.size() + 1);  // and the hold at the end
  const double s = scale_from(svg, "fill=\"#cc79a7\"", 1);
  for (std::size_t i = 0; i < kPath.size(); ++i) {
    REQUIRE(robot.times[i] == Approx(kPath[i].t / 12.5).margin(1e-6));
    REQUIRE(robot.values[i].x - robot.values[0].x == near((kPath[i].x - kPath[0].x) * s));
    REQUIRE(robot.values[i].y - robot.values[0].y == near(-(kPath[i].y - kPath[0].y) * s));
  }
  REQUIRE(robot.values[0].x == robot.values[1].x);  // the wait
  REQUIRE(robot.times[1] > robot.times[0]);
  REQUIRE(robot.values.back().x == robot.values[kPath.size() - 1].x);  // held at the goal
  // the element's own transform is the place at t = 0 (a viewer without animation)
  REQUIRE(svg.find("<g transform=\"translate(" + svg_drawing::num(robot.values[0].x) + " " +
                   svg_drawing::num(robot.values[0].y) + ")\">") != std::string::npos);
  require_valid_svg(svg, "robot");
}

TEST_CASE("the animation's clock shows every tenth of a second once, t = 0 without animation, and loops") {
  const World w = crossing_world();
  const std::string svg = render_motion_animation(figure_of(w));
  const std::vector<std::string> labels = all(svg, ">(t = [0-9.]+ s)<animate", 1);
  REQUIRE(labels.size() == 116);  // 0.0 .. 11.5
  REQUIRE(labels.front() == "t = 0 s");
  REQUIRE(labels[57] == "t = 5.7 s");
  REQUIRE(labels.back() == "t = 11.5 s");
  REQUIRE(all(svg, "<text [^>]*visibility=\"visible\">t = ").size() == 1);
  // each label's window starts where the one before ends
  const std::vector<std::string> windows = all(svg, "values=\"(hidden;)?visible(;hidden)?\" keyTimes=\"([^\"]*)\"", 3);
  REQUIRE(windows.size() == labels.size());
  double end = 0;
  for (std::size_t i = 0; i < windows.size(); ++i) {
    const std::vector<double> k = numbers(windows[i]);
    REQUIRE(k.front() == 0);
    if (i > 0) REQUIRE(k[1] == Approx(end).margin(1e-9));
    end = k.back();
  }
  REQUIRE(end == 0.92);  // the last label from t = 11.5 holds to the end of the loop (its window "0;0.92")
  // a long scene ticks coarser: at most about 200 labels
  const World far = crossing_world();
  const std::string slow = render_motion_animation(figure_of(far, {{0, 0, 0}, {0, 0, 300}, {10, 0, 310}}));
  REQUIRE(all(slow, ">t = [0-9.]+ s<animate").size() == 156);  // every 2 s from 0 to 310
  REQUIRE(slow.find("dur=\"61.000s\"") != std::string::npos);   // 60 s and the hold
}

TEST_CASE("the animation's span: the arrival, the movers' last key when later but at most twice the arrival") {
  const World w = crossing_world();  // the last key at 8
  REQUIRE(motion_figure_span(figure_of(w, {{0, 0, 0}, {10, 0, 10}})) == 10);
  REQUIRE(motion_figure_span(figure_of(w, {{0, 0, 0}, {5, 0, 5}})) == 8);
  REQUIRE(motion_figure_span(figure_of(w, {{0, 0, 0}, {3, 0, 3}})) == 6);
  REQUIRE(motion_figure_span(figure_of(w, {})) == 8);
  REQUIRE(motion_instants_span(figure_of(w, {{0, 0, 0}, {5, 0, 5}})) == 5);
  REQUIRE(motion_instants_span(figure_of(w, {})) == 8);
  // without a path the movers play alone: no robot track
  const std::string alone = render_motion_animation(figure_of(w, {}));
  REQUIRE(tracks(alone).size() == 2);
  REQUIRE(alone.find(">robot<") == std::string::npos);
  require_valid_svg(alone, "alone");
}

TEST_CASE("the instants figure draws each mover and the robot where they are at each instant, one colour each") {
  const World w = crossing_world();
  const MotionFigure f = figure_of(w);
  REQUIRE(motion_instants(11.5, 5) == std::vector<double>{0, 2.875, 5.75, 8.625, 11.5});
  REQUIRE(motion_instants(11.5, 1) == std::vector<double>{0});
  const std::string svg = render_motion_instants(f, 5);
  for (const char* label : {">t = 0 s<", ">t = 2.9 s<", ">t = 5.8 s<", ">t = 8.6 s<", ">t = 11.5 s<"})
    REQUIRE(svg.find(label) != std::string::npos);
  const std::vector<double> times = motion_instants(11.5, 5);
  const std::array<const char*, 5> colour{"#d55e00", "#0072b2", "#009e73", "#cc79a7", "#e69f00"};
  const double s = scale_from(svg, "fill=\"none\" stroke=\"#d55e00\"", 1);  // the circle at instant 0
  double circle0 = 0, robot0 = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    INFO("instant " << i);
    // per instant: the circle, the box's outline, the robot disk, in its colour
    const std::string paint = std::string("fill=\"none\" stroke=\"") + colour[i] + "\"";
    const std::vector<std::string> circles = all(svg, "<circle cx=\"[^\"]*\" cy=\"([^\"]*)\" r=\"[^\"]*\" " + paint, 1);
    const std::vector<std::string> robot_x = all(svg, "<circle cx=\"([^\"]*)\" cy=\"[^\"]*\" r=\"[^\"]*\" " + paint, 1);
    REQUIRE(circles.size() == 2);  // the mover and the robot
    REQUIRE(all(svg, "<path d=\"[^\"]*\" " + paint).size() == 1);
    const double cy = std::stod(circles[0]), rx = std::stod(robot_x[1]);
    if (i == 0) circle0 = cy, robot0 = rx;
    REQUIRE(circle0 - cy == near(offset_at(w.moving_obstacles()[0].motion, times[i]).y * s));
    REQUIRE(rx - robot0 == near(position_at(kPath, times[i]).x * s));
  }
  REQUIRE_THROWS_AS(render_motion_instants(f, 0), InputError);
  REQUIRE_THROWS_AS(render_motion_instants(f, kMaxInstants + 1), InputError);
  require_valid_svg(svg, "instants");
  require_valid_svg(render_motion_instants(f, kMaxInstants), "instants_many");
}

TEST_CASE("the scene at a time: the movers and the robot where they are then, and bad times and paths refused") {
  const World w = crossing_world();
  const MotionFigure f = figure_of(w);
  const std::string svg = render_motion_at(f, 4);
  REQUIRE(svg.find(">moving obstacle at t = 4 s<") != std::string::npos);
  REQUIRE(svg.find(">robot at t = 4 s<") != std::string::npos);
  const double s = scale_from(svg, "fill=\"#cc79a7\"", 1);
  auto cx_in = [&](const std::string& text, const std::string& paint) {
    return std::stod(all(text, "<circle cx=\"([^\"]*)\" [^>]*" + paint, 1).front());
  };
  auto cx = [&](const std::string& paint) { return cx_in(svg, paint); };
  auto cy = [&](const std::string& paint) { return std::stod(all(svg, "<circle cx=\"[^\"]*\" cy=\"([^\"]*)\" [^>]*" + paint, 1).front()); };
  // the mover at (5, -3 + 3) = (5, 0) at t = 4, the robot at (2.5, 0): 2.5 apart, on one line
  const std::string mover = "fill=\"#cc79a7\"", robot = "fill=\"#009e73\" fill-opacity";
  REQUIRE(cx(mover) - cx(robot) == near(2.5 * s));
  REQUIRE(cy(mover) == cy(robot));
  require_valid_svg(svg, "at");
  // after the arrival the robot stands at the goal
  const std::string late = render_motion_at(f, 100);
  REQUIRE(cx_in(late, robot) - cx(robot) == near(7.5 * s));
  for (double bad : {-1.0, std::nan(""), HUGE_VAL, 1e301}) REQUIRE_THROWS_AS(render_motion_at(f, bad), InputError);
  REQUIRE_THROWS_WITH(render_motion_at(figure_of(w, {{0, 0, 0}, {1, 0, 3}, {2, 0, 2}}), 1),
                      "path: point 2: t = 2 comes before the previous point's 3 (t never decreases)");
  REQUIRE_THROWS_AS(render_motion_animation(figure_of(w, {{0, 0, 0}, {1, 0, std::nan("")}})), InputError);
}

TEST_CASE("a plan among moving obstacles draws as an animation, instants and a scene, each valid SVG 1.1") {
  const World w = crossing_world();
  SolveOptions o;
  o.planner = "sipp";
  const Solution sol = solve(w, {{0, 0}, {10, 0}}, o);
  REQUIRE(sol.ok());
  MotionFigure f = figure_of(w, sol.timed_path);
  f.path_label = "sipp";
  f.style.palette = Palette::grayscale;
  const std::string animation = render_motion_animation(f);
  REQUIRE(tracks(animation).back().values.size() == sol.timed_path.size() + 1);
  REQUIRE(animation.find(">sipp, arrival ") != std::string::npos);
  require_valid_svg(animation, "plan_animation");
  require_valid_svg(render_motion_instants(f, 3), "plan_instants");
  require_valid_svg(render_motion_at(f, *sol.arrival_time / 2), "plan_at");
}

TEST_CASE("the path figure of a world with moving obstacles draws them at t = 0, and a static world's has no such entry") {
  const World w = crossing_world();
  Figure f{&w, Point{0, 0}, Point{10, 0}, nullptr, nullptr, "t0", {}, {}};
  const std::string svg = render_svg(f);
  REQUIRE(svg.find(">moving obstacle, at t = 0<") != std::string::npos);
  REQUIRE(all(svg, "<(circle|path) [^>]*fill=\"#cc79a7\" stroke").size() == 2);  // the circle and the box
  WorldOptions o;
  o.robot_radius = 0.5;
  const World still({square_obstacle(2, 2, 3, 3)}, o, {}, "still");
  const std::string plain = render_svg({&still, Point{0, 0}, Point{10, 0}, nullptr, nullptr, "t0", {}, {}});
  REQUIRE(plain.find("moving obstacle") == std::string::npos);
  REQUIRE(plain.find("#cc79a7") == std::string::npos);
}

TEST_CASE("each moving obstacle's course is drawn through its keys with their times, and a timed path's stops with theirs") {
  const World w = crossing_world();
  const MotionFigure f = figure_of(w);
  const Figure path_figure{&w, Point{0, 0}, Point{10, 0}, nullptr, nullptr, "t0", {{"sipp", timed_points(kPath), {}, {}, false}}, {}};
  const std::pair<const char*, std::string> figures[] = {{"at 4", render_motion_at(f, 4)},
                                                         {"instants", render_motion_instants(f, 5)},
                                                         {"animation", render_motion_animation(f)},
                                                         {"path figure", render_svg(path_figure, {kPath})}};
  for (const auto& [name, svg] : figures) {
    INFO(name);
    // the courses: the circle's centre from (5, -3) at t = 2 to (5, 3) at 6; the box's centre
    // (7.5, -3.5) up to (7.5, -1.5) by t = 3, held there to t = 8 (a key at one place: one stop)
    const std::vector<std::string> courses = all(svg, "<polyline [^>]*stroke-dasharray=\"4 2\" points=\"([^\"]*)\"", 1);
    REQUIRE(courses.size() == 2);
    const PageMap m = page_map(svg, {0, 0}, {10, 0});
    const std::vector<double> circle = numbers(courses[0]), box = numbers(courses[1]);
    REQUIRE(circle.size() == 4);
    REQUIRE(box.size() == 6);
    const std::pair<std::vector<double>, std::vector<Point>> want[] = {{circle, {{5, -3}, {5, 3}}},
                                                                       {box, {{7.5, -3.5}, {7.5, -1.5}, {7.5, -1.5}}}};
    for (const auto& [drawn, points] : want)
      for (std::size_t i = 0; i < points.size(); ++i) {
        REQUIRE(drawn[2 * i] == near(m.at(points[i]).x));
        REQUIRE(drawn[2 * i + 1] == near(m.at(points[i]).y));
      }
    // every stop's time, the movers' and the path's (its wait at the start, its arrival)
    std::vector<std::string> labels = time_labels(svg);
    std::sort(labels.begin(), labels.end());
    REQUIRE(labels == std::vector<std::string>{"0 s", "0\xE2\x80\x93" "1.5 s", "11.5 s", "2 s", "3\xE2\x80\x93" "8 s", "6 s"});
    REQUIRE(svg.find(">course of a moving obstacle, key times<") != std::string::npos);
    require_valid_svg(svg, "courses");
  }
  // times for more paths than there are, or times that run backwards: refused, not drawn
  REQUIRE_THROWS_AS(render_svg(path_figure, {kPath, kPath}), InputError);
  REQUIRE_THROWS_WITH(render_svg(path_figure, {{{0, 0, 0}, {1, 0, 3}, {2, 0, 2}}}),
                      "path: point 2: t = 2 comes before the previous point's 3 (t never decreases)");
  // a static world has no course
  WorldOptions o;
  o.robot_radius = 0.5;
  const World still({square_obstacle(2, 2, 3, 3)}, o, {}, "still");
  const std::string plain = render_svg({&still, Point{0, 0}, Point{10, 0}, nullptr, nullptr, "t0", {}, {}});
  REQUIRE(plain.find("time-label") == std::string::npos);
  REQUIRE(plain.find("course") == std::string::npos);
}

TEST_CASE("a timed plan's path figure is titled by its arrival, says it shows t = 0, and labels the path's stops") {
  // a wall x in [4, 5] whose gap y in [-1, 1] a box closes until it slides up out of it between
  // t = 6 and t = 8: the robot must wait somewhere before it
  WorldOptions door_options;
  door_options.robot_radius = 0.4;
  door_options.robot_speed = 1;
  const World w({square_obstacle(4, 1, 5, 10), square_obstacle(4, -10, 5, -1)}, door_options, {}, "crossing",
                {{square_obstacle(4, -1, 5, 1), {{6, 0, 0}, {8, 0, 3}}, "obstacles[2]"}});
  SolveOptions options;
  options.planner = "sipp";
  const Query q{{0, 0}, {10, 0}};
  const Solution sol = solve(w, q, options);
  REQUIRE(sol.ok());
  const Figure f = plan_figure(w, q, "crossing", sol);
  const std::string arrival = svg_drawing::length_text(*sol.arrival_time);
  REQUIRE(f.title == "crossing \xE2\x80\x94 sipp planner, arrival " + arrival + " s (moving obstacles at t = 0)");
  const std::vector<TimedPath> times = plan_figure_times(f, sol);
  REQUIRE(times.size() == 1);
  REQUIRE(times[0].size() == sol.timed_path.size());
  REQUIRE(times[0].back().t == sol.timed_path.back().t);
  const std::string svg = render_svg(f, plan_figure_times(f, sol));
  REQUIRE(svg.find(">sipp, arrival " + arrival + " s<") != std::string::npos);
  REQUIRE(svg.find("length") == std::string::npos);
  REQUIRE(svg.find(">moving obstacle, at t = 0<") != std::string::npos);
  const std::vector<std::string> labels = time_labels(svg);
  std::size_t k = 0;  // sipp waits for the door: its stop says from when until when
  while (k + 1 < sol.timed_path.size() && sol.timed_path[k + 1].p() != sol.timed_path[k].p()) ++k;
  REQUIRE(k + 1 < sol.timed_path.size());
  char wait[64];
  std::snprintf(wait, sizeof wait, "%.4g\xE2\x80\x93%.4g s", sol.timed_path[k].t, sol.timed_path[k + 1].t);
  REQUIRE(std::find(labels.begin(), labels.end(), std::string(wait)) != labels.end());
  require_valid_svg(svg, "plan_figure");
  // a static plan keeps its length
  WorldOptions o;
  o.robot_radius = 0.5;
  const World still({square_obstacle(2, 2, 3, 3)}, o, {}, "still");
  options.planner = "visibility";
  const Solution plain = solve(still, q, options);
  const Figure g = plan_figure(still, q, "still", plain);
  REQUIRE(g.title == "still \xE2\x80\x94 visibility planner, length " + svg_drawing::length_text(plain.validation->length));
  REQUIRE(plan_figure_times(g, plain).empty());
}

TEST_CASE("the labels of a crowded moving scene (SP and GP too) cover no other label or obstacle or mover or robot or path and the clock sits in the legend") {
  const World w = crowded_world();
  const TimedPath path{{0, 0, 0}, {0, 0, 1}, {10, 0, 11}};
  const MotionFigure f = figure_of(w, path);
  const std::vector<double> instants = motion_instants(motion_instants_span(f), 5);
  std::vector<std::string> warn_at, warn_instants, warn_animation, warn_path;
  const Figure path_figure{&w, Point{0, 0}, Point{10, 0}, nullptr, nullptr, "t0", {{"p", timed_points(path), {}, {}, false}}, {}};
  struct Drawn {
    const char* name;
    std::string svg;
    std::vector<double> times;  // where the figure draws the movers and the robot
    std::vector<std::string>* warnings;
  } figures[] = {{"at 3", render_motion_at(f, 3, &warn_at), {3}, &warn_at},
                 {"instants", render_motion_instants(f, 5, &warn_instants), instants, &warn_instants},
                 {"animation", render_motion_animation(f, &warn_animation), {0}, &warn_animation},
                 {"path figure", render_svg(path_figure, {path}, &warn_path), {0}, &warn_path}};
  for (const Drawn& d : figures) {
    INFO(d.name);
    const PageMap m = page_map(d.svg, {0, 0}, {10, 0});
    const svg_drawing::PageRect plot = plot_rect(d.svg);
    const std::vector<PlacedText> labels = plot_labels(d.svg);
    std::vector<Obstacle> shapes = w.obstacles();
    for (double t : d.times) {
      for (const MovingObstacle& mover : w.moving_obstacles()) shapes.push_back(translated(mover.shape, offset_at(mover.motion, t)));
      shapes.push_back(circle_obstacle(position_at(path, t).x, position_at(path, t).y, w.robot_radius()));
    }
    const Point a = m.at({0, 0}), b = m.at({10, 0});
    std::size_t time_labels_drawn = 0;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      INFO(labels[i].text);
      const svg_drawing::PageRect& r = labels[i].box;
      REQUIRE((r.x0 >= plot.x0 && r.y0 >= plot.y0 && r.x1 <= plot.x1 && r.y1 <= plot.y1));
      for (std::size_t j = i + 1; j < labels.size(); ++j) REQUIRE_FALSE(r.overlaps(labels[j].box));
      for (const Obstacle& shape : shapes) REQUIRE_FALSE(meets(r, shape, m));
      if (labels[i].text == "SP" || labels[i].text == "GP") continue;
      ++time_labels_drawn;
      REQUIRE_FALSE((r.x1 > std::min(a.x, b.x) && r.x0 < std::max(a.x, b.x) && r.y0 < a.y && r.y1 > a.y));  // the path
    }
    // 3 + 5 + 2 stops of the courses, 2 of the path: each labelled, or counted in the warning
    std::size_t unlabelled = 0;
    for (const std::string& warning : *d.warnings)
      if (warning.find("not labelled with their times") != std::string::npos) unlabelled += std::stoul(warning);
    REQUIRE(time_labels_drawn + unlabelled == 12);
    REQUIRE(time_labels_drawn >= 6);
  }
  // a small figure has no room for every label: those left out are counted, none overlaps
  MotionFigure small = f;
  small.style.width = FigureLength{180, false};
  std::vector<std::string> warnings;
  const std::string tight = render_motion_at(small, 3, &warnings);
  const std::vector<PlacedText> placed = plot_labels(tight);
  for (std::size_t i = 0; i < placed.size(); ++i)
    for (std::size_t j = i + 1; j < placed.size(); ++j) REQUIRE_FALSE(placed[i].box.overlaps(placed[j].box));
  REQUIRE(warnings.size() == 1);
  const std::size_t left_out = std::stoul(warnings[0]);
  REQUIRE(left_out > 0);
  REQUIRE(time_labels(tight).size() + left_out == 12);
  REQUIRE(warnings[0].find("no room beside them that covers nothing else drawn") != std::string::npos);
  // the clock: below the plot, in the legend, each of its texts
  const std::string& animation = figures[2].svg;
  const svg_drawing::PageRect plot = plot_rect(animation);
  const std::vector<std::string> clock = all(animation, "<text x=\"([^\"]*)\" y=\"([^\"]*)\" visibility=", 2);
  REQUIRE(clock.size() > 10);
  for (const std::string& y : clock) REQUIRE(std::stod(y) - svg_drawing::kLegendFont > plot.y1);
  // without a legend the clock stays, alone below the plot
  MotionFigure bare = f;
  bare.style.legend = false;
  const std::string no_legend = render_motion_animation(bare);
  REQUIRE(all(no_legend, "visibility=\"visible\">t = 0 s<").size() == 1);
  REQUIRE(no_legend.find(">moving obstacle<") == std::string::npos);
  require_valid_svg(no_legend, "no_legend");
}

TEST_CASE("the window holds every moving obstacle at every key, the world's bounds grown when one leaves them") {
  WorldOptions o;
  o.robot_radius = 0.25;
  o.robot_speed = 1;
  o.bounds = Box{-1, -1, 11, 11};
  // a circle that leaves the bounds: from (5, 5) to (20, 5) by t = 10
  std::vector<MovingObstacle> movers{{circle_obstacle(5, 5, 0.5), {{0, 0, 0}, {10, 15, 0}}, "obstacles[0]"}};
  const World w({}, o, {}, "leaving", std::move(movers));
  MotionFigure f = figure_of(w, {});
  f.start = Point{0, 5};
  f.goal = Point{10, 5};
  const std::string instants = render_motion_instants(f, 3), at_end = render_motion_at(f, 10);
  for (const std::string* svg : {&instants, &at_end}) {
    const svg_drawing::PageRect plot = plot_rect(*svg);
    const std::vector<std::string> circles = all(*svg, "<circle cx=\"([^\"]*)\" cy=\"([^\"]*)\" r=\"([^\"]*)\" fill=\"(none\" stroke=\"#[0-9a-f]*|#cc79a7)\"");
    REQUIRE(!circles.empty());
    for (const std::string& c : circles) {
      const std::vector<double> v = numbers(c);
      INFO(c);
      REQUIRE(v[0] + v[2] <= plot.x1);
      REQUIRE(v[0] - v[2] >= plot.x0);
    }
    // the circle at t = 10 is drawn: its centre 15 units right of where it starts
    const PageMap m = page_map(*svg, {0, 5}, {10, 5});
    REQUIRE(m.at({20.5, 5}).x <= plot.x1);
    REQUIRE(m.at({-1, 11}).x >= plot.x0);  // and the bounds are still in the window
    REQUIRE(m.at({-1, 11}).y >= plot.y0);
  }
  // a world whose movers stay inside its bounds is drawn in the bounds, as before
  WorldOptions inside = o;
  std::vector<MovingObstacle> stay{{circle_obstacle(5, 5, 0.5), {{0, 0, 0}, {10, 3, 0}}, "obstacles[0]"}};
  const World kept({}, inside, {}, "kept", std::move(stay));
  MotionFigure g = figure_of(kept, {});
  g.start = Point{0, 5};
  g.goal = Point{10, 5};
  const std::string svg = render_motion_instants(g, 3);
  const PageMap m = page_map(svg, {0, 5}, {10, 5});
  const svg_drawing::PageRect plot = plot_rect(svg);
  REQUIRE(m.at({-1, 0}).x == near(plot.x0));
  REQUIRE(m.at({11, 0}).x == near(plot.x1));
}

}  // namespace psoplan
