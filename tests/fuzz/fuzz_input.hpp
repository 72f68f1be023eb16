/// @file
/// Structured decoding of a fuzzer's byte string, and the invariant check of the fuzz targets.
///
/// `FuzzInput` turns bytes into the values a target feeds the library. Every scalar costs one
/// selector byte that picks how it is made, so the fuzzer can keep a documented default (and
/// reach deep code with accepted parameters), scale it, write a plain number, pick a special
/// value (NaN, +-Inf, +-0, huge, denormal) or give the raw bit pattern:
///
/// | selector | value                                                           | more bytes |
/// |----------|-----------------------------------------------------------------|------------|
/// | 0-63     | the default                                                     | 0          |
/// | 64-127   | default * m / 1024, m an int16 (so x0 ... x32, either sign)     | 2          |
/// | 128-191  | n / 16, n an int16 (about +-2048 in steps of 1/16)              | 2          |
/// | 192-223  | `kSpecial[b % 16]`                                              | 1          |
/// | 224-255  | the raw bits of a T (IEEE 754, little endian)                   | sizeof(T)  |
///
/// Past the end every read returns the default (selector 0, bytes 0), so a short input is a
/// valid one. `tests/fuzz/make_seeds.py` writes seeds in this encoding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>

/// Invariant of a fuzz target: print the condition and where, then trap (a libFuzzer crash,
/// a failing ctest in the corpus replay).
#define AUVLOS_FUZZ_CHECK(cond)                                                            \
  do {                                                                                     \
    if (!(cond)) {                                                                         \
      std::fprintf(stderr, "%s:%d: fuzz invariant violated: %s\n", __FILE__, __LINE__, #cond); \
      __builtin_trap();                                                                    \
    }                                                                                      \
  } while (false)

/// A finding that is not a condition: print it and trap.
#define AUVLOS_FUZZ_FAIL(what)                                                          \
  do {                                                                                  \
    std::fprintf(stderr, "%s:%d: fuzz finding: %s\n", __FILE__, __LINE__, what);      \
    __builtin_trap();                                                                   \
  } while (false)

// Precondition violations inside the core are findings too: route the core's assertion hook
// to the same trap. Include this header before any auvlos header.
#if !defined(AUVLOS_ASSERT)
#define AUVLOS_ASSERT(cond) AUVLOS_FUZZ_CHECK(cond)
#endif

namespace auvlos::fuzz {

/// Reads values from a byte string, front to back.
class FuzzInput {
 public:
  FuzzInput(const std::uint8_t* data, std::size_t size) noexcept : data_(data), size_(size) {}

  [[nodiscard]] bool empty() const noexcept { return pos_ >= size_; }
  [[nodiscard]] std::size_t remaining() const noexcept { return empty() ? 0 : size_ - pos_; }

  /// Next byte, 0 past the end.
  std::uint8_t byte() noexcept { return empty() ? std::uint8_t{0} : data_[pos_++]; }

  /// Next little-endian 16-bit signed integer.
  std::int16_t int16() noexcept {
    const auto lo = static_cast<std::uint16_t>(byte());
    const auto hi = static_cast<std::uint16_t>(byte());
    return static_cast<std::int16_t>(static_cast<std::uint16_t>(lo | (hi << 8U)));
  }

  /// Next scalar in the encoding of the file comment.
  template <class T>
  T scalar(T default_value) noexcept {
    const std::uint8_t selector = byte();
    if (selector < 64) {
      return default_value;
    }
    if (selector < 128) {
      return default_value * T(int16()) / T(1024);
    }
    if (selector < 192) {
      return T(int16()) / T(16);
    }
    if (selector < 224) {
      return special<T>(byte());
    }
    return raw<T>();
  }

  /// An enum value: bytes below 128 map onto the `count` valid values, others pass through
  /// unchanged (mostly out of range, which the library must reject).
  template <class E>
  E enumValue(E default_value, unsigned count) noexcept {
    const std::uint8_t b = byte();
    if (b == 0) {
      return default_value;
    }
    const unsigned v = b < 128 ? static_cast<unsigned>(b) % count : static_cast<unsigned>(b);
    return static_cast<E>(v);
  }

  /// An int: the default for a selector below 64, else an int16 times `scale`.
  int integer(int default_value, int scale) noexcept {
    const std::uint8_t selector = byte();
    return selector < 64 ? default_value : int{int16()} * scale;
  }

  /// A count in [0, max]: the default for selector 0, else the next byte pair modulo max + 1.
  std::size_t count(std::size_t default_value, std::size_t max) noexcept {
    const std::uint8_t selector = byte();
    if (selector < 64) {
      return default_value;
    }
    return static_cast<std::size_t>(static_cast<std::uint16_t>(int16())) % (max + 1);
  }

 private:
  template <class T>
  static T special(std::uint8_t index) noexcept {
    using L = std::numeric_limits<T>;
    const T table[16] = {L::quiet_NaN(), L::infinity(),   -L::infinity(), T(0),
                         -T(0),          L::max(),        L::lowest(),    L::denorm_min(),
                         L::min(),       T(1e30),         T(-1e30),       L::epsilon(),
                         T(1e-30),       T(-1e-30),       T(1),           T(-1)};
    return table[index % 16U];
  }

  template <class T>
  T raw() noexcept {
    unsigned char bytes[sizeof(T)] = {};
    for (unsigned char& b : bytes) {
      b = byte();
    }
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }

  const std::uint8_t* data_;  ///< the input
  std::size_t size_;          ///< its length [bytes]
  std::size_t pos_{0};        ///< next byte to read
};

}  // namespace auvlos::fuzz
