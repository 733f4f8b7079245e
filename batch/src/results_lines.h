#pragma once
// Internal to the batch engine: the lines of results.jsonl, sealed as they are written and
// checked as --resume and merge read them back.
//
// A line is one JSON object (keys sorted, as nlohmann dumps them) ending in
// ,"line_hash":"fnv1a64:<16 hex digits>"} : FNV-1a 64 of the line's bytes without that member
// (the same text ending in "}"). Any byte changed since (a coordinate, a renamed key) fails it.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace psoplan::results {

// The most results.jsonl may hold (a 2,000-query batch writes ~130 MB), and one line.
inline constexpr std::uint64_t kMaxFileBytes = std::uint64_t{16} << 30;
inline constexpr std::size_t kMaxLineBytes = std::size_t{256} << 20;
// batch.json holds each item's input hash: ~80 bytes an item.
inline constexpr std::uint64_t kMaxRecordBytes = std::uint64_t{1} << 30;

// `j` (without any line_hash it had) as one sealed line, newline included.
std::string sealed_line(nlohmann::json j);

// What is wrong with a line read back ("" when nothing): not JSON, not sealed or sealed for other
// bytes, or a field of the wrong type. `parsed` is the line when it is right.
std::string line_fault(std::string_view text, nlohmann::json& parsed);

// Throws InputError unless `file` is a regular file (links followed) of at most `limit` bytes
// ("out/results.jsonl: not a regular file (a character device)"); false when it does not exist.
bool check_readable(const std::filesystem::path& file, std::uint64_t limit);

// One line of a results file as read: its number (from 1), where it starts, its bytes (without
// the newline), and its fault: "" or why it cannot be a result (torn, too long, line_fault).
struct ReadLine {
  std::size_t number = 0;
  std::uint64_t offset = 0;
  std::size_t length = 0;
  nlohmann::json j;
  std::string fault;
};
// Calls take(line) for each line of `file` (check_readable first; nothing when it is missing),
// one line in memory at a time.
void read_lines(const std::filesystem::path& file, const std::function<void(const ReadLine&)>& take);

// Where one results.jsonl line is: its item's index, the file (of a list), its bytes there.
struct LineRef {
  std::size_t index = 0, file = 0;
  std::uint64_t offset = 0;
  std::size_t length = 0;  // without the newline
};

// The lines (sealed again: their index may have changed) in index order (stable) as `file`,
// written atomically; where each went.
std::vector<LineRef> write_sorted(const std::filesystem::path& file, std::vector<nlohmann::json> lines);
// The lines, in index order (stable), into `target` through a temporary file renamed over it:
// copied from their files, so memory holds one line at a time. A source may be the target.
void write_sorted(const std::filesystem::path& target, const std::vector<std::filesystem::path>& sources,
                  std::vector<LineRef> refs);

// An FNV-1a 64 value as "fnv1a64:<16 hex digits>" (line seals, file records, input hashes).
std::string hex_hash(std::uint64_t h);
// FNV-1a 64 of bytes, as hex_hash writes it.
std::string content_hash(std::string_view bytes);
// An output file's record in its item's line: {"bytes": N, "hash": content_hash}.
nlohmann::json file_record(std::string_view content);
// "" when `file` holds what `record` says, else why not ("missing", "is 10 bytes, the line says 12").
std::string file_fault(const std::filesystem::path& file, const nlohmann::json& record);

}  // namespace psoplan::results
