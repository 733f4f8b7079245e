// psoplan: exact path planning for a disk robot among polygons and circles.
#include <CLI/CLI.hpp>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "batch.h"
#include "commands.h"
#include "psoplan/geometry/primitives.h"
#include "psoplan/io/errors.h"

namespace {
using namespace psoplan;
using namespace psoplan::cli;

// strtod, not stod: an underflowing value (1e-310) is a number, not an error.
bool parse_number(const std::string& s, double& v) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && acceptable_magnitude(v);
}

std::optional<Point> parse_point(const std::string& text, const std::string& flag) {
  if (text.empty()) return std::nullopt;
  std::size_t comma = text.find(',');
  Point p;
  if (comma == std::string::npos || !parse_number(text.substr(0, comma), p.x) ||
      !parse_number(text.substr(comma + 1), p.y))
    throw InputError(flag + " " + text + ": expected X,Y with finite numbers of magnitude at most 1e150");
  return p;
}

// Rejects NaN and infinities for every numeric flag.
const CLI::Validator kFinite(
    [](std::string& s) {
      double v;
      return parse_number(s, v) ? std::string() : "expected a finite number, got " + s;
    },
    "FINITE");

// CLI11's NonNegativeNumber names the whole double range in its message; this says it plainly.
const CLI::Validator kNonNegative(
    [](std::string& s) {
      double v;
      return parse_number(s, v) && v >= 0 ? std::string() : "must be a number >= 0, got " + s;
    },
    "NONNEGATIVE");

struct CommonFlags {
  std::string start, goal;
  std::optional<double> radius;
};

void add_common(CLI::App* app, CommonOptions& o, CommonFlags& f) {
  app->add_option("scenario", o.scenario, "scenario JSON file, or a WKT polygon file")->required();
  app->add_option("--start", f.start, "start X,Y (overrides the scenario)");
  app->add_option("--goal", f.goal, "goal X,Y (overrides the scenario)");
  app->add_option("--radius", f.radius, "robot radius r >= 0 (overrides the scenario)")->check(kFinite & kNonNegative);
  app->add_option("--disk-sides", o.disk_sides, "sides of the polygon that replaces the disk (default 32)")
      ->check(CLI::Range(3, 4096));
}

void finish_common(CommonOptions& o, const CommonFlags& f) {
  o.overrides.start = parse_point(f.start, "--start");
  o.overrides.goal = parse_point(f.goal, "--goal");
  o.overrides.robot_radius = f.radius;
}

void add_planner_flags(CLI::App* app, PlanOptions& o) {
  SwarmFlags& s = o.swarm;
  app->add_option("--planner", o.planner, "pso (default), visibility (the exact optimum), or paper")
      ->check(CLI::IsMember({"pso", "visibility", "paper"}));
  app->add_option("--seed", o.seed, "random seed (default 1)");
  app->add_option("--particles", s.particles, "swarm size N (paper 500, pso 30)")->check(CLI::Range(1, 1000000));
  app->add_option("--iterations", s.iterations, "PSO iterations (paper 100, pso 60)")->check(CLI::Range(1, 1000000));
  app->add_option("--stall-iterations", s.stall_iterations,
                  "stop after this many iterations without improvement, 0 never (paper 0, pso 20)")
      ->check(CLI::Range(0, 1000000));
  app->add_option("--waypoints", s.waypoints, "grid lines / waypoints n (paper 100, pso 12)")->check(CLI::Range(0, 100000));
  app->add_option("--w-max", s.w_max, "initial inertia weight (0.9)")->check(kFinite);
  app->add_option("--w-min", s.w_min, "final inertia weight (0.4)")->check(kFinite);
  app->add_option("--c1", s.c1, "cognitive learning factor (paper 2, pso 1.5)")->check(kFinite);
  app->add_option("--c2", s.c2, "social learning factor (paper 2, pso 1.5)")->check(kFinite);
  app->add_option("--v-max", s.v_max, "velocity clamp and eq. 5 maximum (paper 200 world units; pso 0.05 of a line)")
      ->check(kFinite & CLI::Validator([](std::string& v) {
        return std::strtod(v.c_str(), nullptr) > 0 ? std::string() : "must be > 0";
      }, "POSITIVE"));
  app->add_option("--v-min", s.v_min, "eq. 5 minimum initial velocity (paper 0, pso -0.05)")->check(kFinite);
  app->add_option("--clearance-weight", o.pso.clearance_weight, "pso: reward per unit of clearance above r (default 0)")
      ->check(kFinite & kNonNegative);
  app->add_option("--clearance-cap", o.pso.clearance_cap, "pso: clearance above r that still earns reward (default r)")
      ->check(kFinite & kNonNegative);
  app->add_option("--smoothness-weight", o.pso.smoothness_weight, "pso: cost per radian of total turning (default 0)")
      ->check(kFinite & kNonNegative);
  app->add_flag("!--no-tighten", o.pso.tighten, "pso: skip the exact tightening post-pass");
  app->add_flag("--compare-optimal", o.compare_optimal, "also run the visibility planner; report optimal_length and gap");
  app->add_option("--convergence-svg", o.convergence_svg, "pso/paper: plot best cost per iteration");
  app->add_flag("--convergence-log", o.convergence_log, "log scale for --convergence-svg");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"psoplan: exact, collision-free paths for a disk robot among polygon and circle "
               "obstacles.\nExit codes: 0 ok/valid, 1 no path/invalid path, 2 bad input or "
               "unwritable output, 3 internal error."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "psoplan 0.1.0");

  PlanOptions plan;
  CommonFlags plan_flags;
  CLI::App* plan_cmd = app.add_subcommand("plan", "plan a path and write its figure, WKT and report");
  add_common(plan_cmd, plan.common, plan_flags);
  add_planner_flags(plan_cmd, plan);
  plan_cmd->add_option("--svg", plan.svg, "write the figure (SVG 1.1)");
  plan_cmd->add_option("--wkt", plan.wkt, "write the path as a WKT LINESTRING");
  plan_cmd->add_option("--json", plan.json, "write the JSON report ('-' for stdout)");
  plan_cmd->add_option("--cspace-wkt", plan.cspace_wkt, "write the C-space as a WKT MULTIPOLYGON");
  plan_cmd->add_flag("--show-grid", plan.show_grid, "draw the grid lines in the figure");

  ValidateOptions validate;
  CommonFlags validate_flags;
  CLI::App* validate_cmd = app.add_subcommand("validate", "check a WKT LINESTRING exactly against the true disk");
  add_common(validate_cmd, validate.common, validate_flags);
  validate_cmd->add_option("path", validate.path_file, "path file (one WKT LINESTRING)")->required();
  validate_cmd->add_option("--json", validate.json, "write the JSON verdict ('-' for stdout)");

  RenderOptions render;
  CommonFlags render_flags;
  CLI::App* render_cmd = app.add_subcommand("render", "draw a scenario (and a path) without planning");
  add_common(render_cmd, render.common, render_flags);
  render_cmd->add_option("--path", render.path_file, "path file to draw (WKT LINESTRING)");
  render_cmd->add_option("--svg", render.svg, "output figure")->required();
  render_cmd->add_flag("--show-grid", render.show_grid, "draw the paper's grid lines");
  render_cmd->add_option("--waypoints", render.waypoints, "grid lines for --show-grid (default 100)")
      ->check(CLI::Range(0, 1000000));

  BatchOptions batch;
  CLI::App* batch_cmd = app.add_subcommand("batch", "plan many scenarios / queries on worker threads");
  batch_cmd->add_option("inputs", batch.inputs, "scenario files, folders of *.json scenarios, queries *.csv")
      ->required();
  batch_cmd->add_option("--out", batch.out_dir, "output folder: results.jsonl, <id>.wkt, <id>.svg")->required();
  batch_cmd->add_option("--jobs", batch.jobs, "worker threads (default: the cores)")->check(CLI::Range(1, 1024));
  batch_cmd->add_flag("--resume", batch.resume, "skip items already in results.jsonl");
  batch_cmd->add_option("--shard", batch.shard, "run the K-th of N disjoint slices, K/N with 0 <= K < N");
  batch_cmd->add_flag("--svg", batch.svg, "also write <id>.svg per item");
  batch_cmd->add_option("--disk-sides", batch.plan.common.disk_sides, "sides of the polygon that replaces the disk (default 32)")
      ->check(CLI::Range(3, 4096));
  add_planner_flags(batch_cmd, batch.plan);

  MergeOptions merge;
  CLI::App* merge_cmd = app.add_subcommand("merge", "merge the results.jsonl of batch shards");
  merge_cmd->add_option("dirs", merge.dirs, "batch output folders")->required();
  merge_cmd->add_option("--out", merge.out_dir, "folder for the merged results.jsonl")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "psoplan: error: " << e.what() << " (see psoplan --help)\n";
    return kBadInput;
  }
  try {
    if (*plan_cmd) {
      finish_common(plan.common, plan_flags);
      return run_plan(plan);
    }
    if (*batch_cmd) {
      if (!batch.plan.convergence_svg.empty()) throw InputError("--convergence-svg: not available in batch");
      return run_batch(batch);
    }
    if (*merge_cmd) return run_merge(merge);
    if (*validate_cmd) {
      finish_common(validate.common, validate_flags);
      return run_validate(validate);
    }
    finish_common(render.common, render_flags);
    return run_render(render);
  } catch (const InputError& e) {
    std::cerr << "psoplan: error: " << e.what() << "\n";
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
