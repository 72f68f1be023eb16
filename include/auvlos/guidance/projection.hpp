/// @file
/// Smooth parameter projection for the adaptive LOS estimates.
///
/// References: [1] Pomet & Praly (1992), "Adaptive nonlinear regulation: estimation from the
/// Lyapunov equation", IEEE TAC; [2] Lavretsky & Gibson (2011), "Projection operator in
/// adaptive systems", arXiv:1112.4232; [3] Fossen & Aguiar (2024), ALOS with Proj(.).
///
/// Scalar form used here, for an estimate theta with bound M > 0 and thickness eps in (0, 1]:
///   f(theta) = ((1 + eps) theta^2 - M^2) / (eps M^2)   (f <= 0 inside |theta| <= M/sqrt(1+eps),
///                                                      f = 1 on |theta| = M)
///   Proj(theta, y) = y (1 - f(theta))  if f(theta) > 0 and y theta > 0  (pushing outwards)
///                  = y                 otherwise.
/// Proj is Lipschitz in theta (no switching jump, unlike freezing the estimate), leaves every
/// inward rate untouched, and scales an outward rate to zero at |theta| = M, so in continuous
/// time |theta(0)| <= M implies |theta(t)| <= M.
#pragma once

#include "auvlos/math/saturation.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// Projected rate of an estimate.
/// @param estimate current estimate theta [any unit u]
/// @param rate unprojected update law y [u/s]
/// @param bound M > 0 [u]
/// @param thickness eps in (0, 1], width of the transition band [1]
/// @return Proj(theta, y) [u/s]
/// Precondition: bound > 0, 0 < thickness <= 1.
template <class T>
T smoothProjection(T estimate, T rate, T bound, T thickness) noexcept {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");
  const T bound_sq = bound * bound;
  const T f = ((T(1) + thickness) * estimate * estimate - bound_sq) / (thickness * bound_sq);
  if (f > T(0) && rate * estimate > T(0)) {
    return rate * (T(1) - f);
  }
  return rate;
}

/// One forward-Euler step of the projected update law: theta + dt Proj(theta, y), then kept in
/// [-M, M]. In continuous time the projection alone keeps the bound; the final clamp only
/// removes the O(dt^2) overshoot a large Euler step can make inside the transition band.
/// @param dt_s step [s], > 0
/// @return the advanced estimate, |result| <= bound [u]
template <class T>
T projectedEulerStep(T estimate, T rate, T dt_s, T bound, T thickness) noexcept {
  return saturate(estimate + dt_s * smoothProjection(estimate, rate, bound, thickness), bound);
}

}  // namespace auvlos
