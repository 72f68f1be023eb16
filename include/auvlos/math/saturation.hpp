/// @file
/// Saturation and the boundary-layer switching functions of sliding-mode control
/// (Slotine & Li 1991, §7.2; Fossen 2021, §16.4).
#pragma once

#include <cmath>

#include "auvlos/types.hpp"

namespace auvlos {

/// Clamp x to [lo, hi]. Precondition: lo <= hi.
template <class T>
constexpr T clamp(T x, T lo, T hi) noexcept {
  return x < lo ? lo : (x > hi ? hi : x);
}

/// Clamp x to [-limit, limit]. Precondition: limit >= 0.
template <class T>
constexpr T saturate(T x, T limit) noexcept {
  return clamp(x, -limit, limit);
}

/// Unit saturation sat(x) = clamp(x, -1, 1).
template <class T>
constexpr T sat(T x) noexcept {
  return clamp(x, T(-1), T(1));
}

/// Boundary-layer shapes replacing sign(s) in sliding-mode control.
enum class BoundaryLayer : unsigned char {
  kSat,   ///< sat(s / phi): linear inside the layer, +-1 outside
  kTanh,  ///< tanh(s / phi): smooth everywhere
};

/// The boundary layer's shape at x = s / phi: sat(x) or tanh(x), in [-1, 1].
template <class T>
T boundaryLayerShape(T x, BoundaryLayer shape) noexcept {
  using std::tanh;
  return shape == BoundaryLayer::kTanh ? tanh(x) : sat(x);
}

/// Continuous approximation of sign(s) with boundary-layer thickness phi > 0.
/// @param s sliding variable [its own unit]
/// @param phi boundary-layer thickness, same unit as s, > 0
/// @return a value in [-1, 1]
template <class T>
T switching(T s, T phi, BoundaryLayer shape) noexcept {
  return boundaryLayerShape(s / phi, shape);
}

}  // namespace auvlos
