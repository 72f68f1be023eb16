/// @file
/// Host side of the host-vs-target comparison: parse table lines (common/table_format.hpp)
/// and compare them within a tolerance in ULP. Host-only code (std::string, std::vector).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace auvlos::firmware {

/// One parsed row line: index, segment, status and the column values as double.
struct ParsedRow {
  std::size_t index{0};            // row index
  unsigned segment{0};             // active segment
  unsigned status{0};              // Status value
  std::vector<double> values;      // column values, widened exactly to double
  std::vector<std::int64_t> ulp_keys;  // monotonic integer keys for the ULP distance
};

/// Monotonic integer key of a float or double bit pattern: adjacent representable values
/// differ by 1, +0 and -0 share a key.
inline std::int64_t ulpKey(std::uint64_t bits, bool is_float) {
  if (is_float) {
    const auto b = static_cast<std::uint32_t>(bits);
    const auto magnitude = static_cast<std::int64_t>(b & 0x7FFFFFFFu);
    return (b & 0x80000000u) != 0u ? -magnitude : magnitude;
  }
  const auto magnitude = static_cast<std::int64_t>(bits & 0x7FFFFFFFFFFFFFFFull);
  return (bits & 0x8000000000000000ull) != 0u ? -magnitude : magnitude;
}

inline double bitsToDouble(std::uint64_t bits, bool is_float) {
  if (is_float) {
    const auto b = static_cast<std::uint32_t>(bits);
    float f = 0.0F;
    std::memcpy(&f, &b, sizeof f);
    return static_cast<double>(f);
  }
  double d = 0.0;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

/// Parse a `row ...` line. @return false when the line is not a well-formed row
inline bool parseRow(const std::string& line, bool is_float, ParsedRow& row) {
  std::istringstream in(line);
  std::string tag;
  if (!(in >> tag) || tag != "row" || !(in >> row.index >> row.segment >> row.status)) {
    return false;
  }
  row.values.clear();
  row.ulp_keys.clear();
  const std::size_t digits = is_float ? 8 : 16;
  std::string hex;
  while (in >> hex) {
    if (hex.size() != digits || hex.find_first_not_of("0123456789abcdef") != std::string::npos) {
      return false;
    }
    const std::uint64_t bits = std::stoull(hex, nullptr, 16);
    row.values.push_back(bitsToDouble(bits, is_float));
    row.ulp_keys.push_back(ulpKey(bits, is_float));
  }
  return !row.values.empty();
}

/// Tolerance of the comparison: a distance in units in the last place of the scalar, the same
/// for every value whatever its magnitude (no absolute or relative floor: near zero a float's
/// ulp is tiny, and a floor would hide any difference there).
struct Tolerance {
  std::int64_t max_ulps{0};  // accepted distance in units in the last place
};

/// Distance of two values in ULP (both NaN: 0; one NaN: max).
inline std::int64_t ulpDistance(std::int64_t key_a, double a, std::int64_t key_b, double b) {
  if (std::isnan(a) || std::isnan(b)) {
    return (std::isnan(a) && std::isnan(b)) ? 0 : std::numeric_limits<std::int64_t>::max();
  }
  return key_a > key_b ? key_a - key_b : key_b - key_a;
}

/// True when two values are at most tol.max_ulps apart.
inline bool withinTolerance(std::int64_t key_a, double a, std::int64_t key_b, double b,
                            const Tolerance& tol) {
  if (!std::isfinite(a) || !std::isfinite(b)) {
    return (std::isnan(a) && std::isnan(b)) || a == b;  // non-finite: exactly the same only
  }
  return ulpDistance(key_a, a, key_b, b) <= tol.max_ulps;
}

}  // namespace auvlos::firmware
