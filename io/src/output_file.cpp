#include "psoplan/io/output_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "psoplan/io/errors.h"

namespace psoplan {
namespace {

// PSOPLAN_TEST_WRITE_FAULT=N[:ERRNO]: the step that fails, and as what (0: none).
struct InjectedFault {
  long step = 0;
  int error = ENOSPC;
};

InjectedFault injected_fault() {
  InjectedFault f;
  const char* spec = std::getenv("PSOPLAN_TEST_WRITE_FAULT");
  if (!spec || !*spec) return f;
  char* end = nullptr;
  f.step = std::strtol(spec, &end, 10);
  if (*end == ':') {
    const std::string name = end + 1;
    f.error = name == "EACCES" ? EACCES : name == "EROFS" ? EROFS : name == "EIO" ? EIO : ENOSPC;
  }
  return f;
}

// One output step: false (errno set) when it is the one PSOPLAN_TEST_WRITE_FAULT names.
bool step_allowed() {
  static const InjectedFault fault = injected_fault();
  static std::atomic<long> steps{0};
  if (fault.step <= 0 || ++steps != fault.step) return true;
  errno = fault.error;
  return false;
}

[[noreturn]] void fail(const std::string& name, int error) {
  throw OutputError(name + ": cannot write file: " + std::strerror(error));
}

bool ends_with(const std::string& s, const std::string& end) {
  return s.size() > end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// NAME.tmp.PID, NAME one of the files psoplan writes (.wkt, .svg, .json, .jsonl, .world): the
// PID, else 0.
long temporary_pid(const std::string& file) {
  const std::size_t at = file.rfind(".tmp.");
  if (at == std::string::npos || at == 0) return 0;
  const std::string name = file.substr(0, at);
  if (!ends_with(name, ".wkt") && !ends_with(name, ".svg") && !ends_with(name, ".json") &&
      !ends_with(name, ".jsonl") && !ends_with(name, ".world"))
    return 0;
  const std::string digits = file.substr(at + 5);
  if (digits.empty() || digits.size() > 10 || digits.find_first_not_of("0123456789") != std::string::npos) return 0;
  return std::strtol(digits.c_str(), nullptr, 10);
}

bool process_gone(long pid) { return kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

}  // namespace

std::string temporary_name(const std::string& target) { return target + ".tmp." + std::to_string(getpid()); }

std::size_t remove_stale_temporaries(const std::string& dir) {
  DIR* d = opendir(dir.c_str());
  if (!d) return 0;
  std::vector<std::string> stale;
  while (const dirent* e = readdir(d)) {
    const long pid = temporary_pid(e->d_name);
    if (pid > 0 && (pid == getpid() || process_gone(pid))) stale.push_back(dir + "/" + e->d_name);
  }
  closedir(d);
  std::size_t removed = 0;
  for (const std::string& f : stale) {
    struct stat st {};
    if (lstat(f.c_str(), &st) == 0 && S_ISREG(st.st_mode) && unlink(f.c_str()) == 0) ++removed;
  }
  return removed;
}

OutputFile::OutputFile(const std::string& path, Mode mode, const std::string& name)
    : path_(path), name_(name.empty() ? path : name) {
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (mode == Mode::append ? O_APPEND : O_TRUNC);
  if (!step_allowed()) fail(name_, errno);
  fd_ = ::open(path.c_str(), flags, 0666);
  if (fd_ < 0) fail(name_, errno);
  struct stat st {};
  regular_ = fstat(fd_, &st) == 0 && S_ISREG(st.st_mode);
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
}

void OutputFile::write(std::string_view text) {
  if (!step_allowed()) fail(name_, errno);
  while (!text.empty()) {
    const ssize_t n = ::write(fd_, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(name_, errno);
    if (n == 0) fail(name_, EIO);
    text.remove_prefix(static_cast<std::size_t>(n));
  }
}

void OutputFile::sync() {
  if (!regular_) return;
  if (!step_allowed() || fsync(fd_) != 0) fail(name_, errno);
}

void OutputFile::close() {
  const int fd = fd_;
  fd_ = -1;
  if (!step_allowed()) {
    const int e = errno;
    ::close(fd);
    fail(name_, e);
  }
  if (::close(fd) != 0 && errno != EINTR) fail(name_, errno);
}

void rename_checked(const std::string& from, const std::string& to, const std::string& name) {
  if (!step_allowed() || std::rename(from.c_str(), to.c_str()) != 0) fail(name, errno);
}

void sync_filesystem(const std::string& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail(dir, errno);
  const bool ok = step_allowed() && syncfs(fd) == 0;
  const int e = errno;
  ::close(fd);
  if (!ok) fail(dir, e);
}

void sync_directory(const std::string& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // (a folder we could rename into but not open: nothing more to do)
  const bool ok = step_allowed() && (fsync(fd) == 0 || errno == EINVAL);
  const int e = errno;
  ::close(fd);
  if (!ok) fail(dir, e);
}

}  // namespace psoplan
