#pragma once
// `psoplan batch` and `psoplan merge`: their flags as the batch library's options, and its
// summary printed (the engine is psoplan/batch/batch.h).
#include <string>
#include <vector>

#include "commands.h"

namespace psoplan::cli {

struct BatchFlags {
  std::vector<std::string> inputs;
  std::string out_dir;
  unsigned jobs = 0;  // 0: the machine's cores
  bool resume = false, svg = false;
  std::string shard;  // "K/N", 0 <= K < N
  std::vector<std::string> world_files;  // --world: prepared worlds for the items' worlds
  std::string obstacles_file;  // --obstacles: the obstacle file of every queries-CSV row
  CommonOptions common;  // --start --goal --radius --disk-sides --cspace (no scenario)
  SolveOptions solve;    // planner, seed, swarm flags, --time-limit, --compare-optimal
};

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out_dir;
};

int run_batch_command(const BatchFlags& flags);
int run_merge_command(const MergeOptions& o);

}  // namespace psoplan::cli
