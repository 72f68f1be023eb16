/// @file
/// Finite-value checks used at every entry point of the core.
/// (Do not build the core with -ffast-math: it makes these checks meaningless.)
#pragma once

#include <cmath>
#include <type_traits>

#include <Eigen/Core>

namespace auvlos {

/// True when x is neither NaN nor infinite.
template <class T, std::enable_if_t<std::is_floating_point<T>::value, int> = 0>
bool isFinite(T x) noexcept {
  using std::isfinite;
  return isfinite(x);
}

/// True when every coefficient of an Eigen expression is finite.
template <class Derived>
bool isFinite(const Eigen::MatrixBase<Derived>& m) noexcept {
  return m.allFinite();
}

/// True when every argument is finite.
/// Arguments of one floating-point type are tested together: x - x is 0 for a finite x and
/// NaN for an infinite or NaN one, and a sum holding a NaN is NaN, so one sum and one compare
/// test them all (no compare and branch per value; the core's tick checks a dozen values at
/// a time). Other argument lists are tested one by one.
template <class T, class... Rest>
bool allFinite(T first, Rest... rest) noexcept {
  if constexpr (std::is_floating_point<T>::value && std::conjunction<std::is_same<T, Rest>...>::value) {
    // x - x is the test, not a redundant expression (0 x would cost a register for the 0).
    return ((first - first) + ... + (rest - rest)) == T(0);  // NOLINT(misc-redundant-expression)
  } else if constexpr (sizeof...(rest) == 0) {
    return isFinite(first);
  } else {
    return isFinite(first) && allFinite(rest...);
  }
}

}  // namespace auvlos
