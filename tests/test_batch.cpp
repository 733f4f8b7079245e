// The batch library called directly (no CLI): run_batch's summary and results folder, shards
// merged, --resume, and bad input refused before anything is written.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "psoplan/batch/batch.h"
#include "temp_files.h"

using namespace psoplan;
using psoplan::test::temp_file;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A square, a triangle (one corner with a z value: a warning) and a ring whose hole holds the
// last query's goal. Rows: two that have a path, a start inside the square, a goal in the hole.
const char* kObstacles =
    "POLYGON Z ((1 1 0, 2 1 0, 2 2 0, 1 2 0, 1 1 0))\n"
    "POLYGON((3 0, 4 0, 4 3, 3 0))\n"
    "POLYGON((6 6, 9 6, 9 9, 6 9, 6 6), (7 7, 8 7, 8 8, 7 8, 7 7))\n";
// A queries CSV over those obstacles, in files of its own (`tag`_obstacles.wkt, `tag`.csv): the
// test cases run in parallel processes, and one rewriting a file another reads could fail it.
std::string queries_csv(const std::string& tag) {
  const std::string obstacles = tag + "_obstacles.wkt";
  temp_file(obstacles, kObstacles);
  return temp_file(tag + ".csv", "obstacles,start_x,start_y,goal_x,goal_y,radius,label\n" + obstacles +
                                     ",0,0,5,2.5,0.1,a\n" + obstacles + ",0,0,5,1,0.1,b\n" + obstacles +
                                     ",1.5,1.5,5,1,0.1,c\n" + obstacles + ",0,0,7.5,7.5,0.1,d\n");
}

std::string fresh_dir(const std::string& name) {
  const std::string dir = std::string(PSOPLAN_TEST_TMP) + "/" + name;
  fs::remove_all(dir);
  return dir;
}

BatchOptions fast_options(const std::string& csv, const std::string& out) {
  BatchOptions o;
  o.inputs = {csv};
  o.out_dir = out;
  o.jobs = 2;
  o.solve.parameters = {{"particles", std::int64_t{40}}, {"iterations", std::int64_t{20}}, {"waypoints", std::int64_t{20}}};
  return o;
}

// results.jsonl's lines without the times, which differ from run to run (and the line_hash
// that seals them).
std::vector<json> result_lines(const std::string& file) {
  std::vector<json> lines;
  std::ifstream in(file);
  for (std::string text; std::getline(in, text);) {
    json j = json::parse(text);
    j.erase("time_ms");
    j.erase("cspace_ms");
    j.erase("line_hash");
    lines.push_back(j);
  }
  return lines;
}

}  // namespace

TEST_CASE("run_batch plans a queries CSV into a results folder and counts its statuses", "[batch]") {
  const std::string csv = queries_csv("batch_queries"), out = fresh_dir("batch_whole");
  BatchOptions o = fast_options(csv, out);
  std::vector<std::string> warnings;
  std::vector<BatchProgress> progress;
  o.on_warning = [&](const std::string& w) { warnings.push_back(w); };
  o.on_progress = [&](const BatchProgress& p) { progress.push_back(p); };
  const BatchSummary s = run_batch(o);
  CHECK(s.items == 4);
  CHECK(s.ok == 2);
  CHECK(s.bad_input == 1);
  CHECK(s.no_path == 1);
  CHECK(s.timeout + s.internal_error == 0);
  CHECK(s.worst() == SolveStatus::bad_input);
  CHECK(s.results_file == (fs::path(out) / "results.jsonl").string());
  CHECK(s.median_plan_ms.has_value());
  CHECK(!s.median_gap.has_value());  // no compare_optimal
  CHECK(s.skipped + s.replanned == 0);
  // the obstacle file is read once for the four rows: its warning once
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("z coordinates ignored") != std::string::npos);
  REQUIRE(progress.size() == 4);
  CHECK(progress.back().done == 4);
  CHECK(progress.back().total == 4);

  const std::vector<json> lines = result_lines(s.results_file);
  REQUIRE(lines.size() == 4);
  const char* statuses[] = {"ok", "ok", "bad_input", "no_path"};
  for (std::size_t i = 0; i < 4; ++i) {
    INFO("line " << i);
    CHECK(lines[i]["index"] == i);
    CHECK(lines[i]["status"] == statuses[i]);
    CHECK(lines[i]["columns"].value("label", "") == std::string(1, static_cast<char>('a' + i)));  // the extra column, carried
    CHECK(lines[i].contains("wkt") == (i < 2));
    CHECK(lines[i].contains("convergence") == (i < 2));  // pso's series, from each item's own trace
  }
  CHECK(fs::file_size(fs::path(out) / lines[0]["wkt"].get<std::string>()) > 0);
  CHECK(fs::exists(fs::path(out) / "batch.json"));
  CHECK(summary_table(s).find("| 4 | 2 | 1 | 0 | 1 | 0 | 0 | n/a | n/a | ") != std::string::npos);
}

TEST_CASE("batch shards merged equal the whole batch, and resume plans only what changed", "[batch]") {
  const std::string csv = queries_csv("batch_shard_queries"), whole = fresh_dir("batch_all");
  const BatchSummary all = run_batch(fast_options(csv, whole));
  std::vector<std::string> shards;
  for (std::size_t k = 0; k < 3; ++k) {
    BatchOptions o = fast_options(csv, fresh_dir("batch_shard" + std::to_string(k)));
    o.shard = {k, 3};
    CHECK(run_batch(o).items == (k == 0 ? 2 : 1));
    shards.push_back(o.out_dir);
  }
  const BatchSummary merged = merge_batches({shards[2], shards[0], shards[1]}, fresh_dir("batch_merged"));
  CHECK(merged.items == all.items);
  CHECK(merged.ok == all.ok);
  CHECK(merged.bad_input == all.bad_input);
  CHECK(merged.no_path == all.no_path);
  CHECK(!merged.seconds.has_value());
  CHECK(result_lines(merged.results_file) == result_lines(all.results_file));

  // resume: the three planned items kept, the bad input planned again
  BatchOptions again = fast_options(csv, whole);
  again.resume = true;
  std::size_t planned = 0;
  again.on_progress = [&](const BatchProgress& p) { planned = p.done; };
  const BatchSummary resumed = run_batch(again);
  CHECK(resumed.skipped == 3);
  CHECK(resumed.replanned == 1);
  CHECK(planned == 1);
  CHECK(resumed.items == 4);
  CHECK(result_lines(resumed.results_file) == result_lines(all.results_file));

  // other settings: resume and merge refuse to mix them
  again.solve.seed = 2;
  CHECK_THROWS_WITH(run_batch(again), Catch::Contains("planned with other settings: seed was 1, now 2"));
  BatchOptions other = fast_options(csv, fresh_dir("batch_seed2"));
  other.solve.seed = 2;
  run_batch(other);
  CHECK_THROWS_AS(merge_batches({shards[0], other.out_dir}, fresh_dir("batch_mixed")), InputError);
  CHECK(!fs::exists(std::string(PSOPLAN_TEST_TMP) + "/batch_mixed"));
}

TEST_CASE("run_batch refuses bad options and inputs before it writes anything", "[batch]") {
  const std::string out = fresh_dir("batch_refused");
  const std::string bad_csv = temp_file("batch_bad_header.csv", "start_x,start_y\n0,0\n");
  CHECK_THROWS_WITH(run_batch(fast_options(bad_csv, out)), Catch::Contains("batch_bad_header.csv: header"));
  BatchOptions o = fast_options(queries_csv("batch_refused_queries"), out);
  o.shard = {2, 2};
  CHECK_THROWS_WITH(run_batch(o), Catch::Contains("2/2: expected K/N with 0 <= K < N"));
  o.shard = {};
  o.solve.planner = "rrt";
  CHECK_THROWS_WITH(run_batch(o), Catch::Contains("unknown planner rrt"));
  o.solve.planner = "pso";
  o.solve.time_limit_ms = -1;
  CHECK_THROWS_AS(run_batch(o), InputError);
  o.solve.time_limit_ms.reset();
  PlanTrace trace;  // one trace for items on several threads: refused (each item has its own)
  o.solve.trace = &trace;
  CHECK_THROWS_WITH(run_batch(o), Catch::Contains("trace: a batch plans on several threads"));
  CHECK(!fs::exists(out));
  CHECK(parse_shard("1/4").index == 1);
  CHECK(parse_shard("1/4").count == 4);
  CHECK_THROWS_WITH(parse_shard("4/4"), "shard 4/4: expected K/N with 0 <= K < N");
  CHECK_THROWS_WITH(parse_shard("4/4", "--shard"), "--shard 4/4: expected K/N with 0 <= K < N");
}

TEST_CASE("run_batch's messages call the options by the caller's names: the C++ ones by default", "[batch]") {
  const std::string out = fresh_dir("batch_names");
  const std::string csv = queries_csv("batch_names_queries");
  const std::string no_obstacles =
      temp_file("batch_no_obstacles.csv", "start_x,start_y,goal_x,goal_y,radius\n0,0,1,1,0.1\n");
  BatchOptions o = fast_options(csv, out);
  o.disk_sides = 2;
  CHECK_THROWS_WITH(run_batch(o), "disk_sides 2: disk sides must be 3 ... 4096");
  o.disk_sides = 32;
  o.out_dir.clear();
  CHECK_THROWS_WITH(run_batch(o), "out_dir: no output folder given");
  BatchOptions headless = fast_options(no_obstacles, out);
  CHECK_THROWS_WITH(run_batch(headless), Catch::EndsWith("(need obstacles,start_x,start_y,goal_x,goal_y,radius; "
                                                         "obstacles_file, start, goal and robot_radius may stand in "
                                                         "for their columns)"));
  // the CLI's names: its flags, word for word
  o.names.disk_sides = "--disk-sides";
  o.names.out_dir = "--out";
  o.disk_sides = 2;
  o.out_dir = out;
  CHECK_THROWS_WITH(run_batch(o), "--disk-sides 2: disk sides must be 3 ... 4096");
  o.disk_sides = 32;
  o.out_dir.clear();
  CHECK_THROWS_WITH(run_batch(o), "--out: no output folder given");
  headless.names.obstacles_file = "--obstacles";
  headless.names.robot_radius = "--radius";
  CHECK_THROWS_WITH(run_batch(headless), Catch::Contains("; --obstacles, start, goal and --radius may stand in"));
  CHECK(!fs::exists(out));
  // a polygon file without endpoints: a bad item whose message says how this caller gives them
  const std::string square = temp_file("batch_names_square.wkt", "POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))\n");
  BatchOptions polygons = fast_options(square, out);
  run_batch(polygons);
  CHECK_THAT(result_lines(out + "/results.jsonl").at(0)["message"].get<std::string>(),
             Catch::EndsWith("start: missing (give it in the scenario or with start X,Y)"));
  polygons.names.start = "--start";
  run_batch(polygons);
  CHECK_THAT(result_lines(out + "/results.jsonl").at(0)["message"].get<std::string>(),
             Catch::EndsWith("start: missing (give it in the scenario or with --start X,Y)"));
}

TEST_CASE("run_batch stops at the first output it cannot write, and a resume completes the batch", "[batch]") {
  const std::string csv = queries_csv("batch_full_queries"), out = fresh_dir("batch_full");
  fs::create_directories(out);
  fs::create_symlink("/dev/full", fs::path(out) / "results.jsonl");
  BatchOptions o = fast_options(csv, out);
  try {
    run_batch(o);
    FAIL("a batch whose results.jsonl is /dev/full returned");
  } catch (const BatchOutputError& e) {
    CHECK(std::string(e.what()).find(out + "/results.jsonl: cannot write file: No space left on device (the batch "
                                           "stopped: 0 of 4 items") == 0);
    CHECK(e.summary.items == 0);
  }
  o.resume = true;  // reads regular files only: /dev/full is refused, not read without end
  CHECK_THROWS_WITH(run_batch(o), Catch::Contains("results.jsonl: not a regular file (a character device)"));
  fs::remove(fs::path(out) / "results.jsonl");
  CHECK(run_batch(o).items == 4);
}

TEST_CASE("merge_batches refuses a shard that lacks items, or merges it marked incomplete", "[batch]") {
  const std::string csv = queries_csv("batch_incomplete_queries");
  std::vector<std::string> shards;
  for (std::size_t k = 0; k < 2; ++k) {
    BatchOptions o = fast_options(csv, fresh_dir("batch_incomplete" + std::to_string(k)));
    o.shard = {k, 2};
    run_batch(o);
    shards.push_back(o.out_dir);
  }
  const std::string results = shards[1] + "/results.jsonl";
  std::string first;
  std::getline(std::ifstream(results), first);
  std::ofstream(results, std::ios::trunc) << first << "\n";  // killed before its second line
  BatchMergeOptions m;
  m.dirs = shards;
  m.out_dir = fresh_dir("batch_incomplete_merged");
  CHECK_THROWS_WITH(merge_batches(m), Catch::StartsWith("merge: incomplete: " + shards[1] + " lacks 1 of 2 items"));
  CHECK(!fs::exists(m.out_dir));
  m.allow_incomplete = true;
  const BatchSummary s = merge_batches(m);
  CHECK(s.items == 3);
  CHECK(s.missing == 1);
  const json record = json::parse(std::ifstream(m.out_dir + "/batch.json"));
  CHECK(record["incomplete"]["missing_items"].size() == 1);
  CHECK(record["incomplete"]["missing_shards"].empty());
  // a shard not given at all
  m.dirs = {shards[0]};
  m.allow_incomplete = false;
  CHECK_THROWS_WITH(merge_batches(m), Catch::Contains("shard 1/2 not given"));
}
