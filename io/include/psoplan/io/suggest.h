#pragma once
// "Did you mean ...?" for a misspelt field, flag or subcommand.
#include <string>
#include <vector>

namespace psoplan {

// The candidate closest to `word` (edit distance, case-insensitive), or "" when none is close
// enough to be a likely misspelling: at most 2 edits (1 for words of up to 4 letters), or one
// name containing the other (e.g. "radius" and "robot_radius").
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

// " (did you mean \"x\"?)" or "" (the quote character is `quote`).
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates,
                         const std::string& quote = "\"");

}  // namespace psoplan
