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
// Two files in `files` naming one target are an OutputError (their temporary files would collide).
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

// A usage check before anything is computed: `outputs` (flag, path; empty paths skipped) must
// name different files, none of them one of `inputs`. Throws InputError, e.g.
// "--svg same.out and --wkt same.out name the same file".
void check_output_paths(const std::vector<std::pair<std::string, std::string>>& outputs,
                        const std::vector<std::string>& inputs);

}  // namespace psoplan
