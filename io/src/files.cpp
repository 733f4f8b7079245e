#include "psoplan/io/files.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <sys/stat.h>

#include "psoplan/io/errors.h"
#include "psoplan/io/output_file.h"
#include "psoplan/io/same_file.h"

namespace psoplan {

std::string read_text_file(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw InputError(path + ": cannot read file: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": cannot read file: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read file: " + std::strerror(errno));
  std::string text;
  if (S_ISREG(st.st_mode)) {  // one read of the known size (a stream copy is several times slower)
    text.resize(static_cast<std::size_t>(st.st_size));
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (in.bad()) throw InputError(path + ": cannot read file: read error");
    if (in.peek() != std::ifstream::traits_type::eof()) {  // it grew meanwhile: the rest too
      std::ostringstream rest;
      rest << in.rdbuf();
      text += rest.str();
    }
  } else {  // a pipe or device: no size to go by
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad()) throw InputError(path + ": cannot read file: read error");
    text = s.str();
  }
  // a UTF-8 byte order mark (spreadsheets write one) is not part of the text
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
  return text;
}

namespace {

struct Pending {
  std::string target, temporary, content;
  bool direct = false;  // stdout, FIFO or device: no rename possible
};

[[noreturn]] void fail(const std::string& path, int e) {
  throw OutputError(path + ": cannot write file: " + std::strerror(e));
}

Pending plan_write(const std::string& path, std::string content) {
  Pending p{path, "", std::move(content)};
  if (path == "-") return p.direct = true, p;
  std::error_code ec;
  std::filesystem::path target(path);
  if (std::filesystem::is_symlink(target, ec)) target = std::filesystem::weakly_canonical(target, ec);
  auto st = std::filesystem::status(target, ec);
  if (std::filesystem::exists(st) && std::filesystem::is_directory(st)) fail(path, EISDIR);
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) return p.direct = true, p;
  p.target = target.string();
  p.temporary = temporary_name(p.target);
  return p;
}

}  // namespace

bool same_file(const std::string& a, const std::string& b) {
  if (a == "-" || b == "-") return a == b;
  std::error_code ec, ec2;
  if (std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec2)) {
    const bool same = std::filesystem::equivalent(a, b, ec);
    if (!ec) return same;
  }
  auto normal = [](const std::string& p) {
    std::error_code e;
    std::filesystem::path absolute = std::filesystem::absolute(p, e).lexically_normal();
    // a link to a file not written yet is still its target
    for (int hops = 0; hops < 40 && std::filesystem::is_symlink(absolute, e); ++hops) {
      const std::filesystem::path t = std::filesystem::read_symlink(absolute, e);
      absolute = (t.is_absolute() ? t : absolute.parent_path() / t).lexically_normal();
    }
    std::filesystem::path c = std::filesystem::weakly_canonical(absolute, e);  // links followed
    return e ? absolute : c.lexically_normal();
  };
  return normal(a) == normal(b);
}

void check_output_paths(const std::vector<std::pair<std::string, std::string>>& outputs,
                        const std::vector<std::string>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const auto& [flag, path] = outputs[i];
    if (path.empty()) continue;
    for (const std::string& input : inputs)
      if (!input.empty() && same_file(path, input))
        throw InputError(flag + " " + path + ": names the input " + input + " (it would be overwritten)");
    for (std::size_t j = 0; j < i; ++j)
      if (!outputs[j].second.empty() && same_file(path, outputs[j].second))
        throw InputError(outputs[j].first + " " + outputs[j].second + " and " + flag + " " + path +
                         " name the same file");
  }
}

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
  write_files_atomically(files, FileSync::each);
}

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files, FileSync sync) {
  for (std::size_t i = 0; i < files.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (same_file(files[i].first, files[j].first))
        throw OutputError(files[i].first + ": cannot write file: named twice (as " + files[j].first + ")");
  std::vector<Pending> pending;
  for (const auto& [path, content] : files) pending.push_back(plan_write(path, content));
  auto discard = [&] {
    for (const Pending& p : pending)
      if (!p.direct) std::remove(p.temporary.c_str());
  };
  try {
    // each temporary file written, flushed to the disk and closed, every step checked
    for (const Pending& p : pending) {
      if (p.direct) continue;
      OutputFile f(p.temporary, OutputFile::Mode::truncate, p.target);
      f.write(p.content);
      if (sync == FileSync::each) f.sync();
      f.close();
    }
    for (const Pending& p : pending) {
      if (!p.direct) continue;
      if (p.target == "-") {
        std::cout << p.content << std::flush;
        if (!std::cout) throw OutputError("-: cannot write to standard output");
        continue;
      }
      OutputFile f(p.target, OutputFile::Mode::truncate);
      f.write(p.content);
      f.close();
    }
    std::set<std::string> folders;
    for (const Pending& p : pending) {
      if (p.direct) continue;
      rename_checked(p.temporary, p.target, p.target);
      folders.insert(std::filesystem::path(p.target).parent_path().string());
    }
    if (sync == FileSync::each)
      for (const std::string& folder : folders) sync_directory(folder);  // the renames themselves kept
  } catch (const OutputError&) {
    discard();
    throw;
  }
}

}  // namespace psoplan
