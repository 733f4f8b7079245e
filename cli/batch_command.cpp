#include "batch_command.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "psoplan/batch/batch.h"

namespace psoplan::cli {
namespace {

// The progress line on stderr: a bar redrawn in place on a terminal, else a line every 5 s
// (and the last), for a log.
class ProgressPrinter {
 public:
  ProgressPrinter() : tty_(isatty(STDERR_FILENO)) {}
  void operator()(const BatchProgress& p) {
    if (!tty_ && p.done != p.total && p.seconds - last_ < 5) return;
    last_ = p.seconds;
    const double rate = p.seconds > 0 ? p.done / p.seconds : 0;
    const double eta = rate > 0 ? (p.total - p.done) / rate : 0;
    char line[160];
    if (tty_) {
      const int width = 30, filled = p.total ? static_cast<int>(width * p.done / p.total) : width;
      std::snprintf(line, sizeof line, "\r[%-*s] %zu/%zu items, %.1f/s, ETA %.0f s ", width,
                    std::string(filled, '#').c_str(), p.done, p.total, rate, eta);
      std::cerr << line << (p.done == p.total ? "\n" : "") << std::flush;
    } else {
      std::snprintf(line, sizeof line, "batch: %zu/%zu items, %.1f items/s, ETA %.0f s\n", p.done, p.total, rate, eta);
      std::cerr << line << std::flush;
    }
  }

 private:
  bool tty_;
  double last_ = -1e9;
};

void print_warning(const std::string& warning) { std::cerr << "psoplan: warning: " << warning << "\n"; }

// An output that could not be written stopped it: one line, exit 5, and no summary table (a
// Slurm task that printed none failed, see tools/slurm_batch.sh).
int stopped(const OutputError& e) {
  std::cerr << "psoplan: error: " << e.what() << "\n";
  return kOutputFailed;
}

// The library's messages in the command line's words.
BatchOptionNames flag_names() {
  BatchOptionNames n;
  n.obstacles_file = "--obstacles";
  n.movers_file = "--movers";
  n.start = "--start";
  n.goal = "--goal";
  n.robot_radius = "--radius";
  n.robot_speed = "--speed";
  n.out_dir = "--out";
  n.jobs = "--jobs";
  n.shard = "--shard";
  n.disk_sides = "--disk-sides";
  n.cspace = "--cspace";
  n.resume = "--resume";
  n.world_files = "--world";
  n.settings = "flags";
  return n;
}

BatchOptions library_options(const BatchFlags& f) {
  BatchOptions o = f.options;
  o.names = flag_names();
  o.overrides = f.common.overrides;
  o.disk_sides = f.common.disk_sides;
  o.cspace = f.common.cspace;
  if (!f.shard.empty()) o.shard = parse_shard(f.shard, o.names.shard);
  o.on_progress = ProgressPrinter();
  o.on_warning = print_warning;
  return o;
}

// The table on stdout and, after --resume, what it kept on stderr.
void print_summary(const BatchSummary& s) {
  std::cout << summary_table(s);
  if (s.skipped || s.replanned)
    std::cerr << "batch: " << s.skipped << " items already in " << s.results_file << " were skipped (--resume); "
              << s.replanned << " earlier results were planned again (input changed, bad input, or no longer an input)\n";
}

}  // namespace

int run_batch_command(const BatchFlags& flags) {
  try {
    const BatchSummary summary = run_batch(library_options(flags));
    print_summary(summary);
    return exit_code(summary.worst());
  } catch (const OutputError& e) {
    return stopped(e);
  }
}

int run_merge_command(const MergeOptions& o) {
  BatchMergeOptions m;
  m.dirs = o.dirs;
  m.out_dir = o.out_dir;
  m.allow_incomplete = o.allow_incomplete;
  m.allow_incomplete_name = "--allow-incomplete";
  m.on_warning = print_warning;
  try {
    const BatchSummary summary = merge_batches(m);
    std::cout << summary_table(summary);
    if (summary.missing || summary.missing_shards)
      print_warning("merge: " + o.out_dir + " is incomplete: " + std::to_string(summary.missing) + " items and " +
                    std::to_string(summary.missing_shards) + " shards missing (listed in its batch.json)");
    return exit_code(summary.worst());
  } catch (const OutputError& e) {
    return stopped(e);
  }
}

}  // namespace psoplan::cli
