/// @file
/// The core Mission a scenario flies: its capacities, its path, and the one routine that sets
/// it up. The scenario holds the core's own parameter struct (`Scenario::mission`), so nothing
/// is copied here; the simulator, the replay tool and the loader's validation all set up their
/// Mission with `setUpMission`, so they fly exactly the tick firmware runs.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "auvlos/field/potential_field.hpp"
#include "auvlos/mission/mission.hpp"
#include "auvlos/planner/field_planner.hpp"
#include "auvlos/sim/scenario/scenario.hpp"

namespace auvlos::sim {

/// Waypoint capacity of the guidance in the simulator.
inline constexpr std::size_t kSimMaxWaypoints = 256;
/// Obstacle capacity of the planner's potential field in the simulator.
inline constexpr std::size_t kSimMaxObstacles = 16;

/// The simulator's mission object (large: keep it on the heap).
using SimMission = Mission<double, kSimMaxWaypoints>;
/// The guidance path of the simulator.
using SimPath = SimMission::Path;

/// The planner's potential field around the scenario's obstacles.
PotentialFieldParams<double> potentialFieldParams(const Scenario& s);
/// The planner's streamline and decimation parameters.
FieldPlannerParams<double> plannerParams(const Scenario& s);

/// The `waypoints:` list as a guidance path (per-waypoint speeds kept).
/// @throws std::invalid_argument naming the problem (more than kSimMaxWaypoints, or a
///         waypoint the path refuses); the loader has rejected both before a run starts
SimPath waypointPath(const Scenario& s);

/// A value the core refused: the scenario key to blame and why.
struct CoreParamError {
  std::string key;   ///< full dotted key (or section) of the scenario
  std::string what;  ///< message, e.g. "rejected by the heading controller (invalid_parameter)"
};

/// Configure `mission` with the scenario's parameters and start it on its path: `path` for a
/// waypoint or planner scenario, the `path_field` line or orbit otherwise.
/// @return the first refusal (key and reason), or nothing when the mission is ready to fly
std::optional<CoreParamError> setUpMission(const Scenario& s, const SimPath& path, SimMission& mission);

/// Run every core validation the scenario's run would meet (each stage's parameters, the
/// mission set-up on its waypoints or field, the planner, capacities) without flying.
/// @return the first refusal, or nothing when the run can be set up
std::optional<CoreParamError> checkCoreParams(const Scenario& s);

}  // namespace auvlos::sim
