/// @file
/// The simulator's scenario: everything one `auvsim` run needs, as plain host-side values.
///
/// A `Scenario` is what `loadScenario()` makes of a YAML file (see docs/scenario-format.md).
/// Every member has the documented default as its initialiser, so a default-constructed
/// `Scenario` is the table of defaults. Angles are stored in radians (`*_rad`); the file
/// spells them in degrees (`*_deg`) and the loader converts at the edge. Positions are NED
/// [m] (z = depth, down positive).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "auvlos/field/potential_field.hpp"
#include "auvlos/mission/mission.hpp"
#include "auvlos/planner/field_planner.hpp"
#include "auvlos/sim/nav/nav_faults.hpp"
#include "auvlos/sim/plant/current.hpp"
#include "auvlos/sim/plant/plant.hpp"
#include "auvlos/sim/plant/remus100.hpp"
#include "auvlos/sim/plant/vehicle.hpp"
#include "auvlos/types.hpp"

namespace auvlos::sim {

/// Fastest speed command a scenario may give, on a leg (`waypoints[i].speed_mps`) or for the
/// mission (`speed_mps`) [m/s]. Derived from the plant: the REMUS 100's steady straight-run
/// speed at its propeller limit (1525 rpm) is 2.554 m/s (`auvsim SCENARIO.yaml --performance`,
/// checked in tests/sim/plant/test_performance.cpp); 2.5 m/s leaves the speed loop's feedback
/// 33 rpm of headroom above the feed-forward (594.52 rpm/(m/s) x 2.5 + 5.48 = 1492 rpm).
/// A vehicle made slower (`vehicle.rpm_limit`) shows an unreachable command as
/// `propeller_saturated_s` in the summary.
inline constexpr double kMaxSpeedCommand_mps = 2.5;

/// Where the reference path comes from (exactly one per scenario).
enum class PathSource : std::uint8_t {
  kWaypoints,  ///< `waypoints:` list flown by LOS guidance
  kPlanner,    ///< `planner:` potential-field plan from start to goal, flown by LOS guidance
  kPathField,  ///< `path_field:` a line/orbit vector field commands the course directly
};

using auvlos::LosLaw;           // los | ilos | alos (the core guidance law of an axis)
using auvlos::HeadingLaw;       // smc | lqr (the core autopilot's enum)
using auvlos::VerticalControl;  // pitch | depth
enum class FieldShape : std::uint8_t { kLine, kOrbit };

/// One waypoint of `waypoints:`.
struct ScenarioWaypoint {
  Vec3<double> pos_ned_m{Vec3<double>::Zero()};  ///< position, NED [m]
  double speed_mps{0.0};                         ///< speed on the leg ending here; 0 = `speed_mps` [m/s]
};

/// A spherical (3-D) or cylindrical (2-D, given as [x, y]) obstacle of `planner.obstacles`.
struct ScenarioObstacle {
  Vec3<double> center_ned_m{Vec3<double>::Zero()};  ///< centre, NED [m]
  double radius_m{1.0};                             ///< radius [m]
};

struct InitialConfig {
  Vec3<double> pos_ned_m{Vec3<double>::Zero()};  ///< start position, NED [m]
  double heading_rad{0.0};                       ///< start heading psi [rad]
  double pitch_rad{0.0};                         ///< start pitch theta, > 0 nose up [rad]
  double speed_mps{0.0};                         ///< start surge speed u [m/s]
};

/// `planner:` the plan's end points and obstacles; its field and streamline parameters are
/// the core's own structs, bound key by key by the loader.
struct PlannerConfig {
  bool has_start{false};                          ///< false: start at `initial.position_ned_m`
  Vec3<double> start_ned_m{Vec3<double>::Zero()}; ///< plan start, NED [m]
  Vec3<double> goal_ned_m{Vec3<double>::Zero()};  ///< plan goal, NED [m] (required)
  std::vector<ScenarioObstacle> obstacles;        ///< obstacles
  PotentialFieldParams<double> field{};           ///< attractive and repulsive gains, distances
  FieldPlannerParams<double> plan{};              ///< streamline step, budget, stall and decimation
};

/// The geometry of a `path_field:` mission; the fields' parameters (approach angle, gain,
/// depth LOS) are the core's, in `Scenario::mission.line` and `.orbit`.
struct PathFieldConfig {
  FieldShape shape{FieldShape::kLine};            ///< line or orbit (required)
  Vec3<double> origin_ned_m{Vec3<double>::Zero()};///< line: a point on it; orbit: centre, NED [m]
  double course_rad{0.0};                         ///< line: its course chi_q [rad]
  double radius_m{50.0};                          ///< orbit radius rho [m]
  bool clockwise{true};                           ///< orbit direction seen from above
  double depth_m{0.0};                            ///< depth held while following [m]
  double length_m{400.0};                         ///< mission ends after this distance flown [m]
};

struct SimConfig {
  double dt_s{0.02};               ///< control and plant step [s]
  double t_max_s{600.0};           ///< time limit [s]
  double log_rate_hz{10.0};        ///< CSV rows per simulated second [Hz]
  Integrator integrator{Integrator::kRk4};  ///< plant integrator (plant.hpp)
  std::uint32_t seed{1};           ///< RNG seed (current variation)
};

/// The water the vehicle flies in: the free surface is z = 0 (NED, z down); a seabed is optional.
struct EnvironmentConfig {
  double seabed_depth_m{0.0};  ///< depth of a flat seabed, > 0; 0 = no seabed [m]
};

struct OutputsConfig {
  std::string dir;           ///< output folder; empty = out/<scenario name>
  bool csv{true};            ///< write log.csv
  bool summary_json{true};   ///< write summary.json
  bool plots{true};          ///< run the plot hook after the run
};

/// A whole scenario. Defaults are the documented ones (docs/scenario-format.md).
struct Scenario {
  std::string name;                          ///< defaults to the file's stem
  std::string description;                   ///< free text
  std::string source_file;                   ///< the file it was loaded from (set by the loader)
  VehicleConfig vehicle{};                   ///< the model flown and its constants (vehicle.hpp)
  InitialConfig initial{};
  PathSource path_source{PathSource::kWaypoints};
  std::vector<ScenarioWaypoint> waypoints;   ///< for kWaypoints
  PlannerConfig planner{};                   ///< for kPlanner
  PathFieldConfig path_field{};              ///< for kPathField
  /// The core tick's parameters (`auvlos::Mission`), bound key by key by the loader: the
  /// navigation check (`navigation.monitor`), guidance (`guidance`, `speed_mps`), the path
  /// fields (`path_field`) and the controllers (`control`, actuator limits from `vehicle`).
  /// Their defaults are the core's own; nothing is copied in between.
  MissionParams<double> mission{};
  double capture_m{2.0};                     ///< `guidance.capture_m`: |y_e|, |z_e| below this count as captured [m]
  CurrentModelParams current{};             ///< mean current and its variation (seed: sim.seed)
  NavigationConfig navigation{};             ///< navigation noise and faults (the health check: mission.navigation)
  EnvironmentConfig environment{};
  SimConfig sim{};
  OutputsConfig outputs{};
};

const char* toString(PathSource v) noexcept;
const char* toString(LosLaw v) noexcept;
const char* toString(HeadingLaw v) noexcept;
const char* toString(Integrator v) noexcept;
const char* toString(FieldShape v) noexcept;
const char* toString(VerticalControl v) noexcept;

}  // namespace auvlos::sim
