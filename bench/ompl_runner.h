#pragma once
// OMPL's RRT* and BIT* with their usual set-up, for comparison only (linked by this benchmark).
#include <string>
#include <vector>

#include "psoplan/io/world_io.h"

namespace psoplan::bench {

struct OmplSetting {
  std::string label;
  std::string planner;  // "rrtstar" | "bitstar"
  double seconds;
};

struct OmplRun {
  bool solved = false;
  std::vector<Point> path;
  double ms = 0;
};

std::vector<OmplSetting> ompl_settings();
OmplRun run_ompl(const Problem& s, const OmplSetting& setting, unsigned seed);

}  // namespace psoplan::bench
