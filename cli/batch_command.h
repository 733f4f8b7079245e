#pragma once
// `psoplan batch` and `psoplan merge`: their flags as the batch library's options, and its
// summary printed (the engine is psoplan/batch/batch.h).
#include <string>
#include <vector>

#include "commands.h"
#include "psoplan/batch/batch.h"

namespace psoplan::cli {

struct BatchFlags {
  // The flags that are the library's options as they are: inputs, --out, --jobs, --resume,
  // --svg, --world, --obstacles, and solve (planner, seed, swarm flags, --time-limit,
  // --compare-optimal)
  BatchOptions options;
  CommonOptions common;  // --start --goal --radius --disk-sides --cspace (no scenario)
  std::string shard;     // "K/N", 0 <= K < N: parsed by the library (parse_shard)
};

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out_dir;
  bool allow_incomplete = false;  // --allow-incomplete
};

int run_batch_command(const BatchFlags& flags);
int run_merge_command(const MergeOptions& o);

}  // namespace psoplan::cli
