#include "batch_record.h"

#include <set>

#include "psoplan/io/errors.h"
#include "psoplan/io/files.h"
#include "results_lines.h"

namespace psoplan::results {
namespace fs = std::filesystem;
using nlohmann::json;

// "parameters.seed: 1 there, 2 here" for the first setting that differs, or "".
std::string first_difference(const json& there, const json& here, const std::string& prefix) {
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
  if (!check_readable(file, kMaxRecordBytes)) return nullptr;
  json j = json::parse(read_text_file(file.string()), nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("settings") || !j["settings"].is_object() ||
      (j.contains("inputs") && !j["inputs"].is_object()))
    throw InputError(file.string() + ": not a batch record (expected an object with \"settings\" and \"inputs\")");
  return j;
}

// batch.json: the settings, each item's input hash, and (a batch's, not a merge's) its shard.
void write_batch_json(const fs::path& dir, const json& settings, const json& inputs, const json& extra) {
  json record{{"settings", settings}, {"inputs", inputs}};
  record.update(extra);
  write_files_atomically({{(dir / "batch.json").string(), record.dump(2) + "\n"}});
}

}  // namespace psoplan::results
