#pragma once
// Batches: many scenarios and queries planned on worker threads into one output folder, with
// --resume, shards and their merge. The engine of `psoplan batch` / `psoplan merge` and of
// psoplan.batch / psoplan.merge in Python: the same inputs give the same results files (but for
// the times and the line_hash that seals them, and the options' names in a bad item's message:
// BatchOptions::names).
//
// An output folder holds results.jsonl (one JSON line per item, in input order: the report of
// `psoplan plan --json` with the item's id, index, CSV columns, input hash, the size and hash of
// each file it names under "files", and last its own "line_hash"), batch.json (the shard, the
// settings and each item's input hash, which --resume and merge compare) and, per item,
// <name>.wkt (a valid path) and <name>.svg (with `svg`). A line is written only once its files
// are in place (written, synced, renamed); --resume keeps a line only when it, and each file it
// names, are as written (docs/cli.md, psoplan batch).
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "psoplan/geometry/world.h"
#include "psoplan/io/batch_input.h"
#include "psoplan/io/errors.h"
#include "psoplan/io/world_io.h"
#include "psoplan/planner/solve.h"

namespace psoplan {

// The index-th of count disjoint slices of a batch's items: those whose index in the whole
// input (before sharding) is index modulo count. Shards of one input, merged, are the whole.
struct BatchShard {
  std::size_t index = 0, count = 1;
};

// What the batch's messages call its options: the caller's names, declared once. The defaults
// are BatchOptions' own (also psoplan.batch's keywords, but for worlds and obstacles); the CLI
// passes its flags ("--out", "--disk-sides", ..., settings "flags").
struct BatchOptionNames : BatchInputNames {
  std::string out_dir = "out_dir", jobs = "jobs", shard = "shard", disk_sides = "disk_sides",
              cspace = "cspace", resume = "resume", world_files = "world_files";
  std::string settings = "settings";  // "run with the same settings"
};

// "K/N" as a shard; InputError "NAME TEXT: expected K/N with 0 <= K < N".
BatchShard parse_shard(const std::string& text, const std::string& name = BatchOptionNames().shard);

// How far a batch is: called after each planned item, from the thread that called run_batch.
struct BatchProgress {
  std::size_t done = 0, total = 0;  // items of this run (without those --resume kept)
  double seconds = 0;               // since planning began
};

struct BatchOptions {
  // Scenario files, polygon or GeoJSON files (with overrides' start, goal and radius), folders
  // of *.json scenarios, queries *.csv (see expand_batch_inputs in psoplan/io/batch_input.h).
  std::vector<std::string> inputs;
  std::string out_dir;  // created when missing
  // planner, its parameters, seed, time limit, compare_optimal (trace must stay null: the
  // items plan on several threads, each with a trace of its own for its report's convergence)
  SolveOptions solve;
  FileOverrides overrides;  // start, goal, radius for every item (--start --goal --radius)
  int disk_sides = 32;          // 3 ... 4096
  CSpaceModel cspace = CSpaceModel::disk;
  bool svg = false;     // also write <name>.svg per item
  unsigned jobs = 0;    // worker threads, at most 1024; 0: the machine's cores
  BatchShard shard;     // the default: every item
  bool resume = false;  // keep the results of items already planned with these settings and inputs
  // Prepared worlds (psoplan prepare): an item whose world one was made from takes its C-space
  // from it; one no item used is a warning.
  std::vector<std::string> world_files;
  // The obstacle file of every queries-CSV row, standing in for an obstacles column.
  std::string obstacles_file;
  // Moving obstacles joining the world of every queries-CSV row (read_movers_file in
  // psoplan/io/world_io.h); every input must then be a CSV. A row's map may also be a
  // scenario with movers of its own.
  std::string movers_file;
  // Both optional. on_progress is called from the calling thread; on_warning (input read but
  // partly ignored, an unused prepared world) one call at a time, maybe from a worker thread.
  std::function<void(const BatchProgress&)> on_progress;
  std::function<void(const std::string& warning)> on_warning;
  BatchOptionNames names;  // the options' names in messages and warnings
};

// What a batch (or a merge) holds: its results.jsonl counted by status.
struct BatchSummary {
  std::string results_file;  // OUT/results.jsonl
  std::size_t items = 0, ok = 0, no_path = 0, not_found = 0, bad_input = 0, timeout = 0, internal_error = 0;
  // gap (with compare_optimal) and planning time over the items that have one: the median is
  // the upper one, the sorted values' [n / 2]
  std::optional<double> median_gap, max_gap, median_plan_ms;
  // run_batch only: wall-clock seconds of the whole call, and the process's peak resident MB
  std::optional<double> seconds, peak_rss_mb;
  // with resume: earlier results kept, and earlier ones planned again (input changed, bad
  // input, or no longer an input)
  std::size_t skipped = 0, replanned = 0;
  // merge_batches with allow_incomplete: the items the folders' batch.json list but no folder
  // has a result for, and the shards K/N not given
  std::size_t missing = 0, missing_shards = 0;

  // The gravest status present: internal_error, bad_input, timeout, not_found, no_path, else ok.
  SolveStatus worst() const;
};

// The summary as the Markdown table `psoplan batch` prints (time and rate n/a for a merge).
std::string summary_table(const BatchSummary& summary);

// A batch stopped by an output it could not write (an item's file, results.jsonl, batch.json):
// what() names the file and the OS error ("out/q-3.wkt: cannot write file: No space left on
// device (the batch stopped: ...)"). results.jsonl holds whole lines for the items recorded
// before (each after its files were in place), so a run with `resume` completes the batch.
struct BatchOutputError : OutputError {
  BatchOutputError(const std::string& message, BatchSummary batch_summary)
      : OutputError(message), summary(std::move(batch_summary)) {}
  BatchSummary summary;  // the items recorded
};

// Plans every item of the inputs (of the shard) into out_dir. A bad item is a bad_input line of
// results.jsonl, not an exception. Throws InputError for bad options or inputs (an unreadable
// or malformed CSV, a missing input, --resume over other settings, a prepared world that is
// none), before anything is written to out_dir; OutputError when out_dir or results.jsonl
// cannot be written; BatchOutputError as above.
BatchSummary run_batch(const BatchOptions& options);

struct BatchMergeOptions {
  std::vector<std::string> dirs;  // batch folders (shards of one input)
  std::string out_dir;
  // Merge folders that lack items (a shard killed before its end: items its batch.json lists
  // without a result line) or shards (K/N of N recorded, not given); the merged batch.json then
  // holds "incomplete": {"missing_items": [ids], "missing_shards": ["K/N"]}.
  bool allow_incomplete = false;
  std::string allow_incomplete_name = "allow_incomplete";  // its name in messages
  // A results line that cannot be merged (torn, changed, malformed): one call each.
  std::function<void(const std::string& warning)> on_warning;
};

// The results of batch folders as one folder: results.jsonl in index order, an item in several
// folders taken once (from the first), batch.json with every input hash. InputError when a
// folder has no results or batch.json, when the folders were planned with other settings, when
// one lacks items or shards are missing (unless allow_incomplete), or when no folder has a
// result (nothing is written then).
BatchSummary merge_batches(const BatchMergeOptions& options);
BatchSummary merge_batches(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace psoplan
