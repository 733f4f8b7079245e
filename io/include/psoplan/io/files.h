#pragma once
#include <string>

namespace psoplan {

// The whole file; throws InputError("<path>: cannot read file") when missing or unreadable.
std::string read_text_file(const std::string& path);

// Writes to a temporary file next to `path` and renames it over `path`, so readers never see a
// half-written file. "-" writes to standard output. Throws OutputError.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace psoplan
