#pragma once
// Internal to io: telling JSON from WKT by its first character.
#include <string>

namespace psoplan {

// True when the first non-blank character opens a JSON object or array.
bool starts_like_json(const std::string& text);

}  // namespace psoplan
