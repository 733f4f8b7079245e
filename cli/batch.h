#pragma once
// `psoplan batch` and `psoplan merge`.
#include <string>
#include <vector>

#include "commands.h"

namespace psoplan::cli {

struct BatchOptions {
  std::vector<std::string> inputs;
  std::string out_dir;
  unsigned jobs = 0;  // 0: the machine's cores
  bool resume = false, svg = false;
  std::string shard;  // "K/N", 0 <= K < N
  std::vector<std::string> world_files;  // --world: prepared worlds for the items' worlds
  std::string obstacles_file;  // --obstacles: the obstacle file of every queries-CSV row
  PlanOptions plan;   // planner, seed, swarm flags, --compare-optimal, --disk-sides
};

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out_dir;
};

int run_batch(const BatchOptions& o);
int run_merge(const MergeOptions& o);

}  // namespace psoplan::cli
