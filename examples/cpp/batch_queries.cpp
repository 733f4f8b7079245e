// A batch from a program: the queries of a CSV planned on worker threads into a results folder,
// as `psoplan batch` plans them (the same results.jsonl), then its shards merged.
//   batch_queries QUERIES.csv OUT_DIR   (run from the repository root: data/queries.csv out)
#include <psoplan/batch/batch.h>

#include <iostream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: batch_queries QUERIES.csv OUT_DIR\n";
    return 2;
  }
  const std::string csv = argv[1], out = argv[2];
  // batch: begin
  psoplan::BatchOptions options;
  options.inputs = {csv};               // scenario files, folders of them, queries CSVs
  options.out_dir = out + "/all";       // results.jsonl, batch.json, <name>.wkt
  options.solve.planner = "visibility"; // planner, parameters, seed, time limit, compare_optimal
  options.jobs = 2;                     // worker threads (0: the cores)
  options.on_warning = [](const std::string& w) { std::cerr << "warning: " << w << "\n"; };
  try {
    const psoplan::BatchSummary all = psoplan::run_batch(options);  // bad items: lines, not throws
    std::cout << psoplan::summary_table(all);          // the table `psoplan batch` prints
    options.out_dir = out + "/shard0";                 // the same in two shards, then merged
    options.shard = {0, 2};
    psoplan::run_batch(options);
    options.out_dir = out + "/shard1";
    options.shard = {1, 2};
    psoplan::run_batch(options);
    const psoplan::BatchSummary merged = psoplan::merge_batches({out + "/shard0", out + "/shard1"}, out + "/merged");
    if (merged.items != all.items || merged.ok != all.ok) return 1;
    return all.worst() == psoplan::SolveStatus::ok ? 0 : 1;
  } catch (const psoplan::InputError& e) {  // a CSV without its columns, --resume over other settings
    std::cerr << e.what() << "\n";
    return 2;
  }
  // batch: end
}
