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
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "psoplan/geometry/fnv1a.h"
#include "psoplan/geometry.h"
#include "psoplan/io.h"
#include "psoplan/io/obstacle_file.h"
#include "psoplan/io/world_io.h"
#include "psoplan/version.h"
#include "psoplan/planner.h"

namespace psoplan::cli {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

struct ItemResult {
  std::string line;  // one results.jsonl line, newline included
  std::vector<std::pair<std::string, std::string>> files;
};

// A change detector for --resume: FNV-1a over texts, each followed by a separator byte.
class ContentHash {
 public:
  void add(std::string_view text) {
    h_.add_text(text);
    h_.add_value(static_cast<unsigned char>(0xff));  // a separator: ("ab", "c") differs from ("a", "bc")
  }
  std::string hex() const {
    char b[32];
    std::snprintf(b, sizeof b, "fnv1a64:%016llx", static_cast<unsigned long long>(h_.value()));
    return b;
  }

 private:
  Fnv1a64 h_;
};

// What an item's plan depends on besides the settings: its scenario file (and the obstacle
// file a scenario names), or its CSV row and obstacle file. A missing file hashes as missing.
// With --obstacles, its path stands for the row's obstacles column (that the row lacks).
class InputHasher {
 public:
  explicit InputHasher(bool obstacles_flag) : obstacles_flag_(obstacles_flag) {}
  std::string hash(const BatchItem& item) {
    ContentHash h;
    if (item.scenario.empty()) {
      h.add(item.row_text);
      if (obstacles_flag_) h.add("--obstacles " + item.obstacles);
      h.add(file_text(item.obstacles));
      return h.hex();
    }
    const std::string text = file_text(item.scenario);
    h.add(text);
    const json doc = json::parse(text, nullptr, false);
    if (doc.is_object() && doc.contains("obstacles") && doc["obstacles"].is_string())
      h.add(file_text((fs::path(item.scenario).parent_path() / doc["obstacles"].get<std::string>()).string()));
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
  bool obstacles_flag_;
  std::map<std::string, std::string> texts_;
};

json point_json(Point p) { return json::array({p.x, p.y}); }

class BatchRunner {
 public:
  // jobs workers use at most jobs worlds at a time; a few more kept help inputs that alternate
  BatchRunner(const BatchOptions& o, unsigned jobs)
      : o_(o), worlds_(4 * static_cast<std::size_t>(jobs) + 8) {
    worlds_.use_prepared(o.world_files);  // (a file that is no prepared world: an error now)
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
    r.line = line.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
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
    options.disk_sides = o_.plan.common.disk_sides;
    options.cspace = o_.plan.common.cspace;
    try {
      return worlds_.get(file, options);
    } catch (const InputError& e) {
      throw InputError(item.id + ": " + e.what());
    }
  }

  // A scenario file (or polygon / GeoJSON file with --start --goal --radius): its own world, or
  // the shared one of the obstacle file it names.
  std::shared_ptr<const World> load_scenario_item(const BatchItem& item, std::string& name, Query& query) {
    LoadOptions l;
    l.overrides = o_.plan.common.overrides;
    l.disk_sides = o_.plan.common.disk_sides;
    l.cspace = o_.plan.common.cspace;
    l.hints = {" or with --start X,Y", " or with --goal X,Y", " or with --radius R"};
    l.on_warning = [](const std::string& w) { std::cerr << "psoplan: warning: " << w << "\n"; };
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
    const Solution sol = solve(*world, query, o_.plan.solve);
    if (sol.status == SolveStatus::bad_input) throw InputError(item.id + ": " + sol.reason);
    PlanReport report{&sol, world.get(), name, query, source};
    report.id = item.id;
    report.index = item.index;
    report.columns = item.columns;
    json line = json::parse(plan_report_json(report, true));
    const fs::path base = fs::path(o_.out_dir) / item.name;
    const bool valid = sol.validation && sol.validation->valid;
    if (valid) {
      files.emplace_back(base.string() + ".wkt", format_linestring(sol.path));
      line["wkt"] = item.name + ".wkt";
    }
    if (o_.svg) {
      char length[32];
      std::snprintf(length, sizeof length, "%.4f", valid ? sol.validation->length : 0.0);
      std::string title = name + " \xE2\x80\x94 " + sol.planner + " planner, " +
                          (valid ? std::string("length ") + length : std::string("no path"));
      Figure f{world.get(), query.start, query.goal, &world->cspace(), nullptr, title, {}, {}};
      if (valid) {
        FigurePath p;
        p.label = sol.planner;
        p.points = sol.path;
        p.length = sol.validation->length;
        f.paths.push_back(std::move(p));
      }
      files.emplace_back(base.string() + ".svg", render_svg(f));
      line["svg"] = item.name + ".svg";
    }
    return line;
  }

  const BatchOptions& o_;
  WorldCache worlds_;
};

struct Summary {
  std::size_t items = 0, ok = 0, no_path = 0, bad = 0, timeout = 0, internal = 0;
  std::vector<double> gaps, plan_ms;
  void add(const json& j) {
    ++items;
    if (j.contains("time_ms") && j["time_ms"].is_number()) plan_ms.push_back(j["time_ms"].get<double>());
    std::string status = j.value("status", "");
    if (status == "ok") ++ok;
    else if (status == "no_path") ++no_path;
    else if (status == "timeout") ++timeout;
    else if (status == "internal_error") ++internal;
    else ++bad;
    if (j.contains("gap") && j["gap"].is_number()) gaps.push_back(j["gap"].get<double>());
  }
  // the gravest status present: an internal error, bad input, a timeout, no path
  int exit_code() const {
    return internal ? kInternal : bad ? kBadInput : timeout ? kTimeout : no_path ? kNoPath : kOk;
  }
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
    std::cout << "| items | ok | no path | bad input | timeout | internal error | median gap | max gap | median plan ms "
                 "| time s | items/s | peak RSS MB |\n"
              << "|---|---|---|---|---|---|---|---|---|---|---|---|\n"
              << "| " << items << " | " << ok << " | " << no_path << " | " << bad << " | " << timeout << " | "
              << internal << " | "
              << (g.empty() ? "n/a" : number(100 * g[g.size() / 2], "%.4f %%")) << " | "
              << (g.empty() ? "n/a" : number(100 * g.back(), "%.4f %%"))
              << " | " << (t.empty() ? "n/a" : number(t[t.size() / 2], "%.2f")) << " | "
              << (seconds > 0 ? number(seconds, "%.2f") : "n/a") << " | "
              << (seconds > 0 ? number(items / seconds, "%.1f") : "n/a") << " | "
              << (peak_rss_mb < 0 ? "n/a" : number(peak_rss_mb, "%.1f")) << " |\n";
  }
};

// Where one results.jsonl line is: its item's index, the file (of a list), its bytes there.
struct LineRef {
  std::size_t index = 0, file = 0;
  std::uint64_t offset = 0;
  std::size_t length = 0;  // without the newline
};

// Writes the lines in index order (stable), returning where each went in the file.
std::vector<LineRef> write_sorted(const fs::path& file, std::vector<json> lines) {
  std::stable_sort(lines.begin(), lines.end(),
                   [](const json& a, const json& b) { return a["index"].get<std::size_t>() < b["index"].get<std::size_t>(); });
  std::string content;
  std::vector<LineRef> refs;
  for (const json& j : lines) {
    const std::string line = j.dump(-1, ' ', false, json::error_handler_t::replace);
    refs.push_back({j["index"].get<std::size_t>(), 0, content.size(), line.size()});
    content += line + "\n";
  }
  write_files_atomically({{file.string(), content}});
  return refs;
}

bool by_index(const LineRef& a, const LineRef& b) { return a.index < b.index; }

// Calls take(line, ref) for every line of the file that parses as a result (a torn last line
// from a kill does not); one line in memory at a time.
template <class F>
void scan_results(const fs::path& file, std::size_t file_id, F take) {
  std::ifstream in(file, std::ios::binary);
  std::string text;
  for (std::uint64_t offset = 0; std::getline(in, text);) {
    json j = json::parse(text, nullptr, false);
    if (!j.is_discarded() && j.is_object() && j.contains("id") && j.contains("index"))
      take(j, LineRef{j["index"].get<std::size_t>(), file_id, offset, text.size()});
    offset += text.size() + 1;
  }
}

// Lines already in results.jsonl that parse, whole.
std::vector<json> read_results(const fs::path& file) {
  std::vector<json> out;
  scan_results(file, 0, [&out](const json& j, const LineRef&) { out.push_back(j); });
  return out;
}

// The lines, in index order (stable), into `target` through a temporary file renamed over it:
// copied from their files, so memory holds one line at a time (a 2,000-query batch's results
// are ~130 MB of paths). A source may be the target itself.
void write_sorted(const fs::path& target, const std::vector<fs::path>& sources, std::vector<LineRef> refs) {
  std::stable_sort(refs.begin(), refs.end(), by_index);
  const fs::path temporary = target.string() + ".sorting";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    std::vector<std::ifstream> in;
    for (const fs::path& f : sources) in.emplace_back(f, std::ios::binary);
    std::string line;
    for (const LineRef& r : refs) {
      line.resize(r.length);
      in[r.file].clear();
      in[r.file].seekg(static_cast<std::streamoff>(r.offset));
      in[r.file].read(line.data(), static_cast<std::streamsize>(r.length));
      if (!in[r.file]) throw OutputError(sources[r.file].string() + ": cannot read back a result line");
      out << line << '\n';
    }
    out.close();
    if (!out) {
      std::remove(temporary.c_str());
      throw OutputError(target.string() + ": cannot write file");
    }
  }
  std::error_code ec;
  fs::rename(temporary, target, ec);
  if (ec) {
    std::remove(temporary.c_str());
    throw OutputError(target.string() + ": cannot write file: " + ec.message());
  }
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


// What a batch ran with: results made with other settings are not mixed (--resume, merge).
json settings_json(const BatchOptions& o) {
  const SolveOptions& p = o.plan.solve;
  json parameters = json::object();  // only those given: the others are the planner's defaults
  for (const auto& [name, value] : p.parameters)
    std::visit([&, key = name](const auto& v) { parameters[key] = v; }, value);
  const FileOverrides& v = o.plan.common.overrides;
  json overrides{{"start", v.start ? point_json(*v.start) : json(nullptr)},
                 {"goal", v.goal ? point_json(*v.goal) : json(nullptr)},
                 {"radius", v.robot_radius ? json(*v.robot_radius) : json(nullptr)}};
  return {{"psoplan_version", PSOPLAN_VERSION},
          {"planner", p.planner},
          {"parameters", parameters},
          {"seed", p.seed},
          {"time_limit_ms", p.time_limit_ms ? json(*p.time_limit_ms) : json(nullptr)},
          {"compare_optimal", p.compare_optimal},
          {"disk_sides", o.plan.common.disk_sides},
          {"cspace", to_string(o.plan.common.cspace)},
          {"overrides", overrides}};
}

// "parameters.seed: 1 there, 2 here" for the first setting that differs, or "".
std::string first_difference(const json& there, const json& here, const std::string& prefix = "") {
  std::set<std::string> keys;
  for (const auto& [k, v] : there.items()) keys.insert(k);
  for (const auto& [k, v] : here.items()) keys.insert(k);
  for (const std::string& k : keys) {
    const json a = there.contains(k) ? there[k] : json(nullptr), b = here.contains(k) ? here[k] : json(nullptr);
    if (a.is_object() && b.is_object()) {
      std::string d = first_difference(a, b, prefix + k + ".");
      if (!d.empty()) return d;
    } else if (a != b) {
      return prefix + k + " was " + a.dump() + ", now " + b.dump();
    }
  }
  return "";
}

// DIR/batch.json, or null when there is none; one that does not parse is bad input.
json read_batch_json(const fs::path& dir) {
  const fs::path file = dir / "batch.json";
  std::error_code ec;
  if (!fs::exists(file, ec)) return nullptr;
  json j = json::parse(read_text_file(file.string()), nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("settings"))
    throw InputError(file.string() + ": not a batch record (expected an object with \"settings\")");
  return j;
}

void write_batch_json(const fs::path& dir, const json& settings, const json& inputs) {
  const json record{{"settings", settings}, {"inputs", inputs}};
  write_files_atomically({{(dir / "batch.json").string(), record.dump(2) + "\n"}});
}

// The earlier lines --resume keeps: made with these settings (else a usage error naming the
// difference), for an item of this run whose input hash is unchanged, and not bad input.
std::vector<json> resumable_lines(const fs::path& dir, const json& settings,
                                  const std::map<std::string, std::string>& hashes, std::size_t& dropped) {
  const fs::path results = dir / "results.jsonl";
  std::vector<json> previous = read_results(results);
  const json record = read_batch_json(dir);
  if (previous.empty()) return previous;
  if (record.is_null())
    throw InputError((dir / "batch.json").string() + ": missing, so the results in " + results.string() +
                     " cannot be matched to these settings (run without --resume to plan them again)");
  const std::string diff = first_difference(record["settings"], settings);
  if (!diff.empty())
    throw InputError("--resume: " + (dir / "batch.json").string() + ": planned with other settings: " + diff +
                     " (run without --resume, or with the same flags)");
  std::vector<json> kept;
  for (json& j : previous) {
    auto it = hashes.find(j["id"].get<std::string>());
    const bool same_input = it != hashes.end() && j.value("input_hash", "") == it->second;
    if (same_input && j.value("status", "") != "bad_input") kept.push_back(std::move(j));
    else ++dropped;
  }
  return kept;
}

std::vector<BatchItem> my_items(const BatchOptions& o) {
  std::vector<BatchItem> items = expand_batch_inputs(o.inputs, o.plan.common.overrides, o.obstacles_file);
  if (o.shard.empty()) return items;
  auto [k, n] = parse_shard(o.shard);
  std::vector<BatchItem> mine;
  for (BatchItem& it : items)
    if (it.index % n == k) mine.push_back(std::move(it));
  return mine;
}

}  // namespace

int run_batch(const BatchOptions& o) {
  const auto t0 = Clock::now();
  std::vector<BatchItem> items = my_items(o);
  const unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  BatchRunner runner(o, jobs);
  for (const std::string& input : o.inputs)
    if (same_file(input, o.out_dir)) throw InputError("--out " + o.out_dir + ": names the input " + input);
  std::map<std::string, std::string> hashes;
  InputHasher hasher(!o.obstacles_file.empty());
  for (const BatchItem& it : items) hashes[it.id] = hasher.hash(it);
  const json settings = settings_json(o);
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (!fs::is_directory(o.out_dir)) throw OutputError(o.out_dir + ": cannot create the output folder");
  const fs::path results = fs::path(o.out_dir) / "results.jsonl";
  std::size_t replanned = 0;
  std::vector<json> previous;
  if (o.resume) previous = resumable_lines(o.out_dir, settings, hashes, replanned);
  std::set<std::string> done;
  for (const json& j : previous) done.insert(j["id"].get<std::string>());
  std::vector<BatchItem> todo;
  for (BatchItem& it : items)
    if (!done.count(it.id)) todo.push_back(std::move(it));
  write_batch_json(o.out_dir, settings, json(hashes));
  // Keep the whole earlier lines (a torn one is dropped), then append as items finish; only
  // where each line lies is remembered, for the final order.
  std::vector<LineRef> lines = write_sorted(results, previous);
  std::uint64_t end = lines.empty() ? 0 : lines.back().offset + lines.back().length + 1;
  Summary summary;
  for (const json& j : previous) summary.add(j);
  previous = {};
  std::ofstream out(results, std::ios::app | std::ios::binary);
  if (!out) throw OutputError(results.string() + ": cannot write file");

  std::vector<std::optional<ItemResult>> finished(todo.size());
  std::mutex mutex;
  std::condition_variable ready;
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  for (unsigned w = 0; w < std::min<std::size_t>(jobs, std::max<std::size_t>(todo.size(), 1)); ++w)
    workers.emplace_back([&] {
      for (std::size_t i; (i = next++) < todo.size();) {
        ItemResult r = runner.run(todo[i], hashes.at(todo[i].id));
        std::lock_guard<std::mutex> lock(mutex);
        finished[i] = std::move(r);
        ready.notify_one();
      }
    });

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
    const json j = json::parse(r.line);
    summary.add(j);
    lines.push_back({j["index"].get<std::size_t>(), 0, end, r.line.size() - 1});
    end += r.line.size();
    progress.update(i + 1);
  }
  for (std::thread& t : workers) t.join();
  out.close();
  for (const std::string& f : runner.unused_prepared())
    std::cerr << "psoplan: warning: --world " << f << ": no item's world was made from it (other obstacles, radius, "
              << "bounds, disk sides or --cspace); those worlds were built\n";
  if (!std::is_sorted(lines.begin(), lines.end(), by_index))
    write_sorted(results, {results}, std::move(lines));
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  summary.print(std::chrono::duration<double>(Clock::now() - t0).count(), usage.ru_maxrss / 1024.0);
  if (!done.empty() || replanned)
    std::cerr << "batch: " << done.size() << " items already in " << results.string()
              << " were skipped (--resume); " << replanned
              << " earlier results were planned again (input changed, bad input, or no longer an input)\n";
  if (!output_error.empty()) throw OutputError(output_error);
  return summary.exit_code();
}

int run_merge(const MergeOptions& o) {
  std::vector<fs::path> files;
  std::vector<LineRef> all;
  Summary summary;
  std::set<std::string> seen;
  json settings, inputs = json::object();
  std::string first_record;
  for (const std::string& dir : o.dirs) {
    const fs::path file = fs::path(dir) / "results.jsonl";
    if (!fs::exists(file)) throw InputError(file.string() + ": cannot read file: no results here");
    const json record = read_batch_json(dir);
    const std::string record_file = (fs::path(dir) / "batch.json").string();
    if (record.is_null())
      throw InputError(record_file + ": missing, so the settings of " + dir + " are unknown (plan it again)");
    if (settings.is_null()) {
      settings = record["settings"];
      first_record = record_file;
    } else if (std::string d = first_difference(settings, record["settings"]); !d.empty()) {
      throw InputError(record_file + ": planned with other settings than " + first_record + ": " + d);
    }
    if (record.contains("inputs") && record["inputs"].is_object()) inputs.update(record["inputs"]);
    files.push_back(file);
    scan_results(file, files.size() - 1, [&](const json& j, const LineRef& ref) {
      if (!seen.insert(j["id"].get<std::string>()).second) return;
      all.push_back(ref);
      summary.add(j);
    });
  }
  if (all.empty()) throw InputError("merge: no results in " + o.dirs.front() + (o.dirs.size() > 1 ? " ..." : "") +
                                    ": every results.jsonl is empty (nothing merged)");
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (!fs::is_directory(o.out_dir)) throw OutputError(o.out_dir + ": cannot create the output folder");
  write_batch_json(o.out_dir, settings, inputs);
  write_sorted(fs::path(o.out_dir) / "results.jsonl", files, std::move(all));
  summary.print(0, -1);
  return summary.exit_code();
}

}  // namespace psoplan::cli
