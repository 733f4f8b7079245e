#include "psoplan/batch/batch.h"

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "psoplan/figures/svg.h"
#include "psoplan/geometry/fnv1a.h"
#include "psoplan/io/batch_input.h"
#include "psoplan/io/files.h"
#include "psoplan/io/report.h"
#include "psoplan/io/report_json.h"
#include "psoplan/io/same_file.h"
#include "batch_record.h"
#include "psoplan/io/output_file.h"
#include "psoplan/io/wkt.h"
#include "psoplan/io/world_io.h"
#include "psoplan/planner/parameters.h"
#include "psoplan/version.h"
#include "results_lines.h"

namespace psoplan {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using results::first_difference;
using results::LineRef;
using results::LineWarnings;
using results::read_batch_json;
using results::Tally;
using results::write_batch_json;

struct ItemResult {
  std::string line;  // one results.jsonl line, newline included
  nlohmann::json brief;  // what the tally and the results file take from it (index, status, times, gap)
  std::vector<std::pair<std::string, std::string>> files;
  std::exception_ptr failure;  // what escaped the item's planning instead (a bug)
};

// A change detector for --resume: FNV-1a over texts, each followed by a separator byte.
class ContentHash {
 public:
  void add(std::string_view text) {
    h_.add_text(text);
    h_.add_value(static_cast<unsigned char>(0xff));  // a separator: ("ab", "c") differs from ("a", "bc")
  }
  std::string hex() const { return results::hex_hash(h_.value()); }

 private:
  Fnv1a64 h_;
};

// What an item's plan depends on besides the settings: its scenario file (and the obstacle
// file a scenario names), or its CSV row and obstacle file. A missing file hashes as missing.
// With --obstacles, its path stands for the row's obstacles column (that the row lacks).
class InputHasher {
 public:
  InputHasher(bool obstacles_flag, std::string movers_file)
      : obstacles_flag_(obstacles_flag), movers_file_(std::move(movers_file)) {}
  std::string hash(const BatchItem& item) {
    ContentHash h;
    if (item.scenario.empty()) {
      h.add(item.row_text);
      // hashed text, not a message (the CLI's word, so earlier batch.json hashes still match)
      if (obstacles_flag_) h.add("--obstacles " + item.obstacles);
      add_with_named_files(h, item.obstacles);
      if (!movers_file_.empty()) h.add("--movers " + movers_file_), h.add(file_text(movers_file_));
      return h.hex();
    }
    add_with_named_files(h, item.scenario);
    return h.hex();
  }

 private:
  const std::string& file_text(const std::string& path) {  // a map read once for 2,000 rows
    auto it = texts_.find(path);
    if (it != texts_.end()) return it->second;
    std::string text;
    try {
      text = read_text_file(path);
    } catch (const InputError&) {
      text = "\x01missing";
    }
    return texts_.emplace(path, std::move(text)).first->second;
  }
  // A file, and the map files it names when it is a scenario.
  void add_with_named_files(ContentHash& h, const std::string& path) {
    const std::string& text = file_text(path);
    h.add(text);
    for (const std::string& named : files_named_in(path, text)) h.add(file_text(named));
  }
  bool obstacles_flag_;
  std::string movers_file_;
  std::map<std::string, std::string> texts_;
};

json point_json(Point p) { return json::array({p.x, p.y}); }

// BatchOptions::on_warning, one call at a time (workers warn as they read their inputs).
class Warnings {
 public:
  explicit Warnings(const std::function<void(const std::string&)>& sink) : sink_(sink) {}
  void operator()(const std::vector<std::string>& warnings) {
    if (!sink_ || warnings.empty()) return;
    std::lock_guard<std::mutex> lock(mutex_);
    for (const std::string& w : warnings) sink_(w);
  }

 private:
  const std::function<void(const std::string&)>& sink_;
  std::mutex mutex_;
};

class BatchRunner {
 public:
  // jobs workers use at most jobs worlds at a time; a few more kept help inputs that alternate
  BatchRunner(const BatchOptions& o, unsigned jobs, Warnings& warn)
      : o_(o), warn_(warn), worlds_(4 * static_cast<std::size_t>(jobs) + 8, o.names.robot_speed) {
    worlds_.use_prepared(o.world_files);  // (a file that is no prepared world: an error now)
    if (o.movers_file.empty()) return;
    std::vector<std::string> warnings;
    worlds_.use_movers(read_movers_file(o.movers_file, &warnings));  // (a bad one: an error now)
    warn_(warnings);
  }
  std::vector<std::string> unused_prepared() const { return worlds_.unused_prepared(); }

  ItemResult run(const BatchItem& item, const std::string& input_hash) {
    ItemResult r;
    json line;
    try {
      line = plan_item(item, r.files);
    } catch (const InputError& e) {
      line = bad_input(item, e.what());
    } catch (const std::invalid_argument& e) {
      line = bad_input(item, item.id + ": " + std::string(e.what()));
    }
    line["input_hash"] = input_hash;
    r.line = results::sealed_line(line);
    for (const char* key : {"index", "status", "time_ms", "gap"})
      if (line.contains(key)) r.brief[key] = std::move(line[key]);
    return r;
  }

 private:
  // A bad item's line repeats what it asked for, as far as it could be read.
  static json bad_input(const BatchItem& item, const std::string& message) {
    json j = json::parse(bad_input_json(item.id, item.index, message, item.columns));
    if (item.parsed) {
      j["start"] = point_json(item.start);
      j["goal"] = point_json(item.goal);
      j["robot_radius"] = item.radius;
    }
    return j;
  }

  // The cached world of an obstacle file; its read error makes the item bad input.
  std::shared_ptr<const World> shared_world(const BatchItem& item, const std::string& file, double r,
                                            const std::optional<Box>& bounds) {
    WorldOptions options;
    options.robot_radius = r;
    options.bounds = bounds;
    options.disk_sides = o_.disk_sides;
    options.cspace = o_.cspace;
    options.robot_speed = o_.overrides.robot_speed;
    options.after_arrival = o_.overrides.after_arrival.value_or(AfterArrival::stay);
    std::vector<std::string> warnings;
    try {
      std::shared_ptr<const World> world = worlds_.get(file, options, &warnings);
      warn_(warnings);
      return world;
    } catch (const InputError& e) {
      throw InputError(item.id + ": " + e.what());
    }
  }

  // A scenario file (or polygon / GeoJSON file with --start --goal --radius): its own world, or
  // the shared one of the obstacle file it names.
  std::shared_ptr<const World> load_scenario_item(const BatchItem& item, std::string& name, Query& query) {
    LoadOptions l;
    l.overrides = o_.overrides;
    l.disk_sides = o_.disk_sides;
    l.cspace = o_.cspace;
    l.hints = MissingHints::given_as(o_.names.start, o_.names.goal, o_.names.robot_radius, o_.names.robot_speed);
    l.on_warning = [this](const std::string& w) { warn_({w}); };
    Problem p = load_problem(item.scenario, l);
    name = p.name;
    query = p.query();
    if (p.obstacles_file.empty()) {
      worlds_.adopt_prepared(p.world);
      return std::make_shared<const World>(std::move(p.world));
    }
    return shared_world(item, p.obstacles_file, p.world.robot_radius(), p.world.options().bounds);
  }

  json plan_item(const BatchItem& item, std::vector<std::pair<std::string, std::string>>& files) {
    if (!item.error.empty()) throw InputError(item.error);
    std::string name = item.id;  // a CSV row is its own name and source
    Query query{item.start, item.goal};
    const std::shared_ptr<const World> world = item.scenario.empty()
                                                   ? shared_world(item, item.obstacles, item.radius, item.bounds)
                                                   : load_scenario_item(item, name, query);
    const std::string source = item.scenario.empty() ? item.id : item.scenario;
    // the line reports the plan's convergence series, which only a trace records: one per item
    // (the items plan on several threads), without the swarm's snapshots
    PlanTrace trace;
    SolveOptions traced = o_.solve;
    traced.trace = &trace;
    const Solution sol = solve(*world, query, traced);
    if (sol.status == SolveStatus::bad_input) throw InputError(item.id + ": " + sol.reason);
    PlanReport report{&sol, world.get(), name, query, source};
    report.trace = &trace;
    report.id = item.id;
    report.index = item.index;
    report.columns = item.columns;
    json line = plan_report_object(report);
    const fs::path base = fs::path(o_.out_dir) / item.name;
    const bool valid = sol.validation && sol.validation->valid;
    if (valid) {
      files.emplace_back(base.string() + ".wkt", solution_path_wkt(sol, *world));
      line["wkt"] = item.name + ".wkt";
      line["files"][item.name + ".wkt"] = results::file_record(files.back().second);
    }
    if (o_.svg) {  // plan --svg's figure
      std::vector<std::string> warnings;
      const Figure f = plan_figure(*world, query, name, sol);
      files.emplace_back(base.string() + ".svg", render_svg(f, plan_figure_times(f, sol), &warnings));
      for (const std::string& w : warnings) warn_({item.name + ".svg: " + w});
      line["svg"] = item.name + ".svg";
      line["files"][item.name + ".svg"] = results::file_record(files.back().second);
    }
    return line;
  }

  const BatchOptions& o_;
  Warnings& warn_;
  WorldCache worlds_;
};

// What a batch ran with: results made with other settings are not mixed (--resume, merge).
json settings_json(const BatchOptions& o) {
  const SolveOptions& p = o.solve;
  json parameters = json::object();  // only those given: the others are the planner's defaults
  for (const auto& [name, value] : p.parameters)
    std::visit([&, key = name](const auto& v) { parameters[key] = v; }, value);
  const FileOverrides& v = o.overrides;
  json overrides{{"start", v.start ? point_json(*v.start) : json(nullptr)},
                 {"goal", v.goal ? point_json(*v.goal) : json(nullptr)},
                 {"radius", v.robot_radius ? json(*v.robot_radius) : json(nullptr)}};
  if (v.robot_speed) overrides["speed"] = *v.robot_speed;  // (only when given: batch.json as before without)
  if (v.after_arrival) overrides["after_arrival"] = after_arrival_name(*v.after_arrival);
  return {{"psoplan_version", PSOPLAN_VERSION},
          {"planner", p.planner},
          {"parameters", parameters},
          {"seed", p.seed},
          {"time_limit_ms", p.time_limit_ms ? json(*p.time_limit_ms) : json(nullptr)},
          {"compare_optimal", p.compare_optimal},
          {"disk_sides", o.disk_sides},
          {"cspace", to_string(o.cspace)},
          {"overrides", overrides}};
}

// "" when every file `line` names holds what it records, else the first fault, in words.
std::string files_fault(const fs::path& dir, const json& line) {
  if (!line.contains("files")) return "";
  for (const auto& [name, record] : line["files"].items())
    if (std::string fault = results::file_fault(dir / name, record); !fault.empty())
      return (dir / name).string() + ": " + fault;
  return "";
}

// The earlier lines --resume keeps: made with these settings (else a usage error naming the
// difference), well formed and sealed (results_lines.h), the first for their item, for an item
// of this run whose input hash is unchanged, not bad input, and whose files hold what the line
// records. A line or file that fails is one warning naming it; its item is planned again.
std::vector<json> resumable_lines(const fs::path& dir, const json& settings,
                                  const std::map<std::string, std::string>& hashes, const BatchOptionNames& names,
                                  std::size_t& dropped, std::vector<std::string>& warned) {
  const fs::path results = dir / "results.jsonl";
  LineWarnings warnings(results.string());
  auto where = [&](std::size_t number) { return results.string() + ":" + std::to_string(number); };
  std::vector<std::pair<std::size_t, json>> previous;  // (line number, line)
  results::read_lines(results, [&](const results::ReadLine& l) {
    if (l.fault.empty()) previous.emplace_back(l.number, l.j);
    else warnings.add(where(l.number) + ": " + l.fault + "; its item is planned again");
  });
  dropped += warnings.count();
  const json record = read_batch_json(dir);
  if (previous.empty()) {
    warned = warnings.all();
    return {};
  }
  if (record.is_null())
    throw InputError((dir / "batch.json").string() + ": missing, so the results in " + results.string() +
                     " cannot be matched to these settings (run without " + names.resume + " to plan them again)");
  const std::string diff = first_difference(record["settings"], settings);
  if (!diff.empty())
    throw InputError(names.resume + ": " + (dir / "batch.json").string() + ": planned with other settings: " +
                     diff + " (run without " + names.resume + ", or with the same " + names.settings + ")");
  std::vector<json> kept;
  std::map<std::string, std::size_t> first_line;
  for (auto& [number, j] : previous) {
    const std::string id = j["id"].get<std::string>();
    if (const auto [it, first] = first_line.emplace(id, number); !first) {
      warnings.add(where(number) + ": a second line for item " + id + " (line " + std::to_string(it->second) +
                         " has it): dropped");
      continue;
    }
    auto it = hashes.find(id);
    if (it == hashes.end() || j["input_hash"] != it->second || j["status"] == "bad_input") {
      ++dropped;
      continue;
    }
    if (const std::string fault = files_fault(dir, j); !fault.empty()) {
      warnings.add(fault + ", so the item of " + where(number) + " is planned again");
      ++dropped;
      continue;
    }
    kept.push_back(std::move(j));
  }
  warned = warnings.all();
  return kept;
}

// The options' own faults, found before any input is read (the CLI's flags rule them out).
void check_options(const BatchOptions& o) {
  const BatchOptionNames& n = o.names;
  if (o.out_dir.empty()) throw InputError(n.out_dir + ": no output folder given");
  if (o.jobs > 1024)
    throw InputError(n.jobs + " " + std::to_string(o.jobs) + ": expected 1 ... 1024 worker threads (0: the cores)");
  if (o.shard.count == 0 || o.shard.index >= o.shard.count)
    throw InputError(n.shard + " " + std::to_string(o.shard.index) + "/" + std::to_string(o.shard.count) +
                     ": expected K/N with 0 <= K < N");
  if (o.disk_sides < 3 || o.disk_sides > 4096)
    throw InputError(n.disk_sides + " " + std::to_string(o.disk_sides) + ": disk sides must be 3 ... 4096");
  if (o.solve.trace)
    throw InputError("trace: a batch plans on several threads and traces each item itself (its convergence series "
                     "goes into results.jsonl); leave it null");
  if (const std::string fault = solve_options_fault(o.solve); !fault.empty()) throw InputError(fault);
}

std::vector<BatchItem> my_items(const BatchOptions& o) {
  std::vector<BatchItem> items = expand_batch_inputs(o.inputs, o.overrides, o.obstacles_file, o.names);
  for (const BatchItem& it : items)  // a scenario keeps its own movers: these would be lost on it
    if (!o.movers_file.empty() && !it.scenario.empty())
      throw InputError(o.names.movers_file + " " + o.movers_file + ": adds moving obstacles to queries CSV rows, and " +
                       it.scenario + " is not one (list movers in the scenario's obstacles)");
  if (o.shard.count == 1) return items;
  std::vector<BatchItem> mine;
  for (BatchItem& it : items)
    if (it.index % o.shard.count == o.shard.index) mine.push_back(std::move(it));
  return mine;
}

// What a run starts from: the items it plans, every item's input hash (by id), and the earlier
// results --resume keeps.
struct RunStart {
  std::vector<BatchItem> todo;
  std::map<std::string, std::string> hashes;
  std::vector<json> kept;
  std::size_t skipped = 0, replanned = 0;
  std::vector<std::string> warnings;  // resume's: lines and files it could not keep
};

// Hashes the items, makes the folder (removing the temporary files a killed run left), takes
// what --resume keeps, and writes batch.json.
RunStart start_run(const BatchOptions& o, std::vector<BatchItem> items, const json& settings) {
  RunStart run;
  InputHasher hasher(!o.obstacles_file.empty(), o.movers_file);
  for (const BatchItem& it : items) run.hashes[it.id] = hasher.hash(it);
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (!fs::is_directory(o.out_dir)) throw OutputError(o.out_dir + ": cannot create the output folder");
  remove_stale_temporaries(o.out_dir);
  if (const fs::path sorting = fs::path(o.out_dir) / "results.jsonl.sorting"; fs::is_regular_file(sorting, ec))
    fs::remove(sorting, ec);  // (the sorted rewrite's temporary file before psoplan named them NAME.tmp.PID)
  if (o.resume) run.kept = resumable_lines(o.out_dir, settings, run.hashes, o.names, run.replanned, run.warnings);
  std::map<std::string, std::size_t> index_of;
  for (const BatchItem& it : items) index_of[it.id] = it.index;
  std::set<std::string> done;
  for (json& j : run.kept) {
    done.insert(j["id"].get<std::string>());
    j["index"] = index_of.at(j["id"].get<std::string>());  // where the item is now: inputs may have been added before it
  }
  run.skipped = done.size();
  for (BatchItem& it : items)
    if (!done.count(it.id)) run.todo.push_back(std::move(it));
  write_batch_json(o.out_dir, settings, json(run.hashes),
                   {{"shard", {{"index", o.shard.index}, {"count", o.shard.count}}}});
  return run;
}

// results.jsonl as the items finish: whole lines appended in input order, each only once its
// item's files are on the disk, every write checked, so that --resume loses none; only where
// each line lies is remembered, for the final order by index. The files of up to 64 items (or
// of half a second) are synced at once (one syncfs), then their lines appended: a sync per
// file cost ~5.7 ms an item on the 2-core machine's virtual disk.
class ResultsFile {
 public:
  // The file begins with the earlier lines kept.
  ResultsFile(const fs::path& path, const std::vector<json>& kept)
      : path_(path), lines_(results::write_sorted(path, kept)), out_(path.string(), OutputFile::Mode::append) {
    end_ = lines_.empty() ? 0 : lines_.back().offset + lines_.back().length + 1;
  }
  // The line of an item whose files are written and renamed, not yet synced.
  void stage(const ItemResult& r) {
    if (staged_.empty()) first_staged_ = Clock::now();
    staged_.push_back({r.line, r.brief, {}, nullptr});  // (its files are written: not kept)
  }
  bool due() const {
    return staged_.size() >= 64 || (!staged_.empty() && Clock::now() - first_staged_ >= std::chrono::milliseconds(500));
  }
  // The staged lines' files synced, then the lines appended (and counted in `tally`).
  void commit(Tally& tally) {
    if (staged_.empty()) return;
    sync_filesystem(path_.parent_path().string());
    for (const ItemResult& r : staged_) {
      out_.write(r.line);
      lines_.push_back({r.brief["index"].get<std::size_t>(), 0, end_, r.line.size() - 1});
      end_ += r.line.size();
      tally.add(r.brief);
    }
    staged_.clear();
  }
  // Committed, synced, closed, and in index order (a shard's or a resumed run's lines come out
  // of order).
  void finish(Tally& tally) {
    commit(tally);
    out_.sync();
    out_.close();
    auto by_index = [](const LineRef& a, const LineRef& b) { return a.index < b.index; };
    if (!std::is_sorted(lines_.begin(), lines_.end(), by_index)) results::write_sorted(path_, {path_}, std::move(lines_));
  }

 private:
  fs::path path_;
  std::vector<LineRef> lines_;
  std::uint64_t end_ = 0;
  OutputFile out_;
  std::vector<ItemResult> staged_;
  Clock::time_point first_staged_;
};

// Plans run.todo on `jobs` threads and hands each result, in input order, to take(i, result) on
// this thread. What a worker could not make a result line of (a bug, memory) is rethrown here,
// after every worker stopped.
template <class Take>
void plan_in_order(BatchRunner& runner, const RunStart& run, unsigned jobs, Take take) {
  const std::vector<BatchItem>& todo = run.todo;
  std::vector<std::optional<ItemResult>> finished(todo.size());
  std::mutex mutex;
  std::condition_variable ready;
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  for (unsigned w = 0; w < std::min<std::size_t>(jobs, std::max<std::size_t>(todo.size(), 1)); ++w)
    workers.emplace_back([&] {
      for (std::size_t i; (i = next++) < todo.size();) {
        ItemResult r;
        try {
          r = runner.run(todo[i], run.hashes.at(todo[i].id));
        } catch (...) {
          r.failure = std::current_exception();
          next = todo.size();  // the others stop after their current item
        }
        std::lock_guard<std::mutex> lock(mutex);
        finished[i] = std::move(r);
        ready.notify_one();
      }
    });
  std::exception_ptr failure;
  for (std::size_t i = 0; i < todo.size() && !failure; ++i) {
    std::unique_lock<std::mutex> lock(mutex);
    ready.wait(lock, [&] { return finished[i].has_value(); });
    ItemResult r = std::move(*finished[i]);
    finished[i].reset();
    lock.unlock();
    failure = r.failure;
    try {
      if (!failure) take(i, r);
    } catch (...) {
      failure = std::current_exception();
      next = todo.size();
    }
  }
  for (std::thread& t : workers) t.join();
  if (failure) std::rethrow_exception(failure);
}

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

}  // namespace

BatchShard parse_shard(const std::string& s, const std::string& name) {
  std::size_t slash = s.find('/');
  char* end = nullptr;
  if (slash == std::string::npos) throw InputError(name + " " + s + ": expected K/N");
  long k = std::strtol(s.c_str(), &end, 10);
  bool ok = end == s.c_str() + slash;
  long n = std::strtol(s.c_str() + slash + 1, &end, 10);
  ok = ok && *end == '\0' && n >= 1 && k >= 0 && k < n;
  if (!ok) throw InputError(name + " " + s + ": expected K/N with 0 <= K < N");
  return {static_cast<std::size_t>(k), static_cast<std::size_t>(n)};
}

SolveStatus BatchSummary::worst() const {
  return internal_error ? SolveStatus::internal_error
         : bad_input    ? SolveStatus::bad_input
         : timeout      ? SolveStatus::timeout
         : not_found    ? SolveStatus::not_found
         : no_path      ? SolveStatus::no_path
                        : SolveStatus::ok;
}

std::string summary_table(const BatchSummary& s) {
  auto number = [](const std::optional<double>& v, const char* format, double scale = 1) {
    if (!v) return std::string("n/a");
    char b[32];
    std::snprintf(b, sizeof b, format, scale * *v);
    return std::string(b);
  };
  const std::optional<double> seconds = s.seconds && *s.seconds > 0 ? s.seconds : std::nullopt;
  const std::optional<double> rate = seconds ? std::optional<double>(s.items / *seconds) : std::nullopt;
  return "| items | ok | no path | not found | bad input | timeout | internal error | median gap | max gap | median "
         "plan ms | time s | items/s | peak RSS MB |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n| " +
         std::to_string(s.items) + " | " + std::to_string(s.ok) + " | " + std::to_string(s.no_path) + " | " +
         std::to_string(s.not_found) + " | " +
         std::to_string(s.bad_input) + " | " + std::to_string(s.timeout) + " | " + std::to_string(s.internal_error) +
         " | " + number(s.median_gap, "%.4f %%", 100) + " | " + number(s.max_gap, "%.4f %%", 100) + " | " +
         number(s.median_plan_ms, "%.2f") + " | " + number(seconds, "%.2f") + " | " + number(rate, "%.1f") + " | " +
         number(s.peak_rss_mb, "%.1f") + " |\n";
}

namespace {

// Plans the items into o.out_dir: results.jsonl begins with what --resume keeps, then each
// item's line once its files are in place. OutputError (the first write that failed) stops it.
BatchSummary plan_into_folder(const BatchOptions& o, BatchRunner& runner, unsigned jobs, Warnings& warn,
                              std::vector<BatchItem> items, Tally& tally) {
  RunStart run = start_run(o, std::move(items), settings_json(o));
  warn(run.warnings);
  const fs::path results = fs::path(o.out_dir) / "results.jsonl";
  ResultsFile file(results, run.kept);
  for (const json& j : run.kept) tally.add(j);
  run.kept = {};
  const auto planning = Clock::now();
  plan_in_order(runner, run, jobs, [&](std::size_t i, const ItemResult& r) {
    try {
      write_files_atomically(r.files, FileSync::later);  // in place; synced before the line that names them
    } catch (const OutputError&) {
      try {
        file.commit(tally);  // the items before it recorded
      } catch (const OutputError&) {
      }  // (the first failure is the one told)
      throw;
    }
    file.stage(r);
    if (file.due()) file.commit(tally);
    if (o.on_progress) o.on_progress({i + 1, run.todo.size(), seconds_since(planning)});
  });
  for (const std::string& f : runner.unused_prepared())
    warn({o.names.world_files + " " + f +
          ": no item's world was made from it (other obstacles, radius, bounds, disk sides or " + o.names.cspace +
          "); those worlds were built"});
  file.finish(tally);
  BatchSummary summary = tally.summary(results);
  summary.skipped = run.skipped;
  summary.replanned = run.replanned;
  return summary;
}

}  // namespace

BatchSummary run_batch(const BatchOptions& o) {
  const auto t0 = Clock::now();
  check_options(o);
  std::vector<BatchItem> items = my_items(o);
  const unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  Warnings warn(o.on_warning);
  BatchRunner runner(o, jobs, warn);
  for (const std::string& input : o.inputs)
    if (same_file(input, o.out_dir))
      throw InputError(o.names.out_dir + " " + o.out_dir + ": names the input " + input);
  Tally tally;  // the lines recorded
  const std::size_t total = items.size();
  try {
    BatchSummary summary = plan_into_folder(o, runner, jobs, warn, std::move(items), tally);
    summary.seconds = seconds_since(t0);
    summary.peak_rss_mb = peak_rss_mb();
    return summary;
  } catch (const OutputError& e) {
    BatchSummary summary = tally.summary(fs::path(o.out_dir) / "results.jsonl");
    summary.seconds = seconds_since(t0);
    const std::string stopped = " (the batch stopped: " + std::to_string(summary.items) + " of " +
                                std::to_string(total) + " items are in results.jsonl; run it again with " +
                                o.names.resume + " to complete it)";
    throw BatchOutputError(e.what() + stopped, std::move(summary));
  }
}

}  // namespace psoplan
