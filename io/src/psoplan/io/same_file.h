#pragma once
// Internal to io (and the batch engine): whether two paths name one file.
#include <string>

namespace psoplan {

// True when a and b name one file: the same existing file (links followed), or the same path
// once made absolute and normalised. "-" (standard output) is only itself.
bool same_file(const std::string& a, const std::string& b);

}  // namespace psoplan
