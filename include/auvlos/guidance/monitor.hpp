/// @file
/// Convergence and divergence monitors of LOS guidance.
///
/// Lyapunov function of the path-normal error, V_e = 1/2 (y_e^2 + z_e^2) (seed eq. (9); the
/// along-track error is not penalised in path following). With a kinematic vehicle flying
/// at u_d > 0 along the coupled LOS commands, dV_e/dt <= 0 on every straight segment.
///
/// Divergence monitor, in the spirit of the mission-abort checks of fielded AUV software
/// (a "cross-track error too large and not closing" check and a "no progress" timeout), made
/// phase-aware so that it never aborts a vehicle the Lyapunov function says is converging.
#pragma once

#include <cmath>
#include <cstdint>

#include "auvlos/types.hpp"

namespace auvlos {

/// V_e = 1/2 (y_e^2 + z_e^2) [m^2].
template <class T>
constexpr T lyapunovValue(T cross_track_m, T vertical_track_m) noexcept {
  return T(0.5) * (cross_track_m * cross_track_m + vertical_track_m * vertical_track_m);
}

/// Which checks of the divergence monitor apply (see DivergenceMonitor).
enum class MonitorPhase : std::uint8_t {
  kApproach,   ///< the leg is not captured yet: only approach progress is checked
  kTransient,  ///< the first transient_time_s after a switch: approach progress only
  kTracking,   ///< captured: track error and progress
};

/// Limits of the divergence monitor.
template <class T>
struct DivergenceLimits {
  T max_track_error_m{T(25)};    ///< limit on |e| = sqrt(y_e^2 + z_e^2); also the capture bound, > 0 [m]
  T track_error_time_s{T(30)};   ///< window over which a large |e| must decrease, >= 0 [s]
  T min_progress_mps{T(0.05)};   ///< least mean rate of progress x_e - |e| over a window, >= 0 [m/s]
  T progress_time_s{T(60)};      ///< progress window once captured, >= 0 [s]
  /// Progress window before capture and after a switch, >= 0 [s]. Default: a vehicle heading
  /// straight away from its leg turns 180 deg in 60 s at the 3 deg/s heading reference rate,
  /// drifting up to 2 turning radii (2 x 21 m, docs/simulator.md) further off, and needs
  /// 42 m / 1.3 m/s = 32 s to come back: about 100 s before it gains; 150 s leaves margin.
  T approach_time_s{T(150)};
  /// Length of the post-switch transient phase, >= 0 [s]. Default: the 180 deg turn of a
  /// U-turn at the 3 deg/s heading reference rate.
  T transient_time_s{T(60)};
};

/// State of the divergence monitor on the active leg.
template <class T>
struct DivergenceTimers {
  MonitorPhase phase{MonitorPhase::kApproach};  ///< checks that apply
  T leg_time_s{T(0)};            ///< time on the active leg [s]
  bool in_window{false};         ///< a track-error window is open (|e| above the limit)
  T track_error_s{T(0)};         ///< time in the current track-error window [s]
  T window_error_m{T(0)};        ///< |e| at the start of that window [m]
  T stalled_s{T(0)};             ///< time since the progress measure last gained [s]
  T mark_progress_m{T(0)};       ///< x_e - |e| when it last gained [m]
};

/// Divergence monitor, as a pure step function on the path-frame errors of the active leg.
///
/// LOS is uniformly globally asymptotically stable for a vehicle that holds its heading and
/// speed commands (seed eq. (9)-(10): dV_e/dt <= 0 on a straight leg), so the monitor only
/// flags what that argument excludes, and never a vehicle whose V_e is falling:
/// - Track error (phase kTracking): |e| above max_track_error_m and **not decreased** over a
///   window of track_error_time_s (the window restarts at the current |e| whenever it has
///   decreased). Detects, within track_error_time_s of |e| crossing the limit, a vehicle
///   pushed off by a current faster than it can crab against.
/// - Progress (every phase): the progress measure P = x_e - |e| (along-track distance minus
///   distance to the leg) must gain min_progress_mps x window within each window (window =
///   progress_time_s when tracking, approach_time_s before capture and after a switch). A
///   converging vehicle gains either by closing on the leg or by advancing along it; a vehicle
///   circling on a stuck rudder or a fin sign error (which drives the rudder to its limit)
///   gains nothing over a turn: flagged within one window after its last gain, and a
///   stationary one too (the stall check).
/// Phases: kApproach from the start of a leg until capture (within max_track_error_m of the
/// leg as a segment: sqrt(|e|^2 + min(x_e, 0)^2), so a start behind w_k approaches); after
/// a switch kTransient for transient_time_s (the turn onto the new leg, whose overshoot is the
/// vehicle's turning circle, not divergence), then kApproach until capture; then kTracking.
/// Comparing over windows, not tick-to-tick rates, keeps navigation noise from resetting or
/// triggering the checks.
template <class T>
DivergenceTimers<T> monitorStep(const DivergenceLimits<T>& lim, const DivergenceTimers<T>& prev, bool new_leg,
                                bool after_switch, T along_track_m, T error_m, T dt_s) noexcept {
  DivergenceTimers<T> t = prev;
  const T progress_m = along_track_m - error_m;
  if (new_leg) {
    t = DivergenceTimers<T>{};
    t.phase = after_switch ? MonitorPhase::kTransient : MonitorPhase::kApproach;
    t.mark_progress_m = progress_m;
  } else {
    t.leg_time_s += dt_s;
  }
  if (t.phase == MonitorPhase::kTransient && t.leg_time_s >= lim.transient_time_s) {
    t.phase = MonitorPhase::kApproach;
  }
  // Capture: within max_track_error_m of the leg as a segment, so a vehicle on the extension
  // of the leg behind its start is still approaching.
  using std::sqrt;
  const T behind_m = along_track_m < T(0) ? along_track_m : T(0);
  if (t.phase == MonitorPhase::kApproach &&
      sqrt(error_m * error_m + behind_m * behind_m) <= lim.max_track_error_m) {
    t.phase = MonitorPhase::kTracking;
    t.stalled_s = T(0);
    t.mark_progress_m = progress_m;
  }
  const bool tracking = t.phase == MonitorPhase::kTracking;
  // Track error: a window starts when |e| exceeds the limit; decreased over it: restart.
  if (!tracking || error_m <= lim.max_track_error_m) {
    t.in_window = false;
    t.track_error_s = T(0);
  } else if (!t.in_window || (t.track_error_s >= lim.track_error_time_s && error_m < t.window_error_m)) {
    t.in_window = true;
    t.track_error_s = T(0);
    t.window_error_m = error_m;
  } else {
    t.track_error_s += dt_s;
  }
  // Progress: gained enough since the mark -> new mark.
  const T window_s = tracking ? lim.progress_time_s : lim.approach_time_s;
  if (!new_leg) {
    if (progress_m - t.mark_progress_m >= lim.min_progress_mps * window_s) {
      t.mark_progress_m = progress_m;
      t.stalled_s = T(0);
    } else {
      t.stalled_s += dt_s;
    }
  }
  return t;
}

/// The track-error flag of a monitor state: a window as long as the limit with |e| not below
/// where it started.
template <class T>
constexpr bool trackErrorFlag(const DivergenceLimits<T>& lim, const DivergenceTimers<T>& t, T error_m) noexcept {
  return t.in_window && t.track_error_s >= lim.track_error_time_s && error_m >= t.window_error_m;
}

/// The stall flag of a monitor state: no gain of progress for longer than the phase's window.
template <class T>
constexpr bool stallFlag(const DivergenceLimits<T>& lim, const DivergenceTimers<T>& t) noexcept {
  return t.stalled_s > (t.phase == MonitorPhase::kTracking ? lim.progress_time_s : lim.approach_time_s);
}

}  // namespace auvlos
