// psoplan: exact path planning for a disk robot among polygons and circles.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <map>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>

#include "batch_command.h"
#include "commands.h"
#include "psoplan/geometry/primitives.h"
#include "psoplan/io/errors.h"
#include "psoplan/io/suggest.h"
#include "psoplan/planner/parameters.h"
#include "psoplan/version.h"

namespace {
using namespace psoplan;
using namespace psoplan::cli;

// A usage error: the command line itself is wrong (exit 2, like bad input).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// strtod, not stod: an underflowing value (1e-310) is a number, not an error.
bool parse_number(const std::string& s, double& v) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && acceptable_magnitude(v);
}

// " (write it as --start 1,2)" for "(1, 2)", "1, 2" or "[1 2]": the two numbers without
// brackets and spaces, when that is what was meant; else "".
std::string point_suggestion(const std::string& text, const std::string& flag) {
  std::string spaced = text;
  for (char& c : spaced)
    if (c != '\0' && std::strchr("()[],;", c)) c = ' ';
  std::istringstream in(spaced);
  std::string x, y, more;
  double v;
  if (!(in >> x >> y) || (in >> more) || !parse_number(x, v) || !parse_number(y, v)) return "";
  const std::string point = x + "," + y;
  return point == text ? "" : " (write it as " + flag + " " + point + ")";
}

std::optional<Point> parse_point(const std::string& text, const std::string& flag) {
  if (text.empty()) return std::nullopt;
  std::size_t comma = text.find(',');
  Point p;
  if (comma == std::string::npos || !parse_number(text.substr(0, comma), p.x) ||
      !parse_number(text.substr(comma + 1), p.y))
    throw UsageError(flag + " " + text + ": expected X,Y with finite numbers of magnitude at most 1e150" +
                     point_suggestion(text, flag));
  return p;
}

// One message that names every limit, whatever is wrong with the value (NaN, 1e200, -1).
CLI::Validator number_at_least(double min, bool strictly, const std::string& what) {
  return CLI::Validator(
      [=](std::string& s) {
        double v;
        const bool ok = parse_number(s, v) && (strictly ? v > min : v >= min);
        return ok ? std::string() : "expected " + what + " of magnitude at most 1e150, got " + s;
      },
      "NUMBER");
}
const CLI::Validator kNonNegative = number_at_least(0, false, "a finite number >= 0");
const CLI::Validator kPositive = number_at_least(0, true, "a finite number > 0");
// solve's range for a time limit (kMaxTimeLimitMs), checked here so that the message names the flag
const CLI::Validator kTimeLimit(
    [](std::string& s) {
      double v;
      const bool ok = parse_number(s, v) && v > 0 && v <= kMaxTimeLimitMs;
      return ok ? std::string() : "expected a number of ms in (0, 1e12], got " + s;
    },
    "MS");

// The seed is an unsigned 64-bit integer: "-1" must not wrap around to 2^64 - 1.
std::uint64_t parse_seed(const std::string& s) {
  bool digits = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
  errno = 0;
  const unsigned long long v = digits ? std::strtoull(s.c_str(), nullptr, 10) : 0;
  if (!digits || errno == ERANGE)
    throw UsageError("--seed " + s + ": expected an integer from 0 to 18446744073709551615");
  return v;
}

struct CommonFlags {
  std::string start, goal, cspace = "disk";
  std::optional<double> radius, speed;
  std::string after_arrival;
};

// --start --goal --radius --speed (every subcommand that reads scenarios) and, where the C-space
// is built, --disk-sides.
void add_overrides(CLI::App* app, CommonOptions& o, CommonFlags& f, bool disk_sides) {
  app->add_option("--start", f.start, "start X,Y (overrides the scenario; a polygon file has none: plan needs it, validate takes the path's first point)");
  app->add_option("--goal", f.goal, "goal X,Y (overrides the scenario; a polygon file has none: plan needs it, validate takes the path's last point)");
  app->add_option("--radius", f.radius, "robot radius r >= 0 (overrides the scenario)")->check(kNonNegative);
  app->add_option("--speed", f.speed,
                  "the robot's top speed v in [1e-100, 1e150] (overrides the scenario's robot_speed; a scenario with moving obstacles "
                  "needs one: timed paths move no faster)")
      ->check(kPositive);
  app->add_option("--after-arrival", f.after_arrival,
                  "among moving obstacles, what the robot does once at its goal: stay (the default: plans and "
                  "the judge hold the goal until every mover's last key) or leave (off the floor at its arrival); "
                  "overrides the scenario's after_arrival")
      ->check(CLI::IsMember({"stay", "leave"}));
  if (!disk_sides) return;
  app->add_option("--disk-sides", o.disk_sides,
                  "sides of the polygon that contains the disk: the C-space's certified filter (--cspace disk) "
                  "or the robot itself (--cspace kgon) (default 32)")
      ->check(CLI::Range(3, 4096));
  app->add_option("--cspace", f.cspace,
                  "disk: decide with the true disk, exact (default); kgon: the K-gon alone (conservative: "
                  "closes gaps up to 2r/cos(pi/K) wide)")
      ->check(CLI::IsMember({"disk", "kgon"}));
}

void add_common(CLI::App* app, CommonOptions& o, CommonFlags& f, bool disk_sides) {
  app->add_option("scenario", o.scenario, "scenario JSON, WKT polygon file or GeoJSON file")->required();
  add_overrides(app, o, f, disk_sides);
}

void finish_common(CommonOptions& o, const CommonFlags& f) {
  o.overrides.start = parse_point(f.start, "--start");
  o.overrides.goal = parse_point(f.goal, "--goal");
  o.overrides.robot_radius = f.radius;
  o.overrides.robot_speed = f.speed;
  if (!f.after_arrival.empty()) o.overrides.after_arrival = after_arrival_from(f.after_arrival);
  o.cspace = f.cspace == "kgon" ? CSpaceModel::kgon : CSpaceModel::disk;
}

// The flag of a registry parameter: --stall-iterations for stall_iterations; a switch that is
// on by default is turned off with --no-<name>.
std::string flag_of(const ParameterSpec& spec) {
  std::string f = spec.name;
  std::replace(f.begin(), f.end(), '_', '-');
  const bool off_switch = spec.type == ParameterType::boolean && std::get<bool>(spec.default_value);
  return (off_switch ? "--no-" : "--") + f;
}

// "swarm size N (pso 30, paper 500)": the help of the first planner that declares it, with
// every planner's default.
std::string flag_help(const std::string& name) {
  std::string help, defaults;
  for (const PlannerInfo& p : planner_infos())
    if (const ParameterSpec* spec = p.find(name)) {
      // a switch on by default is a --no- flag: its help says what giving it turns off
      const bool off_switch = spec->type == ParameterType::boolean && std::get<bool>(spec->default_value);
      if (help.empty())
        help = off_switch ? "turn off the " + spec->help
                          : (spec->type == ParameterType::boolean ? "" : format_range(*spec) + ": ") + spec->help;
      defaults += (defaults.empty() ? "" : ", ") + p.name +
                  (off_switch ? ": on by default" : " " + format_parameter(spec->default_value));
    }
  return help + " (" + defaults + ")";
}

// The planner flags, made from the registry: every parameter of every planner once, its text
// kept until the planner is known and the value can be checked against that planner.
struct PlannerFlags {
  std::string planner = "pso", seed = "1";
  std::optional<double> time_limit_ms;
  bool compare_optimal = false;
  std::map<std::string, std::string> text;  // parameter -> as given (a switch: its flag's count)
  std::map<std::string, CLI::Option*> options;
};

void add_planner_flags(CLI::App* app, PlannerFlags& f) {
  std::vector<std::string> names;
  for (const PlannerInfo& p : planner_infos())
    names.push_back(p.name);
  app->add_option("--planner", f.planner, "pso (default), visibility (the exact optimum), or paper (the paper's)")
      ->check(CLI::IsMember(names));
  app->add_option("--seed", f.seed, "random seed, an integer 0 ... 2^64 - 1 (default 1)");
  app->add_option("--time-limit", f.time_limit_ms,
                  "stop planning after this many ms, in (0, 1e12] (status timeout, exit 4; the path is written "
                  "when whole and valid: pso's best so far, visibility's route once its search ended; on a moving "
                  "world the exact timed judge is within the limit too, and a plan it could not finish is not "
                  "written)")
      ->check(kTimeLimit);
  app->add_flag("--compare-optimal", f.compare_optimal, "also run the visibility planner; report optimal_length and gap");
  for (const PlannerInfo& p : planner_infos())
    for (const ParameterSpec& spec : p.parameters) {
      if (f.options.count(spec.name)) continue;
      f.options[spec.name] = spec.type == ParameterType::boolean
                                 ? app->add_flag(flag_of(spec))->description(flag_help(spec.name))
                                 : app->add_option(flag_of(spec), f.text[spec.name], flag_help(spec.name));
    }
}

// A parameter's text as the type its spec declares.
ParameterValue typed_value(const ParameterSpec& spec, const std::string& text, const std::string& flag) {
  if (spec.type == ParameterType::integer) {
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end || errno == ERANGE) throw UsageError(flag + " " + text + ": expected an integer");
    return std::int64_t{v};
  }
  double v;
  if (!parse_number(text, v)) throw UsageError(flag + " " + text + ": expected a finite number of magnitude at most 1e150");
  return v;
}

// SolveOptions from the flags, each given parameter checked against the chosen planner.
SolveOptions solve_options(const PlannerFlags& f, const std::string& subcommand) {
  SolveOptions o;
  o.planner = f.planner;
  o.seed = parse_seed(f.seed);
  o.time_limit_ms = f.time_limit_ms;
  o.compare_optimal = f.compare_optimal;
  const PlannerInfo& planner = *find_planner_info(f.planner);
  for (const auto& [name, option] : f.options) {
    if (option->count() == 0) continue;
    const ParameterSpec* spec = planner.find(name);
    std::string flag = option->get_name();
    if (!spec)
      throw UsageError(flag + ": the " + planner.name + " planner has no such parameter (see psoplan " + subcommand +
                       " --help)");
    const ParameterValue v = spec->type == ParameterType::boolean ? ParameterValue{!std::get<bool>(spec->default_value)}
                                                                  : typed_value(*spec, f.text.at(name), flag);
    const std::string fault = parameter_fault(planner, {{name, v}});
    if (!fault.empty())
      throw UsageError(flag + ": " + fault.substr(fault.find(": ") + 2) + " (see psoplan " + subcommand + " --help)");
    o.parameters[name] = v;
  }
  return o;
}

const std::vector<std::string> kSubcommands{"plan", "prepare", "validate", "render", "batch", "merge", "planners"};

// `psoplan planners`: the registry as docs/planners.md's parameter table (a test keeps them equal).
int print_planners() {
  std::cout << "| planner | flag | type | default | range | meaning |\n|---|---|---|---|---|---|\n";
  for (const PlannerInfo& p : planner_infos()) {
    if (p.parameters.empty()) std::cout << "| `" << p.name << "` | | | | | no parameters: " << p.summary << " |\n";
    for (const ParameterSpec& s : p.parameters) {
      const char* type = s.type == ParameterType::boolean ? "switch" : s.type == ParameterType::integer ? "integer" : "number";
      std::cout << "| `" << p.name << "` | `" << flag_of(s) << "` | " << type << " | "
                << format_parameter(s.default_value) << " | " << format_range(s) << " | " << s.help << " |\n";
    }
  }
  return kOk;
}

std::vector<std::string> flag_names(const CLI::App* app) {
  std::vector<std::string> names;
  for (const CLI::Option* opt : app->get_options()) {
    for (const std::string& n : opt->get_lnames()) names.push_back("--" + n);
    for (const std::string& n : opt->get_snames()) names.push_back("-" + n);
  }
  return names;
}

bool looks_like_number(const std::string& s) {
  double v;
  return parse_number(s, v);
}

// What CLI11 would say badly, said plainly before it parses: no or an unknown subcommand, an
// unknown flag with the nearest known one, and a point given as two words.
void check_command_line(int argc, char** argv, const CLI::App& app) {
  if (argc < 2)
    throw UsageError("a subcommand is required: plan, prepare, validate, render, batch, merge or planners (see psoplan --help)");
  const std::string sub = argv[1];
  if (sub.empty() || sub[0] == '-') return;  // --help, --version, or CLI11's own message
  if (std::find(kSubcommands.begin(), kSubcommands.end(), sub) == kSubcommands.end())
    throw UsageError("unknown subcommand " + sub + did_you_mean(sub, kSubcommands, "") + " (see psoplan --help)");
  const CLI::App* cmd = app.get_subcommand(sub);
  const std::vector<std::string> known = flag_names(cmd);
  const std::string help = " (see psoplan " + sub + " --help)";
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;
    const bool flag = arg.size() > 1 && arg[0] == '-' && !looks_like_number(arg.substr(0, arg.find(',')));
    if (flag) {
      const std::string name = arg.substr(0, arg.find('='));
      if (std::find(known.begin(), known.end(), name) == known.end())
        throw UsageError("unknown flag " + name + did_you_mean(name, known, "") + help);
    }
    if ((arg == "--start" || arg == "--goal") && i + 2 < argc && looks_like_number(argv[i + 1]) &&
        looks_like_number(argv[i + 2]))
      throw UsageError(arg + " " + argv[i + 1] + " " + argv[i + 2] + ": write the point as " + arg + " " +
                       argv[i + 1] + "," + argv[i + 2] + help);
  }
}

// Positional words no argument takes (extras are allowed so that this message, not CLI11's,
// names them).
void check_extras(const CLI::App* cmd) {
  const std::vector<std::string> extra = cmd->remaining();
  if (!extra.empty())
    throw UsageError("unexpected argument " + extra.front() + " (see psoplan " + cmd->get_name() + " --help)");
}

// The figure flags of plan and render (--svg; plan's --convergence-svg takes the size,
// palette and title flags too).
void add_figure_flags(CLI::App* cmd, FigureOptions& f) {
  CLI::Option* title = cmd->add_option("--title", f.title, "the figure's title (default: scenario, planner and length)");
  cmd->add_flag("--no-title", f.no_title, "no title above the figure (not with --title)")->excludes(title);
  cmd->add_option("--width", f.width, "figure width: 85mm (a two-column paper's column), 600px or 600 (default 640 px)");
  cmd->add_option("--height", f.height,
                  "figure height in px or mm (default: from the width at equal aspect); with --width the plot fills the "
                  "box at equal aspect, centred, the legend below or beside it");
  cmd->add_option("--palette", f.palette,
                  "okabe-ito (colour-blind safe; paths also differ by dash and marker), grayscale (for black-and-white "
                  "print) or classic")
      ->default_str("okabe-ito");
  cmd->add_flag("--crop", f.crop, "the window around the path(s), start and goal instead of the whole world");
  cmd->add_option("--units", f.units, "axis units, e.g. m: the axes read x (m), y (m)");
  cmd->add_flag("--no-legend", f.no_legend, "no legend");
}

// The figures of a moving scene (plan and render), the robot on `robot`'s timed path.
void add_motion_figure_flags(CLI::App* cmd, MotionFigureOptions& m, const std::string& robot) {
  cmd->add_option("--animation-svg", m.animation_svg,
                  "moving obstacles: an animated SVG (SMIL, looping, with a clock) of the obstacles moving and the robot "
                  "disk along " + robot + " in real time (in 2 s to 60 s), then a 1 s hold");
  cmd->add_option("--instants-svg", m.instants_svg,
                  "moving obstacles: each moving obstacle's outline and the robot disk at --instants times evenly spaced "
                  "from 0 to the arrival, one colour, dash and marker per instant");
  cmd->add_option("--instants", m.instants, "how many instants --instants-svg draws (1 to 20, default 5)")
      ->check(CLI::Range(1, kMaxInstants));
}

// Every subcommand's options as parsed, and the subcommand given.
struct CommandLine {
  CLI::App* plan_cmd = nullptr;
  CLI::App *prepare_cmd = nullptr, *validate_cmd = nullptr, *render_cmd = nullptr;
  CLI::App *batch_cmd = nullptr, *merge_cmd = nullptr, *planners_cmd = nullptr;
  PlanOptions plan;
  CommonFlags plan_flags;
  PlannerFlags plan_planner;
  bool curves = false;
  PrepareOptions prepare;
  CommonFlags prepare_flags;
  ValidateOptions validate;
  CommonFlags validate_flags;
  RenderOptions render;
  CommonFlags render_flags;
  BatchFlags batch;
  CommonFlags batch_flags;
  PlannerFlags batch_planner;
  MergeOptions merge;

  std::vector<CLI::App*> commands() const {
    return {plan_cmd, prepare_cmd, validate_cmd, render_cmd, batch_cmd, merge_cmd, planners_cmd};
  }
};

void add_plan_outputs(CLI::App* plan_cmd, PlanOptions& plan, bool& curves) {
  plan_cmd->add_option("--convergence-svg", plan.convergence_svg,
                       "pso and paper: plot the best cost per iteration (paper: summed over its grid lines)");
  plan_cmd->add_flag("--convergence-log", plan.convergence_log, "log scale for --convergence-svg");
  plan_cmd->add_option("--swarm-svg", plan.swarm_svg,
                       "pso and paper: an animated SVG of the swarm (a few particles and gbest, iteration by iteration; "
                       "paper: line by line as the path grows)");
  plan_cmd->add_option("--swarm-strip", plan.swarm_strip,
                       "pso and paper: the swarm at iterations 0, 5, 20 and the last, side by side (for print)");
  plan_cmd->add_option("--seeds", plan.seeds,
                       "with --convergence-svg: plan once per seed (e.g. 1-10 or 1,4,7-9) and plot every run thin and "
                       "their median bold; the other outputs are the first seed's");
  plan_cmd->add_option("--convergence-optimum", plan.convergence_optimum,
                       "the dashed optimum line of --convergence-svg: auto (pso with only length counting: the proven "
                       "visibility optimum), none, or a value")
      ->default_str("auto");
  plan_cmd->add_option("--svg", plan.svg,
                       "write the figure (SVG 1.1); among moving obstacles: them at t = 0, their courses and the path's "
                       "stops with their times, titled by the arrival");
  plan_cmd->add_option("--wkt", plan.wkt, "write the path as a WKT LINESTRING (with --curves: a COMPOUNDCURVE)");
  plan_cmd->add_flag("--curves", curves,
                     "--wkt and --svg: the true disk's route itself, tangent segments and CIRCULARSTRING arcs "
                     "(judged exactly as a curve), instead of the polyline that circumscribes its arcs (a warning when "
                     "there is none, e.g. a timed path among moving obstacles); an error without --wkt or --svg");
  plan_cmd->add_option("--json", plan.json, "write the JSON report ('-' for stdout)");
  plan_cmd->add_option("--cspace-wkt", plan.cspace_wkt,
                       "write the C-space: the obstacles grown by the true disk (arcs exact, straight pieces outward "
                       "within ~1e-10) as WKT MULTISURFACE of CURVEPOLYGONs (a polygon whose edges' lengths span more "
                       "than 2^41 is grown by the 64-gon instead, with a warning); in the kgon model as --kgon-cspace-wkt");
  plan_cmd->add_option("--kgon-cspace-wkt", plan.kgon_cspace_wkt,
                       "write the C-space of the K-gon that contains the disk (--disk-sides) as a WKT MULTIPOLYGON");
}

void add_plan(CLI::App& app, CommandLine& c) {
  c.plan_cmd = app.add_subcommand("plan", "plan a path and write its figure, WKT and report");
  CLI::App* plan_cmd = c.plan_cmd;
  add_common(plan_cmd, c.plan.common, c.plan_flags, true);
  add_planner_flags(plan_cmd, c.plan_planner);
  add_plan_outputs(plan_cmd, c.plan, c.curves);
  plan_cmd->add_flag("--show-grid", c.plan.show_grid, "draw the grid lines (and the path's waypoints) in the figure");
  add_figure_flags(plan_cmd, c.plan.figure);
  add_motion_figure_flags(plan_cmd, c.plan.motion, "the planned timed path");
  plan_cmd->add_option("--world", c.plan.world_file,
                       "take the C-space and its tested tangents from this prepared world (psoplan prepare) instead of "
                       "building and testing them; refused unless made from these obstacles, radius, bounds, disk sides and --cspace");
}

void add_prepare_validate_render(CLI::App& app, CommandLine& c) {
  c.prepare_cmd =
      app.add_subcommand("prepare", "build a world's C-space once, test its tangents once (within a budget: docs/formats.md), "
                                    "and write both as a prepared world for plan and batch --world");
  add_common(c.prepare_cmd, c.prepare.common, c.prepare_flags, true);
  c.prepare_cmd->add_option("-o,--out", c.prepare.out, "the prepared world file to write")->required();
  // a prepared world is the static C-space: no endpoints, and moving obstacles are left out
  for (const char* unused : {"--start", "--goal", "--speed", "--after-arrival"})
    c.prepare_cmd->remove_option(c.prepare_cmd->get_option(unused));

  c.validate_cmd = app.add_subcommand("validate", "check a WKT path (LINESTRING or curve) exactly against the true disk");
  add_common(c.validate_cmd, c.validate.common, c.validate_flags, false);  // the true disk: no K-gon
  c.validate_cmd->add_option("path", c.validate.path_file, "path file: one WKT LINESTRING, CIRCULARSTRING or COMPOUNDCURVE (arcs judged exactly)")->required();
  c.validate_cmd->add_option("--json", c.validate.json, "write the JSON verdict ('-' for stdout)");

  CLI::App* render_cmd = c.render_cmd = app.add_subcommand("render", "draw a scenario (and a path) without planning");
  add_common(render_cmd, c.render.common, c.render_flags, true);
  render_cmd->add_option("--path", c.render.path_files,
                         "a path to draw, FILE or FILE:LABEL (WKT LINESTRING or curve; repeatable: each its own colour, "
                         "dash and marker, in the legend with its label and length; a LINESTRING M is a timed path, "
                         "drawn by its points, and the robot's in --time, --animation-svg and --instants-svg)");
  render_cmd->add_option("--svg", c.render.svg, "output figure (one of --svg, --animation-svg, --instants-svg is needed)");
  render_cmd->add_option("--time", c.render.time,
                         "--svg draws the scene at time T (s): each moving obstacle where it is then, and the robot disk "
                         "where the timed --path has it")
      ->check(kNonNegative);
  render_cmd->add_flag("--show-grid", c.render.show_grid, "draw the paper's grid lines (needs start and goal)");
  add_figure_flags(render_cmd, c.render.figure);
  add_motion_figure_flags(render_cmd, c.render.motion, "the timed --path (LINESTRING M) when given");
  render_cmd->add_option("--waypoints", c.render.waypoints, "grid lines for --show-grid (default 100)")
      ->check(CLI::Range(0, 1000000));
}

void add_batch_merge_planners(CLI::App& app, CommandLine& c) {
  BatchFlags& batch = c.batch;
  CLI::App* batch_cmd = c.batch_cmd = app.add_subcommand("batch", "plan many scenarios / queries on worker threads");
  batch_cmd->add_option("inputs", batch.options.inputs,
                        "scenario files, polygon or GeoJSON files (with --start --goal --radius), folders "
                        "of *.json scenarios, queries *.csv (a row's obstacles: a polygon, GeoJSON or scenario file)")
      ->required();
  batch_cmd->add_option("--out", batch.options.out_dir, "output folder: results.jsonl, batch.json, <name>.wkt, <name>.svg")->required();
  batch_cmd->add_option("--jobs", batch.options.jobs, "worker threads (default: the cores)")->check(CLI::Range(1, 1024));
  batch_cmd->add_flag("--resume", batch.options.resume, "skip items already in results.jsonl with unchanged input and settings");
  batch_cmd->add_option("--shard", batch.shard, "run the K-th of N disjoint slices, K/N with 0 <= K < N");
  batch_cmd->add_flag("--svg", batch.options.svg, "also write <name>.svg per item: the figure plan --svg writes");
  batch_cmd->add_option("--world", batch.options.world_files,
                        "prepared worlds (psoplan prepare, repeatable): an item whose world one was made from takes "
                        "its C-space from it");
  batch_cmd->add_option("--obstacles", batch.options.obstacles_file,
                        "the obstacle file (polygon, GeoJSON, or a scenario with its movers) of every queries-CSV row, "
                        "standing in for an obstacles column (relative to the working folder; a CSV that has the "
                        "column as well is an error)");
  batch_cmd->add_option("--movers", batch.options.movers_file,
                        "a movers file (JSON: \"obstacles\" that all move, optional \"robot_speed\") whose moving "
                        "obstacles join the world of every queries-CSV row; every input must be a CSV");
  add_overrides(batch_cmd, batch.common, c.batch_flags, true);
  add_planner_flags(batch_cmd, c.batch_planner);

  c.merge_cmd = app.add_subcommand("merge", "merge the results.jsonl of batch shards");
  c.merge_cmd->add_option("dirs", c.merge.dirs, "batch output folders")->required();
  c.merge_cmd->add_option("--out", c.merge.out_dir, "folder for the merged results.jsonl")->required();
  c.merge_cmd->add_flag("--allow-incomplete", c.merge.allow_incomplete,
                        "merge folders that lack items (a shard stopped before its end) or shards; the merged "
                        "batch.json lists what is missing under \"incomplete\"");

  c.planners_cmd = app.add_subcommand("planners", "list every planner and its parameters (a Markdown table)");
}

// Parses the command line (UsageError for what is wrong with it); false for --help and
// --version, which have been answered (exit code in `exit`).
bool parse(CLI::App& app, const CommandLine& c, int argc, char** argv, int& exit) {
  check_command_line(argc, argv, app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return exit = app.exit(e), false;  // --help, --version
    const bool sub = argc > 1 && std::find(kSubcommands.begin(), kSubcommands.end(), argv[1]) != kSubcommands.end();
    throw UsageError(e.what() + std::string(" (see psoplan ") + (sub ? std::string(argv[1]) + " " : "") + "--help)");
  }
  for (CLI::App* cmd : c.commands())
    if (*cmd) check_extras(cmd);
  return true;
}

// Runs the subcommand given.
int run(CommandLine& c) {
  if (*c.planners_cmd) return print_planners();
  if (*c.plan_cmd) {
    finish_common(c.plan.common, c.plan_flags);
    c.plan.solve = solve_options(c.plan_planner, "plan");
    c.plan.solve.curves = c.curves;
    if (c.curves && c.plan.wkt.empty() && c.plan.svg.empty())
      throw UsageError("--curves: it changes only what --wkt and --svg write, and neither is given (give --wkt FILE "
                       "or --svg FILE, or leave out --curves)");
    return run_plan(c.plan);
  }
  if (*c.batch_cmd) {
    finish_common(c.batch.common, c.batch_flags);
    c.batch.options.solve = solve_options(c.batch_planner, "batch");
    return run_batch_command(c.batch);
  }
  if (*c.merge_cmd) return run_merge_command(c.merge);
  if (*c.prepare_cmd) {
    finish_common(c.prepare.common, c.prepare_flags);
    return run_prepare(c.prepare);
  }
  if (*c.validate_cmd) {
    finish_common(c.validate.common, c.validate_flags);
    return run_validate(c.validate);
  }
  finish_common(c.render.common, c.render_flags);
  return run_render(c.render);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"psoplan: exact, collision-free paths for a disk robot among polygon and circle "
               "obstacles.\nExit codes: 0 ok/valid, 1 no path (proven: start and goal in different free regions)/invalid path, "
               "2 bad input, usage or unwritable output, 3 internal error, 4 time limit reached (--time-limit; status "
               "timeout), 5 batch or merge stopped by an output it could not write (batch --resume completes it), 6 not "
               "found (the planner ended without a path, and none is proven not to exist)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "psoplan " PSOPLAN_VERSION);
  CommandLine c;
  add_plan(app, c);
  add_prepare_validate_render(app, c);
  add_batch_merge_planners(app, c);
  for (CLI::App* cmd : c.commands()) cmd->allow_extras();
  try {
    int exit = 0;
    if (!parse(app, c, argc, argv, exit)) return exit;
    return run(c);
  } catch (const UsageError& e) {
    std::cerr << "psoplan: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const InputError& e) {
    // a polygon file reports each of its bad polygons: one error line each
    std::istringstream lines(e.what());
    for (std::string line; std::getline(lines, line);) std::cerr << "psoplan: error: " << line << "\n";
    return kBadInput;
  } catch (const OutputError& e) {
    std::cerr << "psoplan: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "psoplan: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "psoplan: internal error: " << e.what() << "\n";
    return kInternal;
  }
}
