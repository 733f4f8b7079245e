#pragma once
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace psoplan {

// The 64-bit Mersenne twister, MT19937-64: the same sequence as std::mt19937_64 from the same
// seed (a test compares them), written out because the swarm draws ~10^7 numbers a plan and the
// standard library's twist branches on a random bit (a misprediction every other word). Here the
// twist is branch-free and the tempering runs once per block of 312 words, in a loop the
// compiler can vectorise.
class MersenneTwister64 {
 public:
  static constexpr std::size_t kWords = 312;
  explicit MersenneTwister64(std::uint64_t seed) {
    state_[0] = seed;
    for (std::size_t i = 1; i < kWords; ++i)
      state_[i] = 6364136223846793005ull * (state_[i - 1] ^ (state_[i - 1] >> 62)) + i;
  }
  // The next block of kWords tempered outputs, in the order std::mt19937_64 gives them.
  const std::array<std::uint64_t, kWords>& next_block() {
    twist();
    for (std::size_t i = 0; i < kWords; ++i) block_[i] = temper(state_[i]);
    return block_;
  }

 private:
  static constexpr std::size_t kShift = 156;
  static constexpr std::uint64_t kMatrix = 0xb5026f5aa96619e9ull, kUpper = ~0ull << 31, kLower = ~kUpper;
  static std::uint64_t mix(std::uint64_t upper, std::uint64_t lower, std::uint64_t far) {
    const std::uint64_t y = (upper & kUpper) | (lower & kLower);
    return far ^ (y >> 1) ^ ((0 - (y & 1)) & kMatrix);
  }
  void twist() {
    std::size_t i = 0;
    for (; i < kWords - kShift; ++i) state_[i] = mix(state_[i], state_[i + 1], state_[i + kShift]);
    for (; i < kWords - 1; ++i) state_[i] = mix(state_[i], state_[i + 1], state_[i + kShift - kWords]);
    state_[kWords - 1] = mix(state_[kWords - 1], state_[0], state_[kShift - 1]);
  }
  static std::uint64_t temper(std::uint64_t x) {
    x ^= (x >> 29) & 0x5555555555555555ull;
    x ^= (x << 17) & 0x71d67fffeda60000ull;
    x ^= (x << 37) & 0xfff7eee000000000ull;
    return x ^ (x >> 43);
  }
  std::array<std::uint64_t, kWords> state_{}, block_{};
};

// Every random choice flows from one seed. The conversion to [0, 1) is written out so the
// sequence is the same with any standard library.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  std::uint64_t next() {
    if (used_ == MersenneTwister64::kWords) refill();
    return block_[used_++];
  }
  double uniform() { return to_unit(next()); }
  // (w >> 11) * 2^-53, in steps a vector unit has (SSE2 has no 64-bit integer to double
  // conversion): the low 52 bits through the 2^52 exponent trick, the top bit as 0.5. Every
  // step is exact; a test compares it with the plain conversion.
  static double to_unit(std::uint64_t w) {
    const std::uint64_t low = ((w >> 11) & 0xfffffffffffffull) | 0x4330000000000000ull;
    const std::uint64_t half = (0 - (w >> 63)) & 0x3fe0000000000000ull;
    double l, h;
    std::memcpy(&l, &low, sizeof l);
    std::memcpy(&h, &half, sizeof h);
    return (l - 0x1p52) * 0x1p-53 + h;
  }
  double uniform(double lo, double hi) { return lo + uniform() * (hi - lo); }
  // out[0 .. count) = the next count uniform() values, in order.
  void fill(double* out, std::size_t count) {
    while (count > 0) {
      if (used_ == MersenneTwister64::kWords) refill();
      const std::size_t take = std::min(count, MersenneTwister64::kWords - used_);
      for (std::size_t i = 0; i < take; ++i) out[i] = to_unit(block_[used_ + i]);
      out += take, count -= take, used_ += take;
    }
  }

 private:
  void refill() {
    block_ = engine_.next_block().data();
    used_ = 0;
  }
  MersenneTwister64 engine_;
  const std::uint64_t* block_ = nullptr;
  std::size_t used_ = MersenneTwister64::kWords;
};

}  // namespace psoplan
