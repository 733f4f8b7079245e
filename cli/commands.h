#pragma once
// The subcommands behind `psoplan plan | validate | render`. Each returns the exit code.
#include <optional>
#include <string>

#include "psoplan/io/scenario.h"
#include "psoplan/planner/paper_planner.h"

namespace psoplan::cli {

enum ExitCode { kOk = 0, kNoPath = 1, kBadInput = 2, kInternal = 3 };

struct CommonOptions {
  std::string scenario;
  ScenarioOverrides overrides;
  int disk_sides = 32;
};

struct PlanOptions {
  CommonOptions common;
  std::string planner = "paper";
  PaperParameters paper;
  std::string svg, wkt, json, cspace_wkt;
  bool show_grid = false;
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
