/// @file
/// Surge-speed controller: propeller command from a speed command, as the steady-state
/// feed-forward map plus PI feedback with anti-windup, saturated to the propeller limit.
///
///   n = sat_nmax( a u_d + b + k_p (u_d − u) + k_i ∫(u_d − u) ).
///
/// Default map fitted (least squares) to the steady speeds of the REMUS 100 model
/// (Fossen 2021 / Python Vehicle Simulator; Allen et al., OCEANS 2000 propeller), fins at
/// zero, no current: 400 rpm → 0.660 m/s, 600 → 1.001, 777 → 1.2996, 800 → 1.338,
/// 1000 → 1.674, 1200 → 2.009, 1525 → 2.554; a = 594.52 rpm/(m/s), b = 5.48 rpm, residuals
/// within 2.2 rpm. The feedback gains are defaults to be tuned against the plant.
#pragma once

#include "auvlos/config.hpp"
#include "auvlos/control/anti_windup.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/math/saturation.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// Steady-state feed-forward n_ff = a u_d + b [rpm] for a speed u_d [m/s].
template <class T>
constexpr T speedFeedforwardRpm(T speed_cmd_mps, T slope_rpm_per_mps, T offset_rpm) noexcept {
  return slope_rpm_per_mps * speed_cmd_mps + offset_rpm;
}

template <class T>
class SpeedController {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");

 public:
  struct Params {
    T feedforward_slope_rpm_per_mps{T(594.52)};  ///< a, > 0 [rpm/(m/s)]
    T feedforward_offset_rpm{T(5.48)};           ///< b, finite [rpm]
    T kp_rpm_per_mps{T(400)};                    ///< k_p, >= 0 [rpm/(m/s)]
    T ki_rpm_per_m{T(30)};                       ///< k_i, >= 0 [rpm/m] (rpm per (m/s)·s)
    T rpm_limit{T(1525)};                        ///< |n| limit, > 0 [rpm] (REMUS 100: 1525)
  };

  struct Output {
    T rpm{T(0)};               ///< propeller command n within ±limit [rpm]
    T unsaturated_rpm{T(0)};   ///< command before saturation [rpm]
    T feedforward_rpm{T(0)};   ///< a u_d + b [rpm]
    T speed_error_mps{T(0)};   ///< u_d − u [m/s]
    T speed_error_integral_m{T(0)};  ///< ∫(u_d − u) after this step [m]
    bool saturated{false};     ///< true when the limit was active
    Status status{Status::kOk};  ///< kOk; kNonFiniteInput or kInvalidParameter (dt <= 0): held
  };

  /// @return kOk or kInvalidParameter (nothing changed)
  [[nodiscard]] Status setParams(const Params& p) noexcept {
    const bool ok = allFinite(p.feedforward_slope_rpm_per_mps, p.feedforward_offset_rpm, p.kp_rpm_per_mps,
                              p.ki_rpm_per_m, p.rpm_limit) &&
                    p.feedforward_slope_rpm_per_mps > T(0) && p.kp_rpm_per_mps >= T(0) && p.ki_rpm_per_m >= T(0) &&
                    p.rpm_limit > T(0);
    if (!ok) {
      return Status::kInvalidParameter;
    }
    params_ = p;
    integral_limit_m_ = integralLimit(p);
    integral_m_ = saturate(integral_m_, integral_limit_m_);
    return Status::kOk;
  }
  [[nodiscard]] const Params& params() const noexcept { return params_; }

  /// @param speed_cmd_mps commanded surge speed u_d [m/s]; @param speed_mps measured u [m/s];
  /// @param dt_s > 0 [s]
  Output update(T speed_cmd_mps, T speed_mps, T dt_s) noexcept {
    if (!allFinite(speed_cmd_mps, speed_mps, dt_s)) {
      return held(Status::kNonFiniteInput);
    }
    if (!(dt_s > T(0))) {
      return held(Status::kInvalidParameter);
    }
    return updatePrechecked(speed_cmd_mps, speed_mps, dt_s);
  }

  /// The same step for a caller that has checked the input itself (the Autopilot).
  /// Precondition: every argument finite, dt_s > 0.
  Output updatePrechecked(T speed_cmd_mps, T speed_mps, T dt_s) noexcept {
    AUVLOS_ASSERT(allFinite(speed_cmd_mps, speed_mps, dt_s) && dt_s > T(0));
    const Params& p = params_;
    const T e = speed_cmd_mps - speed_mps;
    const T ff = speedFeedforwardRpm(speed_cmd_mps, p.feedforward_slope_rpm_per_mps, p.feedforward_offset_rpm);
    const T n_raw = ff + p.kp_rpm_per_mps * e + p.ki_rpm_per_m * integral_m_;
    integral_m_ = integrateWithAntiWindup(integral_m_, e, dt_s, n_raw, p.rpm_limit, p.ki_rpm_per_m, integral_limit_m_);
    Output o;
    o.rpm = saturate(n_raw, p.rpm_limit);
    o.unsaturated_rpm = n_raw;
    o.feedforward_rpm = ff;
    o.speed_error_mps = e;
    o.speed_error_integral_m = integral_m_;
    o.saturated = n_raw > p.rpm_limit || n_raw < -p.rpm_limit;
    o.status = Status::kOk;
    last_ = o;
    return o;
  }

  /// Clear the integral; the held command becomes zero.
  void reset() noexcept {
    integral_m_ = T(0);
    last_ = Output{};
  }

 private:
  /// |∫e| bound: the integral term alone reaches at most the limit [m].
  static T integralLimit(const Params& p) noexcept {
    return p.ki_rpm_per_m > T(0) ? p.rpm_limit / p.ki_rpm_per_m : T(0);
  }
  Output held(Status s) const noexcept {
    Output o = last_;
    o.status = s;
    return o;
  }

  Params params_{};       ///< validated parameters
  T integral_limit_m_{integralLimit(params_)};  ///< bound on |∫e| of params_, set with them [m]
  T integral_m_{T(0)};    ///< ∫(u_d − u) dt [m]
  Output last_{};         ///< last valid output (held on bad input)
};

}  // namespace auvlos
