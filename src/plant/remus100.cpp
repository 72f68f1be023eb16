// REMUS 100 equations of motion (see include/auvlos/sim/plant/remus100.hpp for references
// and conventions). The comments "Eq. N" number the steps of one evaluation: current (1),
// relative speeds (2), clipping (3), propeller (4), Coriolis (5), damping (6), hull
// lift/drag (7), cross-flow drag (8), restoring (9), fins (10), forces (11),
// acceleration (12), actuator lags (13).
#include "auvlos/sim/plant/remus100.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "../detail/checks.hpp"
#include "auvlos/sim/plant/free_surface.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>


namespace auvlos::sim {
namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;
constexpr double kHullAreaFactor = 0.7;       // S = 0.7 L d, the hull's reference area [-]
constexpr double kHullSpanEfficiency = 0.7;   // induced drag CL² / (π 0.7 AR) [-]
constexpr double kSurgeSwayDampingDecay = 3.0;  // D11, D22 scaled by exp(-3 U_r) [s/m]
constexpr double kPropellerTorqueScale = 0.1;   // roll moment K_p / 10 of the reference model [-]
constexpr int kCrossFlowStrips = Remus100Model::kCrossFlowStrips;  // x_i = -L/2 + i L/20

// S(a): S(a) b = a × b.
Mat3<double> skew(const Vec3<double>& a) {
  Mat3<double> s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

// C(ν) ν of a symmetric 6×6 inertia matrix M (Fossen 2021, ch. 3 and 6): with
// [a₁; a₂] = M ν, C(ν) = [[0, −S(a₁)], [−S(a₁), −S(a₂)]], so C(ν) ν = [ν₂ × a₁; ν₁ × a₁ + ν₂ × a₂]
// (cross products instead of the 6×6 matrix and its product).
Vec6<double> coriolisForce(const Mat6<double>& m, const Vec6<double>& nu) {
  const Vec6<double> a = m * nu;
  const Vec3<double> nu1 = nu.head<3>();
  const Vec3<double> nu2 = nu.tail<3>();
  const Vec3<double> a1 = a.head<3>();
  const Vec3<double> a2 = a.tail<3>();
  Vec6<double> c;
  c.head<3>() = nu2.cross(a1);
  c.tail<3>() = nu1.cross(a1) + nu2.cross(a2);
  return c;
}

// C_A(ν) ν of the diagonal added mass M_A = diag(A) without the Munk moment: the entries
// C_A(4,0), (0,4), (4,2), (2,4), (5,0), (0,5), (5,1), (1,5) of the full C_A are zero (as in
// Fossen's remus100 model); what is left of C_A(ν) ν, written out.
Vec6<double> addedMassCoriolisForce(const Vec6<double>& added, const Vec6<double>& nu) {
  const Vec6<double> a = added.cwiseProduct(nu);  // [a₁; a₂] = M_A ν
  Vec6<double> c;
  c << 0.0, -a(2) * nu(3), a(1) * nu(3),
      a(2) * nu(1) - a(1) * nu(2) + (a(5) * nu(4) - a(4) * nu(5)),
      a(3) * nu(5) - a(5) * nu(3), a(4) * nu(3) - a(3) * nu(4);
  return c;
}

// Cross-flow drag sums Σ |v_i| v_i and Σ x_i |v_i| v_i over the strips, v_i = v_r + x_i r,
// in closed form (see Remus100Model::crossflow_moments): [Y, N] before the factor −c.
struct CrossFlowSums {
  double y;  // Σ |v_i| v_i [m²/s²]
  double n;  // Σ x_i |v_i| v_i [m³/s²]
};

CrossFlowSums crossFlowSums(const Remus100Model& model, double v_r, double r) {
  // v_i is linear in x_i: the first k strips (x_i below the zero x* = −v_r / r) have the
  // sign of −r, the rest the sign of r (all the sign of v_r when r = 0).
  int k = 0;
  double sign = v_r < 0.0 ? -1.0 : 1.0;
  if (r != 0.0) {
    sign = r < 0.0 ? -1.0 : 1.0;
    const double q = (-v_r / r - model.crossflow_x0_m) / model.crossflow_dx_m;  // x* in strips
    // k = #{i : x_i < x*}; a strip at x* has v_i = 0 and adds nothing on either side.
    k = q > 0.0 ? (q < double(kCrossFlowStrips) ? int(std::ceil(q)) : kCrossFlowStrips) : 0;
  }
  const std::array<double, 4>& d = model.crossflow_moments[std::size_t(k)];
  const double vv = v_r * v_r;
  const double vr2 = 2.0 * v_r * r;
  const double rr = r * r;
  return CrossFlowSums{sign * (vv * d[0] + vr2 * d[1] + rr * d[2]),
                       sign * (vv * d[1] + vr2 * d[2] + rr * d[3])};
}

// ned_R_body = Rz(ψ) Ry(θ) Rx(φ) in closed form (Fossen 2021, eq. 2.18) from the attitude's
// trigonometry: the same matrix as rotZyx without its trigonometry and products.
Mat3<double> rotZyxFromTrig(const AttitudeTrig& t) {
  const double sp = t.sin_roll;
  const double cp = t.cos_roll;
  const double st = t.sin_pitch;
  const double ct = t.cos_pitch;
  const double s_psi = t.sin_yaw;
  const double c_psi = t.cos_yaw;
  Mat3<double> r;
  r << c_psi * ct, -s_psi * cp + c_psi * st * sp, s_psi * sp + c_psi * cp * st,
      s_psi * ct, c_psi * cp + sp * st * s_psi, -c_psi * sp + st * s_psi * cp,
      -st, ct * sp, ct * cp;
  return r;
}

// Restoring forces g(η) (Fossen 2021, ch. 4), from the attitude only.
// moment_arm = W r_g − B r_b [N m].
Vec6<double> restoring(double weight_n, double buoyancy_n, const Vec3<double>& moment_arm,
                       const AttitudeTrig& trig) {
  const double sp = trig.sin_roll;
  const double cp = trig.cos_roll;
  const double st = trig.sin_pitch;
  const double ct = trig.cos_pitch;
  const double wb = weight_n - buoyancy_n;
  Vec6<double> g;
  g << wb * st, -wb * ct * sp, -wb * ct * cp,
      -moment_arm.y() * ct * cp + moment_arm.z() * ct * sp,
      moment_arm.z() * st + moment_arm.x() * ct * cp,
      -moment_arm.x() * ct * sp - moment_arm.y() * st;
  return g;
}

double clipSymmetric(double x, double limit) { return std::clamp(x, -limit, limit); }

void requireRemusParam(bool ok, const char* field, const char* rule) { detail::requireParam(ok, "Remus100Params", field, rule); }

struct NamedValue {
  double value;      // the parameter's value
  const char* name;  // its field name
};

void validate(const Remus100Params& p) {
  const NamedValue positive[] = {
      {p.density_kgpm3, "density_kgpm3"}, {p.gravity_mps2, "gravity_mps2"},
      {p.length_m, "length_m"}, {p.diameter_m, "diameter_m"},
      {p.surge_time_constant_s, "surge_time_constant_s"}, {p.sway_time_constant_s, "sway_time_constant_s"},
      {p.heave_time_constant_s, "heave_time_constant_s"}, {p.yaw_time_constant_s, "yaw_time_constant_s"},
      {p.fin_area_m2, "fin_area_m2"}, {p.rudder_limit_rad, "rudder_limit_rad"},
      {p.stern_plane_limit_rad, "stern_plane_limit_rad"}, {p.rpm_limit, "rpm_limit"},
      {p.fin_time_constant_s, "fin_time_constant_s"},
      {p.propeller_time_constant_s, "propeller_time_constant_s"},
      {p.propeller_diameter_m, "propeller_diameter_m"}, {p.advance_ratio_max, "advance_ratio_max"}};
  for (const NamedValue& f : positive) {
    requireRemusParam(std::isfinite(f.value) && f.value > 0.0, f.name, "must be finite and > 0");
  }
  const NamedValue non_negative[] = {
      {p.hull_drag_coefficient, "hull_drag_coefficient"},
      {p.crossflow_drag_coefficient, "crossflow_drag_coefficient"},
      {p.roll_added_inertia_ratio, "roll_added_inertia_ratio"},
      {p.roll_damping_ratio, "roll_damping_ratio"}, {p.pitch_damping_ratio, "pitch_damping_ratio"},
      {p.advance_speed_ratio, "advance_speed_ratio"}, {p.thrust_deduction, "thrust_deduction"}};
  for (const NamedValue& f : non_negative) {
    requireRemusParam(std::isfinite(f.value) && f.value >= 0.0, f.name, "must be finite and >= 0");
  }
  const NamedValue finite[] = {{p.net_buoyancy_n, "net_buoyancy_n"},
                               {p.rudder_lift_slope, "rudder_lift_slope"},
                               {p.stern_plane_lift_slope, "stern_plane_lift_slope"},
                               {p.kt0, "kt0"}, {p.kq0, "kq0"}, {p.kt_max, "kt_max"}, {p.kq_max, "kq_max"}};
  for (const NamedValue& f : finite) {
    requireRemusParam(std::isfinite(f.value), f.name, "must be finite");
  }
  requireRemusParam(p.thrust_deduction < 1.0, "thrust_deduction", "must be < 1");
  requireRemusParam(p.diameter_m < p.length_m, "diameter_m", "must be smaller than length_m (prolate hull)");
  requireRemusParam(p.cg_body_m.allFinite(), "cg_body_m", "must be finite");
  requireRemusParam(p.cb_body_m.allFinite(), "cb_body_m", "must be finite");
  requireRemusParam(p.cg_body_m.z() > p.cb_body_m.z(), "cg_body_m",
          "z must exceed cb_body_m z (metacentric height > 0)");
}

}  // namespace

Remus100Model makeRemus100(const Remus100Params& params) {
  validate(params);
  const Remus100Params& p = params;
  Remus100Model model;
  model.params = p;

  // Prolate spheroid hull, neutrally buoyant at net_buoyancy_n = 0 (as in Fossen's remus100 model).
  const double a = 0.5 * p.length_m;
  const double b = 0.5 * p.diameter_m;
  const double m = 4.0 / 3.0 * kPi * p.density_kgpm3 * a * b * b;
  const double ix = 2.0 / 5.0 * m * b * b;
  const double iy = 1.0 / 5.0 * m * (a * a + b * b);
  model.mass_kg = m;
  model.inertia_kgm2 = Vec3<double>(ix, iy, iy);
  model.weight_n = m * p.gravity_mps2;
  model.buoyancy_n = model.weight_n + p.net_buoyancy_n;

  // M_RB = Hᵀ diag(m, m, m, I_x, I_y, I_z) H, H = [[I, S(r_bg)ᵀ], [0, I]] (Fossen 2021, ch. 3).
  Mat6<double> h = Mat6<double>::Identity();
  h.topRightCorner<3, 3>() = skew(p.cg_body_m).transpose();
  Vec6<double> cg_inertia;
  cg_inertia << m, m, m, ix, iy, iy;
  model.mass_rigid_body = h.transpose() * cg_inertia.asDiagonal() * h;

  // Lamb's k-factors of the spheroid (H. Lamb, Hydrodynamics, 1932; used by Fossen's remus100 model).
  const double e = std::sqrt(1.0 - (b / a) * (b / a));
  const double e2 = e * e;
  const double e3 = e2 * e;
  const double log_term = std::log((1.0 + e) / (1.0 - e));
  const double alpha0 = 2.0 * (1.0 - e2) / e3 * (0.5 * log_term - e);
  const double beta0 = 1.0 / e2 - (1.0 - e2) / (2.0 * e3) * log_term;
  const double k1 = alpha0 / (2.0 - alpha0);
  const double k2 = beta0 / (2.0 - beta0);
  const double k_prime =
      e2 * e2 * (beta0 - alpha0) / ((2.0 - e2) * (2.0 * e2 - (2.0 - e2) * (beta0 - alpha0)));
  Vec6<double> added;
  added << m * k1, m * k2, m * k2, p.roll_added_inertia_ratio * ix, k_prime * iy, k_prime * iy;
  model.mass_added = added.asDiagonal();
  model.mass = model.mass_rigid_body + model.mass_added;
  model.mass_inverse = model.mass.inverse();

  // Linear damping from time constants and relative damping ratios (Fossen's remus100 model).
  const Mat6<double>& mm = model.mass;
  const double metacentric_z = p.cg_body_m.z() - p.cb_body_m.z();
  const double w_roll = std::sqrt(model.weight_n * metacentric_z / mm(3, 3));
  const double w_pitch = std::sqrt(model.weight_n * metacentric_z / mm(4, 4));
  model.linear_damping << mm(0, 0) / p.surge_time_constant_s, mm(1, 1) / p.sway_time_constant_s,
      mm(2, 2) / p.heave_time_constant_s, mm(3, 3) * 2.0 * p.roll_damping_ratio * w_roll,
      mm(4, 4) * 2.0 * p.pitch_damping_ratio * w_pitch, mm(5, 5) / p.yaw_time_constant_s;

  // Hull lift and drag (as in Fossen's remus100 model).
  model.hull_area_m2 = kHullAreaFactor * p.length_m * p.diameter_m;
  model.hull_aspect_ratio = p.diameter_m * p.diameter_m / model.hull_area_m2;
  const double ar = model.hull_aspect_ratio;
  model.hull_lift_slope = kPi * ar / (1.0 + std::sqrt(1.0 + 0.25 * ar * ar));
  model.hull_zero_lift_drag = p.hull_drag_coefficient * kPi * b * b / model.hull_area_m2;
  model.fin_position_x_m = -a;

  // Per-evaluation constants.
  model.restoring_moment_arm_nm = model.weight_n * p.cg_body_m - model.buoyancy_n * p.cb_body_m;
  const double d2 = p.propeller_diameter_m * p.propeller_diameter_m;
  const double rho_d4 = p.density_kgpm3 * d2 * d2;
  const double rho_d5 = rho_d4 * p.propeller_diameter_m;
  model.thrust_coeff_j0 = rho_d4 * p.kt0;
  model.torque_coeff_j0 = rho_d5 * p.kq0;
  model.thrust_coeff_slope = rho_d4 * (p.kt_max - p.kt0) / p.advance_ratio_max;
  model.torque_coeff_slope = rho_d5 * (p.kq_max - p.kq0) / p.advance_ratio_max;
  model.advance_per_speed = p.advance_speed_ratio / p.propeller_diameter_m;
  model.fin_pressure_area = 0.5 * p.density_kgpm3 * 2.0 * p.fin_area_m2;
  model.fin_rate_per_error = 1.0 / p.fin_time_constant_s;
  model.propeller_rate_per_error = 1.0 / p.propeller_time_constant_s;

  // Cross-flow strips and the power sums D_j of their positions for every split k.
  model.crossflow_x0_m = -0.5 * p.length_m;
  model.crossflow_dx_m = p.length_m / double(kCrossFlowStrips - 1);
  model.crossflow_strip_coeff =
      0.5 * p.density_kgpm3 * p.diameter_m * p.crossflow_drag_coefficient * model.crossflow_dx_m;
  for (std::size_t k = 0; k < model.crossflow_moments.size(); ++k) {
    std::array<double, 4>& d = model.crossflow_moments[k];
    d = {0.0, 0.0, 0.0, 0.0};
    for (int i = 0; i < kCrossFlowStrips; ++i) {
      const double x = model.crossflow_x0_m + double(i) * model.crossflow_dx_m;
      const double s = std::size_t(i) < k ? -1.0 : 1.0;
      d[0] += s;
      d[1] += s * x;
      d[2] += s * x * x;
      d[3] += s * x * x * x;
    }
  }
  return model;
}

AttitudeTrig attitudeTrig(const Vec6<double>& eta) noexcept {
  AttitudeTrig t;
  t.sin_roll = std::sin(eta(3));
  t.cos_roll = std::cos(eta(3));
  t.sin_pitch = std::sin(eta(4));
  t.cos_pitch = std::cos(eta(4));
  t.sin_yaw = std::sin(eta(5));
  t.cos_yaw = std::cos(eta(5));
  return t;
}

PlantStateRate stateDerivative(const Remus100Model& model, const PlantState& state,
                               const ActuatorCommand& command, const Current& current) noexcept {
  return stateDerivative(model, state, command, current, attitudeTrig(state.eta));
}

PlantStateRate stateDerivative(const Remus100Model& model, const PlantState& state,
                               const ActuatorCommand& command, const Current& current,
                               const AttitudeTrig& trig) noexcept {
  const Remus100Params& p = model.params;
  const Vec6<double>& eta = state.eta;
  const Vec6<double>& nu = state.nu;
  const double psi = eta(5);

  // Eq. 1: current in {b}, relative velocity, frame-rotation term of the current.
  // (no trigonometry without a current: the common case costs nothing)
  const bool has_current = current.speed_mps != 0.0;
  const double u_c = has_current ? current.speed_mps * std::cos(current.direction_rad - psi) : 0.0;
  const double v_c = has_current ? current.speed_mps * std::sin(current.direction_rad - psi) : 0.0;
  Vec6<double> nu_r = nu;
  nu_r(0) -= u_c;
  nu_r(1) -= v_c;
  Vec6<double> a_c = Vec6<double>::Zero();
  a_c(0) = nu(5) * v_c;
  a_c(1) = -nu(5) * u_c;

  // Eq. 2: angle of attack and speeds.
  const double u_r = nu_r(0);
  const double v_r = nu_r(1);
  const double w_r = nu_r(2);
  const double alpha = std::atan2(w_r, u_r);
  const double speed = nu.head<3>().norm();
  const double speed_r2 = nu_r.head<3>().squaredNorm();
  const double speed_r = std::sqrt(speed_r2);

  // Eq. 3: actuator states (and commands) clipped to their limits.
  const double delta_r = clipSymmetric(state.rudder_rad, p.rudder_limit_rad);
  const double delta_s = clipSymmetric(state.stern_plane_rad, p.stern_plane_limit_rad);
  const double n_rpm = clipSymmetric(state.rpm, p.rpm_limit);

  // Eq. 4: propeller thrust and torque (Allen, Vorus & Prestero 2000).
  const double n_rps = n_rpm / 60.0;
  const double n_abs_n = std::abs(n_rps) * n_rps;
  double thrust_n = model.thrust_coeff_j0 * n_abs_n;
  double torque_nm = model.torque_coeff_j0 * n_abs_n;
  if (n_rps > 0.0) {
    const double advance = model.advance_per_speed * speed * n_rps;  // J n² = (V_a / D_p) n
    thrust_n += model.thrust_coeff_slope * advance;
    torque_nm += model.torque_coeff_slope * advance;
  }

  // Eq. 5: Coriolis C(ν_r) ν_r, no Munk moment in the added-mass part.
  const Vec6<double> coriolis_force = coriolisForce(model.mass_rigid_body, nu_r) +
                                      addedMassCoriolisForce(model.mass_added.diagonal(), nu_r);

  // Eq. 6: linear damping, surge and sway fading with speed.
  Vec6<double> damping = model.linear_damping;
  const double fade = std::exp(-kSurgeSwayDampingDecay * speed_r);
  damping(0) *= fade;
  damping(1) *= fade;

  // Eq. 7: hull lift and drag.
  const double dyn_pressure_area = 0.5 * p.density_kgpm3 * speed_r2 * model.hull_area_m2;
  const double cl = model.hull_lift_slope * alpha;
  const double cd = model.hull_zero_lift_drag +
                    cl * cl / (kPi * kHullSpanEfficiency * model.hull_aspect_ratio);
  const double drag_n = dyn_pressure_area * cd;
  const double lift_n = dyn_pressure_area * cl;
  // cos α, sin α from the velocity (α = atan2(w_r, u_r)); trigonometry only when both are 0.
  const double speed_xz = std::sqrt(u_r * u_r + w_r * w_r);
  const double ca = speed_xz > 0.0 ? u_r / speed_xz : std::cos(alpha);
  const double sa = speed_xz > 0.0 ? w_r / speed_xz : std::sin(alpha);

  // Eq. 8: cross-flow drag by strip theory (its strip sums in closed form).
  const CrossFlowSums strips = crossFlowSums(model, v_r, nu(5));
  const double crossflow_y = -model.crossflow_strip_coeff * strips.y;
  const double crossflow_n = -model.crossflow_strip_coeff * strips.n;

  // Eq. 9: restoring forces, buoyancy scaled by the hull's submerged share at the free surface
  // (free_surface.hpp; 1 when submerged), the tail at depth z - x_fin sin(theta).
  const SurfaceImmersion wet =
      surfaceImmersion(eta(2), eta(2) - model.fin_position_x_m * trig.sin_pitch, 0.5 * p.diameter_m);
  // Submerged (wet.hull == 1, the common case) the moment arm precomputed by makeRemus100; at
  // the surface the buoyancy's part of it shrinks with the displaced volume.
  const double buoyancy_n = model.buoyancy_n * wet.hull;
  const Vec3<double> moment_arm = wet.hull == 1.0
                                      ? model.restoring_moment_arm_nm
                                      : Vec3<double>(model.weight_n * p.cg_body_m - buoyancy_n * p.cb_body_m);
  const Vec6<double> g = restoring(model.weight_n, buoyancy_n, moment_arm, trig);

  // Eq. 10: fin forces (of the fins' submerged share).
  const double fin_pressure_area = model.fin_pressure_area * wet.tail;
  const double q_h = fin_pressure_area * (u_r * u_r + v_r * v_r);
  const double q_v = fin_pressure_area * (u_r * u_r + w_r * w_r);
  const double x_rudder = -q_h * p.rudder_lift_slope * delta_r * delta_r;
  const double x_stern = -q_v * p.stern_plane_lift_slope * delta_s * delta_s;
  const double y_rudder = -q_h * p.rudder_lift_slope * delta_r;
  const double z_stern = -q_v * p.stern_plane_lift_slope * delta_s;

  // Eq. 11, 7, 8: generalised forces.
  Vec6<double> tau;
  thrust_n *= wet.tail;  // the propeller's submerged share
  torque_nm *= wet.tail;
  tau << (1.0 - p.thrust_deduction) * thrust_n + x_rudder + x_stern + (-ca * drag_n + sa * lift_n),
      y_rudder + crossflow_y, z_stern + (-sa * drag_n - ca * lift_n), kPropellerTorqueScale * torque_nm,
      -model.fin_position_x_m * z_stern, model.fin_position_x_m * y_rudder + crossflow_n;

  // Eq. 12: acceleration.
  const Vec6<double> forces = tau - coriolis_force - damping.cwiseProduct(nu_r) - g;
  PlantStateRate rate;
  rate.nu = a_c + model.mass_inverse * forces;

  // Eq. 13: actuator lags (commands clipped as the states are).
  rate.rudder_rad =
      (clipSymmetric(command.rudder_rad, p.rudder_limit_rad) - delta_r) * model.fin_rate_per_error;
  rate.stern_plane_rad = (clipSymmetric(command.stern_plane_rad, p.stern_plane_limit_rad) - delta_s) *
                         model.fin_rate_per_error;
  rate.rpm = (clipSymmetric(command.rpm, p.rpm_limit) - n_rpm) * model.propeller_rate_per_error;

  // Kinematics η̇ = J(η) ν (Fossen 2021, ch. 2).
  const double sp = trig.sin_roll;
  const double cp = trig.cos_roll;
  const Mat3<double> ned_R_body = rotZyxFromTrig(trig);
  rate.eta.head<3>() = ned_R_body * nu.head<3>();
  const double inv_ct = 1.0 / trig.cos_pitch;
  const double tt = trig.sin_pitch * inv_ct;
  rate.eta(3) = nu(3) + sp * tt * nu(4) + cp * tt * nu(5);
  rate.eta(4) = cp * nu(4) - sp * nu(5);
  rate.eta(5) = (sp * nu(4) + cp * nu(5)) * inv_ct;
  return rate;
}

}  // namespace auvlos::sim
