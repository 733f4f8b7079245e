#pragma once
// FNV-1a, 64 bits: the project's one hash, for change detection and fingerprints of inputs
// (batch --resume, prepared worlds). Not for adversarial input.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace psoplan {

class Fnv1a64 {
 public:
  void add_bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 0x100000001b3ULL;
  }
  void add_text(std::string_view text) { add_bytes(text.data(), text.size()); }
  // A number's bytes in host order (a double bit for bit).
  template <class T>
  void add_value(T v) {
    add_bytes(&v, sizeof v);
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

}  // namespace psoplan
