/// @file
/// Configuration of the auvlos firmware images. The tick itself is the core's
/// `auvlos::Mission` (include/auvlos/mission/mission.hpp): LOS guidance with
/// waypoint switching -> heading and pitch sliding-mode control -> speed control, in ONE place
/// for the simulator, the replay tool, the C API and these images. The example image, the
/// semihosting test image and the host table program all run it, so the host-vs-target
/// comparison and the size, stack and instruction figures are of what flies.
///
/// This header only fixes what a firmware build chooses: the mission capacity, the feature set
/// (what the demo flies: SMC heading over waypoints, LOS pitch), the control period and the
/// parameter set of the demo vehicle.
#pragma once

#include <cstddef>

#include "auvlos/features.hpp"
#include "auvlos/mission/mission.hpp"
#include "auvlos/path/waypoint_path.hpp"
#include "auvlos/types.hpp"

namespace auvlos::firmware {

/// Waypoint capacity of the firmware mission.
inline constexpr std::size_t kMissionCapacity = 8;

/// The waypoints of a firmware mission.
template <class T>
using MissionPath = WaypointPath<T, kMissionCapacity>;

/// What the images' mission flies, and so all that their core compiles in: SMC heading,
/// LOS pitch (no depth hold), waypoints (no vector fields). The LQR heading law and its
/// DARE design are not linked; firmwareParams() selects nothing else.
using GncFeatures = auvlos::SmcWaypointFeatures;

/// The guidance-and-control tick of the images: the core's Mission with GncFeatures.
template <class T>
using GncMission = auvlos::Mission<T, kMissionCapacity, GncFeatures>;

/// The core's Mission with every feature (what the C API and the simulator run), for the
/// full core's size figure.
template <class T>
using GncMissionFull = auvlos::Mission<T, kMissionCapacity>;

/// Control period dt of the fixed-rate loop [s] (10 Hz).
template <class T>
inline constexpr T kControlPeriodS = T(0.1);

/// Parameters of the demo vehicle: 8 m look-ahead on both axes, pitch commands within
/// 0.35 rad (20 deg); SMC heading, LOS pitch (no depth hold), the rest the core defaults.
template <class T>
MissionParams<T> firmwareParams() noexcept {
  MissionParams<T> p;
  p.guidance.lookahead_h_m = T(8);
  p.guidance.lookahead_v_m = T(8);
  p.guidance.max_pitch_rad = T(0.35);
  return p;
}

}  // namespace auvlos::firmware
