#pragma once
#include <string>
#include <utility>
#include <vector>

namespace psoplan {

// The whole file, without a leading UTF-8 byte order mark; throws InputError("<path>: cannot
// read file") when missing or unreadable.
std::string read_text_file(const std::string& path);

// Writes every (path, content): first each to a temporary file next to its target, then, when
// all succeeded, renames them over their targets, so a failure leaves no file half-written and
// none of the requested files changed. "-" is standard output; a symlink is followed (its target
// is replaced); a FIFO or device is written directly. Throws OutputError.
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace psoplan
