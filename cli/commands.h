#pragma once
// The subcommands behind `psoplan plan | validate | render`. Each returns the exit code.
#include <optional>
#include <string>

#include "psoplan/io/scenario.h"
#include "psoplan/planner/paper_planner.h"
#include "psoplan/planner/pso_planner.h"

namespace psoplan::cli {

enum ExitCode { kOk = 0, kNoPath = 1, kBadInput = 2, kInternal = 3 };

struct CommonOptions {
  std::string scenario;
  ScenarioOverrides overrides;
  int disk_sides = 32;
};

// Swarm flags shared by the PSO planners; unset ones keep each planner's own default.
struct SwarmFlags {
  std::optional<int> particles, iterations, waypoints;
  std::optional<double> w_max, w_min, c1, c2, v_max, v_min;
  std::optional<int> stall_iterations;
};

struct PlanOptions {
  CommonOptions common;
  std::string planner = "pso";
  std::uint64_t seed = 1;
  SwarmFlags swarm;
  PsoParameters pso;  // weights and switches; swarm values come from SwarmFlags
  std::string svg, wkt, json, cspace_wkt, convergence_svg;
  bool show_grid = false, compare_optimal = false, convergence_log = false;
};

struct ValidateOptions {
  CommonOptions common;
  std::string path_file, json;
};

struct RenderOptions {
  CommonOptions common;
  std::string path_file, svg;
  bool show_grid = false;
  int waypoints = 100;
};

int run_plan(const PlanOptions& o);
int run_validate(const ValidateOptions& o);
int run_render(const RenderOptions& o);

}  // namespace psoplan::cli
