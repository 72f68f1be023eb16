/// @file
/// Angle wrapping. ssa = "smallest signed angle" (Fossen 2021, §2.2.4).
#pragma once

#include <cmath>

#include "auvlos/types.hpp"

namespace auvlos {

namespace detail {

/// The general case of `ssa`: an angle outside [-pi, pi) folded back into it.
template <class T>
T ssaFold(T angle_rad) noexcept {
  using std::floor;
  constexpr T kTwoPi = T(2) * kPi<T>;
  T wrapped = angle_rad - kTwoPi * floor((angle_rad + kPi<T>) / kTwoPi);
  // Rounding can land exactly on +pi (or a hair outside); fold it back into the interval.
  if (wrapped >= kPi<T>) {
    wrapped -= kTwoPi;
  }
  if (wrapped < -kPi<T>) {
    wrapped = -kPi<T>;
  }
  return wrapped;
}

}  // namespace detail

/// Wrap an angle to [-pi, pi).
/// @param angle_rad any finite angle [rad]
/// @return the equivalent angle in [-pi, pi) [rad]; NaN stays NaN (callers check finiteness)
template <class T>
inline T ssa(T angle_rad) noexcept {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");
  // Fast path, small enough to inline at every call: most angles are already wrapped, and
  // the general formula (detail::ssaFold) returns them unchanged.
  if (angle_rad >= -kPi<T> && angle_rad < kPi<T>) {
    return angle_rad;
  }
  return detail::ssaFold(angle_rad);
}

}  // namespace auvlos
