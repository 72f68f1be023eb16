/// @file
/// LQR heading autopilot, the alternative to `HeadingSmc`: the Nomoto model
/// T ṙ + r = K δ_r is discretised (zero-order hold, sample time h), the gain is solved
/// in `setParams` by `designLqrHeading` (one `solveDare`; or given directly), and each step applies
///   δ_r = sat_δmax( δ_ff − K_lqr x ),  x = [ssa(ψ − ψ_ref), r − r_ref, ∫e],
///   δ_ff = (T ṙ_ref + r_ref) / K   (the model inverse along the reference).
/// The integral state is optional (q_integral = 0 drops it: a two-state design); it uses
/// conditional-integration anti-windup like every auvlos controller.
///
/// Discrete model (exact ZOH for ψ, r; forward Euler for ∫e, as integrated in `update`),
/// with α = exp(−h/T):
///   ψ⁺ = ψ + T(1−α) r + K(h − T(1−α)) δ,   r⁺ = α r + K(1−α) δ,   z⁺ = z + h e.
/// Signs as in heading_smc.hpp: δ_r > 0 turns to starboard. Default weights give closed-loop
/// poles near −0.11, −0.22 and −1.0 rad/s on the default Nomoto model; defaults to be tuned.
/// References: Fossen 2021, §15.2 (LQR) and §7.2 (Nomoto); Lewis, Vrabie & Syrmos, Optimal Control.
#pragma once

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "auvlos/control/anti_windup.hpp"
#include "auvlos/control/dare.hpp"
#include "auvlos/control/reference_model.hpp"
#include "auvlos/math/angles.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/math/saturation.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// Discrete heading model x⁺ = A x + B δ, x = [e_ψ, r, ∫e_ψ].
template <class T>
struct NomotoHeadingModel {
  Mat3<T> a{Mat3<T>::Identity()};  ///< A [-, s, s]
  Vec3<T> b{Vec3<T>::Zero()};      ///< B [rad/rad, rad/s/rad, rad s/rad]
};

/// ZOH discretisation of ψ̇ = r, T ṙ + r = K δ with the forward-Euler error integral.
/// @param gain_1ps K > 0 [1/s]; @param time_constant_s T > 0 [s]; @param sample_time_s h > 0 [s]
template <class T>
NomotoHeadingModel<T> discretizeNomotoHeading(T gain_1ps, T time_constant_s, T sample_time_s) noexcept {
  using std::exp;
  const T h = sample_time_s;
  const T one_minus_alpha = T(1) - exp(-h / time_constant_s);
  NomotoHeadingModel<T> m;
  m.a << T(1), time_constant_s * one_minus_alpha, T(0),  //
      T(0), T(1) - one_minus_alpha, T(0),                 //
      h, T(0), T(1);
  m.b << gain_1ps * (h - time_constant_s * one_minus_alpha), gain_1ps * one_minus_alpha, T(0);
  return m;
}

/// Where the LQR heading gain comes from.
enum class LqrGainSource : std::uint8_t {
  kDesign,  ///< designed in `LqrHeading::setParams` from the weights by `designLqrHeading` (one DARE solve)
  kGiven,   ///< `LqrHeadingParams::gain` as given (e.g. designed offline with `designLqrHeading`)
};

/// Parameters of `LqrHeading`: the Nomoto model, the design weights (or a given gain), limits.
template <class T>
struct LqrHeadingParams {
  T nomoto_gain_1ps{T(0.25)};        ///< K, > 0 [1/s]
  T nomoto_time_constant_s{T(1)};    ///< T, > 0 [s]
  T sample_time_s{T(0.02)};          ///< design sample time h, > 0 [s] (call update at this rate)
  T q_heading_per_rad2{T(1)};        ///< weight on e_ψ², > 0 [1/rad²]
  T q_rate_per_radps2{T(1)};         ///< weight on (r − r_ref)², >= 0 [1/(rad/s)²]
  T q_integral_per_rad2s2{T(0.01)};  ///< weight on (∫e)², >= 0 [1/(rad s)²]; 0: no integral state
  T r_rudder_per_rad2{T(1)};         ///< weight on δ², > 0 [1/rad²]
  T rudder_limit_rad{degToRad(T(15))};  ///< |δ_r| limit, > 0 [rad] (REMUS 100: 15 deg)
  int max_iterations{100000};        ///< Riccati iteration budget, >= 1
  T tolerance{kDareDefaultTolerance<T>};  ///< Riccati relative tolerance, > 0
  LqrGainSource gain_source{LqrGainSource::kDesign};  ///< design the gain, or take `gain`
  Eigen::Matrix<T, 1, 3> gain{Eigen::Matrix<T, 1, 3>::Zero()};  ///< K_lqr with kGiven [rad/rad, s, 1/s]
  typename AngleReferenceModel<T>::Params reference{};  ///< heading reference model
};

/// A designed LQR heading gain.
template <class T>
struct LqrHeadingDesign {
  Eigen::Matrix<T, 1, 3> gain{Eigen::Matrix<T, 1, 3>::Zero()};  ///< K_lqr = [k_e, k_r, k_z] [rad/rad, s, 1/s]
  int iterations{0};                       ///< doubling iterations of the DARE solve
  Status status{Status::kNotInitialized};  ///< kOk, kInvalidParameter, kNotConverged
};

/// True when the parameters are in range (no design is run).
template <class T>
[[nodiscard]] bool lqrHeadingParamsValid(const LqrHeadingParams<T>& p) noexcept {
  const auto positive = [](T x) { return isFinite(x) && x > T(0); };
  const auto non_negative = [](T x) { return isFinite(x) && x >= T(0); };
  const bool model_ok = positive(p.nomoto_gain_1ps) && positive(p.nomoto_time_constant_s) && positive(p.rudder_limit_rad);
  if (p.gain_source == LqrGainSource::kGiven) {
    return model_ok && isFinite(p.gain);
  }
  return model_ok && p.gain_source == LqrGainSource::kDesign && positive(p.sample_time_s) &&
         positive(p.q_heading_per_rad2) && non_negative(p.q_rate_per_radps2) && non_negative(p.q_integral_per_rad2s2) &&
         positive(p.r_rudder_per_rad2) && p.max_iterations >= 1 && positive(p.tolerance);
}

/// Design the LQR heading gain from the Nomoto model and the weights: discretise (ZOH at
/// `sample_time_s`) and solve one DARE. Pure; run it offline and give the gain with
/// LqrGainSource::kGiven to keep the solver out of a firmware image's start-up.
/// @return the gain and kOk, or kInvalidParameter / kNotConverged with a zero or last-iterate gain
template <class T>
[[nodiscard]] LqrHeadingDesign<T> designLqrHeading(const LqrHeadingParams<T>& p) noexcept {
  LqrHeadingDesign<T> d;
  LqrHeadingParams<T> design = p;
  design.gain_source = LqrGainSource::kDesign;
  if (!lqrHeadingParamsValid(design)) {
    d.status = Status::kInvalidParameter;
    return d;
  }
  const NomotoHeadingModel<T> m = discretizeNomotoHeading(p.nomoto_gain_1ps, p.nomoto_time_constant_s, p.sample_time_s);
  const Eigen::Matrix<T, 1, 1> r = Eigen::Matrix<T, 1, 1>::Constant(p.r_rudder_per_rad2);
  if (p.q_integral_per_rad2s2 > T(0)) {
    const Mat3<T> q = Vec3<T>(p.q_heading_per_rad2, p.q_rate_per_radps2, p.q_integral_per_rad2s2).asDiagonal();
    const DareResult<T, 3, 1> res = solveDare<T, 3, 1>(m.a, m.b, q, r, p.max_iterations, p.tolerance);
    d.gain = res.gain;
    d.iterations = res.iterations;
    d.status = res.status;
    return d;
  }
  const Mat2<T> a2 = m.a.template topLeftCorner<2, 2>();
  const Vec2<T> b2 = m.b.template head<2>();
  const Mat2<T> q2 = Vec2<T>(p.q_heading_per_rad2, p.q_rate_per_radps2).asDiagonal();
  const DareResult<T, 2, 1> res = solveDare<T, 2, 1>(a2, b2, q2, r, p.max_iterations, p.tolerance);
  d.gain.template head<2>() = res.gain;
  d.iterations = res.iterations;
  d.status = res.status;
  return d;
}

template <class T>
class LqrHeading {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");

 public:

  struct Output {
    T rudder_rad{T(0)};               ///< δ_r within ±limit, > 0 to starboard [rad]
    T unsaturated_rudder_rad{T(0)};   ///< before saturation [rad]
    T feedforward_rudder_rad{T(0)};   ///< δ_ff [rad]
    bool saturated{false};            ///< true when the limit was active
    T heading_error_rad{T(0)};        ///< ssa(ψ − ψ_ref) [rad]
    T heading_error_integral_rad_s{T(0)};  ///< ∫e after this step [rad s]
    AngleReference<T> reference{};    ///< ψ_ref, r_ref, ṙ_ref
    Status status{Status::kOk};       ///< kOk; kNonFiniteInput or kInvalidParameter (dt <= 0): held
  };

  using Params = LqrHeadingParams<T>;

  /// Unconfigured: `update` holds kNotInitialized until `setParams` succeeds. No work is done.
  LqrHeading() noexcept = default;

  /// Validate and take the parameters; with LqrGainSource::kDesign this runs the design (one
  /// DARE solve, `designLqrHeading`), with kGiven it takes the gain. The integral and the
  /// reference model's state are kept (a retune does not restart the loop). On error nothing
  /// changes.
  /// @return kOk, kInvalidParameter, or kNotConverged (Riccati budget exhausted)
  [[nodiscard]] Status setParams(const Params& p) noexcept {
    AngleReferenceModel<T> reference = reference_;
    if (!lqrHeadingParamsValid(p) || reference.setParams(p.reference) != Status::kOk) {
      return Status::kInvalidParameter;
    }
    LqrHeadingDesign<T> design;
    if (p.gain_source == LqrGainSource::kDesign) {
      design = designLqrHeading(p);
      if (design.status != Status::kOk) {
        return design.status;
      }
    } else {
      design.gain = p.gain;
    }
    params_ = p;
    reference_ = reference;
    gain_ = design.gain;
    dare_iterations_ = design.iterations;
    configured_ = true;
    integral_rad_s_ = saturate(integral_rad_s_, integralLimit());
    return Status::kOk;
  }
  [[nodiscard]] const Params& params() const noexcept { return params_; }
  /// K_lqr = [k_e, k_r, k_z] for x = [e_ψ, r − r_ref, ∫e] [rad/rad, s, 1/s].
  [[nodiscard]] const Eigen::Matrix<T, 1, 3>& gain() const noexcept { return gain_; }
  /// Riccati iterations of the last successful `setParams` (0 with a given gain).
  [[nodiscard]] int dareIterations() const noexcept { return dare_iterations_; }

  /// One control step (same inputs as `HeadingSmc::update`).
  /// @param heading_cmd_rad ψ_d [rad]; @param heading_rad ψ [rad]; @param yaw_rate_radps r [rad/s];
  /// @param dt_s > 0 [s] (the gain is designed for `sample_time_s`)
  Output update(T heading_cmd_rad, T heading_rad, T yaw_rate_radps, T dt_s) noexcept {
    if (!configured_) {
      return held(Status::kNotInitialized);
    }
    if (!allFinite(heading_cmd_rad, heading_rad, yaw_rate_radps, dt_s)) {
      return held(Status::kNonFiniteInput);
    }
    if (!(dt_s > T(0))) {
      return held(Status::kInvalidParameter);
    }
    if (!reference_.isPlaced()) {
      reference_.reset(heading_rad, yaw_rate_radps);
    }
    const AngleReference<T> ref = reference_.update(heading_cmd_rad, dt_s);
    const T e = ssa(heading_rad - ref.angle_rad);
    const T ff = (params_.nomoto_time_constant_s * ref.accel_radps2 + ref.rate_radps) / params_.nomoto_gain_1ps;
    const T u_raw = ff - (gain_(0) * e + gain_(1) * (yaw_rate_radps - ref.rate_radps) + gain_(2) * integral_rad_s_);
    const T limit = params_.rudder_limit_rad;
    integral_rad_s_ = integrateWithAntiWindup(integral_rad_s_, e, dt_s, u_raw, limit, -gain_(2), integralLimit());
    Output o;
    o.rudder_rad = saturate(u_raw, limit);
    o.unsaturated_rudder_rad = u_raw;
    o.feedforward_rudder_rad = ff;
    o.saturated = u_raw > limit || u_raw < -limit;
    o.heading_error_rad = e;
    o.heading_error_integral_rad_s = integral_rad_s_;
    o.reference = ref;
    o.status = Status::kOk;
    last_ = o;
    return o;
  }

  /// Clear the integral and the reference; the held command becomes zero.
  void reset() noexcept {
    reference_.reset();
    integral_rad_s_ = T(0);
    last_ = Output{};
  }

 private:
  /// |∫e| bound: the integral term alone reaches at most the rudder limit [rad s].
  T integralLimit() const noexcept {
    using std::abs;
    const T k_z = abs(gain_(2));
    return k_z > T(0) ? params_.rudder_limit_rad / k_z : T(0);
  }
  Output held(Status s) const noexcept {
    Output o = last_;
    o.status = s;
    return o;
  }

  Params params_{};                         ///< applied parameters
  AngleReferenceModel<T> reference_{};      ///< command filter
  Eigen::Matrix<T, 1, 3> gain_{Eigen::Matrix<T, 1, 3>::Zero()};  ///< K_lqr [rad/rad, s, 1/s]
  int dare_iterations_{0};                  ///< iterations of the last solve
  bool configured_{false};                  ///< setParams has succeeded once
  T integral_rad_s_{T(0)};                  ///< ∫e [rad s]
  Output last_{};                           ///< last valid output (held on bad input)
};

}  // namespace auvlos
