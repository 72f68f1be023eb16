/// @file
/// 3-D line-of-sight guidance along a waypoint path: path-frame errors, heading and pitch
/// commands (plain, integral or adaptive LOS per axis), waypoint switching, a Lyapunov
/// monitor and a divergence monitor. Allocation-free; float and double.
///
/// References: [1] seed eq. (6)-(10b) and Algorithm 1 (corrected as in docs/architecture.md);
/// [2] Breivik & Fossen (2005); [3] Fossen (2021), §12.4; [4] Børhaug et al. (2008);
/// [5] Fossen (2023), ALOS; [6] Fossen & Aguiar (2024), 3-D ALOS.
///
/// Sign conventions (see `path_frame.hpp`): NED, y_e > 0 starboard of the path, z_e > 0 below
/// it; heading psi_d in [-pi, pi), > 0 east of north; pitch theta_d > 0 nose up. A vehicle to
/// starboard of the path is turned to port; a vehicle below the path is pitched up.
///
/// One update, in order: check input -> errors on the active leg -> at most one switch
/// (errors recomputed on the new leg) -> commands from the current law states -> law states
/// advance one forward-Euler step of dt -> monitors -> output. The law states (ILOS integral,
/// ALOS crab estimates) carry over across a switch, since the current they compensate does.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "auvlos/config.hpp"
#include "auvlos/guidance/los_laws.hpp"
#include "auvlos/guidance/monitor.hpp"
#include "auvlos/guidance/path_frame.hpp"
#include "auvlos/guidance/switching.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/path/waypoint_path.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// Parameters of LosGuidance; validated as a whole by `LosGuidance::setParams`.
template <class T>
struct LosParams {
  T lookahead_h_m{T(10)};                             ///< Delta_h, horizontal look-ahead, > 0 [m]
  T lookahead_v_m{T(10)};                             ///< Delta_v, vertical look-ahead, > 0 [m]
  VerticalMode vertical_mode{VerticalMode::kCoupled};  ///< seed eq. (10b) or decoupled
  LosAxisLaw<T> horizontal{};                          ///< heading law; its estimate is beta_hat
  LosAxisLaw<T> vertical{};                            ///< pitch law; its estimate is alpha_hat
  T max_pitch_rad{degToRad(T(30))};                    ///< |theta_d| limit, in (0, pi/2) [rad]
  SwitchRule switch_rule{SwitchRule::kAlongTrackFraction};  ///< when a leg ends
  T switch_radius_m{T(5)};  ///< R of the radius rules, > 0 and < every segment; else >= 0 [m]
  /// Radius of the turn the wheel-over rule anticipates, > 0 [m]. Default: the radius the
  /// vehicle turns on at the default speed, the wider of its full-rudder circle (REMUS 100:
  /// 21 m, docs/simulator.md, `auvsim --performance`) and the heading reference model's
  /// rate-limited turn, 1.3 m/s / 3 deg/s = 24.8 m.
  T turn_radius_m{T(25)};
  T default_speed_mps{T(1.3)};      ///< speed of legs whose end waypoint has none, > 0 [m/s]
  DivergenceLimits<T> divergence{};  ///< divergence monitor limits
};

/// One guidance result. Every field is finite whatever the input.
template <class T>
struct LosOutput {
  T heading_rad{T(0)};           ///< psi_d, desired heading, ssa-wrapped to [-pi, pi) [rad]
  T pitch_rad{T(0)};             ///< theta_d, desired pitch, > 0 nose up, |.| <= max [rad]
  T speed_mps{T(0)};             ///< desired surge speed of the active leg [m/s]
  std::size_t segment{0};        ///< index k of the active leg w_k -> w_{k+1}
  T path_azimuth_rad{T(0)};      ///< pi_h of the active leg [rad]
  T path_elevation_rad{T(0)};    ///< pi_v of the active leg, > 0 climbing [rad]
  T along_track_m{T(0)};         ///< x_e, along the leg from w_k [m]
  T cross_track_m{T(0)};         ///< y_e, > 0 to starboard of the leg [m]
  T vertical_track_m{T(0)};      ///< z_e, > 0 below the leg [m]
  T along_track_fraction{T(0)};  ///< p*, 1 at the end plane of the leg [1]
  T lyapunov{T(0)};              ///< V_e = 1/2 (y_e^2 + z_e^2) [m^2]
  T lyapunov_rate{T(0)};         ///< (V_e - V_e,prev) / dt on the same leg; 0 on a switch [m^2/s]
  T beta_hat_rad{T(0)};          ///< horizontal crab-angle estimate (adaptive law) [rad]
  T alpha_hat_rad{T(0)};         ///< vertical crab-angle estimate (adaptive law) [rad]
  T integral_h_s{T(0)};          ///< ILOS state y_int (kappa_h y_int is in m) [s]
  T integral_v_s{T(0)};          ///< ILOS state z_int (kappa_v z_int is in m) [s]
  bool switched{false};          ///< a waypoint was reached this update (also the last one)
  bool finished{false};          ///< the last waypoint was reached; its depth and the final heading are held, level
  bool track_error_exceeded{false};  ///< |e| above its limit and not decreasing (monitor.hpp)
  bool progress_stalled{false};      ///< no progress toward or along the leg (monitor.hpp)
  MonitorPhase monitor_phase{MonitorPhase::kApproach};  ///< which divergence checks apply
  Status status{Status::kNotInitialized};  ///< kOk, kFinished, or why the output is held
};

/// 3-D LOS guidance over a copied WaypointPath of capacity N.
///
/// Invariant: the stored params are valid; a stored path has at least two waypoints and no
/// segment shorter than kMinSegmentLength (or than the switch radius of a radius rule).
template <class T, std::size_t N>
class LosGuidance {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");

 public:
  static constexpr T kMinSegmentLength{T(1e-2)};  ///< shorter legs give ill-defined angles [m]

  LosGuidance() noexcept = default;

  /// Validate and take the parameters. Keeps the path, the active leg and the law states
  /// (crab estimates are clamped into a smaller new bound).
  /// @return kOk, or kInvalidParameter / kNonFiniteInput and nothing changed
  [[nodiscard]] Status setParams(const LosParams<T>& params) noexcept {
    const Status s = validate(params, has_path_ ? path_.shortestSegment() : T(0));
    if (s != Status::kOk) {
      return s;
    }
    params_ = params;
    if (has_path_) {
      leg_ = legOf(segment_);  // its wheel-over distance follows the switching parameters
    }
    horizontal_.crab_rad = saturate(horizontal_.crab_rad, params_.horizontal.crab_bound_rad);
    vertical_.crab_rad = saturate(vertical_.crab_rad, params_.vertical.crab_bound_rad);
    if (!has_previous_) {
      held_ = initialOutput();
    }
    return Status::kOk;
  }

  /// Copy a path and restart at segment 0 (as `reset()`).
  /// @return kOk, kPathTooShort (< 2 waypoints), kDegenerateSegment (a leg shorter than
  ///         kMinSegmentLength) or kInvalidParameter (a leg not longer than the switch radius
  ///         of a radius rule); on error nothing changed
  [[nodiscard]] Status setPath(const WaypointPath<T, N>& path) noexcept {
    if (!path.isFollowable()) {
      return Status::kPathTooShort;
    }
    const T shortest = path.shortestSegment();
    if (!(shortest >= kMinSegmentLength)) {
      return Status::kDegenerateSegment;
    }
    if (usesRadius(params_.switch_rule) && !(params_.switch_radius_m < shortest)) {
      return Status::kInvalidParameter;
    }
    path_ = path;
    for (std::size_t k = 0; k + 1 < path_.size(); ++k) {
      angles_[k] = pathAngles(Vec3<T>(path_.position(k + 1) - path_.position(k)));
    }
    has_path_ = true;
    reset();
    return Status::kOk;
  }

  /// Back to segment 0 with zero law states, timers and history; keeps params and path.
  void reset() noexcept {
    segment_ = 0;
    leg_ = has_path_ ? legOf(0) : Leg{};
    finished_ = false;
    horizontal_ = LosAxisState<T>{};
    vertical_ = LosAxisState<T>{};
    timers_ = DivergenceTimers<T>{};
    has_previous_ = false;
    held_ = initialOutput();
  }

  /// One guidance tick.
  /// @param pos_ned vehicle position in NED [m]
  /// @param dt_s time since the previous update, > 0 [s] (integrates the law states)
  /// @return the new output; on bad input (status kNonFiniteInput, kInvalidParameter or
  ///         kNotInitialized) the previous valid output with that status
  LosOutput<T> update(const Vec3<T>& pos_ned, T dt_s) noexcept {
    if (!has_path_) {
      return held(Status::kNotInitialized);
    }
    if (!isFinite(pos_ned) || !isFinite(dt_s)) {
      return held(Status::kNonFiniteInput);
    }
    if (!(dt_s > T(0))) {
      return held(Status::kInvalidParameter);
    }
    const Status s = updatePrechecked(pos_ned, dt_s);
    return isValid(s) ? held_ : held(s);
  }

  /// The tick of a caller that has checked the input itself (the Mission: its navigation
  /// check passes on finite samples only, and it refuses a bad dt): the same tick as `update`,
  /// without the input checks, the new output left in `lastOutput()` instead of copied out.
  /// Precondition: hasPath(), pos_ned finite, dt_s finite and > 0.
  /// @return the output's status (kOk or kFinished), or kNonFiniteInput when finite but
  ///         extreme input overflowed (then nothing changed)
  [[nodiscard]] Status updatePrechecked(const Vec3<T>& pos_ned, T dt_s) noexcept {
    AUVLOS_ASSERT(has_path_ && isFinite(pos_ned) && isFinite(dt_s) && dt_s > T(0));
    std::size_t segment = segment_;
    bool finished = finished_;
    const Leg* leg = &leg_;  // the cached leg, or next_leg after a switch
    Leg next_leg;
    PathErrors<T> err = pathErrors(pos_ned, leg->start_ned, leg->ned_R_path);
    T fraction = alongTrackFraction(pos_ned, leg->start_ned, leg->delta_ned, leg->squared_length_m2);
    bool switched = false;
    const T switch_distance_m =
        params_.switch_rule == SwitchRule::kWheelOver ? leg->wheel_over_m : params_.switch_radius_m;
    if (!finished && shouldSwitch(params_.switch_rule, fraction, err.along_track_m, leg->length_m,
                                  pos_ned, leg->end_ned, switch_distance_m)) {
      switched = true;
      if (segment + 2 < path_.size()) {
        ++segment;
        next_leg = legOf(segment);
        leg = &next_leg;
        err = pathErrors(pos_ned, leg->start_ned, leg->ned_R_path);
        fraction = alongTrackFraction(pos_ned, leg->start_ned, leg->delta_ned, leg->squared_length_m2);
      } else {
        finished = true;
      }
    }

    const T lookahead_v =
        verticalLookahead(params_.vertical_mode, err.cross_track_m, params_.lookahead_v_m);
    // Past the last waypoint: hold the final heading (LOS on the last leg's horizontal line)
    // and the final waypoint's depth, level (vertical LOS on the horizontal plane through it),
    // not the last leg's slope, which would drive the vehicle to the surface or the seabed.
    const T elevation_rad = finished ? T(0) : leg->angles.elevation_rad;
    const T vertical_error_m = finished ? pos_ned.z() - leg->end_ned.z() : err.vertical_track_m;
    const T heading_rad = headingCommand(
        leg->angles.azimuth_rad,
        axisCorrection(params_.horizontal, horizontal_, err.cross_track_m, params_.lookahead_h_m));
    const T pitch_rad = pitchCommand(
        elevation_rad, axisCorrection(params_.vertical, vertical_, vertical_error_m, lookahead_v),
        params_.max_pitch_rad);
    const LosAxisState<T> horizontal_next =
        advanceAxis(params_.horizontal, horizontal_, err.cross_track_m, params_.lookahead_h_m, dt_s);
    const LosAxisState<T> vertical_next =
        advanceAxis(params_.vertical, vertical_, vertical_error_m, lookahead_v, dt_s);

    const bool same_leg = has_previous_ && !switched;
    const T lyapunov = lyapunovValue(err.cross_track_m, err.vertical_track_m);
    const T lyapunov_rate = same_leg ? (lyapunov - held_.lyapunov) / dt_s : T(0);
    const T speed_mps = path_.speedOr(segment + 1, params_.default_speed_mps);
    // Checked before anything is written: the output is built in place in held_, the last
    // valid output, which a refused update must leave as it was.
    if (!allFinite(heading_rad, pitch_rad, speed_mps, err.along_track_m, err.cross_track_m,
                   err.vertical_track_m, fraction, lyapunov, lyapunov_rate) ||
        !allFinite(horizontal_next.integral_s, horizontal_next.crab_rad, vertical_next.integral_s,
                   vertical_next.crab_rad)) {
      return Status::kNonFiniteInput;  // finite but extreme input overflowed
    }
    const DivergenceLimits<T>& lim = params_.divergence;
    const T error_m = std::sqrt(T(2) * lyapunov);
    const DivergenceTimers<T> timers =
        finished ? DivergenceTimers<T>{}
                 : monitorStep(lim, timers_, !same_leg, switched, err.along_track_m, error_m, dt_s);

    LosOutput<T>& out = held_;
    out.heading_rad = heading_rad;
    out.pitch_rad = pitch_rad;
    out.speed_mps = speed_mps;
    out.segment = segment;
    out.path_azimuth_rad = leg->angles.azimuth_rad;
    out.path_elevation_rad = leg->angles.elevation_rad;
    out.along_track_m = err.along_track_m;
    out.cross_track_m = err.cross_track_m;
    out.vertical_track_m = err.vertical_track_m;
    out.along_track_fraction = fraction;
    out.lyapunov = lyapunov;
    out.lyapunov_rate = lyapunov_rate;
    out.beta_hat_rad = horizontal_.crab_rad;
    out.alpha_hat_rad = vertical_.crab_rad;
    out.integral_h_s = horizontal_.integral_s;
    out.integral_v_s = vertical_.integral_s;
    out.switched = switched;
    out.finished = finished;
    out.track_error_exceeded = !finished && trackErrorFlag(lim, timers, error_m);
    out.progress_stalled = !finished && stallFlag(lim, timers);
    out.monitor_phase = timers.phase;
    out.status = finished ? Status::kFinished : Status::kOk;

    if (leg != &leg_) {
      leg_ = next_leg;
    }
    segment_ = segment;
    finished_ = finished;
    horizontal_ = horizontal_next;
    vertical_ = vertical_next;
    timers_ = timers;
    has_previous_ = true;
    return out.status;
  }

  [[nodiscard]] const LosParams<T>& params() const noexcept { return params_; }
  /// The copied path (empty before a successful setPath).
  [[nodiscard]] const WaypointPath<T, N>& path() const noexcept { return path_; }
  [[nodiscard]] bool hasPath() const noexcept { return has_path_; }
  /// Index k of the active leg.
  [[nodiscard]] std::size_t segment() const noexcept { return segment_; }
  [[nodiscard]] bool finished() const noexcept { return finished_; }
  /// The last valid output (before any valid update: zeros with the first leg's angles).
  [[nodiscard]] const LosOutput<T>& lastOutput() const noexcept { return held_; }
  [[nodiscard]] const LosAxisState<T>& horizontalState() const noexcept { return horizontal_; }
  [[nodiscard]] const LosAxisState<T>& verticalState() const noexcept { return vertical_; }

  /// Check a parameter set against a path whose shortest leg is `shortest_segment_m`
  /// (0 when there is no path). Pure; used by setParams.
  [[nodiscard]] static Status validate(const LosParams<T>& p, T shortest_segment_m) noexcept {
    const DivergenceLimits<T>& d = p.divergence;
    if (!allFinite(p.lookahead_h_m, p.lookahead_v_m, p.max_pitch_rad, p.switch_radius_m,
                   p.turn_radius_m, p.default_speed_mps, d.max_track_error_m, d.track_error_time_s,
                   d.min_progress_mps, d.progress_time_s, d.approach_time_s, d.transient_time_s) ||
        !axisFinite(p.horizontal) || !axisFinite(p.vertical)) {
      return Status::kNonFiniteInput;
    }
    const bool ok = p.lookahead_h_m > T(0) && p.lookahead_v_m > T(0) && p.max_pitch_rad > T(0) &&
                    p.max_pitch_rad < kPi<T> / T(2) && p.default_speed_mps > T(0) &&
                    validAxis(p.horizontal) && validAxis(p.vertical) &&
                    validMode(p.vertical_mode) && validRule(p.switch_rule) &&
                    p.switch_radius_m >= T(0) && p.turn_radius_m > T(0) &&
                    (!usesRadius(p.switch_rule) ||
                     (p.switch_radius_m > T(0) &&
                      (shortest_segment_m <= T(0) || p.switch_radius_m < shortest_segment_m))) &&
                    d.max_track_error_m > T(0) && d.track_error_time_s >= T(0) &&
                    d.min_progress_mps >= T(0) && d.progress_time_s >= T(0) && d.approach_time_s >= T(0) &&
                    d.transient_time_s >= T(0);
    return ok ? Status::kOk : Status::kInvalidParameter;
  }

 private:
  /// Constants of one leg, computed once when it becomes active (setPath, reset, a switch)
  /// instead of every tick (the rotation costs two sqrt; the angles, two atan2, are those
  /// setPath computed for every leg).
  struct Leg {
    Vec3<T> start_ned{Vec3<T>::Zero()};  ///< w_k [m]
    Vec3<T> end_ned{Vec3<T>::Zero()};    ///< w_{k+1} [m]
    Vec3<T> delta_ned{Vec3<T>::Zero()};  ///< w_{k+1} - w_k [m]
    PathAngles<T> angles{};              ///< pi_h, pi_v [rad]
    Mat3<T> ned_R_path{Mat3<T>::Identity()};  ///< Rz(pi_h) Ry(pi_v) [1]
    T length_m{T(0)};                    ///< L_k [m]
    T squared_length_m2{T(0)};           ///< L_k^2 [m^2]
    T wheel_over_m{T(0)};                ///< wheel-over distance before w_{k+1} (kWheelOver) [m]
  };

  Leg legOf(std::size_t k) const noexcept {
    Leg leg;
    leg.start_ned = path_.position(k);
    leg.end_ned = path_.position(k + 1);
    leg.delta_ned = leg.end_ned - leg.start_ned;
    leg.angles = angles_[k];
    leg.ned_R_path = nedRotationPath(leg.delta_ned);  // from the direction: no sin/cos
    leg.length_m = leg.delta_ned.norm();
    leg.squared_length_m2 = leg.delta_ned.squaredNorm();
    if (params_.switch_rule == SwitchRule::kWheelOver && k + 2 < path_.size()) {
      const T next_azimuth = angles_[k + 1].azimuth_rad;
      using std::fabs;
      const T turn = fabs(ssa(next_azimuth - leg.angles.azimuth_rad));
      leg.wheel_over_m = wheelOverDistance(turn, params_.turn_radius_m, leg.length_m);
    }
    return leg;
  }

  LosOutput<T> initialOutput() const noexcept {
    LosOutput<T> out;
    if (has_path_) {
      const Leg& leg = leg_;
      out.heading_rad = ssa(leg.angles.azimuth_rad);
      out.pitch_rad = saturate(leg.angles.elevation_rad, params_.max_pitch_rad);
      out.speed_mps = path_.speedOr(1, params_.default_speed_mps);
      out.path_azimuth_rad = leg.angles.azimuth_rad;
      out.path_elevation_rad = leg.angles.elevation_rad;
    }
    return out;
  }

  LosOutput<T> held(Status status) const noexcept {
    LosOutput<T> out = held_;
    out.status = status;
    out.switched = false;
    return out;
  }

  static bool axisFinite(const LosAxisLaw<T>& a) noexcept {
    return allFinite(a.integral_gain, a.adaptive_gain, a.crab_bound_rad);
  }
  static bool validAxis(const LosAxisLaw<T>& a) noexcept {
    return (a.law == LosLaw::kPlain || a.law == LosLaw::kIntegral || a.law == LosLaw::kAdaptive) &&
           a.integral_gain >= T(0) && a.adaptive_gain >= T(0) && a.crab_bound_rad > T(0) &&
           a.crab_bound_rad < kPi<T> / T(2);
  }
  static bool validMode(VerticalMode m) noexcept {
    return m == VerticalMode::kCoupled || m == VerticalMode::kDecoupled;
  }
  static bool validRule(SwitchRule r) noexcept {
    return r == SwitchRule::kAlongTrackFraction || r == SwitchRule::kAlongTrackDistance ||
           r == SwitchRule::kAcceptanceSphere || r == SwitchRule::kWheelOver;
  }
  /// The rules that switch on switch_radius_m (which must then be shorter than every leg).
  static bool usesRadius(SwitchRule r) noexcept {
    return r == SwitchRule::kAlongTrackDistance || r == SwitchRule::kAcceptanceSphere;
  }

  LosParams<T> params_{};                ///< validated parameters
  WaypointPath<T, N> path_{};            ///< copied path
  /// pi_h, pi_v of every leg k (w_k -> w_{k+1}), computed by setPath so that a switch costs no
  /// arctangent [rad]
  std::array<PathAngles<T>, N> angles_{};
  bool has_path_{false};                 ///< a followable path has been set
  std::size_t segment_{0};               ///< active leg k
  Leg leg_{};                            ///< constants of leg k (valid with has_path_)
  bool finished_{false};                 ///< last waypoint reached
  LosAxisState<T> horizontal_{};         ///< heading-law state (y_int [s], beta_hat [rad])
  LosAxisState<T> vertical_{};           ///< pitch-law state (z_int [s], alpha_hat [rad])
  DivergenceTimers<T> timers_{};         ///< divergence monitor state on the active leg
  bool has_previous_{false};             ///< held_ comes from a valid update
  LosOutput<T> held_{};                  ///< last valid output
};

}  // namespace auvlos
