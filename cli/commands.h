#pragma once
// The subcommands behind `psoplan plan | validate | render`. Each returns the exit code.
#include <optional>
#include <string>
#include <vector>

#include "psoplan/figures/svg.h"
#include "psoplan/io/world_io.h"
#include "psoplan/planner/solve.h"

namespace psoplan::cli {

// kOutputFailed: batch and merge, an output that could not be written stopped them
enum ExitCode { kOk = 0, kNoPath = 1, kBadInput = 2, kInternal = 3, kTimeout = 4, kOutputFailed = 5, kNotFound = 6 };

// The exit code of a solution's status (bad_input is thrown as InputError before this).
int exit_code(SolveStatus status);

struct CommonOptions {
  std::string scenario;
  FileOverrides overrides;
  int disk_sides = 32;
  CSpaceModel cspace = CSpaceModel::disk;  // --cspace disk | kgon
};

// How a figure looks: --title / --no-title, --width / --height (px or mm), --palette, --crop,
// --units, --no-legend.
struct FigureOptions {
  std::optional<std::string> title;
  bool no_title = false, crop = false, no_legend = false;
  std::string width, height, palette = "okabe-ito", units;
};
// The style they ask for; InputError on a bad length or palette.
FigureStyle figure_style(const FigureOptions& o);

// The figures of a moving scene (plan and render): --animation-svg, --instants-svg, --instants N.
struct MotionFigureOptions {
  std::string animation_svg, instants_svg;
  std::optional<int> instants;  // how many instants --instants-svg draws (default 5)
  bool any() const { return !animation_svg.empty() || !instants_svg.empty(); }
};

struct PlanOptions {
  CommonOptions common;
  std::string world_file;  // --world: a prepared world (psoplan prepare) for the C-space
  SolveOptions solve;  // planner, its parameters, seed, time limit, --compare-optimal
  std::string svg, wkt, json, cspace_wkt, kgon_cspace_wkt, convergence_svg;
  bool show_grid = false, convergence_log = false;
  FigureOptions figure;
  std::string swarm_svg, swarm_strip;       // the swarm at work: animated, and small multiples
  std::string seeds;                        // --seeds 1-10: one run per seed for --convergence-svg
  std::string convergence_optimum = "auto";  // --convergence-optimum auto | none | VALUE
  MotionFigureOptions motion;
};

struct PrepareOptions {
  CommonOptions common;
  std::string out;  // -o
};

struct ValidateOptions {
  CommonOptions common;
  std::string path_file, json;
};

struct RenderOptions {
  CommonOptions common;
  std::vector<std::string> path_files;  // --path FILE[:LABEL], repeatable
  std::string svg;
  std::optional<double> time;  // --time T: --svg draws the scene at time T
  FigureOptions figure;
  MotionFigureOptions motion;
  bool show_grid = false;
  int waypoints = 100;
};

int run_plan(const PlanOptions& o);
int run_prepare(const PrepareOptions& o);
int run_validate(const ValidateOptions& o);
int run_render(const RenderOptions& o);

}  // namespace psoplan::cli
