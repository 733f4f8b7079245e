#pragma once
// Internal to the batch engine: what run_batch and merge_batches share about a results folder:
// batch.json read, compared and written, results counted by status, warnings about its lines.
#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "psoplan/batch/batch.h"

namespace psoplan::results {

// "parameters.seed was 1, now 2" for the first setting that differs, or "".
std::string first_difference(const nlohmann::json& there, const nlohmann::json& here, const std::string& prefix = "");
// DIR/batch.json, or null when there is none; one that does not parse is bad input.
nlohmann::json read_batch_json(const std::filesystem::path& dir);
// batch.json: the settings, each item's input hash, and `extra` (a batch's shard, a merge's
// incompleteness).
void write_batch_json(const std::filesystem::path& dir, const nlohmann::json& settings, const nlohmann::json& inputs,
                      const nlohmann::json& extra = nlohmann::json::object());

// The counts of results.jsonl lines by status, and the values of the summary's medians.
class Tally {
 public:
  void add(const nlohmann::json& j) {
    if (j.contains("time_ms") && j["time_ms"].is_number()) plan_ms_.push_back(j["time_ms"].get<double>());
    if (j.contains("gap") && j["gap"].is_number()) gaps_.push_back(j["gap"].get<double>());
    ++s_.items;
    const std::string status = j.value("status", "");
    if (status == "ok") ++s_.ok;
    else if (status == "no_path") ++s_.no_path;
    else if (status == "not_found") ++s_.not_found;
    else if (status == "timeout") ++s_.timeout;
    else if (status == "internal_error") ++s_.internal_error;
    else ++s_.bad_input;
  }
  BatchSummary summary(const std::filesystem::path& results) const {
    BatchSummary s = s_;
    s.results_file = results.string();
    std::vector<double> g = gaps_, t = plan_ms_;
    std::sort(g.begin(), g.end());
    std::sort(t.begin(), t.end());
    if (!g.empty()) s.median_gap = g[g.size() / 2], s.max_gap = g.back();
    if (!t.empty()) s.median_plan_ms = t[t.size() / 2];
    return s;
  }

 private:
  BatchSummary s_;
  std::vector<double> gaps_, plan_ms_;
};

// The warnings about one file's lines: the first 20 in full, then how many more (a folder of
// 2,000 lines that all fail says so in 21 lines, not 2,000).
class LineWarnings {
 public:
  explicit LineWarnings(std::string file) : file_(std::move(file)) {}
  void add(std::string warning) {
    ++count_;
    if (kept_.size() < 20) kept_.push_back(std::move(warning));
  }
  std::size_t count() const { return count_; }
  std::vector<std::string> all() const {
    std::vector<std::string> out = kept_;
    if (count_ > kept_.size())
      out.push_back(file_ + ": ... and " + std::to_string(count_ - kept_.size()) + " more lines or files like these");
    return out;
  }

 private:
  std::string file_;
  std::vector<std::string> kept_;
  std::size_t count_ = 0;
};

}  // namespace psoplan::results
