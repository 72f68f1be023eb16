/// @file
/// The set-up of one run: the path (planned around the obstacles for a planner scenario), the
/// plant in its initial state, the current, and the core's Mission (run_parts.hpp).
#include <stdexcept>
#include <string>

#include "run_parts.hpp"

#include "../detail/checks.hpp"

namespace auvlos::sim::run_detail {

namespace {

using detail::requireOk;

/// Plan around the obstacles; the outcome's mission status on failure.
MissionStatus planPathFor(const Scenario& s, Path& path) {
  if (s.planner.obstacles.size() > kSimMaxObstacles) {
    throw std::invalid_argument("planner.obstacles: at most " + std::to_string(kSimMaxObstacles));
  }
  PotentialField<double, kSimMaxObstacles> field;
  requireOk(field.setParams(potentialFieldParams(s)), "planner field parameters");
  requireOk(field.setGoal(s.planner.goal_ned_m), "planner.goal_ned_m");
  for (const auto& ob : s.planner.obstacles) {
    requireOk(field.addObstacle(ob.center_ned_m, ob.radius_m), "planner.obstacles");
  }
  const Vec3<double> start = s.planner.has_start ? s.planner.start_ned_m : s.initial.pos_ned_m;
  const FieldPlanResult<double> r = planPath(field, start, plannerParams(s), path);
  if (r.status == Status::kLocalMinimum) {
    return MissionStatus::kLocalMinimum;
  }
  return r.status == Status::kOk ? MissionStatus::kCompleted : MissionStatus::kPlannerFailed;
}

/// The initial pose η and velocity ν (actuators at rest).
std::pair<Vec6<double>, Vec6<double>> initialState(const Scenario& s) {
  Vec6<double> eta = Vec6<double>::Zero();
  Vec6<double> nu = Vec6<double>::Zero();
  eta.head<3>() = s.initial.pos_ned_m;
  eta[4] = s.initial.pitch_rad;
  eta[5] = s.initial.heading_rad;
  nu[0] = s.initial.speed_mps;
  return {eta, nu};
}

}  // namespace

Path scenarioPath(const Scenario& s, MissionStatus& plan) {
  plan = MissionStatus::kCompleted;
  Path path;
  if (s.path_source == PathSource::kPlanner) {
    plan = planPathFor(s, path);
  } else if (s.path_source == PathSource::kWaypoints) {
    path = waypointPath(s);
  }
  return path;
}

std::unique_ptr<VehiclePlant> initialPlant(const Scenario& s) {
  IntegratorOptions io;
  io.method = s.sim.integrator;
  auto plant = std::make_unique<VehiclePlant>(s.vehicle, io);
  const auto [eta0, nu0] = initialState(s);
  if (plant->setState(eta0, nu0) != PlantStatus::kOk) {
    throw std::invalid_argument("initial: the plant refused the initial state");
  }
  return plant;
}

CurrentModel currentOf(const Scenario& s) {
  CurrentModelParams cp = s.current;
  cp.seed = s.sim.seed;
  return CurrentModel(cp);
}

std::unique_ptr<SimMission> missionOf(const Scenario& s, const Path& path) {
  auto mission = std::make_unique<SimMission>();  // large: on the heap
  if (const auto refused = setUpMission(s, path, *mission)) {
    throw std::invalid_argument(refused->key + ": " + refused->what);
  }
  return mission;
}

}  // namespace auvlos::sim::run_detail
