/// @file
/// Text format of the comparison table, written identically by the target test image and
/// the host table program. One line per table row:
///   row <index> <segment> <status> <hex bits of each output column...>
/// Values are the exact bit patterns of the scalar (8 hex digits for float, 16 for double),
/// so no floating-point printing is involved and the target needs no stdio.
/// No heap, no stdio: the caller hands the finished line to its own output.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "common/gnc_config.hpp"

namespace auvlos::firmware {

/// Names of the output columns, in the order they are written.
inline constexpr const char* kTableColumns[] = {
    "rudder_rad",    "stern_plane_rad", "propeller_rpm",    "heading_cmd_rad",
    "pitch_cmd_rad", "cross_track_m",   "vertical_track_m", "lyapunov"};
inline constexpr std::size_t kTableColumnCount = sizeof(kTableColumns) / sizeof(kTableColumns[0]);

/// Longest line formatRow can produce, with its newline and terminator.
inline constexpr std::size_t kTableLineCapacity = 256;

/// Small append-only text buffer over caller-provided storage (truncates, never overflows).
class LineBuffer {
 public:
  LineBuffer(char* storage, std::size_t capacity) noexcept : data_(storage), capacity_(capacity) {
    data_[0] = '\0';
  }
  void put(char c) noexcept {
    if (size_ + 1 < capacity_) {
      data_[size_++] = c;
      data_[size_] = '\0';
    }
  }
  void put(const char* text) noexcept {
    for (; *text != '\0'; ++text) {
      put(*text);
    }
  }
  void putUnsigned(std::uint64_t value) noexcept {
    char digits[21];
    std::size_t n = 0;
    do {
      digits[n++] = static_cast<char>('0' + value % 10u);
      value /= 10u;
    } while (value != 0u);
    while (n > 0) {
      put(digits[--n]);
    }
  }
  void putHex(std::uint64_t value, int digits) noexcept {
    for (int shift = 4 * (digits - 1); shift >= 0; shift -= 4) {
      put("0123456789abcdef"[(value >> shift) & 0xFu]);
    }
  }
  [[nodiscard]] const char* c_str() const noexcept { return data_; }

 private:
  char* data_;             // storage, always terminated
  std::size_t capacity_;   // storage size [chars]
  std::size_t size_{0};    // characters written
};

/// Bit pattern of a float or double, widened to 64 bits.
template <class T>
std::uint64_t scalarBits(T value) noexcept {
  if constexpr (sizeof(T) == 4) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
  } else {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
  }
}

/// The header line: `table scalar=<float|double> rows=<n> cols=<m>`.
template <class T>
void formatHeader(LineBuffer& line, std::size_t rows) noexcept {
  line.put("table scalar=");
  line.put(sizeof(T) == 4 ? "float" : "double");
  line.put(" rows=");
  line.putUnsigned(rows);
  line.put(" cols=");
  line.putUnsigned(kTableColumnCount);
  line.put('\n');
}

/// One row line of the table.
template <class T>
void formatRow(LineBuffer& line, std::size_t index, const MissionOutput<T>& out) noexcept {
  const LosOutput<T>& g = out.guidance;
  const ActuatorCommand<T>& c = out.command;
  const T values[kTableColumnCount] = {c.rudder_rad,     c.stern_plane_rad,  c.rpm,
                                       g.heading_rad,    g.pitch_rad,        g.cross_track_m,
                                       g.vertical_track_m, g.lyapunov};
  line.put("row ");
  line.putUnsigned(index);
  line.put(' ');
  line.putUnsigned(g.segment);
  line.put(' ');
  line.putUnsigned(static_cast<std::uint64_t>(out.status));
  for (const T v : values) {
    line.put(' ');
    line.putHex(scalarBits(v), 2 * static_cast<int>(sizeof(T)));
  }
  line.put('\n');
}

}  // namespace auvlos::firmware
