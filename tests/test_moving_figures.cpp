// Figures of moving scenes: the animation's tracks are the motions' keys and the path's points
// (held before and after, at key times in [0, 1] that never decrease), the clock, the instants'
// outlines where the motions put them, the scene at one time, valid SVG 1.1, and the static path
// figure of a world without motion as it was.
#include <catch2/catch.hpp>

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

}  // namespace psoplan
