// Fuzz target: the library's API in memory (World, make_circle / make_polygon, solve, validate)
// fed raw doubles, every bit pattern (NaN payloads, infinities, subnormals, -0.0): a bad number
// must be bad input and a fine one must get an answer (tests/api_numbers.h); a broken property
// or an unexpected exception is a bug (trap).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <vector>

#include "api_numbers.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<double> numbers(size / sizeof(double));
  if (!numbers.empty()) std::memcpy(numbers.data(), data, numbers.size() * sizeof(double));
  psoplan::test::NumberFeed feed(numbers.data(), numbers.size());
  try {
    if (!psoplan::test::drive_api(feed).empty()) __builtin_trap();
  } catch (const std::exception&) {
    __builtin_trap();
  }
  return 0;
}
