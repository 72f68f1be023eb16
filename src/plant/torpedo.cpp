// Torpedo AUV equations of motion (see include/auvlos/sim/plant/torpedo.hpp for references,
// conventions and the decisions on the published model's quirks).
//
// The published torpedo is the REMUS 100 model with its two fin pairs replaced by four lift-only
// fins (no fin drag) and T_n = 0.1 s. Forces add, so ν̇ is the REMUS 100 derivative with its
// fins at zero (hull, damping, Coriolis, cross-flow, restoring, propeller, kinematics) plus
// M⁻¹ Σ τ_k of the four fins.
#include "auvlos/sim/plant/torpedo.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "../detail/checks.hpp"
#include "auvlos/sim/plant/free_surface.hpp"
#include "basic_plant.ipp"

namespace auvlos::sim {
namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;
constexpr double kDegToRad = kPi / 180.0;
// The REMUS 100 model's roll moment per propeller torque (remus100.cpp applies it): the
// torpedo's own factor replaces it.
constexpr double kRemusPropellerTorqueScale = 0.1;

void requireTorpedoParam(bool ok, const std::string& field, const char* rule) {
  detail::requireParam(ok, "TorpedoParams", field.c_str(), rule);
}

void validate(const TorpedoParams& p) {
  const double length = p.hull.length_m;
  for (int k = 0; k < kTorpedoFins; ++k) {
    const TorpedoFin& f = p.fins[static_cast<std::size_t>(k)];
    const std::string fin = "fins[" + std::to_string(k) + "].";
    requireTorpedoParam(std::isfinite(f.mount_angle_rad), fin + "mount_angle_rad", "must be finite");
    requireTorpedoParam(std::isfinite(f.area_m2) && f.area_m2 > 0.0, fin + "area_m2", "must be finite and > 0");
    requireTorpedoParam(std::isfinite(f.lift_slope), fin + "lift_slope", "must be finite");
    requireTorpedoParam(std::isfinite(f.radius_m) && f.radius_m >= 0.0, fin + "radius_m", "must be finite and >= 0");
    requireTorpedoParam(std::isfinite(f.x_from_tail_m) && f.x_from_tail_m >= 0.0 && f.x_from_tail_m <= length,
                        fin + "x_from_tail_m", "must be within [0, hull length]");
    requireTorpedoParam(std::isfinite(f.time_constant_s) && f.time_constant_s > 0.0, fin + "time_constant_s",
                        "must be finite and > 0");
    requireTorpedoParam(std::isfinite(f.limit_rad) && f.limit_rad > 0.0 && f.limit_rad < 0.5 * kPi,
                        fin + "limit_rad", "must be within (0, pi/2)");
  }
  requireTorpedoParam(std::isfinite(p.propeller_roll_torque_factor), "propeller_roll_torque_factor",
                      "must be finite");
}

// Propeller torque K_p [N m] at the clipped rpm (the REMUS 100 propeller map, [3]).
double propellerTorque(const Remus100Params& p, double rpm, double speed_mps) {
  const double n_rps = std::clamp(rpm, -p.rpm_limit, p.rpm_limit) / 60.0;
  const double d5 = std::pow(p.propeller_diameter_m, 5);
  double torque = p.density_kgpm3 * d5 * p.kq0 * std::abs(n_rps) * n_rps;
  if (n_rps > 0.0) {
    const double advance = p.advance_speed_ratio * speed_mps / p.propeller_diameter_m * std::abs(n_rps);
    torque += p.density_kgpm3 * d5 * (p.kq_max - p.kq0) / p.advance_ratio_max * advance;
  }
  return torque;
}

// A direction cosine with the rounding of sin/cos at multiples of 90° removed (cos 90° is
// 6e-17 in floating point), so the allocation on a cross tail is exactly ±δ.
double snapped(double x) { return std::abs(x) < 1e-12 ? 0.0 : x; }

}  // namespace

Remus100Params torpedoDefaultHull() noexcept {
  Remus100Params p;
  p.propeller_time_constant_s = 0.1;  // the published torpedo's T_n (REMUS: 1.0 s)
  return p;
}

std::array<TorpedoFin, kTorpedoFins> torpedoDefaultFins() noexcept {
  std::array<TorpedoFin, kTorpedoFins> fins{};
  const double mount_deg[kTorpedoFins] = {270.0, 90.0, 180.0, 0.0};
  const double lift_slope[kTorpedoFins] = {0.5, 0.5, 0.7, 0.7};
  for (std::size_t k = 0; k < fins.size(); ++k) {
    fins[k].mount_angle_rad = mount_deg[k] * kDegToRad;
    fins[k].lift_slope = lift_slope[k];
  }
  return fins;
}

TorpedoModel makeTorpedo(const TorpedoParams& params) {
  TorpedoModel model;
  model.hull = makeRemus100(params.hull);  // validates the hull, derives M, D, hull lift/drag
  validate(params);
  model.params = params;
  const double rho = params.hull.density_kgpm3;
  for (std::size_t k = 0; k < params.fins.size(); ++k) {
    const TorpedoFin& f = params.fins[k];
    const double s = std::sin(f.mount_angle_rad);
    const double c = std::cos(f.mount_angle_rad);
    const double x = -0.5 * params.hull.length_m + f.x_from_tail_m;
    model.fin_sin[k] = s;
    model.fin_cos[k] = c;
    model.fin_x_m[k] = x;
    // τ_k / f_k = [F; R × F] / f with F = f [0, sin φ, −cos φ], R = [x, c_r cos φ, c_r sin φ].
    model.fin_force_per_lift[k] << 0.0, s, -c, -f.radius_m, x * c, x * s;
    model.fin_accel_per_lift[k] = model.hull.mass_inverse * model.fin_force_per_lift[k];
    model.fin_lift_gain[k] = 0.5 * rho * f.area_m2 * f.lift_slope;
  }
  return model;
}

TorpedoVector toVector(const TorpedoState& state) noexcept {
  TorpedoVector x;
  x << state.eta, state.nu, state.fin_rad[0], state.fin_rad[1], state.fin_rad[2], state.fin_rad[3], state.rpm;
  return x;
}

TorpedoState torpedoFromVector(const TorpedoVector& x) noexcept {
  TorpedoState s;
  s.eta = x.head<6>();
  s.nu = x.segment<6>(6);
  for (std::size_t k = 0; k < s.fin_rad.size(); ++k) {
    s.fin_rad[k] = x(12 + static_cast<Eigen::Index>(k));
  }
  s.rpm = x(16);
  return s;
}

TorpedoStateRate stateDerivative(const TorpedoModel& model, const TorpedoState& state,
                                 const TorpedoCommand& command, const Current& current) noexcept {
  return stateDerivative(model, state, command, current, attitudeTrig(state.eta));
}

TorpedoStateRate stateDerivative(const TorpedoModel& model, const TorpedoState& state,
                                 const TorpedoCommand& command, const Current& current,
                                 const AttitudeTrig& trig) noexcept {
  const TorpedoParams& p = model.params;
  // Hull, propeller thrust and torque, restoring and kinematics: the REMUS 100 terms with its
  // fins at zero (they then give no force; the REMUS lag rates are not used).
  PlantState hull_state;
  hull_state.eta = state.eta;
  hull_state.nu = state.nu;
  hull_state.rpm = state.rpm;
  const PlantStateRate hull_rate = stateDerivative(model.hull, hull_state, ActuatorCommand{}, current, trig);

  TorpedoStateRate rate;
  rate.eta = hull_rate.eta;
  rate.nu = hull_rate.nu;
  if (p.propeller_roll_torque_factor != kRemusPropellerTorqueScale) {
    const double torque = propellerTorque(p.hull, state.rpm, state.nu.head<3>().norm());
    rate.nu += model.hull.mass_inverse.col(3) * ((p.propeller_roll_torque_factor - kRemusPropellerTorqueScale) * torque);
  }

  // Relative velocity in {b} (no vertical current).
  const double psi = state.eta(5);
  const bool has_current = current.speed_mps != 0.0;
  const double u_r = state.nu(0) - (has_current ? current.speed_mps * std::cos(current.direction_rad - psi) : 0.0);
  const double v_r = state.nu(1) - (has_current ? current.speed_mps * std::sin(current.direction_rad - psi) : 0.0);
  const double w_r = state.nu(2);

  // Fins: lift f_k = ½ ρ A CL δ_k U_k², acting along [0, sin φ, −cos φ] at R_k, times the
  // submerged share of the hull section at the fin's station (free_surface.hpp: depth
  // z − x_k sin θ; exactly 1 more than a hull radius under water, so the model is unchanged
  // there), as the REMUS 100's fins and the propeller are.
  const double radius_m = 0.5 * p.hull.diameter_m;
  const double sin_theta = trig.sin_pitch;
  for (std::size_t k = 0; k < state.fin_rad.size(); ++k) {
    const double vs = v_r * model.fin_sin[k];
    const double wc = w_r * model.fin_cos[k];
    const double in_plane2 = p.fin_speed == FinSpeed::kSumOfSquares ? vs * vs + wc * wc : (vs - wc) * (vs - wc);
    const double wet = submergedFraction(state.eta(2) - model.fin_x_m[k] * sin_theta, radius_m);
    const double lift = wet * model.fin_lift_gain[k] * state.fin_rad[k] * (u_r * u_r + in_plane2);
    rate.nu += lift * model.fin_accel_per_lift[k];
    const TorpedoFin& fin = p.fins[k];
    const double cmd = std::clamp(command.fin_rad[k], -fin.limit_rad, fin.limit_rad);
    rate.fin_rad[k] = (cmd - state.fin_rad[k]) / fin.time_constant_s;
  }
  rate.rpm = (command.rpm - state.rpm) / p.hull.propeller_time_constant_s;
  return rate;
}

TorpedoCommand allocate(const TorpedoModel& model, const ActuatorCommand& generalised) noexcept {
  TorpedoCommand cmd;
  for (std::size_t k = 0; k < cmd.fin_rad.size(); ++k) {
    const double delta = -snapped(model.fin_sin[k]) * generalised.rudder_rad +
                         snapped(model.fin_cos[k]) * generalised.stern_plane_rad;
    const double limit = model.params.fins[k].limit_rad;
    cmd.fin_rad[k] = std::clamp(delta, -limit, limit);
  }
  cmd.rpm = generalised.rpm;
  return cmd;
}

template class BasicPlant<TorpedoVehicle>;

}  // namespace auvlos::sim
