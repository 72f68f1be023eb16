// A reduced vehicle for closed-loop tests of the tick: Nomoto yaw, second-order pitch,
// first-order surge and NED kinematics, integrated with small explicit Euler sub-steps.
// It is written from the models the controllers assume (their headers cite them), with its
// own coefficients so that tests can introduce model mismatch.
#pragma once

#include <cmath>

#include "auvlos/autopilot/autopilot.hpp"

namespace test_vehicle {

template <class T>
struct Coefficients {
  T nomoto_gain_1ps{T(0.3)};        // K: steady yaw rate per rudder angle [1/s]
  T nomoto_time_constant_s{T(1.2)};  // T [s]
  T pitch_gain_1ps{T(0.6)};         // K_theta: nose-down rate per stern-plane angle [1/s]
  T pitch_time_constant_s{T(0.7)};   // T_theta [s]
  T restoring_1ps2{T(0.8)};          // omega_theta^2 [1/s^2]
  T surge_time_constant_s{T(5)};     // first-order surge lag [s]
  T mps_per_rpm{T(1.0 / 597.6)};     // steady speed per rpm [m/s/rpm]
};

template <class T>
struct Vehicle {
  Coefficients<T> c{};
  auvlos::NavState<T> nav{};

  void step(const auvlos::ActuatorCommand<T>& cmd, T dt_s, int substeps = 10) {
    using std::cos;
    using std::sin;
    const T h = dt_s / T(substeps);
    for (int i = 0; i < substeps; ++i) {
      const T r_dot = (c.nomoto_gain_1ps * cmd.rudder_rad - nav.yaw_rate_radps) / c.nomoto_time_constant_s;
      const T q_dot = (-c.pitch_gain_1ps * cmd.stern_plane_rad - nav.pitch_rate_radps) / c.pitch_time_constant_s -
                      c.restoring_1ps2 * sin(nav.pitch_rad);
      const T u_dot = (c.mps_per_rpm * cmd.rpm - nav.surge_mps) / c.surge_time_constant_s;
      const T u = nav.surge_mps;
      nav.pos_ned += h * u *
                     auvlos::Vec3<T>(cos(nav.heading_rad) * cos(nav.pitch_rad),
                                     sin(nav.heading_rad) * cos(nav.pitch_rad), -sin(nav.pitch_rad));
      nav.heading_rad += h * nav.yaw_rate_radps;
      nav.pitch_rad += h * nav.pitch_rate_radps;
      nav.yaw_rate_radps += h * r_dot;
      nav.pitch_rate_radps += h * q_dot;
      nav.surge_mps += h * u_dot;
    }
  }
};

}  // namespace test_vehicle
