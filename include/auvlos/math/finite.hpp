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
template <class T, class... Rest>
bool allFinite(T first, Rest... rest) noexcept {
  if constexpr (sizeof...(rest) == 0) {
    return isFinite(first);
  } else {
    return isFinite(first) && allFinite(rest...);
  }
}

}  // namespace auvlos
