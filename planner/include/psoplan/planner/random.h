#pragma once
#include <cstdint>
#include <random>

namespace psoplan {

// Every random choice flows from one seed. The conversion to [0, 1) is written out so the
// sequence is the same with any standard library.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + uniform() * (hi - lo); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace psoplan
