/// @file
/// Pure formulas of the integral sliding-mode controller on a first-order rate model
/// (the Nomoto form), shared by the heading and pitch controllers.
///
/// Model (Nomoto, Fossen 2021 §7.2): T ẋ_rate + x_rate = K u + d, with x_rate the
/// rate of the controlled angle, u the command and d a known disturbance rate [rad/s].
/// Tracking error e = ssa(x − x_ref), ė = x_rate − x_ref_rate, integral ∫e.
/// Sliding variable (Fossen 2021, eq. 16.479; Healey & Lienard 1993):
///   s = ė + 2λ e + λ² ∫e  =  x_rate − v_r,   v_r = x_ref_rate − 2λ e − λ² ∫e.
/// Control law: u = (T v̇_r + v_r − d − K_d s − K_σ sw(s/φ)) / K, v̇_r = ẍ_ref − 2λ ė − λ² e,
/// which gives the closed loop T ṡ = −(1 + K_d) s − K_σ sw(s/φ), i.e. s → 0 and then
/// e → 0 (on s = 0, ∫e has a double pole at −λ).
///
/// References:
///  [1] T. I. Fossen, Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd ed., 2021, §16.4.
///  [2] A. J. Healey, D. Lienard, "Multivariable sliding mode control for autonomous diving
///      and steering of unmanned underwater vehicles", IEEE J. Oceanic Eng. 18(3), 1993.
///  [3] J.-J. E. Slotine, W. Li, Applied Nonlinear Control, 1991, §7.2 (boundary layer).
#pragma once

#include <limits>

#include "auvlos/math/saturation.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// Sliding variable s = ė + 2λ e + λ² ∫e [rad/s].
/// @param error_rad e [rad]; @param error_rate_radps ė [rad/s];
/// @param error_integral_rad_s ∫e [rad s]; @param lambda_radps λ > 0 [1/s]
/// @note Fossen 2021, eq. (16.479)
template <class T>
constexpr T slidingVariable(T error_rad, T error_rate_radps, T error_integral_rad_s, T lambda_radps) noexcept {
  return error_rate_radps + T(2) * lambda_radps * error_rad +
         lambda_radps * lambda_radps * error_integral_rad_s;
}

/// Virtual reference rate v_r = x_ref_rate − 2λ e − λ² ∫e [rad/s] (so that s = x_rate − v_r).
template <class T>
constexpr T virtualReferenceRate(T ref_rate_radps, T error_rad, T error_integral_rad_s, T lambda_radps) noexcept {
  return ref_rate_radps - T(2) * lambda_radps * error_rad - lambda_radps * lambda_radps * error_integral_rad_s;
}

/// Virtual reference acceleration v̇_r = ẍ_ref − 2λ ė − λ² e [rad/s²].
template <class T>
constexpr T virtualReferenceAccel(T ref_accel_radps2, T error_rad, T error_rate_radps, T lambda_radps) noexcept {
  return ref_accel_radps2 - T(2) * lambda_radps * error_rate_radps - lambda_radps * lambda_radps * error_rad;
}

/// Gains of the integral SMC on a Nomoto-form model, in the model's positive command sense.
template <class T>
struct NomotoSmcGains {
  T model_gain_1ps{T(1)};             ///< K: steady rate per unit command, > 0 [1/s]
  T model_time_constant_s{T(1)};      ///< T: rate time constant, > 0 [s]
  T lambda_radps{T(0.1)};             ///< λ: bandwidth of the error dynamics, > 0 [1/s]
  T damping_gain{T(0.5)};             ///< K_d: linear gain on s, >= 0 [-]
  T switching_gain_radps{T(0.05)};    ///< K_σ: switching gain, >= 0 [rad/s]
  T boundary_layer_radps{T(0.1)};     ///< φ: boundary-layer thickness, > 0 [rad/s]
  BoundaryLayer shape{BoundaryLayer::kSat};  ///< sat(s/φ) or tanh(s/φ)
};

/// True when every gain is finite and within its documented range.
template <class T>
bool gainsAreValid(const NomotoSmcGains<T>& g) noexcept {
  const auto finite_pos = [](T x) { return x > T(0) && x < std::numeric_limits<T>::infinity(); };
  const auto finite_nonneg = [](T x) { return x >= T(0) && x < std::numeric_limits<T>::infinity(); };
  return finite_pos(g.model_gain_1ps) && finite_pos(g.model_time_constant_s) && finite_pos(g.lambda_radps) &&
         finite_nonneg(g.damping_gain) && finite_nonneg(g.switching_gain_radps) &&
         finite_pos(g.boundary_layer_radps) &&
         (g.shape == BoundaryLayer::kSat || g.shape == BoundaryLayer::kTanh);
}

/// Magnitude of ∂u/∂(∫e) of `nomotoSmcCommand` inside the boundary layer [1/s]:
/// λ² (1 + K_d + K_σ/φ) / K. (u falls as the integral grows.)
template <class T>
constexpr T nomotoSmcIntegralSensitivity(const NomotoSmcGains<T>& g) noexcept {
  return g.lambda_radps * g.lambda_radps *
         (T(1) + g.damping_gain + g.switching_gain_radps / g.boundary_layer_radps) / g.model_gain_1ps;
}

/// The divisions of the SMC law, done once when the gains are set (a controller's update
/// then only multiplies).
template <class T>
struct NomotoSmcConstants {
  T inverse_model_gain_s{T(1)};          ///< 1 / K [s]
  T inverse_boundary_layer_s{T(10)};     ///< 1 / φ [s/rad]
  T integral_sensitivity_1ps{T(0)};      ///< nomotoSmcIntegralSensitivity(g) [1/s]
};

/// The constants of gains `g` (valid: K, φ > 0).
template <class T>
constexpr NomotoSmcConstants<T> nomotoSmcConstants(const NomotoSmcGains<T>& g) noexcept {
  return NomotoSmcConstants<T>{T(1) / g.model_gain_1ps, T(1) / g.boundary_layer_radps,
                               nomotoSmcIntegralSensitivity(g)};
}

/// Unsaturated SMC command u = (T v̇_r + v_r − d − K_d s − K_σ sw(s/φ)) / K [rad], with the
/// divisions of `g` precomputed in `k` (= nomotoSmcConstants(g)).
/// @param virtual_accel_radps2 v̇_r; @param virtual_rate_radps v_r; @param sliding_radps s;
/// @param disturbance_radps known rate disturbance d of the model (T ẋ + x = K u + d) [rad/s]
/// @note Fossen 2021, eq. (16.480) with the disturbance feed-forward added
template <class T>
T nomotoSmcCommand(const NomotoSmcGains<T>& g, const NomotoSmcConstants<T>& k, T virtual_accel_radps2,
                   T virtual_rate_radps, T sliding_radps, T disturbance_radps) noexcept {
  const T robust = g.damping_gain * sliding_radps +
                   g.switching_gain_radps * boundaryLayerShape(sliding_radps * k.inverse_boundary_layer_s, g.shape);
  return (g.model_time_constant_s * virtual_accel_radps2 + virtual_rate_radps - disturbance_radps - robust) *
         k.inverse_model_gain_s;
}

/// The same command from the gains alone (computes their constants first).
template <class T>
T nomotoSmcCommand(const NomotoSmcGains<T>& g, T virtual_accel_radps2, T virtual_rate_radps, T sliding_radps,
                   T disturbance_radps) noexcept {
  return nomotoSmcCommand(g, nomotoSmcConstants(g), virtual_accel_radps2, virtual_rate_radps, sliding_radps,
                          disturbance_radps);
}

}  // namespace auvlos
