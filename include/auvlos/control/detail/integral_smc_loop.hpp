/// @file
/// The loop shared by the heading and pitch sliding-mode controllers: reference model,
/// tracking errors, integral SMC law, saturation and anti-windup, input checks.
/// Users include `heading_smc.hpp` or `pitch_smc.hpp`, not this file.
#pragma once

#include "auvlos/config.hpp"
#include "auvlos/control/anti_windup.hpp"
#include "auvlos/control/reference_model.hpp"
#include "auvlos/control/smc_law.hpp"
#include "auvlos/math/angles.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/math/saturation.hpp"
#include "auvlos/status.hpp"

namespace auvlos::detail {

/// One step of the loop, in the model's positive command sense.
template <class T>
struct IntegralSmcStep {
  T command{T(0)};              ///< saturated command [rad]
  T unsaturated_command{T(0)};  ///< command before saturation [rad]
  bool saturated{false};        ///< true when the limit was active
  T sliding_radps{T(0)};        ///< sliding variable s [rad/s]
  T error_rad{T(0)};            ///< ssa(angle − reference angle) [rad]
  T error_integral_rad_s{T(0)}; ///< ∫e after this step [rad s]
  AngleReference<T> reference{};  ///< reference angle, rate, acceleration
  Status status{Status::kOk};   ///< kOk, kNonFiniteInput, kInvalidParameter (dt <= 0)
};

template <class T>
class IntegralSmcLoop {
 public:
  using ReferenceParams = typename AngleReferenceModel<T>::Params;

  IntegralSmcLoop() noexcept = default;
  /// Gains, limit and reference known to be valid (a controller's defaults): stored, not checked.
  IntegralSmcLoop(const NomotoSmcGains<T>& gains, T command_limit_rad, const ReferenceParams& reference) noexcept
      : gains_(gains), constants_(nomotoSmcConstants(gains)), limit_rad_(command_limit_rad),
        integral_limit_rad_s_(integralLimit(constants_, command_limit_rad)), reference_(reference) {}

  /// Validate gains, limit and reference together; apply all or nothing.
  [[nodiscard]] Status setParams(const NomotoSmcGains<T>& gains, T command_limit_rad,
                                 const ReferenceParams& reference) noexcept {
    if (!gainsAreValid(gains) || !isFinite(command_limit_rad) || !(command_limit_rad > T(0))) {
      return Status::kInvalidParameter;
    }
    const Status s = reference_.setParams(reference);
    if (s != Status::kOk) {
      return s;
    }
    gains_ = gains;
    constants_ = nomotoSmcConstants(gains);
    limit_rad_ = command_limit_rad;
    integral_limit_rad_s_ = integralLimit(constants_, command_limit_rad);
    return Status::kOk;
  }

  /// @param command_rad commanded angle [rad]; @param angle_rad measured angle [rad];
  /// @param rate_radps measured rate [rad/s]; @param disturbance_radps known model disturbance d
  /// [rad/s]; @param dt_s step > 0 [s]
  IntegralSmcStep<T> update(T command_rad, T angle_rad, T rate_radps, T disturbance_radps, T dt_s) noexcept {
    if (!allFinite(command_rad, angle_rad, rate_radps, disturbance_radps, dt_s)) {
      return held(Status::kNonFiniteInput);
    }
    if (!(dt_s > T(0))) {
      return held(Status::kInvalidParameter);
    }
    return updatePrechecked(command_rad, angle_rad, rate_radps, disturbance_radps, dt_s);
  }

  /// The same step for a caller that has checked the input (the Autopilot has), returned by
  /// reference (the step is kept as the one a later bad input holds).
  /// Precondition: every argument finite, dt_s > 0.
  const IntegralSmcStep<T>& updatePrechecked(T command_rad, T angle_rad, T rate_radps, T disturbance_radps,
                                             T dt_s) noexcept {
    AUVLOS_ASSERT(allFinite(command_rad, angle_rad, rate_radps, disturbance_radps, dt_s) && dt_s > T(0));
    if (!reference_.isPlaced()) {
      reference_.reset(angle_rad, rate_radps);
    }
    const AngleReference<T>& ref = reference_.updatePrechecked(command_rad, dt_s);
    const T lambda = gains_.lambda_radps;
    const T e = ssa(angle_rad - ref.angle_rad);
    const T e_dot = rate_radps - ref.rate_radps;
    const T s = slidingVariable(e, e_dot, integral_rad_s_, lambda);
    const T v_r = virtualReferenceRate(ref.rate_radps, e, integral_rad_s_, lambda);
    const T v_r_dot = virtualReferenceAccel(ref.accel_radps2, e, e_dot, lambda);
    const T u_raw = nomotoSmcCommand(gains_, constants_, v_r_dot, v_r, s, disturbance_radps);

    integral_rad_s_ = integrateWithAntiWindup(integral_rad_s_, e, dt_s, u_raw, limit_rad_,
                                              -constants_.integral_sensitivity_1ps, integral_limit_rad_s_);

    // Written in place: last_ is what a later bad input holds, and building a local copy
    // first costs a zero-fill and a copy per tick on firmware.
    IntegralSmcStep<T>& out = last_;
    out.command = saturate(u_raw, limit_rad_);
    out.unsaturated_command = u_raw;
    out.saturated = u_raw > limit_rad_ || u_raw < -limit_rad_;
    out.sliding_radps = s;
    out.error_rad = e;
    out.error_integral_rad_s = integral_rad_s_;
    out.reference = ref;
    out.status = Status::kOk;
    return out;
  }

  /// Clear the integral and the reference (it restarts at the next measured state); the held
  /// command becomes zero.
  void reset() noexcept {
    reference_.reset();
    integral_rad_s_ = T(0);
    last_ = IntegralSmcStep<T>{};
  }

  [[nodiscard]] const NomotoSmcGains<T>& gains() const noexcept { return gains_; }
  [[nodiscard]] T commandLimit() const noexcept { return limit_rad_; }
  [[nodiscard]] const ReferenceParams& referenceParams() const noexcept { return reference_.params(); }
  [[nodiscard]] T errorIntegral() const noexcept { return integral_rad_s_; }

 private:
  /// Bound on |∫e|: the integral alone saturates the command there [rad s].
  static T integralLimit(const NomotoSmcConstants<T>& k, T command_limit_rad) noexcept {
    return command_limit_rad / k.integral_sensitivity_1ps;
  }

  IntegralSmcStep<T> held(Status s) const noexcept {
    IntegralSmcStep<T> o = last_;
    o.status = s;
    return o;
  }

  NomotoSmcGains<T> gains_{};            ///< validated SMC gains
  NomotoSmcConstants<T> constants_{nomotoSmcConstants(gains_)};  ///< gains_' divisions, done once
  T limit_rad_{T(0.2618)};               ///< actuator limit [rad]
  T integral_limit_rad_s_{integralLimit(constants_, limit_rad_)};  ///< bound on |∫e| [rad s]
  AngleReferenceModel<T> reference_{};   ///< command filter
  T integral_rad_s_{T(0)};               ///< ∫e [rad s]
  IntegralSmcStep<T> last_{};            ///< last valid step (held on bad input)
};

}  // namespace auvlos::detail
