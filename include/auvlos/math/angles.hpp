/// @file
/// Angle wrapping. ssa = "smallest signed angle" (Fossen 2021, §2.2.4).
#pragma once

#include <cmath>

#include "auvlos/types.hpp"

namespace auvlos {

/// Wrap an angle to [-pi, pi).
/// @param angle_rad any finite angle [rad]
/// @return the equivalent angle in [-pi, pi) [rad]; NaN stays NaN (callers check finiteness)
template <class T>
T ssa(T angle_rad) noexcept {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");
  using std::floor;
  constexpr T kTwoPi = T(2) * kPi<T>;
  // Fast path: most angles are already wrapped, and the general formula returns them unchanged.
  if (angle_rad >= -kPi<T> && angle_rad < kPi<T>) {
    return angle_rad;
  }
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

}  // namespace auvlos
