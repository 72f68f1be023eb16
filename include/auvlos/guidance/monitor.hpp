/// @file
/// Convergence and divergence monitors of LOS guidance.
///
/// Lyapunov function of the path-normal error, V_e = 1/2 (y_e^2 + z_e^2) (seed eq. (9); the
/// along-track error is not penalised in path following). With a kinematic vehicle flying
/// at u_d > 0 along the coupled LOS commands, dV_e/dt <= 0 on every straight segment.
///
/// Divergence monitor, in the spirit of the mission-abort checks of fielded AUV software
/// (e.g. a "cross-track error too large for too long" and a "no progress" timeout): a
/// condition must hold continuously for longer than its time before its flag is raised.
#pragma once

#include "auvlos/types.hpp"

namespace auvlos {

/// V_e = 1/2 (y_e^2 + z_e^2) [m^2].
template <class T>
constexpr T lyapunovValue(T cross_track_m, T vertical_track_m) noexcept {
  return T(0.5) * (cross_track_m * cross_track_m + vertical_track_m * vertical_track_m);
}

/// Limits of the divergence monitor.
template <class T>
struct DivergenceLimits {
  T max_track_error_m{T(25)};    ///< limit on sqrt(y_e^2 + z_e^2), > 0 [m]
  T track_error_time_s{T(30)};   ///< time above the limit before the flag, >= 0 [s]
  T min_progress_mps{T(0.05)};   ///< along-track speed below which the leg is stalled, >= 0 [m/s]
  T progress_time_s{T(60)};      ///< time stalled before the flag, >= 0 [s]
};

/// Persistence timers of the divergence monitor.
template <class T>
struct DivergenceTimers {
  T track_error_s{T(0)};  ///< time the track error has been above its limit [s]
  T stalled_s{T(0)};      ///< time the along-track speed has been below its minimum [s]
};

/// Time a condition has held: grows by dt while it holds, back to zero when it does not.
template <class T>
constexpr T persistence(bool condition, T timer_s, T dt_s) noexcept {
  return condition ? timer_s + dt_s : T(0);
}

/// True when the track error sqrt(2 V_e) is above its limit.
template <class T>
constexpr bool trackErrorAbove(T lyapunov_m2, T max_track_error_m) noexcept {
  return T(2) * lyapunov_m2 > max_track_error_m * max_track_error_m;
}

}  // namespace auvlos
