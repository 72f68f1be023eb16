/// @file
/// Pitch autopilot: integral sliding-mode control tracking a commanded pitch θ_d (from
/// LOS or `DepthHold`), on the second-order pitch model
///   T_θ q̇ + q = −K_θ δ_s − T_θ ω_θ² sin θ,   θ̇ = q (small roll),
/// i.e. M_q q̇ + D_q q + BG_z W sin θ = M_δ δ_s divided by D_q, with the restoring
/// term fed forward. Same integral SMC as the heading (smc_law.hpp) in the nose-up command
/// ū = −δ_s, with its own reference model for θ_d.
///
/// Signs: θ > 0 nose up; δ_s > 0 pitches the nose DOWN (q < 0), so a positive pitch
/// error (θ_d > θ) gives δ_s < 0.
///
/// Defaults from the REMUS 100 model (Fossen 2021 / Python Vehicle Simulator) at 1.3 m/s:
/// D_q/M_q = 2 ζ_θ ω_θ = 2·0.8·0.903 → T_θ = 0.69 s; stern-plane moment
/// x_s·½ρU²A_s CL_δs / M_q ≈ 0.87 1/s² → K_θ = 0.6 1/s; ω_θ² = z_g W / M_q ≈ 0.815 1/s².
/// Defaults to be tuned against the 6-DOF plant.
#pragma once

#include <cmath>

#include "auvlos/control/detail/integral_smc_loop.hpp"
#include "auvlos/control/reference_model.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

template <class T>
class PitchSmc {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");

 public:
  struct Params {
    T pitch_gain_1ps{T(0.6)};            ///< K_θ, > 0 [1/s] (nose-down rate per stern-plane angle)
    T pitch_time_constant_s{T(0.69)};    ///< T_θ, > 0 [s]
    T restoring_1ps2{T(0.815)};          ///< ω_θ², metacentric restoring, >= 0 [1/s²]
    T lambda_radps{T(0.4)};              ///< λ, > 0 [1/s]
    T damping_gain{T(0.5)};              ///< K_d, >= 0 [-]
    T switching_gain_radps{T(0.05)};     ///< K_σ, >= 0 [rad/s]
    T boundary_layer_radps{T(0.1)};      ///< φ, > 0 [rad/s]
    BoundaryLayer boundary_layer{BoundaryLayer::kSat};  ///< sat or tanh
    T stern_plane_limit_rad{degToRad(T(15))};  ///< |δ_s| limit, > 0 [rad] (REMUS 100: 15 deg)
    typename AngleReferenceModel<T>::Params reference{T(0.5), T(1), T(0.0873), T(0.1)};  ///< θ reference
  };

  struct Output {
    T stern_plane_rad{T(0)};              ///< δ_s command within ±limit, > 0 nose down [rad]
    T unsaturated_stern_plane_rad{T(0)};  ///< command before saturation [rad]
    bool saturated{false};                ///< true when the limit was active
    T sliding_radps{T(0)};                ///< sliding variable s [rad/s]
    T pitch_error_rad{T(0)};              ///< ssa(θ − θ_ref) [rad]
    T pitch_error_integral_rad_s{T(0)};   ///< ∫e after this step [rad s]
    AngleReference<T> reference{};        ///< θ_ref [rad], q_ref [rad/s], q̇_ref [rad/s²]
    Status status{Status::kOk};           ///< kOk; kNonFiniteInput or kInvalidParameter (dt <= 0): held
  };

  /// The default parameters (valid by construction: a test checks them with setParams). No work is done.
  PitchSmc() noexcept : loop_(toGains(Params{}), Params{}.stern_plane_limit_rad, Params{}.reference) {}

  /// Validate and apply; on error nothing changes. @return kOk or kInvalidParameter
  [[nodiscard]] Status setParams(const Params& p) noexcept {
    if (!isFinite(p.restoring_1ps2) || !(p.restoring_1ps2 >= T(0))) {
      return Status::kInvalidParameter;
    }
    // The restoring disturbance T_theta omega^2 sin(theta) must stay finite for every pitch:
    // two accepted constants whose product overflows are refused here, at set-up, rather than
    // checked in every tick.
    if (isFinite(p.pitch_time_constant_s) && !isFinite(p.pitch_time_constant_s * p.restoring_1ps2)) {
      return Status::kInvalidParameter;
    }
    const Status s = loop_.setParams(toGains(p), p.stern_plane_limit_rad, p.reference);
    if (s == Status::kOk) {
      params_ = p;
    }
    return s;
  }
  [[nodiscard]] const Params& params() const noexcept { return params_; }

  /// One control step.
  /// @param pitch_cmd_rad commanded pitch θ_d, > 0 nose up [rad]
  /// @param pitch_rad measured pitch θ [rad]
  /// @param pitch_rate_radps measured θ̇ (≈ q for small roll) [rad/s]
  /// @param dt_s > 0 [s]
  Output update(T pitch_cmd_rad, T pitch_rad, T pitch_rate_radps, T dt_s) noexcept {
    const T disturbance = isFinite(pitch_rad) ? restoringDisturbance(params_, pitch_rad) : pitch_rad;
    return toOutput(loop_.update(pitch_cmd_rad, pitch_rad, pitch_rate_radps, disturbance, dt_s));
  }

  /// The same step for a caller that has checked the input itself (the Autopilot).
  /// Precondition: every argument finite, dt_s > 0.
  Output updatePrechecked(T pitch_cmd_rad, T pitch_rad, T pitch_rate_radps, T dt_s) noexcept {
    return toOutput(loop_.updatePrechecked(pitch_cmd_rad, pitch_rad, pitch_rate_radps,
                                           restoringDisturbance(params_, pitch_rad), dt_s));
  }

  /// Clear the integral and the reference.
  void reset() noexcept { loop_.reset(); }

  /// Restoring term of the model as a rate disturbance, d = −T_θ ω_θ² sin θ [rad/s].
  [[nodiscard]] static T restoringDisturbance(const Params& p, T pitch_rad) noexcept {
    using std::sin;
    return -p.pitch_time_constant_s * p.restoring_1ps2 * sin(pitch_rad);
  }

  /// SMC gains in the nose-up command sense (for diagnostics and tests).
  [[nodiscard]] static NomotoSmcGains<T> toGains(const Params& p) noexcept {
    return NomotoSmcGains<T>{p.pitch_gain_1ps, p.pitch_time_constant_s, p.lambda_radps, p.damping_gain,
                             p.switching_gain_radps, p.boundary_layer_radps, p.boundary_layer};
  }

 private:
  /// The loop's step in the stern plane's sense (> 0 nose down).
  static Output toOutput(const detail::IntegralSmcStep<T>& step) noexcept {
    Output o;
    o.stern_plane_rad = -step.command;
    o.unsaturated_stern_plane_rad = -step.unsaturated_command;
    o.saturated = step.saturated;
    o.sliding_radps = step.sliding_radps;
    o.pitch_error_rad = step.error_rad;
    o.pitch_error_integral_rad_s = step.error_integral_rad_s;
    o.reference = step.reference;
    o.status = step.status;
    return o;
  }

  Params params_{};                    ///< applied parameters
  detail::IntegralSmcLoop<T> loop_;    ///< reference, integral, law
};

}  // namespace auvlos
