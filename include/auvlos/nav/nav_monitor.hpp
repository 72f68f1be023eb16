/// @file
/// Navigation-health check in front of the guidance-and-control tick: flags a non-finite
/// sample, a stale (dropped or frozen) position and a position jump, and says what the tick
/// should do with the sample. Pure, allocation-free; float and double.
///
/// Checks, per sample k with time step dt since sample k-1:
/// - non-finite: any field of the navigation state is NaN/inf -> NavAction::kHold (the tick
///   holds its last valid command; nothing else advances).
/// - stale: the position has not moved by more than `still_tolerance_m` since the last new
///   fix while the vehicle's surge says it should (|u| >= `min_moving_speed_mps`). A navigation
///   filter that drops updates or a stuck position sensor looks like this. From the first
///   repeated fix the position is dead-reckoned from the last fix with the live heading,
///   pitch and surge (p += R_z(psi) R_y(theta) [u, 0, 0]^T dt; Fossen 2021, eq. 2.19 kinematics
///   with v = w = 0) -> NavAction::kDeadReckon; the health turns NavHealth::kStale once the fix
///   is older than `stale_time_s` (a short hiccup is not reported).
/// - jump: the fix moved farther from the last accepted position than the vehicle can travel,
///   |p - p_acc| > `max_speed_mps` * age + `jump_margin_m` (age: time since p_acc) ->
///   NavHealth::kJump, NavAction::kDeadReckon. The jumped fix becomes a candidate track; when
///   `confirm_samples` fixes in a row are consistent with each other (each within max speed
///   of the previous candidate), the new track is accepted (NavHealth::kJumpAccepted, the
///   sample is used and the guidance re-captures from there). Why accept rather than reject
///   for ever: a persistent jump is typically a navigation filter correcting itself (a new
///   acoustic or GNSS fix); rejecting it would leave the vehicle on a drifting dead-reckoned
///   position. A single outlier is rejected, since the next fix is consistent with the old
///   track again.
#pragma once

#include <cmath>
#include <cstdint>

#include "auvlos/math/finite.hpp"
#include "auvlos/nav/nav_state.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// Limits of the navigation-health check.
template <class T>
struct NavMonitorParams {
  T max_speed_mps{T(3)};            ///< fastest credible ground speed, > 0 [m/s]
  T jump_margin_m{T(2)};            ///< position noise allowed on top of max speed * age, >= 0 [m]
  T still_tolerance_m{T(1e-4)};     ///< a fix within this of the last fix is not new, >= 0 [m]
  T min_moving_speed_mps{T(0.1)};   ///< below this surge a still position is not stale, >= 0 [m/s]
  T stale_time_s{T(1)};             ///< a fix older than this is reported stale, > 0 [s]
  std::uint16_t confirm_samples{10};  ///< consistent fixes that accept a jumped track, >= 1
};

/// Health of one navigation sample.
enum class NavHealth : std::uint8_t {
  kOk,            ///< a new, plausible fix
  kNonFinite,     ///< a NaN/inf field
  kStale,         ///< no new fix for longer than stale_time_s (dropped or frozen updates)
  kJump,          ///< the fix jumped farther than the vehicle can travel; not used yet
  kJumpAccepted,  ///< a jumped track was confirmed and is used from this sample on
};

/// What the tick does with the sample.
enum class NavAction : std::uint8_t {
  kUse,         ///< feed the sample as it is
  kDeadReckon,  ///< feed the sample with its position replaced by `NavCheck::nav.pos_ned`
  kHold,        ///< do not run the tick: hold the last valid command
};

/// Short, stable name of a health value (for logs).
constexpr const char* toString(NavHealth h) noexcept {
  switch (h) {
    case NavHealth::kOk: return "ok";
    case NavHealth::kNonFinite: return "non_finite";
    case NavHealth::kStale: return "stale";
    case NavHealth::kJump: return "jump";
    case NavHealth::kJumpAccepted: return "jump_accepted";
  }
  return "unknown";
}

/// Short, stable name of an action (for logs).
constexpr const char* toString(NavAction a) noexcept {
  switch (a) {
    case NavAction::kUse: return "use";
    case NavAction::kDeadReckon: return "dead_reckon";
    case NavAction::kHold: return "hold";
  }
  return "unknown";
}

/// Result of one check.
template <class T>
struct NavCheck {
  NavHealth health{NavHealth::kOk};   ///< what was found
  NavAction action{NavAction::kUse};  ///< what the tick should do
  NavState<T> nav{};                  ///< the state to feed (kUse, kDeadReckon); last good one on kHold
  T fix_age_s{T(0)};                  ///< time since the last accepted new fix [s]
  Status status{Status::kNotInitialized};  ///< kOk, kNonFiniteInput (sample or dt), kInvalidParameter (dt <= 0)
};

/// Navigation-health check (see the file comment).
/// Invariant: `nav` of every returned check is finite.
template <class T>
class NavMonitor {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");

 public:
  /// Validate and take the limits; on error nothing changes.
  /// @return kOk, kNonFiniteInput or kInvalidParameter
  [[nodiscard]] Status setParams(const NavMonitorParams<T>& p) noexcept {
    if (!allFinite(p.max_speed_mps, p.jump_margin_m, p.still_tolerance_m, p.min_moving_speed_mps, p.stale_time_s)) {
      return Status::kNonFiniteInput;
    }
    const bool ok = p.max_speed_mps > T(0) && p.jump_margin_m >= T(0) && p.still_tolerance_m >= T(0) &&
                    p.min_moving_speed_mps >= T(0) && p.stale_time_s > T(0) && p.confirm_samples >= 1;
    if (!ok) {
      return Status::kInvalidParameter;
    }
    params_ = p;
    return Status::kOk;
  }

  /// Forget the history; the next finite sample is accepted as it is.
  void reset() noexcept {
    has_fix_ = false;
    candidate_count_ = 0;
    fix_age_s_ = T(0);
  }

  /// Check one sample.
  /// @param sample the navigation state as delivered
  /// @param dt_s time since the previous sample, > 0 [s] (ignored for the first one)
  NavCheck<T> update(const NavState<T>& sample, T dt_s) noexcept {
    // Each outcome is built in its return statement (no default-filled check overwritten).
    const T age_s = fix_age_s_;
    if (!isFinite(sample) || !isFinite(dt_s)) {
      return NavCheck<T>{NavHealth::kNonFinite, NavAction::kHold, last_good_, age_s, Status::kNonFiniteInput};
    }
    if (!has_fix_) {
      accept(sample);
      return NavCheck<T>{NavHealth::kOk, NavAction::kUse, sample, age_s, Status::kOk};
    }
    if (!(dt_s > T(0))) {
      return NavCheck<T>{NavHealth::kOk, NavAction::kHold, last_good_, age_s, Status::kInvalidParameter};
    }
    fix_age_s_ += dt_s;
    const Vec3<T>& p = sample.pos_ned;

    if ((p - last_fix_).norm() <= params_.still_tolerance_m && absolute(sample.surge_mps) >= params_.min_moving_speed_mps) {
      // No new fix while moving: dropped or frozen updates.
      return deadReckoned(sample, dt_s, fix_age_s_ > params_.stale_time_s ? NavHealth::kStale : NavHealth::kOk);
    }
    const T reach_m = params_.max_speed_mps * fix_age_s_ + params_.jump_margin_m;
    if ((p - accepted_).norm() <= reach_m) {
      accept(sample);
      return NavCheck<T>{NavHealth::kOk, NavAction::kUse, sample, T(0), Status::kOk};
    }
    // A jump: track the candidate; accept it once it has been consistent for long enough.
    const bool consistent =
        candidate_count_ > 0 && (p - candidate_).norm() <= params_.max_speed_mps * dt_s + params_.jump_margin_m;
    candidate_count_ = consistent ? static_cast<std::uint16_t>(candidate_count_ + 1) : std::uint16_t{1};
    candidate_ = p;
    last_fix_ = p;
    if (candidate_count_ >= params_.confirm_samples) {
      accept(sample);
      return NavCheck<T>{NavHealth::kJumpAccepted, NavAction::kUse, sample, T(0), Status::kOk};
    }
    return deadReckoned(sample, dt_s, NavHealth::kJump);
  }

  [[nodiscard]] const NavMonitorParams<T>& params() const noexcept { return params_; }

 private:
  static T absolute(T v) noexcept { return v < T(0) ? -v : v; }

  /// Position increment over dt from the sample's heading, pitch and surge [m].
  static Vec3<T> deadReckoningStep(const NavState<T>& s, T dt_s) noexcept {
    using std::cos;
    using std::sin;
    const T cp = cos(s.pitch_rad);
    return Vec3<T>(cos(s.heading_rad) * cp, sin(s.heading_rad) * cp, -sin(s.pitch_rad)) * (s.surge_mps * dt_s);
  }

  void accept(const NavState<T>& s) noexcept {
    has_fix_ = true;
    accepted_ = s.pos_ned;
    last_fix_ = s.pos_ned;
    dead_reckoned_ = s.pos_ned;
    last_good_ = s;
    fix_age_s_ = T(0);
    candidate_count_ = 0;
  }

  /// The sample with its position dead-reckoned one step further. Only the ticks that feed
  /// the dead-reckoned position advance it (its sine and cosine are the costliest part of a
  /// check): a tick that accepts its fix restarts it there, so a step taken then is discarded.
  /// A step that would carry the position past the scalar's range (finite but absurd speed or
  /// time) holds instead: the tick never gets a non-finite position.
  NavCheck<T> deadReckoned(const NavState<T>& sample, T dt_s, NavHealth health) noexcept {
    const Vec3<T> next = dead_reckoned_ + deadReckoningStep(sample, dt_s);
    if (!allFinite(next.x(), next.y(), next.z())) {
      return NavCheck<T>{NavHealth::kNonFinite, NavAction::kHold, last_good_, fix_age_s_, Status::kNonFiniteInput};
    }
    dead_reckoned_ = next;
    NavCheck<T> out{health, NavAction::kDeadReckon, sample, fix_age_s_, Status::kOk};
    out.nav.pos_ned = dead_reckoned_;
    last_good_ = out.nav;
    return out;
  }

  NavMonitorParams<T> params_{};          ///< accepted limits
  bool has_fix_{false};                   ///< a first sample was accepted
  Vec3<T> accepted_{Vec3<T>::Zero()};     ///< last accepted new fix, NED [m]
  Vec3<T> last_fix_{Vec3<T>::Zero()};     ///< last delivered fix (for the still test), NED [m]
  Vec3<T> dead_reckoned_{Vec3<T>::Zero()};  ///< accepted fix advanced by dead reckoning, NED [m]
  Vec3<T> candidate_{Vec3<T>::Zero()};    ///< last fix of a jumped track, NED [m]
  std::uint16_t candidate_count_{0};      ///< consistent fixes of the jumped track so far
  T fix_age_s_{T(0)};                     ///< time since the last accepted fix [s]
  NavState<T> last_good_{};               ///< last state fed to the tick (held on kHold)
};

}  // namespace auvlos
