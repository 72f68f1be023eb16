/// @file
/// The LOS steering laws, one axis at a time, as small pure functions.
///
/// References: [1] seed eq. (10a), (10b); [2] Breivik & Fossen (2005); [3] Børhaug, Pavlov &
/// Pettersen (2008), "Integral LOS control for path following of underactuated marine surface
/// vessels in the presence of constant ocean currents", CDC; [4] Caharija et al. (2016),
/// IEEE TCST; [5] Fossen (2023), "An adaptive line-of-sight (ALOS) guidance law for path
/// following of aircraft and marine craft", IEEE TCST; [6] Fossen & Aguiar (2024), Automatica.
///
/// Every law returns a correction angle c for one axis with error e and look-ahead D:
///   plain     c = atan(e / D)
///   integral  c = atan((e + kappa e_int) / D),   d/dt e_int = D e / (D^2 + (e + kappa e_int)^2)
///   adaptive  c = c_hat + atan(e / D),           d/dt c_hat = Proj(c_hat, gamma D e / sqrt(D^2 + e^2))
/// The horizontal command is psi_d = ssa(pi_h - c_h) with e = y_e (starboard of the path ->
/// turn to port); the vertical command is theta_d = sat(pi_v + c_v) with e = z_e (below the
/// path -> nose up). With the adaptive law c_hat_h is the crab angle beta_hat and c_hat_v the
/// vertical crab angle alpha_hat of [6].
#pragma once

#include <cmath>
#include <cstdint>

#include "auvlos/guidance/projection.hpp"
#include "auvlos/math/angles.hpp"
#include "auvlos/math/saturation.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// Steering law of one axis (horizontal or vertical).
enum class LosLaw : std::uint8_t {
  kPlain,     ///< proportional LOS, seed eq. (10a)/(10b)
  kIntegral,  ///< integral LOS (ILOS) [3], [4]
  kAdaptive,  ///< adaptive LOS (ALOS) with a projected crab-angle estimate [5], [6]
};

/// How the vertical look-ahead is formed.
enum class VerticalMode : std::uint8_t {
  kCoupled,    ///< D_v,eff = sqrt(y_e^2 + D_v^2), seed eq. (10b)
  kDecoupled,  ///< D_v,eff = D_v (Fossen 2021, §12.4)
};

/// Thickness eps of the smooth projection band: the estimate is free up to M / sqrt(1 + eps).
template <class T>
inline constexpr T kProjectionThickness = T(0.1);

/// Parameters of one axis's law.
///
/// Default gains: a critically damped error loop at the default speed U = 1.3 m/s and
/// look-ahead D = 10 m (LosParams). Linearised about the path (small e, a constant cross flow
/// v_c), the error dynamics of the laws above [3], [5] are
///   ILOS: de/dt = -(U/D)(e + kappa e_int) + v_c,  de_int/dt = e / D
///         -> s^2 + (U/D) s + U kappa / D^2 = 0,  damping zeta = sqrt(U / kappa) / 2,
///   ALOS: de/dt = -(U/D) e + U (c - c_hat),        dc_hat/dt = gamma e
///         -> s^2 + (U/D) s + U gamma = 0,          damping zeta = sqrt(U / gamma) / (2 D),
/// so zeta = 1 gives kappa = U / 4 = 0.325 m/s and gamma = U / (4 D^2) = 3.25e-3 1/(m s);
/// rounded down to 0.3 and 3e-3 (zeta = 1.04, natural period 2 pi D / sqrt(U kappa) = 110 s).
/// Both settle on the crab angle and remove the steady error that plain LOS keeps,
/// D tan(asin(v_c / U)). Fossen & Aguiar's REMUS 100 example (gamma = 1e-3, D = 20 m, design
/// speed 2 m/s, the MSS toolbox) is the same rule at zeta = 1.1. A longer look-ahead or a
/// slower leg lowers zeta (less damped, still stable: both loops are stable for any gain > 0).
template <class T>
struct LosAxisLaw {
  LosLaw law{LosLaw::kPlain};  ///< which law
  T integral_gain{T(0.3)};     ///< kappa of ILOS, >= 0 [m/s]; 0 flies as plain LOS
  T adaptive_gain{T(0.003)};   ///< gamma of ALOS, >= 0 [1/(m s)]; 0 flies as plain LOS
  T crab_bound_rad{T(0.5)};    ///< M, bound of the ALOS estimate, > 0 [rad]
};

/// Internal state of one axis's law.
template <class T>
struct LosAxisState {
  T integral_s{T(0)};  ///< e_int of ILOS; kappa e_int is in m, so e_int is in [s]
  T crab_rad{T(0)};    ///< c_hat of ALOS (beta_hat or alpha_hat) [rad]
};

/// Plain LOS correction atan(e / D). Precondition: lookahead_m > 0.
/// @param error_m path-frame error of the axis [m]
/// @return correction [rad], in (-pi/2, pi/2)
template <class T>
T plainLosAngle(T error_m, T lookahead_m) noexcept {
  using std::atan2;
  return atan2(error_m, lookahead_m);
}

/// ILOS correction atan((e + kappa e_int) / D).
template <class T>
T integralLosAngle(T error_m, T integral_s, T lookahead_m, T integral_gain) noexcept {
  using std::atan2;
  return atan2(error_m + integral_gain * integral_s, lookahead_m);
}

/// ILOS integrator rate D e / (D^2 + (e + kappa e_int)^2) [1].
/// @note Børhaug et al. (2008); its magnitude never exceeds |e| / D, so e_int grows slowly.
template <class T>
T integralLosRate(T error_m, T integral_s, T lookahead_m, T integral_gain) noexcept {
  const T shifted = error_m + integral_gain * integral_s;
  return lookahead_m * error_m / (lookahead_m * lookahead_m + shifted * shifted);
}

/// ALOS correction c_hat + atan(e / D).
template <class T>
T adaptiveLosAngle(T error_m, T crab_rad, T lookahead_m) noexcept {
  return crab_rad + plainLosAngle(error_m, lookahead_m);
}

/// Unprojected ALOS update law gamma D e / sqrt(D^2 + e^2) [rad/s].
/// @note Fossen (2023); Fossen & Aguiar (2024), one such law per axis.
template <class T>
T adaptiveLosRate(T error_m, T lookahead_m, T adaptive_gain) noexcept {
  using std::sqrt;
  return adaptive_gain * lookahead_m * error_m / sqrt(lookahead_m * lookahead_m + error_m * error_m);
}

/// Effective vertical look-ahead D_v,eff [m] for a vertical mode.
template <class T>
T verticalLookahead(VerticalMode mode, T cross_track_m, T lookahead_v_m) noexcept {
  using std::sqrt;
  return mode == VerticalMode::kCoupled
             ? sqrt(cross_track_m * cross_track_m + lookahead_v_m * lookahead_v_m)
             : lookahead_v_m;
}

/// Correction angle of one axis for the current state (the command uses the current estimate).
template <class T>
T axisCorrection(const LosAxisLaw<T>& law, const LosAxisState<T>& state, T error_m,
                 T lookahead_m) noexcept {
  switch (law.law) {
    case LosLaw::kIntegral:
      return integralLosAngle(error_m, state.integral_s, lookahead_m, law.integral_gain);
    case LosLaw::kAdaptive: return adaptiveLosAngle(error_m, state.crab_rad, lookahead_m);
    case LosLaw::kPlain: break;
  }
  return plainLosAngle(error_m, lookahead_m);
}

/// State of one axis one forward-Euler step of dt later. Plain LOS has no state.
/// Precondition: dt_s > 0, lookahead_m > 0.
template <class T>
LosAxisState<T> advanceAxis(const LosAxisLaw<T>& law, const LosAxisState<T>& state, T error_m,
                            T lookahead_m, T dt_s) noexcept {
  LosAxisState<T> next = state;
  switch (law.law) {
    case LosLaw::kIntegral:
      next.integral_s += dt_s * integralLosRate(error_m, state.integral_s, lookahead_m, law.integral_gain);
      break;
    case LosLaw::kAdaptive:
      next.crab_rad = projectedEulerStep(state.crab_rad, adaptiveLosRate(error_m, lookahead_m, law.adaptive_gain),
                                         dt_s, law.crab_bound_rad, kProjectionThickness<T>);
      break;
    case LosLaw::kPlain: break;
  }
  return next;
}

/// Heading command psi_d = ssa(pi_h - c_h) [rad], in [-pi, pi).
/// @note seed eq. (10a) with the path azimuth added (Breivik & Fossen 2005).
template <class T>
T headingCommand(T azimuth_rad, T correction_rad) noexcept {
  return ssa(azimuth_rad - correction_rad);
}

/// Pitch command theta_d = sat(pi_v + c_v, theta_max) [rad], > 0 nose up.
/// @note seed eq. (10b) with the path elevation added; sign: below the path -> nose up.
template <class T>
T pitchCommand(T elevation_rad, T correction_rad, T max_pitch_rad) noexcept {
  return saturate(elevation_rad + correction_rad, max_pitch_rad);
}

}  // namespace auvlos
