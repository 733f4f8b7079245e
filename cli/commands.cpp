#include "commands.h"

#include "psoplan/io/prepared_world.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <cstdio>
#include <memory>
#include <iostream>
#include <vector>

#include "psoplan/geometry.h"
#include "psoplan/io.h"
#include "psoplan/io/world_io.h"
#include "psoplan/planner/grid_lines.h"

namespace psoplan::cli {
namespace {

// The file named on the command line, its warnings shown as read, with what `needs` asks
// checked once by the library (in the command line's words: --start, --goal, --radius).
Problem load(const CommonOptions& o, FileNeeds needs) {
  LoadOptions l;
  l.overrides = o.overrides;
  l.disk_sides = o.disk_sides;
  l.cspace = o.cspace;
  l.needs = needs;
  l.hints = MissingHints::given_as("--start", "--goal", "--radius", "--speed");
  l.on_warning = [](const std::string& w) { std::cerr << "psoplan: warning: " << w << "\n"; };
  return load_problem(o.scenario, l);
}

// What a command read and must not overwrite: the file named, its obstacle file and every map
// file a scenario's obstacles list names, and `more`.
std::vector<std::string> files_read(const CommonOptions& o, const Problem& p, std::vector<std::string> more = {}) {
  more.push_back(o.scenario);
  more.push_back(p.obstacles_file);
  more.insert(more.end(), p.map_files.begin(), p.map_files.end());
  return more;
}


// Every requested file's content is computed first, then each is written whole.
struct Outputs {
  std::vector<std::pair<std::string, std::string>> files;
  void add(const std::string& path, std::string content) {
    if (!path.empty()) files.emplace_back(path, std::move(content));
  }
  void write() const { write_files_atomically(files); }
  bool uses_stdout() const {
    for (const auto& f : files)
      if (f.first == "-") return true;
    return false;
  }
};

// The obstacles' bounding box (for grid lines drawn without a radius, so without a C-space).
std::optional<Box> obstacles_extent(const std::vector<Obstacle>& obstacles) {
  if (obstacles.empty()) return std::nullopt;
  const double inf = std::numeric_limits<double>::infinity();
  Box b{inf, inf, -inf, -inf};
  for (const Obstacle& o : obstacles) extend(b, o);
  return b;
}

std::string fixed(double v, int digits = 6) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

// The optimum line of --convergence-svg: a given value; or, by default, for pso when its cost is
// the length alone, the proven visibility optimum.
std::optional<double> convergence_optimum(const PlanOptions& o, const PlannerCapabilities& can, const Solution& sol) {
  const std::string& v = o.convergence_optimum;
  if (v == "none") return std::nullopt;
  if (v != "auto") {
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(x))
      throw InputError("--convergence-optimum: '" + v + "' is not auto, none or a number");
    return x;
  }
  if (!can.convergence_is_path_cost || !sol.optimal_length) return std::nullopt;
  std::optional<double> cost, length;
  for (const auto& [name, value] : sol.cost_terms) {
    if (name == "cost") cost = value;
    if (name == "length") length = value;
  }
  if (!cost || !length || *cost != *length) return std::nullopt;  // turning or clearance count too
  return sol.optimal_length;
}

// "1-10", "3" or "1,4,7-9": the seeds in the order given.
std::vector<std::uint64_t> parse_seeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  auto bad = [&](const std::string& why) { return InputError("--seeds: '" + text + "': " + why + " (give e.g. 1-10 or 1,4,7-9)"); };
  auto number = [&](const std::string& t) {
    if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos) throw bad("'" + t + "' is not a seed");
    return std::stoull(t);
  };
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const std::string part = text.substr(from, comma - from);
    const std::size_t dash = part.find('-');
    const std::uint64_t a = number(part.substr(0, dash)), b = dash == std::string::npos ? a : number(part.substr(dash + 1));
    if (b < a) throw bad("the range " + part + " runs backwards");
    if (b - a >= 1000 || seeds.size() + (b - a) >= 1000) throw bad("more than 1000 runs");
    for (std::uint64_t v = a; v <= b; ++v) seeds.push_back(v);
    from = comma + 1;
  }
  return seeds;
}

// A --path argument: FILE, or FILE:LABEL when FILE alone does not name a file.
std::pair<std::string, std::string> path_and_label(const std::string& arg) {
  const std::size_t colon = arg.rfind(':');
  if (colon == std::string::npos || colon == 0 || std::ifstream(arg).good()) return {arg, ""};
  return {arg.substr(0, colon), arg.substr(colon + 1)};
}

// A figure's warnings (text cut to fit, a swarm that never ran), each naming its flag and file.
void warn_figure(const std::string& flag, const std::string& file, const std::vector<std::string>& warnings,
                 const std::string& hint = "") {
  for (const std::string& w : warnings) std::cerr << "psoplan: warning: " << flag << " " << file << ": " << w << hint << "\n";
}

std::string file_stem(const std::string& path) {
  const std::size_t slash = path.find_last_of('/'), start = slash == std::string::npos ? 0 : slash + 1;
  const std::size_t dot = path.rfind('.');
  return path.substr(start, dot == std::string::npos || dot < start ? std::string::npos : dot - start);
}

bool wants_swarm_figure(const PlanOptions& o) { return !o.swarm_svg.empty() || !o.swarm_strip.empty(); }

// The planner's capabilities, once the figures asked of it are ones it can draw: a swarm
// figure needs a planner that runs a swarm, a convergence plot one with a series. (An unknown
// planner passes: solve says it is unknown.)
PlannerCapabilities capabilities_for_figures(const PlanOptions& o) {
  const PlannerInfo* planner = find_planner_info(o.solve.planner);
  if (!planner) return {};
  const PlannerCapabilities& can = planner->capabilities;
  if (wants_swarm_figure(o) && !can.runs_swarm)
    throw InputError(std::string(o.swarm_svg.empty() ? "--swarm-strip" : "--swarm-svg") + ": the " + planner->name +
                     " planner runs no swarm to draw (use --planner " + planners_that(&PlannerCapabilities::runs_swarm) + ")");
  if (!o.convergence_svg.empty() && !can.has_convergence)
    throw InputError("--convergence-svg: the " + planner->name + " planner runs no swarm to plot (use --planner " +
                     planners_that(&PlannerCapabilities::has_convergence) + ")");
  return can;
}

// --instants counts the instants of --instants-svg; alone it draws nothing.
void check_motion_flags(const MotionFigureOptions& m) {
  if (m.instants && m.instants_svg.empty())
    throw InputError("--instants: it sets how many instants --instants-svg draws (give --instants-svg FILE)");
}

// The moving scene's figures need something that moves: a moving obstacle, or the robot on a
// timed path (render's --path with a LINESTRING M; `hint` says so).
void check_something_moves(const MotionFigureOptions& m, const World& world, bool timed_path, const std::string& hint) {
  if (m.any() && !world.has_motion() && !timed_path)
    throw InputError(world.source() + ": " + (m.animation_svg.empty() ? "--instants-svg" : "--animation-svg") +
                     ": nothing moves: the scenario has no moving obstacles (an obstacle with \"motion\")" + hint);
}

// The moving scene's figures asked for, each written with its warnings.
void add_motion_figures(const MotionFigureOptions& m, const MotionFigure& f, Outputs& out) {
  std::vector<std::string> animation_warnings, instants_warnings;
  if (!m.animation_svg.empty()) out.add(m.animation_svg, render_motion_animation(f, &animation_warnings));
  if (!m.instants_svg.empty()) out.add(m.instants_svg, render_motion_instants(f, m.instants.value_or(5), &instants_warnings));
  warn_figure("--animation-svg", m.animation_svg, animation_warnings);
  warn_figure("--instants-svg", m.instants_svg, instants_warnings);
}

}  // namespace

FigureStyle figure_style(const FigureOptions& o) {
  FigureStyle st;
  if (!o.width.empty()) st.width = parse_figure_length(o.width, "--width");
  if (!o.height.empty()) st.height = parse_figure_length(o.height, "--height");
  const std::optional<Palette> palette = palette_from_string(o.palette);
  if (!palette)
    throw InputError("--palette: '" + o.palette + "' is not a palette" +
                     did_you_mean(o.palette, {"okabe-ito", "grayscale", "classic"}, "") + "; give okabe-ito, grayscale or classic");
  st.palette = *palette;
  st.show_title = !o.no_title;
  st.legend = !o.no_legend;
  st.crop = o.crop;
  st.units = o.units;
  return st;
}

int exit_code(SolveStatus status) {
  switch (status) {
    case SolveStatus::ok: return kOk;
    case SolveStatus::no_path: return kNoPath;
    case SolveStatus::not_found: return kNotFound;
    case SolveStatus::bad_input: return kBadInput;
    case SolveStatus::timeout: return kTimeout;
    case SolveStatus::internal_error: return kInternal;
  }
  return kInternal;
}

namespace {

// The plan flags that contradict each other or the planner, before any file is read; the
// planner's capabilities.
PlannerCapabilities check_plan_flags(const PlanOptions& o) {
  if (!o.seeds.empty() && o.convergence_svg.empty())
    throw InputError("--seeds: it runs one plan per seed for --convergence-svg (give --convergence-svg FILE)");
  check_motion_flags(o.motion);
  return capabilities_for_figures(o);
}

// One plan's inputs and first solution: what every output of `psoplan plan` is made from.
struct PlanRun {
  PlanRun(const PlanOptions& options, PlannerCapabilities capabilities, Problem loaded)
      : o(options), can(std::move(capabilities)), problem(std::move(loaded)) {}
  const PlanOptions& o;
  PlannerCapabilities can;
  Problem problem;
  FigureStyle style;
  std::vector<std::uint64_t> seeds;
  SolveOptions solve_options;  // the first seed's (and what the other seeds' runs repeat)
  PlanTrace trace;             // the first seed's, when an output asked for it (plan_wants_trace)
  Solution sol;
  bool valid = false;  // a path runs from start to goal and is exactly valid (ok, or a timeout's)
};

// The outputs made from the plan's trace: the report (its "convergence"), the convergence plot,
// the swarm figures, and the grid lines drawn in the path figure.
bool plan_wants_trace(const PlanOptions& o) {
  return !o.json.empty() || !o.convergence_svg.empty() || wants_swarm_figure(o) || (o.show_grid && !o.svg.empty());
}

void solve_first(PlanRun& r) {
  const PlanOptions& o = r.o;
  r.solve_options = o.solve;
  r.solve_options.seed = r.seeds.front();
  // the optimum line of a pso convergence plot: the visibility optimum, which --compare-optimal computes
  if (!o.convergence_svg.empty() && o.convergence_optimum == "auto" && r.can.convergence_is_path_cost)
    r.solve_options.compare_optimal = true;
  r.trace.record_swarm = wants_swarm_figure(o);
  if (plan_wants_trace(o)) r.solve_options.trace = &r.trace;
  if (!o.world_file.empty()) load_prepared_world(r.problem.world, o.world_file, "--cspace");
  r.sol = solve(r.problem.world, r.problem.query(), r.solve_options);
  r.solve_options.trace = nullptr;  // (the other seeds' runs trace into their own)
  if (r.sol.status == SolveStatus::bad_input) throw InputError(r.problem.world.source() + ": " + r.sol.reason);
  r.valid = r.sol.validation && r.sol.validation->valid;
}

void add_convergence(const PlanRun& r, Outputs& out) {
  const PlanOptions& o = r.o;
  const Solution& sol = r.sol;
  ConvergenceFigure cf;
  cf.runs.push_back(r.trace.convergence);
  PlanTrace series;  // the other seeds' runs: their series alone (the swarm figures are the first seed's)
  for (std::size_t i = 1; i < r.seeds.size(); ++i) {
    SolveOptions again = r.solve_options;
    again.seed = r.seeds[i];
    again.trace = &series;
    solve(r.problem.world, r.problem.query(), again);
    cf.runs.push_back(series.convergence);
  }
  cf.optimum = convergence_optimum(o, r.can, sol);
  cf.log_scale = o.convergence_log;
  cf.style = r.style;
  cf.title = o.figure.title ? *o.figure.title
                            : r.problem.name + " \xE2\x80\x94 " + sol.planner + " convergence" +
                                  (r.can.convergence_note.empty() ? "" : " (" + r.can.convergence_note + ")") +
                                  (r.seeds.size() > 1 ? ", seeds " + o.seeds : "");
  std::vector<std::string> warnings;
  out.add(o.convergence_svg, render_convergence_svg(cf, &warnings));
  warn_figure("--convergence-svg", o.convergence_svg, warnings);
}

void add_swarm(const PlanRun& r, Outputs& out) {
  const PlanOptions& o = r.o;
  const Problem& p = r.problem;
  SwarmFigure sf{&p.world, p.start, p.goal, &p.world.cspace(), &r.trace.swarm,
                 o.show_grid ? &r.trace.grid_lines : nullptr,
                 o.figure.title ? *o.figure.title : p.name + " \xE2\x80\x94 the " + r.sol.planner + " swarm at work", r.style};
  // a straight guide: only a cost besides length gives the swarm something to search
  const std::string hint = r.trace.swarm.skipped == SwarmSkip::straight_guide
                               ? " (--clearance-weight or --smoothness-weight gives the swarm a cost to trade against length)"
                               : "";
  std::vector<std::string> animation_warnings, strip_warnings;
  if (!o.swarm_svg.empty()) out.add(o.swarm_svg, render_swarm_animation(sf, &animation_warnings));
  if (!o.swarm_strip.empty()) out.add(o.swarm_strip, render_swarm_strip(sf, &strip_warnings));
  warn_figure("--swarm-svg", o.swarm_svg, animation_warnings, hint);
  warn_figure("--swarm-strip", o.swarm_strip, strip_warnings, hint);
}

void add_path_figure(const PlanRun& r, Outputs& out) {
  const PlanOptions& o = r.o;
  const Problem& p = r.problem;
  Figure f = plan_figure(p.world, p.query(), p.name, r.sol, r.style);  // batch --svg draws the same
  if (o.show_grid) f.grid = &r.trace.grid_lines;
  if (o.figure.title) f.title = *o.figure.title;
  for (FigurePath& path : f.paths) path.mark_vertices = o.show_grid;
  std::vector<std::string> warnings;
  out.add(o.svg, render_svg(f, plan_figure_times(f, r.sol), &warnings));
  warn_figure("--svg", o.svg, warnings);
}

// The animation and the instants of a plan among moving obstacles: the timed path when it is
// exactly valid, else the obstacles alone.
void add_plan_motion_figures(const PlanRun& r, Outputs& out) {
  const Problem& p = r.problem;
  const Solution& sol = r.sol;
  MotionFigure f{&p.world, p.start, p.goal, r.valid ? sol.timed_path : TimedPath{}, sol.planner,
                 r.o.figure.title ? *r.o.figure.title
                                  : p.name + " \xE2\x80\x94 " + sol.planner + " planner, " +
                                        (r.valid ? "arrival " + fixed(sol.arrival_time.value_or(0), 4) + " s" : "no path"),
                 r.style};
  add_motion_figures(r.o.motion, f, out);
}

// --curves asked for arcs the solution does not have (a timed path among moving obstacles never
// has them): one line saying why, and which outputs hold the polyline.
void warn_no_curve(const PlanRun& r) {
  const PlanOptions& o = r.o;
  if (!o.solve.curves || !r.sol.curve.empty() || !r.valid || r.sol.curve_note.empty()) return;
  const std::string held = !o.wkt.empty() && !o.svg.empty() ? o.wkt + " and " + o.svg + " hold"
                           : !o.wkt.empty()                 ? o.wkt + " holds"
                                                            : o.svg + " draws";
  std::cerr << "psoplan: warning: --curves: " << r.sol.curve_note << "; " << held << " the polyline\n";
}

// Every requested output, in the order they are computed (the report last: it reports the
// lazily built C-space too).
Outputs plan_outputs(const PlanRun& r) {
  const PlanOptions& o = r.o;
  const Solution& sol = r.sol;
  const ConfigurationSpace& cs = r.problem.world.cspace();
  Outputs out;
  warn_no_curve(r);
  if (r.valid) out.add(o.wkt, solution_path_wkt(sol, r.problem.world));
  if (!o.convergence_svg.empty()) add_convergence(r, out);
  if (wants_swarm_figure(o)) add_swarm(r, out);
  // the C-space the world's model decides with: the true disk's curves, or the k-gon's polygons
  if (!o.cspace_wkt.empty()) {
    out.add(o.cspace_wkt, cs.options().cspace == CSpaceModel::disk ? format_curve_polygons(cs.disk_union())
                                                                  : format_multipolygon(cs.exact_union()));
    if (cs.options().cspace == CSpaceModel::disk) warn_figure("--cspace-wkt", o.cspace_wkt, cs.disk_union_warnings());
  }
  if (!o.kgon_cspace_wkt.empty()) out.add(o.kgon_cspace_wkt, format_multipolygon(cs.exact_union()));
  if (!o.svg.empty()) add_path_figure(r, out);
  add_plan_motion_figures(r, out);
  PlanReport report{&sol, &r.problem.world, r.problem.name, r.problem.query(), r.problem.world.source()};
  report.trace = &r.trace;
  out.add(o.json, plan_report_json(report));
  return out;
}

// A timed plan's arrival time beside the bound no plan can beat ("" for a static world).
std::string arrival_summary(const PlanRun& r) {
  if (!r.problem.world.has_motion()) return "";
  const Solution& sol = r.sol;
  return ", arrival time " + shortest_text(sol.arrival_time.value_or(0)) + " (static lower bound " +
         (sol.static_lower_bound ? shortest_text(*sol.static_lower_bound) : std::string("n/a")) + ")";
}

// The plan's one line on stdout (unless a report goes there).
void print_plan_summary(const PlanRun& r) {
  const Solution& sol = r.sol;
  std::cout << r.problem.name << ": " << to_string(sol.status) << ", length " << shortest_text(sol.validation->length)
            << arrival_summary(r) << ", clearance "
            << (sol.validation->has_clearance ? shortest_text(sol.validation->clearance) : std::string("n/a"))
            << ", valid (exact), " << sol.path.size() << " points, " << fixed(sol.plan_ms, 1)
            << " ms planning + " << fixed(r.problem.world.cspace().build_ms(), 1) << " ms C-space, " << sol.evaluations
            << " evaluations, planner " << sol.planner << ", seed " << sol.seed
            << (sol.gap() ? ", gap " + fixed(100 * *sol.gap(), 4) + " %" : "")
            << (sol.gap() && !sol.optimal_proven ? " (to a route not proven the shortest: " + sol.optimal_unproven_reason + ")"
                                                 : "")
            << "\n";
}

}  // namespace

int run_plan(const PlanOptions& o) {
  PlanRun r(o, check_plan_flags(o), load(o.common, FileNeeds::query));
  check_output_paths({{"--svg", o.svg}, {"--wkt", o.wkt}, {"--json", o.json}, {"--cspace-wkt", o.cspace_wkt},
                      {"--kgon-cspace-wkt", o.kgon_cspace_wkt}, {"--convergence-svg", o.convergence_svg},
                      {"--swarm-svg", o.swarm_svg}, {"--swarm-strip", o.swarm_strip},
                      {"--animation-svg", o.motion.animation_svg}, {"--instants-svg", o.motion.instants_svg}},
                     files_read(o.common, r.problem));
  check_something_moves(o.motion, r.problem.world, false, "");  // (a plan is timed among moving obstacles only)
  r.style = figure_style(o.figure);
  r.seeds = o.seeds.empty() ? std::vector<std::uint64_t>{o.solve.seed} : parse_seeds(o.seeds);
  solve_first(r);
  const Outputs out = plan_outputs(r);
  out.write();
  const Solution& sol = r.sol;
  const std::string& source = r.problem.world.source();
  if (sol.status == SolveStatus::internal_error) {
    std::cerr << "psoplan: internal error (please report it): " << source << ": " << sol.reason << "\n";
    return kInternal;
  }
  if (!sol.ok()) {
    const char* what = sol.status == SolveStatus::timeout     ? "time limit"
                       : sol.status == SolveStatus::not_found ? "not found"
                                                              : "no path";
    std::cerr << "psoplan: " << what << ": " << source
              << ": " << sol.reason << "\n";
    if (!o.wkt.empty() && !r.valid) std::cerr << "psoplan: " << o.wkt << " not written (no exactly valid path from start to goal)\n";
    if (sol.status == SolveStatus::no_path || sol.status == SolveStatus::not_found || !r.valid)
      return exit_code(sol.status);
  }
  if (!out.uses_stdout()) print_plan_summary(r);
  return exit_code(sol.status);
}

// The path's first and last points stand in for a start and goal the input does not give:
// the names of those taken ("start", "goal").
std::vector<std::string> take_endpoints_from_path(Problem& s, Point first, Point last) {
  std::vector<std::string> taken;
  if (!s.start) s.start = first, taken.push_back("start");
  if (!s.goal) s.goal = last, taken.push_back("goal");
  return taken;
}

// A LINESTRING M: judged with its times (on a static world too: the speed, when one is given).
ValidationResult judge_timed(Problem& s, const std::string& file, const std::string& text,
                             std::vector<std::string>& from_path) {
  const TimedPath path = parse_timed_path_file(file, text);
  from_path = take_endpoints_from_path(s, path.front().p(), path.back().p());
  try {
    return validate(s.world, s.query(), path);
  } catch (const InputError& e) {  // (a time the reader let through: named with the file)
    throw InputError(file + ": " + e.what());
  }
}

// A LINESTRING or curve: on a world with moving obstacles it lacks the times it needs.
ValidationResult judge_untimed(Problem& s, const std::string& file, const std::string& text,
                               std::vector<std::string>& from_path) {
  std::vector<std::string> warnings;
  const CurvedPath path = parse_curve_file(file, text, &warnings);
  if (s.world.has_motion())
    throw InputError(file + ": the scenario has moving obstacles, so the path needs its times: write it as "
                     "LINESTRING M (x y t, ...), t in seconds from 0 at each point (psoplan plan --wkt writes one)");
  for (const std::string& w : warnings) std::cerr << "psoplan: warning: " << w << "\n";
  from_path = take_endpoints_from_path(s, path.front().p, path.back().p);
  // without arcs, the polyline's own verdict (its messages count segments and vertices)
  ValidationResult v = has_arc(path) ? validate(s.world, s.query(), path) : validate(s.world, s.query(), curve_points(path));
  // a curve the judge cannot take (arcs with radius 0) is bad input, as a bad arc is
  if (v.violation && v.violation->kind == Violation::Kind::bad_arc)
    throw InputError(file + ": " + v.violation->message());
  return v;
}

int run_validate(const ValidateOptions& o) {
  // start and goal are checked as given (--start, --goal, the scenario's); the path's ends stand in
  // for those not given, and are then judged as part of the path
  Problem s = load(o.common, FileNeeds::radius);  // (validate has no --disk-sides, --cspace: the true disk)
  check_output_paths({{"--json", o.json}}, files_read(o.common, s, {o.path_file}));
  const std::string text = read_text_file(o.path_file);
  std::vector<std::string> from_path;
  const ValidationResult v = is_timed_path_text(text) ? judge_timed(s, o.path_file, text, from_path)
                                                      : judge_untimed(s, o.path_file, text, from_path);
  const World& world = s.world;
  Outputs out;
  out.add(o.json, validation_report_json(s.name, world, o.path_file, v, from_path));
  out.write();
  if (!out.uses_stdout()) {  // the verdict here, its detail once, on stderr
    std::cout << (v.valid ? "valid" : "invalid") << "\n";
    std::cout << "length: " << shortest_text(v.length) << "\n";
    std::cout << "clearance: " << (v.has_clearance ? shortest_text(v.clearance) : std::string("n/a"))
              << " (robot radius " << shortest_text(world.robot_radius()) << (world.has_motion() ? "; static obstacles" : "") << ")\n";
    if (v.timed) std::cout << "arrival time: " << shortest_text(v.arrival_time) << "\n";
    if (!from_path.empty())
      std::cout << "endpoints: " << (from_path.size() == 2 ? "start and goal" : from_path.front())
                << " taken from the path (the input gives none)\n";
  }
  if (!v.valid)
    std::cerr << "psoplan: invalid: " << o.path_file << ": "
              << violation_message(world, *v.violation) << "\n";
  return v.valid ? kOk : kNoPath;
}

int run_prepare(const PrepareOptions& o) {
  // start and goal are not needed (a scenario's are ignored); the radius is
  const Problem s = load(o.common, FileNeeds::world);
  check_output_paths({{"-o", o.out}}, files_read(o.common, s));
  const World& world = s.world;
  write_prepared_world(world, o.out);
  std::cout << o.out << ": " << world.cspace().cells().size() << " cells of " << world.obstacles().size()
            << " obstacles, radius " << world.robot_radius() << ", " << world.options().disk_sides << " disk sides, --cspace "
            << to_string(world.options().cspace) << "; built in " << world.cspace().build_ms() << " ms\n";
  return kOk;
}

namespace {

// render's --svg without --time: the scenario and every path (render_svg).
void add_render_figure(const RenderOptions& o, const Problem& s, std::vector<FigurePath> paths,
                       const std::vector<TimedPath>& timed, const FigureStyle& style, Outputs& out) {
  // without a radius the world has none to grow the obstacles by: no C-space is drawn
  const ConfigurationSpace* cs = s.radius_given ? &s.world.cspace() : nullptr;
  std::vector<GridLine> grid;
  if (o.show_grid) {
    std::optional<Box> free_box = cs ? cs->free_box() : s.world.options().bounds;
    std::optional<Box> extent = cs ? cs->extent() : obstacles_extent(s.world.obstacles());
    grid = make_grid_lines(*s.start, *s.goal, o.waypoints, grid_clip_box(*s.start, *s.goal, free_box, extent));
  }
  Figure f{&s.world, s.start, s.goal, cs, o.show_grid ? &grid : nullptr, o.figure.title ? *o.figure.title : s.name, std::move(paths), style};
  std::vector<std::string> warnings;
  out.add(o.svg, render_svg(f, timed, &warnings));
  warn_figure("--svg", o.svg, warnings);
}

// render's paths as drawn: a curve with arcs as a curve; a LINESTRING M (a timed path) by its
// points, its times in `timed` (timed[i] is path i's; empty for an untimed one).
std::vector<FigurePath> read_render_paths(const std::vector<std::pair<std::string, std::string>>& drawn, bool show_grid,
                                          std::vector<TimedPath>& timed) {
  std::vector<FigurePath> paths;
  for (const auto& [file, label] : drawn) {
    const std::string text = read_text_file(file);
    FigurePath p;
    p.label = label.empty() ? file_stem(file) : label;
    if (is_timed_path_text(text)) {
      timed.push_back(parse_timed_path_file(file, text));
      p.points = timed_points(timed.back());
    } else {
      timed.emplace_back();
      const CurvedPath curve = parse_curve_file(file, text);
      if (has_arc(curve)) p.curve = curve;
      else p.points = curve_points(curve);
    }
    p.mark_vertices = show_grid;
    paths.push_back(std::move(p));
  }
  return paths;
}

// What render's --time, --animation-svg and --instants-svg draw: the scene, and the robot on the
// one --path given, a timed one.
MotionFigure render_motion_figure(const RenderOptions& o, const Problem& s, const std::vector<FigurePath>& paths,
                                  const std::vector<TimedPath>& timed, const FigureStyle& style) {
  const char* flag = o.time ? "--time" : o.motion.animation_svg.empty() ? "--instants-svg" : "--animation-svg";
  if (paths.size() > 1)
    throw InputError(std::string(flag) + ": it draws the robot on one path, and " + std::to_string(paths.size()) +
                     " --path are given");
  const bool any_timed = std::any_of(timed.begin(), timed.end(), [](const TimedPath& t) { return !t.empty(); });
  if (paths.size() == 1 && !any_timed)
    throw InputError(std::string(flag) + ": the robot's --path needs its times: write it as LINESTRING M (x y t, ...) "
                     "(psoplan plan --wkt writes one on a scenario with moving obstacles)");
  check_something_moves(o.motion, s.world, any_timed, " and no --path is a timed path (LINESTRING M)");
  return {&s.world, s.start, s.goal, timed.empty() ? TimedPath{} : timed.front(), paths.empty() ? "" : paths.front().label,
          o.figure.title ? *o.figure.title : s.name, style};
}

}  // namespace

int run_render(const RenderOptions& o) {
  // A figure needs no start, goal or radius: it draws what is given (the C-space with a radius).
  const Problem s = load(o.common, FileNeeds::nothing);
  const FigureStyle style = figure_style(o.figure);
  check_motion_flags(o.motion);
  if (o.time && o.svg.empty()) throw InputError("--time: it sets the time of the scene --svg draws (give --svg FILE)");
  if (o.svg.empty() && !o.motion.any())
    throw InputError("render: give the figure to write: --svg FILE (and --animation-svg FILE or --instants-svg FILE "
                     "for moving obstacles)");
  std::vector<std::string> inputs = files_read(o.common, s);
  std::vector<std::pair<std::string, std::string>> drawn;  // file, label
  for (const std::string& arg : o.path_files) drawn.push_back(path_and_label(arg)), inputs.push_back(drawn.back().first);
  check_output_paths({{"--svg", o.svg}, {"--animation-svg", o.motion.animation_svg}, {"--instants-svg", o.motion.instants_svg}},
                     inputs);
  if (o.show_grid && !(s.start && s.goal))
    throw InputError(s.world.source() + ": --show-grid: the grid lines need the start and the goal (give --start and --goal)");
  std::vector<TimedPath> timed;
  std::vector<FigurePath> paths = read_render_paths(drawn, o.show_grid, timed);
  Outputs out;
  if (o.time || o.motion.any()) {
    MotionFigure mf = render_motion_figure(o, s, paths, timed, style);
    add_motion_figures(o.motion, mf, out);
    if (o.time) {
      char at[64];
      std::snprintf(at, sizeof at, " at t = %.6g s", *o.time);
      if (!o.figure.title) mf.title += at;
      std::vector<std::string> warnings;
      out.add(o.svg, render_motion_at(mf, *o.time, &warnings));
      warn_figure("--svg", o.svg, warnings);
    }
  }
  if (!o.svg.empty() && !o.time) add_render_figure(o, s, std::move(paths), timed, style, out);
  out.write();
  return kOk;
}

}  // namespace psoplan::cli
