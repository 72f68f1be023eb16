/// @file
/// One logged tick of a closed-loop run: plant state, actuators, commands, guidance outputs.
#pragma once

#include <array>

#include "auvlos/nav/nav_state.hpp"
#include "auvlos/types.hpp"

namespace auvlos::sim {

/// What the CSV log holds per row (columns in `kCsvColumns`, same order).
struct TickSample {
  double t_s{0.0};                                ///< simulated time [s]
  Vec6<double> eta{Vec6<double>::Zero()};         ///< x, y, z [m] (NED), phi, theta, psi [rad]
  Vec6<double> nu{Vec6<double>::Zero()};          ///< u, v, w [m/s], p, q, r [rad/s] (body)
  Vec3<double> actuators{Vec3<double>::Zero()};   ///< delta_r, delta_s [rad] the fins realise, n [rpm] (states)
  Vec3<double> commands{Vec3<double>::Zero()};    ///< delta_r, delta_s [rad], n [rpm] (the autopilot's command)
  double psi_d_rad{0.0};                          ///< heading command [rad]
  double theta_d_rad{0.0};                        ///< pitch command [rad]
  double u_d_mps{0.0};                            ///< speed command [m/s]
  int segment{0};                                 ///< active segment index (from waypoint k to k+1)
  Vec3<double> track_error_m{Vec3<double>::Zero()};  ///< x_e, y_e, z_e in the path frame [m]
  double v_e_m2{0.0};                             ///< V_e = (y_e^2 + z_e^2) / 2 [m^2]
  const char* status{"ok"};                       ///< guidance status name
  const char* nav_health{"ok"};                   ///< navigation-health check (NavHealth name)
  const char* nav_action{"use"};                  ///< use, dead_reckon or hold
  double nav_fix_age_s{0.0};                      ///< time since the last accepted position fix [s]
  NavState<double> nav{};                         ///< the navigation sample the tick was given
  bool rudder_saturated{false};       ///< the heading loop's rudder command is at the rudder limit
  bool stern_plane_saturated{false};  ///< the pitch loop's stern-plane command is at its limit
  bool propeller_saturated{false};    ///< the speed loop's propeller command is at the rpm limit
  std::array<double, 4> fins_rad{};               ///< fin states delta_1 .. delta_4 [rad] (vehicle.hpp)
  std::array<double, 4> fin_commands_rad{};       ///< fin commands after the allocation [rad]
};

}  // namespace auvlos::sim
