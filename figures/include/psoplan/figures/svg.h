#pragma once
// SVG 1.1 figures for print: the world y up with equal aspect, nice ticks, a legend, a
// colour-blind-safe palette whose paths also differ by dash and marker, at a size in px or mm.
#include <optional>
#include <string>
#include <vector>

#include "psoplan/geometry/configuration_space.h"
#include "psoplan/geometry/motion.h"
#include "psoplan/geometry/world.h"
#include "psoplan/planner/grid_lines.h"
#include "psoplan/planner/solve.h"
#include "psoplan/planner/swarm_trace.h"

namespace psoplan {

// Okabe-Ito (colour-blind safe; paths also differ by dash and marker), grayscale (black and
// greys: dashes and markers alone), classic (the red path of earlier figures).
enum class Palette { okabe_ito, grayscale, classic };
const char* to_string(Palette p);
std::optional<Palette> palette_from_string(const std::string& name);

// A length on paper: "85mm", "600px" or "600" (px, at 96 per inch).
struct FigureLength {
  double value = 0;
  bool mm = false;
  double px() const { return mm ? value * 96 / 25.4 : value; }
};
// Throws InputError naming `what` (e.g. "--width") on anything else, or a size outside
// 20 px .. 20,000 px.
FigureLength parse_figure_length(const std::string& text, const std::string& what);

struct FigureStyle {
  std::optional<FigureLength> width, height;  // neither: 640 px wide; one: the other follows
  Palette palette = Palette::okabe_ito;
  bool show_title = true;
  bool legend = true;
  bool crop = false;   // the window is the paths' neighbourhood, not the whole world
  std::string units;   // axis units, e.g. "m": "x (m)"; empty: "x"
};

struct FigurePath {
  std::string label;                // the legend's entry
  std::vector<Point> points;        // a polyline, or
  CurvedPath curve;                 // a curve with arcs (drawn instead when not empty)
  std::optional<double> length;     // in the legend (when not given: measured as drawn)
  bool mark_vertices = false;       // a dot at each vertex (the paper's waypoints)
};

// What a figure draws of the problem: the world (a radius of 0 draws no robot disk) and the
// endpoints when given.
struct Figure {
  const World* world = nullptr;
  std::optional<Point> start, goal;
  const ConfigurationSpace* cspace = nullptr;   // drawn (dashed outline) when given
  const std::vector<GridLine>* grid = nullptr;  // drawn when given (--show-grid)
  std::string title;
  std::vector<FigurePath> paths;                // each its own colour, dash and marker
  FigureStyle style;
};

// (On a world with moving obstacles, render_svg draws them filled where they are at t = 0, as the
// robot disk at the start, and each one's course: its box centre's track through its keys, each
// key's time beside it; a timed path's stops carry their times too, so that a path drawn across a
// mover's place at t = 0 shows when each is where. The labels cover no obstacle, line or other
// label: one that finds no room is left out, and a warning says how many were.)

// Text that does not fit wraps (a title or a legend entry onto two lines) and shrinks, down to
// 6 pt; what still does not fit is cut with "...", and each render_* function says so in `warnings`
// when given (also: overlapping tick labels, a plot too small to read, a swarm that never ran).
std::string render_svg(const Figure& figure, std::vector<std::string>* warnings = nullptr);
// The figure of timed paths: times[i] is paths[i]'s timed path (its points are the path's places;
// an empty one: an untimed path). A timed path's legend entry gives its arrival, not its length,
// and on a world with moving obstacles its stops are labelled with their times.
std::string render_svg(const Figure& figure, const std::vector<TimedPath>& times, std::vector<std::string>* warnings = nullptr);

// The path figure of one plan, as `plan --svg` and `batch --svg` draw it: the world, the
// endpoints, the C-space and the exactly valid path (its curve when the solution kept one),
// titled "<name> — <planner> planner, length L"; on a world with moving obstacles the timed path,
// titled by its arrival: "..., arrival T s (moving obstacles at t = 0)"; "no path" without a
// valid one. The figure points into `world` and `sol`: it draws while they live. Draw it with
// render_svg(figure, plan_figure_times(figure, sol)).
Figure plan_figure(const World& world, const Query& query, const std::string& name, const Solution& sol,
                   const FigureStyle& style = {});
// The times of plan_figure's path: the timed path on a world with moving obstacles, else none.
std::vector<TimedPath> plan_figure_times(const Figure& figure, const Solution& sol);

// Best cost per iteration of one or more runs (NaN: no feasible particle yet): each run a thin
// line, their median bold; the optimum, when known, a dashed reference line.
struct ConvergenceFigure {
  std::vector<std::vector<double>> runs;
  std::vector<std::string> run_labels;  // e.g. "seed 3"; only the count is shown when many
  std::optional<double> optimum;
  std::string title;
  bool log_scale = false;
  FigureStyle style;  // width, height, palette, show_title
};
std::string render_convergence_svg(const ConvergenceFigure& figure, std::vector<std::string>* warnings = nullptr);

// The swarm at work (plan --swarm-svg, --swarm-strip), from a plan's trace (PlanTrace::swarm, its
// grid_lines for `grid`): pso's kept particles as paths and gbest's path; the paper's planner
// line by line, its particles on the line and the path so far ending at gbest.
struct SwarmFigure {
  const World* world = nullptr;
  std::optional<Point> start, goal;
  const ConfigurationSpace* cspace = nullptr;
  const SwarmTrace* trace = nullptr;
  const std::vector<GridLine>* grid = nullptr;  // drawn faint when given
  std::string title;
  FigureStyle style;  // width, palette, show_title, legend, units
};
// An animated SVG (SMIL <animate>, looping) with an iteration counter; a viewer without
// animation shows the last frame.
std::string render_swarm_animation(const SwarmFigure& figure, std::vector<std::string>* warnings = nullptr);
// Small multiples for print: iterations 0, 5, 20 and the last, side by side.
std::string render_swarm_strip(const SwarmFigure& figure, std::vector<std::string>* warnings = nullptr);

// Figures of a world whose obstacles move (World::moving_obstacles, issue 24), in the path
// figure's page (title, axes, legend): the static obstacles as in render_svg, the moving ones in
// their own colour, each one's course (its box centre through its keys, each key's time beside
// it), and the robot's timed path when given, its stops labelled with their times. The window
// holds every moving obstacle at each of its motion's keys (the bounds, when the world has them,
// grown to hold them), so the three figures of one scene share it. The labels and the
// animation's clock (in the legend) cover no obstacle, line or other label.
struct MotionFigure {
  const World* world = nullptr;
  std::optional<Point> start, goal;
  TimedPath path;          // the robot's (empty: the obstacles alone); times finite, never decreasing
  std::string path_label;  // its legend entry (empty: "path")
  std::string title;
  FigureStyle style;
};

// The time the animation covers, from 0: the path's arrival time, or the last motion key's time
// when that is later, but then at most twice the arrival time (the obstacles go on after the robot
// has arrived, for a while); without a path (or arriving at 0), the last motion key's time.
double motion_figure_span(const MotionFigure& figure);
// The time the instants figure covers, from 0: the arrival time; without a path, the last key's.
double motion_instants_span(const MotionFigure& figure);
// The instants figure's times: `count` evenly spaced over [0, span] (count 1: t = 0).
std::vector<double> motion_instants(double span, int count);
constexpr int kMaxInstants = 20;

// The scene at time t (>= 0): each moving obstacle where it is at t, the path, and the robot
// disk where the path has it at t (at its goal once arrived). InputError for a t that is
// negative, not finite or beyond 1e300 (kMaxTime, motion.h), and for a path whose times decrease or are not finite.
std::string render_motion_at(const MotionFigure& figure, double t, std::vector<std::string>* warnings = nullptr);
// Each moving obstacle's outline and the robot disk at `instants` (1 .. kMaxInstants) times
// evenly spaced over motion_instants_span, one colour, dash and marker per instant, a legend
// entry "t = ..." each.
std::string render_motion_instants(const MotionFigure& figure, int instants = 5,
                                   std::vector<std::string>* warnings = nullptr);
// An animated SVG (SMIL, looping): each moving obstacle translated along its motion
// (<animateTransform> through its keys, held before the first and after the last), the robot
// disk along the path (its points' times as key times: a wait is two keys at one place), the path
// faint, and a clock. The span (motion_figure_span) plays in real time, but in at least 2 s and at
// most 60 s, then holds its last frame for 1 s. A viewer without animation shows t = 0.
std::string render_motion_animation(const MotionFigure& figure, std::vector<std::string>* warnings = nullptr);

}  // namespace psoplan
