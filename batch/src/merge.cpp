// merge_batches: the results folders of a batch's shards joined into one.
#include <set>

#include "batch_record.h"
#include "psoplan/batch/batch.h"
#include "psoplan/io/errors.h"
#include "results_lines.h"

namespace psoplan {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using results::first_difference;
using results::LineRef;
using results::LineWarnings;
using results::read_batch_json;
using results::Tally;
using results::write_batch_json;

// What a merge found in one folder: its results file, and the items its batch.json lists.
struct MergedFolder {
  std::string dir;
  std::size_t expected = 0, lacking = 0;  // items of its batch.json; of them, without a result anywhere
};

// "s1 lacks 169 of 500 items, s2 lacks 3 of 250" (the folders that lack any).
std::string lacking_text(const std::vector<MergedFolder>& folders) {
  std::string text;
  for (const MergedFolder& f : folders)
    if (f.lacking)
      text += (text.empty() ? "" : ", ") + f.dir + " lacks " + std::to_string(f.lacking) + " of " +
              std::to_string(f.expected) + " items";
  return text;
}

// The shards K/N that batch.json records were run (all of one N, N > 1) but that no folder is.
std::vector<std::string> missing_shards(const std::vector<json>& records) {
  std::set<std::size_t> given;
  std::size_t count = 0;
  for (const json& r : records) {
    const json& s = r.contains("shard") ? r["shard"] : json();
    if (!s.is_object() || !s.contains("index") || !s.contains("count") || !s["index"].is_number_unsigned() ||
        !s["count"].is_number_unsigned())
      return {};  // (a folder of an older psoplan, or a merge: nothing known)
    if (count && s["count"].get<std::size_t>() != count) return {};
    count = s["count"].get<std::size_t>();
    given.insert(s["index"].get<std::size_t>());
  }
  std::vector<std::string> missing;
  for (std::size_t k = 0; count > 1 && k < count && missing.size() < 1000; ++k)
    if (!given.count(k)) missing.push_back(std::to_string(k) + "/" + std::to_string(count));
  return missing;
}

}  // namespace

BatchSummary merge_batches(const std::vector<std::string>& dirs, const std::string& out_dir) {
  BatchMergeOptions o;
  o.dirs = dirs;
  o.out_dir = out_dir;
  return merge_batches(o);
}

namespace {

// The folders of a merge as they are read: their settings (all the same), input hashes and
// results, each line taken once (from the first folder that has it).
class MergeReader {
 public:
  void add(const std::string& dir) {
    const fs::path file = fs::path(dir) / "results.jsonl";
    if (!results::check_readable(file, results::kMaxFileBytes))
      throw InputError(file.string() + ": cannot read file: no results here");
    add_record(dir, read_batch_json(dir));
    files_.push_back(file);
    LineWarnings unmerged(file.string());
    results::read_lines(file, [&](const results::ReadLine& l) {
      if (!l.fault.empty()) return unmerged.add(file.string() + ":" + std::to_string(l.number) + ": " + l.fault +
                                                "; not merged");
      if (!seen_.insert(l.j["id"].get<std::string>()).second) return;
      lines_.push_back({l.j["index"].get<std::size_t>(), files_.size() - 1, l.offset, l.length});
      tally_.add(l.j);
    });
    for (std::string& w : unmerged.all()) warnings_.push_back(std::move(w));
  }
  // The items some batch.json lists that no folder has a line for; counted in their folders.
  json missing_items() {
    json missing = json::array();
    std::set<std::string> counted = seen_;
    for (std::size_t f = 0; f < folders_.size(); ++f) {
      const json listed = records_[f].value("inputs", json::object());  // (held: items() refers to it)
      for (const auto& [id, hash] : listed.items())
        if (counted.insert(id).second) {  // (once, for the first folder that lists it)
          ++folders_[f].lacking;
          missing.push_back(id);
        }
    }
    return missing;
  }
  std::vector<std::string> missing_shards() const { return psoplan::missing_shards(records_); }
  std::string lacking() const { return lacking_text(folders_); }

  const std::vector<std::string>& warnings() const { return warnings_; }
  bool empty() const { return lines_.empty(); }
  // Writes batch.json (with `extra`) and results.jsonl in index order into out_dir.
  BatchSummary write(const std::string& out_dir, const json& extra) {
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (!fs::is_directory(out_dir)) throw OutputError(out_dir + ": cannot create the output folder");
    write_batch_json(out_dir, settings_, inputs_, extra);
    const fs::path results = fs::path(out_dir) / "results.jsonl";
    results::write_sorted(results, files_, std::move(lines_));
    return tally_.summary(results);
  }

 private:
  void add_record(const std::string& dir, const json& record) {
    const std::string record_file = (fs::path(dir) / "batch.json").string();
    if (record.is_null())
      throw InputError(record_file + ": missing, so the settings of " + dir + " are unknown (plan it again)");
    if (settings_.is_null()) {
      settings_ = record["settings"];
      first_record_ = record_file;
    } else if (std::string d = first_difference(settings_, record["settings"]); !d.empty()) {
      throw InputError(record_file + ": planned with other settings than " + first_record_ + ": " + d);
    }
    if (record.contains("inputs")) inputs_.update(record["inputs"]);
    records_.push_back(record);
    folders_.push_back({dir, record.contains("inputs") ? record["inputs"].size() : 0, 0});
  }

  std::vector<fs::path> files_;
  std::vector<LineRef> lines_;
  std::vector<MergedFolder> folders_;
  std::vector<json> records_;
  Tally tally_;
  std::set<std::string> seen_;
  json settings_, inputs_ = json::object();
  std::string first_record_;
  std::vector<std::string> warnings_;
};

}  // namespace

BatchSummary merge_batches(const BatchMergeOptions& o) {
  if (o.dirs.empty()) throw InputError("merge: no batch folders given");
  MergeReader merge;
  for (const std::string& dir : o.dirs) merge.add(dir);
  if (o.on_warning)
    for (const std::string& w : merge.warnings()) o.on_warning(w);
  if (merge.empty())
    throw InputError("merge: no results in " + o.dirs.front() + (o.dirs.size() > 1 ? " ..." : "") +
                     ": every results.jsonl is empty (nothing merged)");
  const json missing = merge.missing_items();
  const std::vector<std::string> shards = merge.missing_shards();
  const bool complete = missing.empty() && shards.empty();
  if (!complete && !o.allow_incomplete) {
    std::string what = merge.lacking();
    if (!shards.empty())
      what += (what.empty() ? "shard " : "; shard ") + shards.front() + (shards.size() > 1 ? " and more" : "") +
              " not given";
    throw InputError("merge: incomplete: " + what + " (complete the batches with --resume, or merge with " +
                     o.allow_incomplete_name + ")");
  }
  json extra = json::object();
  if (!complete) extra["incomplete"] = {{"missing_items", missing}, {"missing_shards", shards}};
  BatchSummary summary = merge.write(o.out_dir, extra);
  summary.missing = missing.size();
  summary.missing_shards = shards.size();
  return summary;
}

}  // namespace psoplan
