/// @file
/// The core parameter structs a scenario configures. One place maps the scenario file's view
/// (`Scenario`) onto what the core's `setParams` take, so the simulator runs exactly the
/// guidance-and-control code firmware runs, and the loader validates with the same code
/// before any output is touched.
#pragma once

#include <optional>
#include <string>

#include "auvlos/autopilot/autopilot.hpp"
#include "auvlos/field/line_field.hpp"
#include "auvlos/field/orbit_field.hpp"
#include "auvlos/field/potential_field.hpp"
#include "auvlos/guidance/los_guidance.hpp"
#include "auvlos/guidance/nav_monitor.hpp"
#include "auvlos/planner/field_planner.hpp"
#include "auvlos/sim/scenario/scenario.hpp"

namespace auvlos::sim {

/// Waypoint capacity of the guidance in the simulator.
inline constexpr std::size_t kSimMaxWaypoints = 256;
/// Obstacle capacity of the planner's potential field in the simulator.
inline constexpr std::size_t kSimMaxObstacles = 16;

/// Heading, pitch/depth and speed controllers; actuator limits from `vehicle`, the LQR's
/// design sample time from `sim.dt_s`.
AutopilotParams<double> autopilotParams(const Scenario& s);
/// LOS guidance: look-ahead, modes, switching, monitors, and the law of each axis.
LosParams<double> losParams(const Scenario& s);
/// Vertical LOS on depth of the path fields.
VerticalLosParams<double> fieldVerticalParams(const Scenario& s);
LineFieldParams<double> lineFieldParams(const Scenario& s);
OrbitFieldParams<double> orbitFieldParams(const Scenario& s);
PotentialFieldParams<double> potentialFieldParams(const Scenario& s);
FieldPlannerParams<double> plannerParams(const Scenario& s);

/// The guidance path of the simulator.
using SimPath = WaypointPath<double, kSimMaxWaypoints>;
/// The `waypoints:` list as a guidance path (per-waypoint speeds kept).
/// @throws std::invalid_argument naming the problem (more than kSimMaxWaypoints, or a
///         waypoint the path refuses); the loader has rejected both before a run starts
SimPath waypointPath(const Scenario& s);

/// A value the core refused: the scenario key to blame and why.
struct CoreParamError {
  std::string key;   ///< full dotted key (or section) of the scenario
  std::string what;  ///< message, e.g. "rejected by the heading controller (invalid_parameter)"
};

/// Run every core validation the scenario's run would meet (controllers, guidance against the
/// waypoints, fields, planner, capacities) without flying.
/// @return the first refusal, or nothing when the run can be set up
std::optional<CoreParamError> checkCoreParams(const Scenario& s);

}  // namespace auvlos::sim
