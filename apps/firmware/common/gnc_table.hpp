/// @file
/// The demonstration mission and the fixed input table of the host-vs-target comparison.
///
/// The table is a sequence of navigation samples along the mission (starting before w_0,
/// crossing every end plane, one non-finite sample, ending past the last waypoint), fed in
/// order into one fresh GncMission. Inputs are double literals cast to the build's scalar, so
/// host and target start from bit-identical values.
#pragma once

#include <cstddef>
#include <limits>

#include "common/gnc_config.hpp"

namespace auvlos::firmware {

/// Four waypoints in NED [m]: north at 5 m depth, east while descending to 10 m, then west
/// at 1.0 m/s on the last leg.
template <class T>
[[nodiscard]] Status makeDemoMission(MissionPath<T>& mission) noexcept {
  mission.clear();
  Status s = mission.add(Vec3<T>(T(0), T(0), T(5)));
  s = (s == Status::kOk) ? mission.add(Vec3<T>(T(40), T(0), T(5))) : s;
  s = (s == Status::kOk) ? mission.add(Vec3<T>(T(40), T(40), T(10))) : s;
  s = (s == Status::kOk) ? mission.add(Vec3<T>(T(0), T(40), T(10)), T(1)) : s;
  return s;
}

/// Parameters the table is flown with: the images' own, with the navigation check's credible
/// speed opened up. The table samples the mission coarsely (5-8 m per row at the 0.1 s period,
/// tens of metres per second) so that 26 rows cross every end plane; at the default 3 m/s
/// every row would be a position jump, dead-reckoned, and the rows would test the navigation
/// check instead of guidance and control. The one non-finite row is still held by the check.
template <class T>
MissionParams<T> tableParams() noexcept {
  MissionParams<T> p = firmwareParams<T>();
  p.navigation.max_speed_mps = T(100);
  return p;
}

/// One row of the input table (SI units, NED, ZYX Euler angles).
struct TableInput {
  double north_m, east_m, down_m;                      // position [m]
  double roll_rad, pitch_rad, yaw_rad;                 // attitude [rad]
  double surge_mps, pitch_rate_radps, yaw_rate_radps;  // [m/s], [rad/s]
};

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// clang-format off
inline constexpr TableInput kTableInputs[] = {
    {-2.0, 3.0, 7.0, 0.02, -0.05, 0.4, 1.0, 0.01, -0.03},
    {3.0, -2.5, 4.0, -0.02, 0.05, -0.3, 1.05, -0.01, 0.03},
    {8.0, 1.8, 5.5, 0.02, -0.05, 0.15, 1.1, 0.01, -0.03},
    {13.0, -1.2, 6.2, -0.02, 0.05, -0.05, 1.15, -0.01, 0.03},
    {18.0, 0.7, 4.8, 0.02, -0.05, 0.6, 1.2, 0.01, -0.03},
    {23.0, -4.0, 5.1, -0.02, 0.05, -3.3, 1.25, -0.01, 0.03},
    {28.0, 2.2, 3.9, 0.02, -0.05, 3.4, 1.3, 0.01, -0.03},
    {33.0, 0.3, 5.0, -0.02, 0.05, 0.02, 1.35, -0.01, 0.03},
    {38.0, -0.6, 5.3, 0.02, -0.05, -0.1, 1.4, 0.01, -0.03},
    {40.5, 1.0, 5.725, 0.01, 0.1, 1.77, 1.3, -0.02, 0.05},
    {38.0, 6.0, 4.55, 0.01, -0.1, 1.37, 1.28, -0.02, -0.05},
    {43.1, 12.0, 6.8, 0.01, 0.1, 1.77, 1.26, -0.02, 0.05},
    {38.6, 18.0, 9.25, 0.01, -0.1, 1.37, 1.24, -0.02, -0.05},
    {40.8, 24.0, 7.6, 0.01, 0.1, 1.77, 1.22, -0.02, 0.05},
    {42.6, 30.0, 8.85, 0.01, -0.1, 1.37, 1.2, -0.02, -0.05},
    {39.1, 36.0, 8.7, 0.01, 0.1, 1.77, 1.18, -0.02, 0.05},
    {kNaN, 20.0, 7.0, 0.0, 0.0, 1.5, 1.3, 0.0, 0.0},
    {40.5, 39.0, 10.2, 0.0, 0.0, 1.6, 1.3, 0.0, 0.0},
    {40.5, 41.0, 10.2, 0.0, 0.0, 1.6, 1.3, 0.0, 0.0},
    {36.0, 41.5, 10.5, -0.03, 0.02, 3.2, 1.03, 0.0, -0.01},
    {28.0, 39.2, 9.5, -0.03, 0.02, 3.0, 0.97, 0.0, -0.01},
    {20.0, 42.4, 11.5, -0.03, 0.02, 3.2, 1.03, 0.0, -0.01},
    {12.0, 37.0, 10.0, -0.03, 0.02, 3.0, 0.97, 0.0, -0.01},
    {4.0, 40.2, 8.0, -0.03, 0.02, 3.2, 1.03, 0.0, -0.01},
    {-1.0, 40.4, 10.1, -0.03, 0.02, 3.0, 0.97, 0.0, -0.01},
    {-3.0, 39.5, 10.0, -0.03, 0.02, 3.2, 1.03, 0.0, -0.01},
};
// clang-format on

inline constexpr std::size_t kTableRows = sizeof(kTableInputs) / sizeof(kTableInputs[0]);

/// The navigation state of a table row in the build's scalar.
template <class T>
NavState<T> toNavState(const TableInput& in) noexcept {
  NavState<T> nav;
  nav.pos_ned = Vec3<T>(static_cast<T>(in.north_m), static_cast<T>(in.east_m),
                        static_cast<T>(in.down_m));
  nav.roll_rad = static_cast<T>(in.roll_rad);
  nav.pitch_rad = static_cast<T>(in.pitch_rad);
  nav.heading_rad = static_cast<T>(in.yaw_rad);
  nav.surge_mps = static_cast<T>(in.surge_mps);
  nav.pitch_rate_radps = static_cast<T>(in.pitch_rate_radps);
  nav.yaw_rate_radps = static_cast<T>(in.yaw_rate_radps);
  return nav;
}

}  // namespace auvlos::firmware
