/// @file
/// Depth hold: outer loop from depth error to a bounded pitch command θ_d for `PitchSmc`.
///
///   e_z = z − z_d (> 0: too deep),  θ_d = clamp(atan2(e_z + k_i ∫e_z, Δ_z), ±θ_max).
///
/// The atan law is the vertical LOS law of Fossen 2021 (§12.4) with the set point as the
/// path: too shallow (z < z_d) gives θ_d < 0 (nose down, dive), too deep gives θ_d > 0. The
/// optional integral term (ILOS-like, Børhaug et al. 2008) removes the steady depth offset of
/// a trim or buoyancy error; it is frozen while θ_d is at ±θ_max and would go deeper, and
/// bounded so that it alone never asks for more than θ_max.
/// Pipeline: `DepthHold::update` → `PitchSmc::update(pitch_cmd_rad, …)`.
#pragma once

#include <cmath>

#include "auvlos/control/anti_windup.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/math/saturation.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// Unbounded depth-hold pitch law atan2(e_z, Δ_z) [rad] with e_z = z − z_d [m], Δ_z > 0 [m].
template <class T>
T depthHoldPitch(T depth_error_m, T look_ahead_m) noexcept {
  using std::atan2;
  return atan2(depth_error_m, look_ahead_m);
}

template <class T>
class DepthHold {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");

 public:
  struct Params {
    T look_ahead_m{T(10)};          ///< Δ_z, > 0 [m]: depth error giving 45 deg before the limit
    T max_pitch_rad{degToRad(T(20))};  ///< θ_max, in (0, π/2) [rad]
    T integral_gain_1ps{T(0.01)};   ///< k_i, >= 0 [1/s] (0 disables the integral)
  };

  struct Output {
    T pitch_cmd_rad{T(0)};                 ///< θ_d within ±θ_max, > 0 nose up [rad]
    T depth_error_m{T(0)};                 ///< z − z_d, > 0 too deep [m]
    T depth_error_integral_m_s{T(0)};      ///< ∫e_z after this step [m s]
    bool saturated{false};                 ///< true when θ_max was active
    Status status{Status::kOk};            ///< kOk; kNonFiniteInput or kInvalidParameter (dt <= 0): held
  };

  /// @return kOk or kInvalidParameter (nothing changed)
  [[nodiscard]] Status setParams(const Params& p) noexcept {
    const bool ok = isFinite(p.look_ahead_m) && p.look_ahead_m > T(0) && isFinite(p.max_pitch_rad) &&
                    p.max_pitch_rad > T(0) && p.max_pitch_rad < kPi<T> / T(2) && isFinite(p.integral_gain_1ps) &&
                    p.integral_gain_1ps >= T(0);
    if (!ok) {
      return Status::kInvalidParameter;
    }
    params_ = p;
    integral_m_s_ = saturate(integral_m_s_, integralLimit());
    return Status::kOk;
  }
  [[nodiscard]] const Params& params() const noexcept { return params_; }

  /// @param depth_cmd_m set point z_d, NED z [m]; @param depth_m measured depth z [m];
  /// @param dt_s > 0 [s]
  Output update(T depth_cmd_m, T depth_m, T dt_s) noexcept {
    if (!allFinite(depth_cmd_m, depth_m, dt_s)) {
      return held(Status::kNonFiniteInput);
    }
    if (!(dt_s > T(0))) {
      return held(Status::kInvalidParameter);
    }
    const T e = depth_m - depth_cmd_m;
    const T k_i = params_.integral_gain_1ps;
    const T theta_raw = depthHoldPitch(e + k_i * integral_m_s_, params_.look_ahead_m);
    integral_m_s_ = integrateWithAntiWindup(integral_m_s_, e, dt_s, theta_raw, params_.max_pitch_rad, k_i,
                                            integralLimit());
    Output o;
    o.pitch_cmd_rad = saturate(theta_raw, params_.max_pitch_rad);
    o.depth_error_m = e;
    o.depth_error_integral_m_s = integral_m_s_;
    o.saturated = theta_raw > params_.max_pitch_rad || theta_raw < -params_.max_pitch_rad;
    o.status = Status::kOk;
    last_ = o;
    return o;
  }

  /// Clear the integral; the held command becomes zero.
  void reset() noexcept {
    integral_m_s_ = T(0);
    last_ = Output{};
  }

 private:
  /// |∫e_z| bound: k_i ∫e_z alone reaches at most Δ_z tan θ_max [m s].
  T integralLimit() const noexcept {
    using std::tan;
    const T k_i = params_.integral_gain_1ps;
    return k_i > T(0) ? params_.look_ahead_m * tan(params_.max_pitch_rad) / k_i : T(0);
  }
  Output held(Status s) const noexcept {
    Output o = last_;
    o.status = s;
    return o;
  }

  Params params_{};         ///< validated parameters
  T integral_m_s_{T(0)};    ///< ∫(z − z_d) dt [m s]
  Output last_{};           ///< last valid output (held on bad input)
};

}  // namespace auvlos
