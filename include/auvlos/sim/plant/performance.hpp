/// @file
/// Manoeuvring figures of the plant, measured by flying it open loop (no controller, no
/// current) through its allocation (vehicle.hpp: any registered model, the generalised rudder,
/// stern plane and rpm commands as the autopilot gives them; the limits are the vehicle's
/// `rudder_limit_rad` and `rpm_limit`, the keys every model shares): the steady speed at a
/// propeller rpm, and the steady turn at full rudder (the
/// turning-circle trial of ship manoeuvring, ITTC 7.5-04-02-01). The simulator uses them where
/// a vehicle figure is needed (the speed range of the scenario keys, the turning radius of
/// turn anticipation); `auvsim --performance` prints them.
///
/// References: T. I. Fossen, Handbook of Marine Craft Hydrodynamics and Motion Control,
/// 2nd ed., Wiley 2021, §13.1 (turning circle, steady turning rate and radius R = U / r).
#pragma once

#include "auvlos/sim/plant/vehicle.hpp"

namespace auvlos::sim {

/// Time flown before a figure is read [s]: 15 surge time constants (20 s, remus100.hpp) of a
/// speed that settles with e^(-t/T); the turn settles faster (yaw, 1 s).
inline constexpr double kPerformanceSettleTime_s = 300.0;

/// Steady straight, level run at a fixed rpm.
struct SteadySpeed {
  double rpm{0.0};        ///< propeller speed held (clipped to the rpm limit) [rpm]
  double speed_mps{0.0};  ///< steady surge speed through the water [m/s]
};

/// Steady turn at full rudder, the rpm held at its straight-run value.
struct SteadyTurn {
  double approach_speed_mps{0.0};  ///< straight-run speed before the rudder is put over [m/s]
  double rpm{0.0};                 ///< propeller speed held [rpm]
  double rudder_rad{0.0};          ///< rudder angle held (the rudder limit) [rad]
  double speed_mps{0.0};           ///< steady horizontal speed in the turn [m/s]
  double yaw_rate_radps{0.0};      ///< steady turning rate r [rad/s]
  double radius_m{0.0};            ///< steady turning radius R = U / r [m]
};

/// The steady straight-run speed at `rpm` (level, stern plane and rudder at 0).
/// @throws std::runtime_error when the plant refuses a step
SteadySpeed measureSteadySpeed(const VehicleConfig& vehicle, double rpm);

/// The rpm whose steady straight-run speed is `speed_mps` (bisection on measureSteadySpeed,
/// to 1e-6 m/s), at most the rpm limit.
/// @throws std::invalid_argument when speed_mps is not in (0, the speed at the rpm limit]
double rpmForSteadySpeed(const VehicleConfig& vehicle, double speed_mps);

/// The steady turn at full (starboard) rudder from a straight run at `approach_speed_mps`,
/// the rpm of that run held.
/// @throws std::invalid_argument as rpmForSteadySpeed; std::runtime_error when the plant
///         refuses a step
SteadyTurn measureFullRudderTurn(const VehicleConfig& vehicle, double approach_speed_mps);

}  // namespace auvlos::sim
