#pragma once
// Internal to io (and the batch engine): output files written through checked POSIX calls.
// Every open, write, fsync, syncfs, close and rename is checked; the first failure is an OutputError
// "<name>: cannot write file: <the OS error>" (e.g. "No space left on device").
//
// For tests: PSOPLAN_TEST_WRITE_FAULT=N[:ERRNO] makes the Nth of these steps in the process
// (counted from 1) fail as the OS would with ERRNO (ENOSPC, the default; EACCES, EROFS, EIO).
// See docs/development.md.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace psoplan {

// The temporary file next to `target` that an atomic write renames over it: TARGET.tmp.PID.
std::string temporary_name(const std::string& target);
// Removes the temporary files a killed psoplan left in `dir`: regular files named NAME.tmp.PID,
// NAME ending in .wkt, .svg, .json, .jsonl or .world, whose process PID is gone (or is this
// one: a PID reused). Returns how many were removed.
std::size_t remove_stale_temporaries(const std::string& dir);

class OutputFile {
 public:
  enum class Mode { truncate, append };
  // `name` names the file in messages (the target of a temporary file, say).
  OutputFile(const std::string& path, Mode mode, const std::string& name = "");
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();  // closes without a check when close() was not called (after a failure)

  void write(std::string_view text);
  void sync();   // fsync (a FIFO or device, which cannot be synced, is left alone)
  void close();  // checked
  const std::string& name() const { return name_; }

 private:
  std::string path_, name_;
  int fd_ = -1;
  bool regular_ = true;
};

// write_files_atomically (files.h) with each temporary file synced before its rename and the
// folders after (each), or neither (later, a sync_filesystem for many files at once).
enum class FileSync { each, later };
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files, FileSync sync);

// syncfs(2) of the file system that holds `dir`: every file written there so far on the disk,
// their renames too; checked (a step of PSOPLAN_TEST_WRITE_FAULT).
void sync_filesystem(const std::string& dir);

// rename(2), checked (a step of PSOPLAN_TEST_WRITE_FAULT); `name` names it in messages.
void rename_checked(const std::string& from, const std::string& to, const std::string& name);
// fsync of a folder, so that files renamed into it stay there after a crash.
void sync_directory(const std::string& dir);

}  // namespace psoplan
