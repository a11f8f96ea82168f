#pragma once
// A reader over the fuzzer's bytes that never fails: past the end it yields zeros. Numbers are
// drawn so that the special values (0, -0, NaN, +-inf, denormals, huge) and scaled Table 1
// values come up often, not only once in 2^64 raw bit patterns.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace flatarm::fuzz {

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }

  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v = (v << 8) | byte();
    return v;
  }

  /// A double: raw bits, a special value, or `typical` scaled by a power of two (signed).
  double number(double typical) {
    const std::uint8_t kind = byte();
    switch (kind % 8) {
      case 0: {
        const std::uint64_t bits = u64();
        double v = 0;
        std::memcpy(&v, &bits, sizeof v);
        return v;
      }
      case 1: return special(byte());
      case 2: return -typical * std::ldexp(1.0, static_cast<int>(byte() % 64) - 32);
      default: return typical * std::ldexp(1.0, static_cast<int>(byte() % 16) - 8);
    }
  }

  static double special(std::uint8_t which) {
    using L = std::numeric_limits<double>;
    switch (which % 12) {
      case 0: return 0.0;
      case 1: return -0.0;
      case 2: return L::quiet_NaN();
      case 3: return L::infinity();
      case 4: return -L::infinity();
      case 5: return L::denorm_min();
      case 6: return L::max();
      case 7: return L::lowest();
      case 8: return L::epsilon();
      case 9: return static_cast<double>(std::numeric_limits<float>::max()) * 2;
      case 10: return 1e-300;
      default: return 1.0;
    }
  }

  bool empty() const { return pos_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_{0};
};

/// Aborts with a message: the fuzzer records the input as a crash.
[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "fuzz invariant violated: %s\n", what);
  std::abort();
}

}  // namespace flatarm::fuzz
