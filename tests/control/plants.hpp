// Nominal linear plants for the closed-loop tests of the controllers (double precision,
// integrated with small forward-Euler sub-steps; controls held over a control step).
#pragma once

#include <cmath>

namespace auvlos_test {

/// First-order fin or propeller lag, x' = (cmd − x)/tau.
struct Lag {
  double tau_s{0.1};
  double state{0.0};
  void step(double cmd, double h) { state += h * (cmd - state) / tau_s; }
};

/// Nomoto yaw model T r' + r = K delta, psi' = r, behind a fin lag.
struct NomotoPlant {
  double gain_1ps{0.25};
  double time_constant_s{1.0};
  double psi_rad{0.0};
  double r_radps{0.0};
  Lag rudder{0.1, 0.0};
  void step(double rudder_cmd_rad, double dt_s, int substeps = 10) {
    const double h = dt_s / substeps;
    for (int i = 0; i < substeps; ++i) {
      rudder.step(rudder_cmd_rad, h);
      const double r_dot = (gain_1ps * rudder.state - r_radps) / time_constant_s;
      psi_rad += h * r_radps;
      r_radps += h * r_dot;
    }
  }
};

/// Pitch model T q' + q = −K delta_s − T w2 sin(theta), theta' = q, plus the depth
/// kinematics z' = −U sin(theta) at constant speed U (no heave velocity).
struct PitchPlant {
  double gain_1ps{0.6};
  double time_constant_s{0.69};
  double restoring_1ps2{0.815};
  double speed_mps{1.3};
  double theta_rad{0.0};
  double q_radps{0.0};
  double depth_m{0.0};
  Lag stern{0.1, 0.0};
  void step(double stern_cmd_rad, double dt_s, int substeps = 10) {
    const double h = dt_s / substeps;
    for (int i = 0; i < substeps; ++i) {
      stern.step(stern_cmd_rad, h);
      const double q_dot =
          (-gain_1ps * stern.state - q_radps) / time_constant_s - restoring_1ps2 * std::sin(theta_rad);
      depth_m += h * (-speed_mps * std::sin(theta_rad));
      theta_rad += h * q_radps;
      q_radps += h * q_dot;
    }
  }
};

/// Steady surge speed of the REMUS 100 model vs rpm (published points, linear interpolation).
inline double steadySpeedMps(double rpm) {
  static const double kRpm[] = {0, 400, 600, 777, 800, 1000, 1200, 1525};
  static const double kSpeed[] = {0, 0.660, 1.001, 1.2996, 1.338, 1.674, 2.009, 2.554};
  const double n = rpm < 0 ? 0 : (rpm > 1525 ? 1525 : rpm);
  for (int i = 1; i < 8; ++i) {
    if (n <= kRpm[i]) {
      const double f = (n - kRpm[i - 1]) / (kRpm[i] - kRpm[i - 1]);
      return kSpeed[i - 1] + f * (kSpeed[i] - kSpeed[i - 1]);
    }
  }
  return kSpeed[7];
}

/// First-order surge model T_u u' + u = u_ss(n) behind the 1 s propeller lag.
struct SurgePlant {
  double time_constant_s{5.0};
  double speed_scale{1.0};  // model mismatch of the steady map
  double u_mps{0.0};
  Lag propeller{1.0, 0.0};
  void step(double rpm_cmd, double dt_s, int substeps = 10) {
    const double h = dt_s / substeps;
    for (int i = 0; i < substeps; ++i) {
      propeller.step(rpm_cmd, h);
      u_mps += h * (speed_scale * steadySpeedMps(propeller.state) - u_mps) / time_constant_s;
    }
  }
};

}  // namespace auvlos_test
