/// @file
/// The REMUS 100 6-DOF plant model: parameters, the precomputed model, the plant state
/// and its time derivative (one evaluation of the equations of motion).
///
/// References:
///  [1] T. I. Fossen, Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd ed.,
///      Wiley 2021: kinematics (ch. 2), rigid-body and added-mass matrices and the
///      Coriolis matrices from M (ch. 3, 6), restoring forces g(η) (ch. 4), currents (ch. 8).
///  [2] T. I. Fossen, Python Vehicle Simulator, vehicle `remus100` (the REMUS 100 model:
///      spheroid hull with Lamb's added mass, linear damping from time constants,
///      hull lift/drag, strip-theory cross-flow drag, fin forces, propeller map).
///  [3] B. Allen, W. S. Vorus, T. Prestero, "Propulsion system performance enhancements on
///      REMUS AUVs", OCEANS 2000 (propeller thrust and torque coefficients).
///
/// Conventions: NED frame {n} (x north, y east, z down) and body frame {b} (x forward,
/// y starboard, z down), origin CO at the hull centre; ZYX Euler angles, θ > 0 nose up.
/// ν is the body velocity relative to EARTH; the current enters through ν_r = ν − ν_c.
/// Signs: δ_r > 0 turns to starboard (r > 0); δ_s > 0 pitches the nose down (q < 0);
/// n > 0 [rpm] pushes forward, n < 0 brakes (thrust from KT0 only).
/// ψ is not wrapped by the plant (it is continuous through ±π).
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Core>

#include "auvlos/sim/plant/current.hpp"
#include "auvlos/types.hpp"

namespace auvlos::sim {

/// Published REMUS 100 constants (Fossen's remus100 model [2], propeller data [3]).
/// Mass, inertia and added mass are derived from the hull (a prolate spheroid, neutrally
/// buoyant at net_buoyancy_n = 0) by makeRemus100().
struct Remus100Params {
  double density_kgpm3{1026.0};               ///< sea-water density ρ [kg/m³]
  double gravity_mps2{9.81};                  ///< gravity g [m/s²]
  double length_m{1.6};                       ///< hull length L [m]
  double diameter_m{0.19};                    ///< hull diameter d [m]
  Vec3<double> cg_body_m{0.0, 0.0, 0.02};     ///< CG w.r.t. CO in {b} [m]; z_g > z_b required
  Vec3<double> cb_body_m{0.0, 0.0, 0.0};      ///< CB w.r.t. CO in {b} [m]
  double net_buoyancy_n{0.0};                 ///< B − W [N]; > 0 floats up (W = m g)
  double hull_drag_coefficient{0.42};         ///< hull drag C_d (CD_0 = C_d π b² / S) [-]
  double crossflow_drag_coefficient{1.1977288343558283};  ///< 2-D cross-flow C_d (Hoerner) [-]
  double roll_added_inertia_ratio{0.3};       ///< M_A44 = ratio · I_x [-]
  double surge_time_constant_s{20.0};         ///< linear surge damping time constant [s]
  double sway_time_constant_s{20.0};          ///< linear sway damping time constant [s]
  double heave_time_constant_s{20.0};         ///< linear heave damping time constant [s]
  double roll_damping_ratio{0.3};             ///< relative damping ζ of roll [-]
  double pitch_damping_ratio{0.8};            ///< relative damping ζ of pitch [-]
  double yaw_time_constant_s{1.0};            ///< linear yaw damping time constant [s]
  double fin_area_m2{0.00665};                ///< area of one fin [m²]; rudder/stern pair 2×
  double rudder_lift_slope{0.5};              ///< CL_δr [1/rad]
  double stern_plane_lift_slope{0.7};         ///< CL_δs [1/rad]
  double rudder_limit_rad{0.2617993877991494};       ///< |δ_r| limit (15°) [rad]
  double stern_plane_limit_rad{0.2617993877991494};  ///< |δ_s| limit (15°) [rad]
  double rpm_limit{1525.0};                   ///< |n| limit [rpm]
  double fin_time_constant_s{0.1};            ///< first-order lag T_δ of both fins [s]
  double propeller_time_constant_s{1.0};      ///< first-order lag T_n of the propeller [s]
  double propeller_diameter_m{0.14};          ///< D_p [m]
  double thrust_deduction{0.1};               ///< thrust deduction t [-]
  double advance_speed_ratio{0.944};          ///< V_a / U [-]
  double advance_ratio_max{0.6632};           ///< J_max of the KT/KQ map [-]
  double kt0{0.4566};                         ///< thrust coefficient at J = 0 [-]
  double kq0{0.0700};                         ///< torque coefficient at J = 0 [-]
  double kt_max{0.1798};                      ///< thrust coefficient at J_max [-]
  double kq_max{0.0312};                      ///< torque coefficient at J_max [-]
};

/// The model with every constant precomputed from Remus100Params (see makeRemus100()).
/// Plain data, copied freely; the derivative reads it only.
struct Remus100Model {
  Remus100Params params{};                      ///< the validated parameters
  double mass_kg{0.0};                          ///< m = 4/3 π ρ a b² [kg]
  Vec3<double> inertia_kgm2{Vec3<double>::Zero()};  ///< [I_x, I_y, I_z] about CG [kg m²]
  double weight_n{0.0};                         ///< W = m g [N]
  double buoyancy_n{0.0};                       ///< B = W + net_buoyancy_n [N]
  Mat6<double> mass_rigid_body{Mat6<double>::Zero()};  ///< M_RB in CO [kg, kg m, kg m²]
  Mat6<double> mass_added{Mat6<double>::Zero()};       ///< M_A (diagonal) [same units]
  Mat6<double> mass{Mat6<double>::Zero()};             ///< M = M_RB + M_A
  Mat6<double> mass_inverse{Mat6<double>::Zero()};     ///< M⁻¹
  Vec6<double> linear_damping{Vec6<double>::Zero()};   ///< diag D; D11, D22 × exp(−3 U_r) at run time
  double hull_area_m2{0.0};                     ///< reference area S = 0.7 L d [m²]
  double hull_aspect_ratio{0.0};                ///< AR = d² / S [-]
  double hull_lift_slope{0.0};                  ///< CL_α = π AR / (1 + √(1 + (AR/2)²)) [1/rad]
  double hull_zero_lift_drag{0.0};              ///< CD_0 = C_d π b² / S [-]
  double fin_position_x_m{0.0};                 ///< x_r = x_s = −L/2 [m]

  // Per-evaluation constants folded once (same physics; see stateDerivative()).
  Vec3<double> restoring_moment_arm_nm{Vec3<double>::Zero()};  ///< W r_g − B r_b [N m]
  double thrust_coeff_j0{0.0};    ///< ρ D⁴ KT0: thrust / (|n| n) at J = 0 [N s²]
  double torque_coeff_j0{0.0};    ///< ρ D⁵ KQ0: torque / (|n| n) at J = 0 [N m s²]
  double thrust_coeff_slope{0.0};  ///< ρ D⁴ (KT_max − KT0) / J_max [N s²]
  double torque_coeff_slope{0.0};  ///< ρ D⁵ (KQ_max − KQ0) / J_max [N m s²]
  double advance_per_speed{0.0};  ///< (V_a / U) / D_p: J = this · U / |n| [1/m]
  double fin_pressure_area{0.0};  ///< ½ ρ · 2 A_fin: fin-pair force / (speed² · CL δ) [kg/m]
  double fin_rate_per_error{0.0};        ///< 1 / T_δ [1/s]
  double propeller_rate_per_error{0.0};  ///< 1 / T_n [1/s]

  /// Strip theory of the cross-flow drag: kCrossFlowStrips strips at
  /// x_i = crossflow_x0_m + i · crossflow_dx_m (i = 0..20, −L/2 to L/2), each of force
  /// −crossflow_strip_coeff |v_i| v_i with v_i = v_r + x_i r. With the sign change of v_i
  /// after the first k strips, the sums over the strips are, in closed form,
  /// Y = −c s (v_r² D₀ + 2 v_r r D₁ + r² D₂) and N = −c s (v_r² D₁ + 2 v_r r D₂ + r² D₃),
  /// s = sign(r) (s = sign(v_r), k = 0 when r = 0), D_j = Σ_{i≥k} x_iʲ − Σ_{i<k} x_iʲ: crossflow_moments[k][j].
  static constexpr int kCrossFlowStrips = 21;
  double crossflow_x0_m{0.0};        ///< x_0 = −L/2 [m]
  double crossflow_dx_m{0.0};        ///< strip width Δx = L / 20 [m]
  double crossflow_strip_coeff{0.0};  ///< c = ½ ρ d C_d,cf Δx [kg/m²]
  std::array<std::array<double, 4>, kCrossFlowStrips + 1> crossflow_moments{};  ///< D_j [mʲ]
};

/// Derive the model from the parameters (Fossen 2021 §3.3, §6.4 and [2]): spheroid mass
/// and inertia, M_RB = Hᵀ diag(m, m, m, I_x, I_y, I_z) H, Lamb's added mass, linear damping
/// from the time constants, hull lift/drag constants. Pure.
/// @throws std::invalid_argument naming the field when a parameter is non-finite or out of
///         range (non-positive lengths, areas, time constants or limits; z_g <= z_b; ...).
Remus100Model makeRemus100(const Remus100Params& params = Remus100Params{});

/// Plant state: pose, body velocity and the actuator states.
struct PlantState {
  Vec6<double> eta{Vec6<double>::Zero()};  ///< η: [x, y, z] NED position of CO [m], [φ, θ, ψ] [rad]
  Vec6<double> nu{Vec6<double>::Zero()};   ///< ν: [u, v, w] [m/s], [p, q, r] [rad/s], body, rel. earth
  double rudder_rad{0.0};                  ///< rudder state δ_r [rad]
  double stern_plane_rad{0.0};             ///< stern-plane state δ_s [rad]
  double rpm{0.0};                         ///< propeller state n [rpm]
};

/// Time derivative of a PlantState, same layout: η̇ [m/s, rad/s], ν̇ [m/s², rad/s²],
/// δ̇_r, δ̇_s [rad/s], ṅ [rpm/s].
using PlantStateRate = PlantState;

/// Actuator commands, held constant over a plant step. They act only through the lags.
struct ActuatorCommand {
  double rudder_rad{0.0};       ///< rudder command δ_r,c [rad]
  double stern_plane_rad{0.0};  ///< stern-plane command δ_s,c [rad]
  double rpm{0.0};              ///< propeller command n_c [rpm]
};

/// The plant state as one 15-vector [η, ν, δ_r, δ_s, n] (the integrator's state type).
using PlantVector = Eigen::Matrix<double, 15, 1>;

/// Pack a state into the integrator's vector (inline: the integrator's stages call it).
inline PlantVector toVector(const PlantState& state) noexcept {
  PlantVector x;
  x << state.eta, state.nu, state.rudder_rad, state.stern_plane_rad, state.rpm;
  return x;
}

/// Unpack the integrator's vector.
inline PlantState fromVector(const PlantVector& x) noexcept {
  PlantState s;
  s.eta = x.head<6>();
  s.nu = x.segment<6>(6);
  s.rudder_rad = x(12);
  s.stern_plane_rad = x(13);
  s.rpm = x(14);
  return s;
}

/// Sines and cosines of a pose's Euler angles φ, θ, ψ: what one evaluation of the equations
/// of motion needs of them (restoring forces, kinematics).
struct AttitudeTrig {
  double sin_roll{0.0};   ///< sin φ
  double cos_roll{1.0};   ///< cos φ
  double sin_pitch{0.0};  ///< sin θ
  double cos_pitch{1.0};  ///< cos θ
  double sin_yaw{0.0};    ///< sin ψ
  double cos_yaw{1.0};    ///< cos ψ
};

/// Largest angle change [rad] attitudeTrigNear() takes by series (beyond it: libm).
inline constexpr double kNearAngleRad = 0.0625;

/// The trigonometry of eta's angles [φ, θ, ψ] = eta(3..5), by libm.
AttitudeTrig attitudeTrig(const Vec6<double>& eta) noexcept;

namespace plant_detail {
// sin(a + d) and cos(a + d) from s = sin a, c = cos a and |d| <= kNearAngleRad: sin d and
// cos d − 1 by their series to d⁹ and d¹⁰ (Horner), then the angle addition.
inline void addAngle(double s, double c, double d, double& sin_out, double& cos_out) {
  constexpr double kS3 = -1.0 / 6.0;  // Taylor coefficients of sin: −1/3!, 1/5!, −1/7!, 1/9!
  constexpr double kS5 = 1.0 / 120.0;
  constexpr double kS7 = -1.0 / 5040.0;
  constexpr double kS9 = 1.0 / 362880.0;
  constexpr double kC2 = -0.5;  // of cos: −1/2!, 1/4!, −1/6!, 1/8!, −1/10!
  constexpr double kC4 = 1.0 / 24.0;
  constexpr double kC6 = -1.0 / 720.0;
  constexpr double kC8 = 1.0 / 40320.0;
  constexpr double kC10 = -1.0 / 3628800.0;
  const double d2 = d * d;
  const double sin_d = d + d * d2 * (kS3 + d2 * (kS5 + d2 * (kS7 + d2 * kS9)));
  const double cos_d_m1 = d2 * (kC2 + d2 * (kC4 + d2 * (kC6 + d2 * (kC8 + d2 * kC10))));
  sin_out = s + (s * cos_d_m1 + c * sin_d);
  cos_out = c + (c * cos_d_m1 - s * sin_d);
}
}  // namespace plant_detail

/// The trigonometry of eta's angles from `base`, that of base_eta's: by angle addition, the
/// sine and cosine of each change d = eta(i) − base_eta(i) from their series (to d⁹ and d¹⁰,
/// remainders below 1e-20) when every |d| <= kNearAngleRad, as between the stages of one
/// integration step; by libm otherwise. Equal to attitudeTrig(eta) within a few ulp.
inline AttitudeTrig attitudeTrigNear(const AttitudeTrig& base, const Vec6<double>& base_eta,
                                     const Vec6<double>& eta) noexcept {
  const double d_roll = eta(3) - base_eta(3);
  const double d_pitch = eta(4) - base_eta(4);
  const double d_yaw = eta(5) - base_eta(5);
  using std::abs;
  if (!(abs(d_roll) <= kNearAngleRad && abs(d_pitch) <= kNearAngleRad && abs(d_yaw) <= kNearAngleRad)) {
    return attitudeTrig(eta);
  }
  AttitudeTrig t;
  plant_detail::addAngle(base.sin_roll, base.cos_roll, d_roll, t.sin_roll, t.cos_roll);
  plant_detail::addAngle(base.sin_pitch, base.cos_pitch, d_pitch, t.sin_pitch, t.cos_pitch);
  plant_detail::addAngle(base.sin_yaw, base.cos_yaw, d_yaw, t.sin_yaw, t.cos_yaw);
  return t;
}

/// One evaluation of the REMUS 100 equations of motion ([1], [2]):
/// ν̇ = a_c + M⁻¹ (τ + τ_ld + τ_cf − (C(ν_r) + D(U_r)) ν_r − g(η)), η̇ = J(η) ν, and the
/// first-order actuator lags. Actuator states are clipped to their limits before they make
/// forces, and the lag rates use the clipped states; commands are clipped too (beyond the
/// reference model, which assumes saturated commands), so a state never winds up past a limit.
/// At the free surface z = 0 buoyancy, fin forces and thrust scale with the submerged shares
/// of the hull and of its tail (free_surface.hpp); exactly 1 one hull radius below it.
/// Precondition: |θ| < 90° (T(Θ) is singular there; the Plant stops before).
/// No allocation; the output is non-finite only when the input is.
PlantStateRate stateDerivative(const Remus100Model& model, const PlantState& state,
                               const ActuatorCommand& command, const Current& current) noexcept;

/// The same with the trigonometry of state.eta's angles given (attitudeTrig(state.eta), or
/// attitudeTrigNear() of a nearby pose's): what an integrator's stages call.
PlantStateRate stateDerivative(const Remus100Model& model, const PlantState& state,
                               const ActuatorCommand& command, const Current& current,
                               const AttitudeTrig& trig) noexcept;

}  // namespace auvlos::sim
