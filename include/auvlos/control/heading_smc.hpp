/// @file
/// Heading autopilot: integral sliding-mode control on the first-order Nomoto model
/// T ṙ + r = K δ_r, with a rate/acceleration-limited reference model for the commanded
/// heading, a boundary layer against chattering, rudder saturation and anti-windup.
///
/// Signs: ψ > 0 clockwise seen from above (0 = north), r = ψ̇; δ_r > 0 turns the vehicle
/// to starboard (r > 0), so K > 0. Heading errors are wrapped with ssa: the reference
/// takes the shorter turn and the output is invariant under ψ, ψ_d → ψ, ψ_d ± 2π.
///
/// Law (see smc_law.hpp): e = ssa(ψ − ψ_ref), s = ė + 2λe + λ²∫e,
///   δ_r = sat_δmax[(T v̇_r + v_r − K_d s − K_σ sw(s/φ)) / K].
///
/// Default gains are Fossen's REMUS 100 heading autopilot (Python Vehicle Simulator,
/// `remus100`: K = 5/20 (r_max/δ_max), T = T_yaw = 1 s, λ = 0.1, φ = 0.1, K_d = 0.5,
/// K_σ = 0.05). For comparison, the rudder moment and yaw damping of the same model at
/// 1.3 m/s give K/T ≈ 0.6 1/s² before sway coupling. They are defaults to be tuned
/// against the 6-DOF plant.
///
/// References: Fossen 2021, §16.4 (eq. 16.479-16.480); Healey & Lienard, IEEE JOE 18(3) 1993.
#pragma once

#include "auvlos/control/detail/integral_smc_loop.hpp"
#include "auvlos/control/reference_model.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

template <class T>
class HeadingSmc {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");

 public:
  struct Params {
    T nomoto_gain_1ps{T(0.25)};          ///< K, > 0 [1/s] (steady yaw rate per rudder angle)
    T nomoto_time_constant_s{T(1)};      ///< T, > 0 [s]
    T lambda_radps{T(0.1)};              ///< λ, error-dynamics bandwidth, > 0 [1/s]
    T damping_gain{T(0.5)};              ///< K_d, linear gain on s, >= 0 [-]
    T switching_gain_radps{T(0.05)};     ///< K_σ, switching gain, >= 0 [rad/s]
    T boundary_layer_radps{T(0.1)};      ///< φ, boundary-layer thickness, > 0 [rad/s]
    BoundaryLayer boundary_layer{BoundaryLayer::kSat};  ///< sat or tanh
    T rudder_limit_rad{degToRad(T(15))};       ///< |δ_r| limit, > 0 [rad] (REMUS 100: 15 deg)
    typename AngleReferenceModel<T>::Params reference{};  ///< heading reference model
  };

  struct Output {
    T rudder_rad{T(0)};               ///< rudder command δ_r, within ±limit, > 0 to starboard [rad]
    T unsaturated_rudder_rad{T(0)};   ///< command before saturation [rad]
    bool saturated{false};            ///< true when the rudder limit was active
    T sliding_radps{T(0)};            ///< sliding variable s [rad/s]
    T heading_error_rad{T(0)};        ///< ssa(ψ − ψ_ref) [rad]
    T heading_error_integral_rad_s{T(0)};  ///< ∫e after this step [rad s]
    AngleReference<T> reference{};    ///< ψ_ref [rad], r_ref [rad/s], ṙ_ref [rad/s²]
    Status status{Status::kOk};       ///< kOk; kNonFiniteInput or kInvalidParameter (dt <= 0): held
  };

  /// The default parameters (valid by construction: a test checks them with setParams). No work is done.
  HeadingSmc() noexcept : loop_(toGains(Params{}), Params{}.rudder_limit_rad, Params{}.reference) {}

  /// Validate and apply; on error nothing changes (all-or-nothing).
  /// @return kOk or kInvalidParameter
  [[nodiscard]] Status setParams(const Params& p) noexcept {
    const Status s = loop_.setParams(toGains(p), p.rudder_limit_rad, p.reference);
    if (s == Status::kOk) {
      params_ = p;
    }
    return s;
  }
  [[nodiscard]] const Params& params() const noexcept { return params_; }

  /// One control step.
  /// @param heading_cmd_rad commanded heading ψ_d (e.g. from LOS) [rad]
  /// @param heading_rad measured heading ψ [rad]
  /// @param yaw_rate_radps measured yaw rate r [rad/s]
  /// @param dt_s time since the last step, > 0 [s]
  Output update(T heading_cmd_rad, T heading_rad, T yaw_rate_radps, T dt_s) noexcept {
    return toOutput(loop_.update(heading_cmd_rad, heading_rad, yaw_rate_radps, T(0), dt_s));
  }

  /// The same step for a caller that has checked the input itself (the Autopilot).
  /// Precondition: every argument finite, dt_s > 0.
  Output updatePrechecked(T heading_cmd_rad, T heading_rad, T yaw_rate_radps, T dt_s) noexcept {
    return toOutput(loop_.updatePrechecked(heading_cmd_rad, heading_rad, yaw_rate_radps, T(0), dt_s));
  }

  /// Clear the integral and the reference (restarts at the next measured heading).
  void reset() noexcept { loop_.reset(); }

  /// SMC gains in the form of smc_law.hpp (for diagnostics and tests).
  [[nodiscard]] static NomotoSmcGains<T> toGains(const Params& p) noexcept {
    return NomotoSmcGains<T>{p.nomoto_gain_1ps, p.nomoto_time_constant_s, p.lambda_radps, p.damping_gain,
                             p.switching_gain_radps, p.boundary_layer_radps, p.boundary_layer};
  }

 private:
  static Output toOutput(const detail::IntegralSmcStep<T>& step) noexcept {
    Output o;
    o.rudder_rad = step.command;
    o.unsaturated_rudder_rad = step.unsaturated_command;
    o.saturated = step.saturated;
    o.sliding_radps = step.sliding_radps;
    o.heading_error_rad = step.error_rad;
    o.heading_error_integral_rad_s = step.error_integral_rad_s;
    o.reference = step.reference;
    o.status = step.status;
    return o;
  }

  Params params_{};                    ///< applied parameters
  detail::IntegralSmcLoop<T> loop_;    ///< reference, integral, law
};

}  // namespace auvlos
