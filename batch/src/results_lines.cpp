#include "results_lines.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>

#include "psoplan/geometry/fnv1a.h"
#include "psoplan/io/errors.h"
#include "psoplan/io/files.h"
#include "psoplan/io/output_file.h"

namespace psoplan::results {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::string_view kSealKey = ",\"line_hash\":\"";
constexpr std::size_t kHashChars = 8 + 16;  // "fnv1a64:" and the digits

std::uint64_t seal_of(std::string_view unsealed_without_brace) {
  Fnv1a64 h;
  h.add_text(unsealed_without_brace);
  h.add_text("}");
  return h.value();
}

const char* kind_of(const fs::file_status& st) {
  switch (st.type()) {
    case fs::file_type::directory: return "a folder";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::socket: return "a socket";
    default: return "not a file";
  }
}

bool plain_file_name(const json& v) {
  if (!v.is_string()) return false;
  const std::string& s = v.get_ref<const std::string&>();
  return !s.empty() && s != "." && s != ".." && s.find('/') == std::string::npos && s.find('\0') == std::string::npos;
}

// The fault of the fields resume and merge read, and of the files a line names ("" when none).
std::string schema_fault(const json& j) {
  static const char* const statuses[] = {"ok", "no_path", "not_found", "bad_input", "timeout", "internal_error"};
  if (!j.is_object()) return "not a JSON object";
  if (!j.contains("id") || !j["id"].is_string() || j["id"].get_ref<const std::string&>().empty())
    return "id: expected a non-empty string";
  if (!j.contains("index") || !j["index"].is_number_unsigned()) return "index: expected a whole number >= 0";
  if (!j.contains("status") || !j["status"].is_string() ||
      std::none_of(std::begin(statuses), std::end(statuses), [&](const char* s) { return j["status"] == s; }))
    return "status: expected one of ok, no_path, not_found, bad_input, timeout, internal_error";
  if (!j.contains("input_hash") || !j["input_hash"].is_string()) return "input_hash: expected a string";
  for (const char* key : {"time_ms", "gap"})
    if (j.contains(key) && !j[key].is_number() && !j[key].is_null()) return std::string(key) + ": expected a number";
  if (j.contains("files")) {
    if (!j["files"].is_object()) return "files: expected an object";
    for (const auto& [name, record] : j["files"].items()) {
      if (!plain_file_name(json(name))) return "files: " + json(name).dump() + " is not a file name of the folder";
      if (!record.is_object() || !record.contains("bytes") || !record["bytes"].is_number_unsigned() ||
          !record.contains("hash") || !record["hash"].is_string())
        return "files." + name + ": expected {\"bytes\": N, \"hash\": \"fnv1a64:...\"}";
    }
  }
  for (const char* key : {"wkt", "svg"}) {
    if (!j.contains(key)) continue;
    if (!plain_file_name(j[key])) return std::string(key) + ": expected a file name of the folder";
    if (!j.contains("files") || !j["files"].contains(j[key].get<std::string>()))
      return std::string(key) + ": " + j[key].dump() + " has no record in files";
  }
  return "";
}

}  // namespace

std::string sealed_line(json j) {
  if (j.is_object()) j.erase("line_hash");
  std::string text = j.dump(-1, ' ', false, json::error_handler_t::replace);
  text.pop_back();  // the closing brace: the seal goes before it
  const std::uint64_t h = seal_of(text);
  return text + std::string(kSealKey) + hex_hash(h) + "\"}\n";
}

std::string line_fault(std::string_view text, json& parsed) {
  const std::size_t tail = kSealKey.size() + kHashChars + 2;  // ,"line_hash":"fnv1a64:…"}
  const std::size_t at = text.size() >= tail ? text.size() - tail : std::string_view::npos;
  parsed = json::parse(text, nullptr, false);
  if (parsed.is_discarded()) return "not a JSON line";
  if (at == std::string_view::npos || text.substr(at, kSealKey.size()) != kSealKey || text.substr(text.size() - 2) != "\"}")
    return "no line_hash at its end (not written by this psoplan, or edited)";
  const std::string_view recorded = text.substr(at + kSealKey.size(), kHashChars);
  if (recorded != hex_hash(seal_of(text.substr(0, at))))
    return "line_hash mismatch (the line was changed after it was written)";
  return schema_fault(parsed);
}

bool check_readable(const fs::path& file, std::uint64_t limit) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (!fs::exists(st)) return false;
  if (!fs::is_regular_file(st))
    throw InputError(file.string() + ": not a regular file (" + kind_of(st) + "); only regular files are read back");
  const std::uint64_t size = fs::file_size(file, ec);
  if (ec) throw InputError(file.string() + ": cannot read file: " + ec.message());
  if (size > limit)
    throw InputError(file.string() + ": " + std::to_string(size) + " bytes, more than the " + std::to_string(limit) +
                     " a batch file may hold");
  return true;
}

void read_lines(const fs::path& file, const std::function<void(const ReadLine&)>& take) {
  if (!check_readable(file, kMaxFileBytes)) return;
  std::unique_ptr<FILE, int (*)(FILE*)> in(std::fopen(file.c_str(), "rb"), &std::fclose);
  if (!in) throw InputError(file.string() + ": cannot read file");
  ReadLine line;
  std::string text;
  std::uint64_t start = 0, count = 0;  // the current line: where it starts, its bytes so far
  auto emit = [&](bool complete) {
    ++line.number;
    line.offset = start;
    line.length = static_cast<std::size_t>(count);
    line.j = nullptr;
    if (count > kMaxLineBytes) line.fault = "longer than " + std::to_string(kMaxLineBytes) + " bytes";
    else if (!complete) line.fault = "torn (no newline at its end: the batch was stopped while writing it)";
    else line.fault = line_fault(text, line.j);
    take(line);
    start += count + 1;
    count = 0;
    text.clear();
  };
  std::vector<char> buffer(1 << 20);
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), in.get())) > 0;) {
    for (std::size_t from = 0; from < n;) {
      const void* newline = std::memchr(buffer.data() + from, '\n', n - from);
      const std::size_t to = newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - buffer.data()) : n;
      count += to - from;
      if (count <= kMaxLineBytes) text.append(buffer.data() + from, to - from);
      else if (!text.empty()) text = std::string();  // an over-long line is not kept
      from = to + (newline ? 1 : 0);
      if (newline) emit(true);
    }
  }
  if (std::ferror(in.get())) throw InputError(file.string() + ": cannot read file: read error");
  if (count > 0) emit(false);
}

std::vector<LineRef> write_sorted(const fs::path& file, std::vector<json> lines) {
  auto index = [](const json& j) { return j["index"].get<std::size_t>(); };
  std::stable_sort(lines.begin(), lines.end(), [&](const json& a, const json& b) { return index(a) < index(b); });
  std::string content;
  std::vector<LineRef> refs;
  for (const json& j : lines) {
    const std::string line = sealed_line(j);
    refs.push_back({index(j), 0, content.size(), line.size() - 1});
    content += line;
  }
  write_files_atomically({{file.string(), content}});
  return refs;
}

void write_sorted(const fs::path& target, const std::vector<fs::path>& sources, std::vector<LineRef> refs) {
  std::stable_sort(refs.begin(), refs.end(), [](const LineRef& a, const LineRef& b) { return a.index < b.index; });
  const std::string temporary = temporary_name(target.string());
  try {
    OutputFile out(temporary, OutputFile::Mode::truncate, target.string());
    std::vector<std::ifstream> in;
    for (const fs::path& f : sources) in.emplace_back(f, std::ios::binary);
    std::string line;
    for (const LineRef& r : refs) {
      line.resize(r.length + 1);
      in[r.file].clear();
      in[r.file].seekg(static_cast<std::streamoff>(r.offset));
      in[r.file].read(line.data(), static_cast<std::streamsize>(r.length));
      if (!in[r.file]) throw OutputError(sources[r.file].string() + ": cannot read back a result line");
      line.back() = '\n';
      out.write(line);
    }
    out.sync();
    out.close();
    rename_checked(temporary, target.string(), target.string());
    sync_directory(target.parent_path().string());
  } catch (const OutputError&) {
    std::remove(temporary.c_str());
    throw;
  }
}

std::string hex_hash(std::uint64_t h) {
  char b[32];
  std::snprintf(b, sizeof b, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return b;
}

std::string content_hash(std::string_view bytes) {
  Fnv1a64 h;
  h.add_text(bytes);
  return hex_hash(h.value());
}

json file_record(std::string_view content) { return {{"bytes", content.size()}, {"hash", content_hash(content)}}; }

std::string file_fault(const fs::path& file, const json& record) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (!fs::exists(st)) return "missing";
  if (!fs::is_regular_file(st)) return std::string("not a regular file (") + kind_of(st) + ")";
  const std::uint64_t size = fs::file_size(file, ec), want = record["bytes"].get<std::uint64_t>();
  if (ec) return "cannot be read: " + ec.message();
  if (size != want) return "is " + std::to_string(size) + " bytes, the line says " + std::to_string(want);
  std::ifstream in(file, std::ios::binary);
  Fnv1a64 h;
  std::vector<char> buffer(1 << 16);
  while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0)
    h.add_bytes(buffer.data(), static_cast<std::size_t>(in.gcount()));
  if (in.bad()) return "cannot be read";
  if (hex_hash(h.value()) != record["hash"].get<std::string>()) return "differs from the line's hash (changed since)";
  return "";
}

}  // namespace psoplan::results
