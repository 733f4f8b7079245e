#pragma once
// Numbers in messages and summaries as the JSON reports write them: the shortest decimal that
// reads back as the same double ("0.1", "2e+100", "9.999999999999998"), never a fixed number of
// digits that hides the difference between two doubles or overflows a buffer.
#include <charconv>
#include <string>

namespace psoplan {

inline std::string shortest_text(double v) {
  char b[32];  // the longest shortest form, "-2.2250738585072014e-308", has 24 characters
  const std::to_chars_result r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

}  // namespace psoplan
