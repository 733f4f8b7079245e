#include "batch.h"

#include <sys/resource.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <list>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "plan_pipeline.h"
#include "psoplan/geometry.h"
#include "psoplan/io.h"
#include "psoplan/planner.h"

namespace psoplan::cli {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

// Obstacles and C-space shared read-only by every item with the same
// (obstacle file, radius, disk sides, bounds); built once, by the first item that needs it.
struct World {
  std::vector<Obstacle> obstacles;
  std::vector<std::string> names;
  std::optional<ConfigurationSpace> cspace;
  std::string error;  // the obstacle file was bad: every item using it is bad input
};

// Worlds (obstacles + C-space + its corner graph) shared by the items that use the same
// (polygon file, r, disk sides, bounds). Only the most recently used ones are kept (4 per
// worker, plus 8), so a batch
// over thousands of polygon files does not hold them all; a world needed again after eviction
// is rebuilt, with the same results (workers keep theirs alive through the shared_ptr).
class WorldCache {
 public:
  explicit WorldCache(std::size_t capacity) : capacity_(capacity) {}

  std::shared_ptr<const World> get(const std::string& file, double r, int sides, const std::optional<Box>& bounds) {
    std::ostringstream text;
    text.precision(17);
    text << file << '|' << r << '|' << sides;
    if (bounds) text << '|' << bounds->xmin << ',' << bounds->ymin << ',' << bounds->xmax << ',' << bounds->ymax;
    const std::string key = text.str();
    std::promise<std::shared_ptr<const World>> promise;
    std::shared_future<std::shared_ptr<const World>> future;
    bool builder = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = cache_.find(key);
      if (it == cache_.end()) {
        future = promise.get_future().share();
        recent_.push_front(key);
        cache_.emplace(key, Entry{future, recent_.begin()});
        builder = true;
        if (cache_.size() > capacity_) {  // drop the least recently used
          cache_.erase(recent_.back());
          recent_.pop_back();
        }
      } else {
        future = it->second.world;
        recent_.splice(recent_.begin(), recent_, it->second.position);
      }
    }
    if (builder) promise.set_value(build(file, r, sides, bounds));
    return future.get();
  }

 private:
  static std::shared_ptr<const World> build(const std::string& file, double r, int sides,
                                            const std::optional<Box>& bounds) {
    auto w = std::make_shared<World>();
    try {
      w->obstacles = read_polygon_file(file, &w->names);
      CSpaceOptions co;
      co.robot_radius = r;
      co.disk_sides = sides;
      co.bounds = bounds;
      w->cspace.emplace(w->obstacles, co);
    } catch (const std::exception& e) {
      w->error = e.what();
    }
    return w;
  }
  struct Entry {
    std::shared_future<std::shared_ptr<const World>> world;
    std::list<std::string>::iterator position;  // in recent_
  };
  const std::size_t capacity_;
  std::mutex mutex_;
  std::map<std::string, Entry> cache_;
  std::list<std::string> recent_;  // most recently used first
};

std::string safe_name(const std::string& id) {
  std::string s;
  for (char c : id) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  while (!s.empty() && s.front() == '.') s.erase(s.begin());
  return s.empty() ? "item" : s;
}

struct ItemResult {
  std::string line;  // one results.jsonl line, newline included
  std::vector<std::pair<std::string, std::string>> files;
};

class BatchRunner {
 public:
  // jobs workers use at most jobs worlds at a time; a few more kept help inputs that alternate
  BatchRunner(const BatchOptions& o, unsigned jobs)
      : o_(o), planner_(make_planner(o.plan)), worlds_(4 * static_cast<std::size_t>(jobs) + 8) {}

  ItemResult run(const BatchItem& item) {
    try {
      return plan_item(item);
    } catch (const InputError& e) {
      return {bad_input_json(item.id, item.index, e.what(), item.columns), {}};
    } catch (const std::invalid_argument& e) {
      return {bad_input_json(item.id, item.index, item.id + ": " + e.what(), item.columns), {}};
    }
  }

 private:
  // The cached obstacles and C-space of a polygon file; its read error makes the item bad input.
  std::shared_ptr<const World> shared_world(const BatchItem& item, const std::string& file, double r,
                                            const std::optional<Box>& bounds) {
    auto world = worlds_.get(fs::absolute(file).lexically_normal().string(), r,
                             o_.plan.common.disk_sides, bounds);
    if (!world->error.empty()) throw InputError(item.id + ": " + world->error);
    return world;
  }

  ItemResult plan_item(const BatchItem& item) {
    if (!item.error.empty()) throw InputError(item.error);
    Scenario s;
    std::shared_ptr<const World> world;
    std::optional<ConfigurationSpace> own;
    const int sides = o_.plan.common.disk_sides;
    if (!item.scenario.empty()) {
      s = load_scenario(item.scenario);
      for (const std::string& w : s.warnings) std::cerr << "warning: " << w << "\n";
      complete_scenario(s, o_.plan.common.overrides);
      if (!s.obstacles_file.empty())
        world = shared_world(item, s.obstacles_file, *s.robot_radius, s.bounds);
      else
        own.emplace(build_cspace(s, sides));
    } else {
      world = shared_world(item, item.obstacles, item.radius, std::nullopt);
      s.name = item.id;
      s.source = item.id;
      s.start = item.start;
      s.goal = item.goal;
      s.robot_radius = item.radius;
      s.obstacles = world->obstacles;
      s.obstacle_names = world->names;
      for (const auto& [what, p] : {std::pair{"start", item.start}, std::pair{"goal", item.goal}}) {
        std::string fault = endpoint_fault(s.obstacles, s.obstacle_names, item.radius, std::nullopt, p);
        if (!fault.empty()) throw InputError(item.id + ": " + what + ": " + fault);
      }
    }
    const ConfigurationSpace& cs = own ? *own : *world->cspace;
    PlanOutcome outcome = plan_and_validate(s, cs, *planner_, o_.plan.compare_optimal);
    PlanReport report = make_report(s, *planner_, outcome, o_.plan.seed, cs, sides);
    report.id = item.id;
    report.index = item.index;
    report.columns = item.columns;
    ItemResult r{plan_report_json(report, true), {}};
    const std::string base = (fs::path(o_.out_dir) / safe_name(item.id)).string();
    if (outcome.ok()) r.files.emplace_back(base + ".wkt", format_linestring(outcome.result.path));
    if (o_.svg) {
      std::string title = s.name + " \xE2\x80\x94 " + planner_->name() + " planner, " +
                          (outcome.ok() ? "length " + std::to_string(outcome.validation->length) : "no path");
      Figure f{&s, &cs, outcome.ok() ? &outcome.result.path : nullptr, nullptr, title};
      r.files.emplace_back(base + ".svg", render_svg(f));
    }
    return r;
  }

  const BatchOptions& o_;
  std::unique_ptr<Planner> planner_;
  WorldCache worlds_;
};

struct Summary {
  std::size_t items = 0, ok = 0, no_path = 0, bad = 0;
  std::vector<double> gaps, plan_ms;
  void add(const json& j) {
    ++items;
    if (j.contains("time_ms") && j["time_ms"].is_number()) plan_ms.push_back(j["time_ms"].get<double>());
    std::string status = j.value("status", "");
    if (status == "ok") ++ok;
    else if (status == "no_path") ++no_path;
    else ++bad;
    if (j.contains("gap") && j["gap"].is_number()) gaps.push_back(j["gap"].get<double>());
  }
  int exit_code() const { return bad ? kBadInput : no_path ? kNoPath : kOk; }
  // peak_rss_mb < 0: not measured (merge)
  void print(double seconds, double peak_rss_mb) const {
    std::vector<double> g = gaps, t = plan_ms;
    std::sort(g.begin(), g.end());
    std::sort(t.begin(), t.end());
    auto number = [](double v, const char* format) {
      char b[32];
      std::snprintf(b, sizeof b, format, v);
      return std::string(b);
    };
    std::cout << "| items | ok | no path | bad input | median gap | max gap | median plan ms | time s | items/s | peak RSS MB |\n"
              << "|---|---|---|---|---|---|---|---|---|---|\n"
              << "| " << items << " | " << ok << " | " << no_path << " | " << bad << " | "
              << (g.empty() ? "n/a" : number(100 * g[g.size() / 2], "%.4f %%")) << " | "
              << (g.empty() ? "n/a" : number(100 * g.back(), "%.4f %%"))
              << " | " << (t.empty() ? "n/a" : number(t[t.size() / 2], "%.2f")) << " | " << seconds << " | "
              << (seconds > 0 ? items / seconds : 0) << " | "
              << (peak_rss_mb < 0 ? "n/a" : number(peak_rss_mb, "%.1f")) << " |\n";
  }
};

// Lines already in results.jsonl that parse (a torn last line from a kill does not).
std::vector<json> read_results(const fs::path& file) {
  std::vector<json> out;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    json j = json::parse(line, nullptr, false);
    if (!j.is_discarded() && j.is_object() && j.contains("id") && j.contains("index")) out.push_back(j);
  }
  return out;
}

void write_sorted(const fs::path& file, std::vector<json> lines) {
  std::stable_sort(lines.begin(), lines.end(),
                   [](const json& a, const json& b) { return a["index"].get<std::size_t>() < b["index"].get<std::size_t>(); });
  std::string content;
  for (const json& j : lines) content += j.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
  write_files_atomically({{file.string(), content}});
}

class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total), tty_(isatty(STDERR_FILENO)), start_(Clock::now()) {}
  void update(std::size_t done) {
    const double s = std::chrono::duration<double>(Clock::now() - start_).count();
    if (!tty_ && done != total_ && s - last_ < 5) return;
    last_ = s;
    const double rate = s > 0 ? done / s : 0;
    const double eta = rate > 0 ? (total_ - done) / rate : 0;
    char line[160];
    if (tty_) {
      const int width = 30, filled = total_ ? static_cast<int>(width * done / total_) : width;
      std::snprintf(line, sizeof line, "\r[%-*s] %zu/%zu items, %.1f/s, ETA %.0f s ", width,
                    std::string(filled, '#').c_str(), done, total_, rate, eta);
      std::cerr << line << (done == total_ ? "\n" : "") << std::flush;
    } else {
      std::snprintf(line, sizeof line, "batch: %zu/%zu items, %.1f items/s, ETA %.0f s\n", done, total_, rate, eta);
      std::cerr << line << std::flush;
    }
  }

 private:
  std::size_t total_;
  bool tty_;
  Clock::time_point start_;
  double last_ = -1e9;
};

std::pair<std::size_t, std::size_t> parse_shard(const std::string& s) {
  std::size_t slash = s.find('/');
  char* end = nullptr;
  if (slash == std::string::npos) throw InputError("--shard " + s + ": expected K/N");
  long k = std::strtol(s.c_str(), &end, 10);
  bool ok = end == s.c_str() + slash;
  long n = std::strtol(s.c_str() + slash + 1, &end, 10);
  ok = ok && *end == '\0' && n >= 1 && k >= 0 && k < n;
  if (!ok) throw InputError("--shard " + s + ": expected K/N with 0 <= K < N");
  return {static_cast<std::size_t>(k), static_cast<std::size_t>(n)};
}

}  // namespace

int run_batch(const BatchOptions& o) {
  const auto t0 = Clock::now();
  std::vector<BatchItem> items = expand_batch_inputs(o.inputs);
  if (!o.shard.empty()) {
    auto [k, n] = parse_shard(o.shard);
    std::vector<BatchItem> mine;
    for (BatchItem& it : items)
      if (it.index % n == k) mine.push_back(std::move(it));
    items.swap(mine);
  }
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (!fs::is_directory(o.out_dir)) throw OutputError(o.out_dir + ": cannot create the output folder");
  const fs::path results = fs::path(o.out_dir) / "results.jsonl";
  std::vector<json> previous;
  if (o.resume) previous = read_results(results);
  std::set<std::string> done;
  for (const json& j : previous) done.insert(j["id"].get<std::string>());
  std::vector<BatchItem> todo;
  for (BatchItem& it : items)
    if (!done.count(it.id)) todo.push_back(std::move(it));
  // Keep the whole earlier lines (a torn one is dropped), then append as items finish.
  write_sorted(results, previous);
  std::ofstream out(results, std::ios::app | std::ios::binary);
  if (!out) throw OutputError(results.string() + ": cannot write file");

  const unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  BatchRunner runner(o, jobs);
  std::vector<std::optional<ItemResult>> finished(todo.size());
  std::mutex mutex;
  std::condition_variable ready;
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  for (unsigned w = 0; w < std::min<std::size_t>(jobs, std::max<std::size_t>(todo.size(), 1)); ++w)
    workers.emplace_back([&] {
      for (std::size_t i; (i = next++) < todo.size();) {
        ItemResult r = runner.run(todo[i]);
        std::lock_guard<std::mutex> lock(mutex);
        finished[i] = std::move(r);
        ready.notify_one();
      }
    });

  Summary summary;
  for (const json& j : previous) summary.add(j);
  Progress progress(todo.size());
  std::string output_error;
  for (std::size_t i = 0; i < todo.size(); ++i) {
    ItemResult r;
    {
      std::unique_lock<std::mutex> lock(mutex);
      ready.wait(lock, [&] { return finished[i].has_value(); });
      r = std::move(*finished[i]);
      finished[i].reset();
    }
    try {
      write_files_atomically(r.files);
    } catch (const OutputError& e) {
      output_error = e.what();
    }
    out << r.line << std::flush;  // whole lines, in input order, flushed: --resume loses none
    previous.push_back(json::parse(r.line));
    summary.add(previous.back());
    progress.update(i + 1);
  }
  for (std::thread& t : workers) t.join();
  out.close();
  write_sorted(results, previous);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  summary.print(std::chrono::duration<double>(Clock::now() - t0).count(), usage.ru_maxrss / 1024.0);
  if (!done.empty()) std::cerr << "batch: " << done.size() << " items already in " << results.string() << " were skipped (--resume)\n";
  if (!output_error.empty()) throw OutputError(output_error);
  return summary.exit_code();
}

int run_merge(const MergeOptions& o) {
  std::vector<json> all;
  std::set<std::string> seen;
  for (const std::string& dir : o.dirs) {
    const fs::path file = fs::path(dir) / "results.jsonl";
    if (!fs::exists(file)) throw InputError(file.string() + ": cannot read file: no results here");
    for (json& j : read_results(file))
      if (seen.insert(j["id"].get<std::string>()).second) all.push_back(std::move(j));
  }
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  write_sorted(fs::path(o.out_dir) / "results.jsonl", all);
  Summary summary;
  for (const json& j : all) summary.add(j);
  summary.print(0, -1);
  return summary.exit_code();
}

}  // namespace psoplan::cli
