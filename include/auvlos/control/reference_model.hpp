/// @file
/// Second-order reference model for a commanded angle (heading or pitch) with rate and
/// acceleration limits: turns a step in the command into a smooth, feasible reference
/// angle, rate and acceleration for the tracking controllers.
///
///   ẍ_ref = clamp(ω² ssa(x_cmd − x_ref) − 2ζω ẋ_ref, ±a_max),  |ẋ_ref| <= r_max,
/// integrated semi-implicitly (rate first, then angle), with sub-steps of at most
/// kMaxStepFraction/ω so any caller step is stable. The angle error goes through ssa, so the
/// reference always takes the shorter turn and the reference angle stays in [−π, π).
/// (Fossen 2021, §12.1.1 reference models; the rate/acceleration limits as in his
/// third-order heading model.) Overshoot-free for steps when a_max >= ω r_max.
#pragma once

#include <cmath>

#include "auvlos/config.hpp"
#include "auvlos/math/angles.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/math/saturation.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// Reference angle, rate and acceleration produced by `AngleReferenceModel`.
template <class T>
struct AngleReference {
  T angle_rad{T(0)};       ///< reference angle, in [−π, π) [rad]
  T rate_radps{T(0)};      ///< reference rate [rad/s]
  T accel_radps2{T(0)};    ///< reference acceleration over the last step [rad/s²]
  Status status{Status::kOk};  ///< kOk, kNonFiniteInput or kInvalidParameter (dt <= 0); held on error
};

/// Rate- and acceleration-limited second-order filter of a commanded angle.
/// Starts (and restarts after `reset()`) at the vehicle state given to `reset(angle, rate)`,
/// or at the first command if it was never placed.
template <class T>
class AngleReferenceModel {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");

 public:
  static constexpr T kMaxStepFraction{T(0.1)};  ///< largest sub-step times ω (stability, accuracy) [-]
  static constexpr int kMaxSubsteps{256};        ///< bound on the work of one update [-]

  struct Params {
    T natural_frequency_radps{T(0.4)};   ///< ω, > 0 [rad/s]
    T damping_ratio{T(1)};               ///< ζ, > 0 [-] (1 = critically damped)
    T rate_limit_radps{T(0.0524)};       ///< r_max, > 0 [rad/s] (default 3 deg/s)
    T accel_limit_radps2{T(0.05)};       ///< a_max, > 0 [rad/s²]
  };

  /// Default parameters, not placed. No work is done.
  AngleReferenceModel() noexcept = default;
  /// Parameters known to be valid (a controller's compile-time defaults); stored, not checked.
  explicit AngleReferenceModel(const Params& valid) noexcept : params_(valid), law_(lawConstants(valid)) {}

  /// Validate and apply parameters; on error nothing changes.
  /// @return kOk or kInvalidParameter (any value non-finite or not > 0)
  [[nodiscard]] Status setParams(const Params& p) noexcept {
    const bool ok = isPositive(p.natural_frequency_radps) && isPositive(p.damping_ratio) &&
                    isPositive(p.rate_limit_radps) && isPositive(p.accel_limit_radps2);
    if (!ok) {
      return Status::kInvalidParameter;
    }
    params_ = p;
    law_ = lawConstants(p);
    step_ = StepConstants{};  // the sub-steps depend on ω: recomputed at the next update
    out_.rate_radps = saturate(out_.rate_radps, params_.rate_limit_radps);
    return Status::kOk;
  }
  [[nodiscard]] const Params& params() const noexcept { return params_; }

  /// Place the reference at the vehicle's angle [rad] and rate [rad/s] (rate clamped to r_max).
  /// Non-finite values leave the reference unplaced (it then starts at the next command).
  void reset(T angle_rad, T rate_radps) noexcept {
    placed_ = allFinite(angle_rad, rate_radps);
    out_ = AngleReference<T>{};
    if (placed_) {
      out_.angle_rad = ssa(angle_rad);
      out_.rate_radps = saturate(rate_radps, params_.rate_limit_radps);
    }
  }
  /// Forget the state; the next update starts at its command.
  void reset() noexcept {
    placed_ = false;
    out_ = AngleReference<T>{};
  }
  [[nodiscard]] bool isPlaced() const noexcept { return placed_; }

  /// Advance the reference by dt toward the commanded angle.
  /// @param command_rad commanded angle [rad] (any value; wrapped with ssa)
  /// @param dt_s time step, > 0 [s]
  AngleReference<T> update(T command_rad, T dt_s) noexcept {
    if (!allFinite(command_rad, dt_s)) {
      return held(Status::kNonFiniteInput);
    }
    if (!(dt_s > T(0))) {
      return held(Status::kInvalidParameter);
    }
    return updatePrechecked(command_rad, dt_s);
  }

  /// The update of a caller that has checked the input itself (a controller loop that checks
  /// its own inputs first): the same step, without the checks, the new reference returned by
  /// reference (it is `state()`).
  /// Precondition: command_rad and dt_s finite, dt_s > 0.
  const AngleReference<T>& updatePrechecked(T command_rad, T dt_s) noexcept {
    AUVLOS_ASSERT(allFinite(command_rad, dt_s) && dt_s > T(0));
    if (!placed_) {
      reset(command_rad, T(0));
    }
    if (!(dt_s == step_.dt_s)) {
      step_ = stepConstants(dt_s);  // a new step size (a controller's dt rarely changes)
    }
    const T h = step_.substep_s;
    const T rate_start = out_.rate_radps;
    T angle = out_.angle_rad;
    T rate = out_.rate_radps;
    for (int i = 0; i < step_.substeps; ++i) {
      const T accel = referenceAccel(ssa(command_rad - angle), rate);
      rate = saturate(rate + h * accel, params_.rate_limit_radps);
      angle = ssa(angle + h * rate);
    }
    out_.angle_rad = angle;
    out_.rate_radps = rate;
    out_.accel_radps2 = (rate - rate_start) * step_.inverse_dt_1ps;
    out_.status = Status::kOk;
    return out_;
  }

  /// Last output (the current reference).
  [[nodiscard]] const AngleReference<T>& state() const noexcept { return out_; }

  /// Limited acceleration of the filter, ẍ = clamp(ω² e − 2ζω ẋ, ±a_max) [rad/s²].
  /// @param error_rad ssa(x_cmd − x_ref) [rad]; @param rate_radps ẋ_ref [rad/s]
  [[nodiscard]] T referenceAccel(T error_rad, T rate_radps) const noexcept {
    return saturate(law_.stiffness_1ps2 * error_rad - law_.damping_1ps * rate_radps, params_.accel_limit_radps2);
  }

 private:
  /// The filter's products of its parameters, formed when they are set (setParams, not every sub-step).
  struct LawConstants {
    T stiffness_1ps2{T(0)};  ///< ω² [1/s²]
    T damping_1ps{T(0)};     ///< 2ζω [1/s]
  };

  static LawConstants lawConstants(const Params& p) noexcept {
    const T w = p.natural_frequency_radps;
    return LawConstants{w * w, T(2) * p.damping_ratio * w};
  }

  /// What an update's step size dt fixes: the sub-steps and the divisions by dt.
  struct StepConstants {
    T dt_s{T(0)};              ///< the step these are for (0: none yet) [s]
    int substeps{1};           ///< sub-steps of at most kMaxStepFraction/ω, 1..kMaxSubsteps [-]
    T substep_s{T(0)};         ///< dt / substeps [s]
    T inverse_dt_1ps{T(0)};    ///< 1 / dt [1/s]
  };

  StepConstants stepConstants(T dt_s) const noexcept {
    using std::ceil;
    const T substeps_real = ceil(dt_s * params_.natural_frequency_radps / kMaxStepFraction);
    StepConstants k;
    k.dt_s = dt_s;
    k.substeps = substeps_real < T(kMaxSubsteps) ? (substeps_real < T(1) ? 1 : static_cast<int>(substeps_real))
                                                 : kMaxSubsteps;
    k.substep_s = dt_s / static_cast<T>(k.substeps);
    k.inverse_dt_1ps = T(1) / dt_s;
    return k;
  }

  static bool isPositive(T x) noexcept { return isFinite(x) && x > T(0); }
  AngleReference<T> held(Status s) const noexcept {
    AngleReference<T> o = out_;
    o.status = s;
    return o;
  }

  Params params_{};             ///< validated parameters
  LawConstants law_{lawConstants(params_)};  ///< ω², 2ζω of params_
  StepConstants step_{};        ///< constants of the last step size
  AngleReference<T> out_{};     ///< current reference [rad, rad/s, rad/s²]
  bool placed_{false};          ///< true once the reference has a starting state
};

}  // namespace auvlos
