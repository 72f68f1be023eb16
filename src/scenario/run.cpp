/// @file
/// runScenario: the closed loop plant -> guidance -> controllers -> plant, and the summary.
#include "auvlos/sim/scenario/run.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "auvlos/mission/mission.hpp"
#include "auvlos/sim/nav/nav_faults.hpp"
#include "auvlos/sim/plant/plant.hpp"
#include "auvlos/sim/plant/vehicle.hpp"
#include "auvlos/sim/scenario/mission_setup.hpp"

#include "../detail/checks.hpp"

namespace auvlos::sim {

const char* toString(MissionStatus s) noexcept {
  switch (s) {
    case MissionStatus::kCompleted: return "completed";
    case MissionStatus::kTimeLimit: return "time_limit";
    case MissionStatus::kLocalMinimum: return "local_minimum";
    case MissionStatus::kPlannerFailed: return "planner_failed";
    case MissionStatus::kDivergence: return "divergence";
    case MissionStatus::kPlantSingularity: return "plant_singularity";
    case MissionStatus::kPlantNonFinite: return "plant_non_finite";
    case MissionStatus::kPlantIntegrator: return "plant_integrator_failed";
    case MissionStatus::kSurfaced: return "surfaced";
    case MissionStatus::kGrounded: return "grounded";
    case MissionStatus::kInterrupted: return "interrupted";
    case MissionStatus::kLinkLost: return "link_lost";
  }
  return "unknown";
}

int exitCode(MissionStatus s) noexcept { return s == MissionStatus::kCompleted ? 0 : 1; }

namespace {

using Path = SimPath;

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

/// The navigation state the tick sees, from the plant state.
NavState<double> navOf(const Vec6<double>& eta, const Vec6<double>& nu) {
  NavState<double> nav;
  nav.pos_ned = eta.head<3>();
  nav.roll_rad = eta[3];
  nav.pitch_rad = eta[4];
  nav.heading_rad = eta[5];
  nav.surge_mps = nu[0];
  nav.sway_mps = nu[1];
  nav.pitch_rate_radps = nu[4];
  nav.yaw_rate_radps = nu[5];
  return nav;
}

ActuatorCommand plantCommand(const auvlos::ActuatorCommand<double>& c) {
  ActuatorCommand p;
  p.rudder_rad = c.rudder_rad;
  p.stern_plane_rad = c.stern_plane_rad;
  p.rpm = c.rpm;
  return p;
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

/// The navigation-health counts of the summary.
void countNav(Summary& sum, const NavCheck<double>& nav, bool fault_active) {
  sum.nav_fault_ticks += fault_active ? 1 : 0;
  sum.nav_non_finite_ticks += nav.health == NavHealth::kNonFinite ? 1 : 0;
  sum.nav_stale_ticks += nav.health == NavHealth::kStale ? 1 : 0;
  sum.nav_jump_ticks += nav.health == NavHealth::kJump ? 1 : 0;
  sum.nav_jumps_accepted += nav.health == NavHealth::kJumpAccepted ? 1 : 0;
  sum.nav_dead_reckoned_ticks += nav.action == NavAction::kDeadReckon ? 1 : 0;
  sum.nav_held_ticks += nav.action == NavAction::kHold ? 1 : 0;
}

TickSample sampleOf(double t_s, const VehiclePlant& plant, const NavState<double>& nav_sample,
                    const MissionOutput<double>& o) {
  const auvlos::ActuatorCommand<double>& c = o.command;
  const LosOutput<double>& g = o.guidance;
  TickSample smp;
  smp.t_s = t_s;
  smp.eta = plant.eta();
  smp.nu = plant.nu();
  const ActuatorReadout a = plant.actuators(plantCommand(c));
  smp.actuators = Vec3<double>(a.rudder_rad, a.stern_plane_rad, a.rpm);
  smp.commands = Vec3<double>(c.rudder_rad, c.stern_plane_rad, c.rpm);
  smp.fins_rad = a.fin_rad;
  smp.fin_commands_rad = a.fin_cmd_rad;
  smp.psi_d_rad = o.reference.heading_rad;
  smp.theta_d_rad = c.pitch_cmd_rad;  // from guidance, or from depth hold
  smp.u_d_mps = o.reference.speed_mps;
  smp.segment = static_cast<int>(g.segment);
  smp.track_error_m = Vec3<double>(g.along_track_m, g.cross_track_m, g.vertical_track_m);
  smp.v_e_m2 = g.lyapunov;
  smp.status = auvlos::toString(o.status);
  smp.nav_health = auvlos::toString(o.navigation.health);
  smp.nav_action = auvlos::toString(o.navigation.action);
  smp.nav_fix_age_s = o.navigation.fix_age_s;
  smp.nav = nav_sample;
  smp.rudder_saturated = c.rudder_saturated;
  smp.stern_plane_saturated = c.stern_plane_saturated;
  smp.propeller_saturated = c.rpm_saturated;
  return smp;
}

/// The per-waypoint records of a waypoint run: the closest 3-D approach to the active target,
/// one record when the guidance moves on from it (switch or finish). Counted once per leg, so
/// several switches in quick succession each leave their own record and none goes unnoticed.
class WaypointLedger {
 public:
  WaypointLedger(const Path& path, double acceptance_radius_m) : path_(path), radius_m_(acceptance_radius_m) {}

  /// One tick: `pos` flown to the target of `segment_before` (the active leg before the tick's
  /// update), then the tick's `segment_after` and `finished`.
  void tick(double t_s, const Vec3<double>& pos, int segment_before, int segment_after, bool finished) {
    if (path_.size() < 2 || done_) {
      return;
    }
    approach(pos, static_cast<std::size_t>(segment_before) + 1);
    if (segment_after != segment_before || finished) {
      record(t_s, static_cast<std::size_t>(segment_before) + 1);
    }
    for (int k = segment_before + 1; k < segment_after; ++k) {  // never: the core switches one leg a tick
      record(t_s, static_cast<std::size_t>(k) + 1);
    }
    done_ = finished;
    if (!finished) {
      approach(pos, static_cast<std::size_t>(segment_after) + 1);
    }
  }

  void fill(Summary& sum) const {
    sum.waypoints = records_;
    sum.waypoints_reached = 0;
    sum.waypoints_passed = 0;
    for (const WaypointRecord& r : records_) {
      sum.waypoints_reached += r.reached ? 1 : 0;
      sum.waypoints_passed += r.reached ? 0 : 1;
      sum.worst_miss_m = std::isnan(sum.worst_miss_m) ? r.closest_m : std::max(sum.worst_miss_m, r.closest_m);
    }
  }

 private:
  void approach(const Vec3<double>& pos, std::size_t target) {
    if (target < path_.size()) {
      closest_m_ = std::min(closest_m_, (pos - path_.position(target)).norm());
    }
  }
  void record(double t_s, std::size_t target) {
    if (target >= path_.size()) {
      return;
    }
    WaypointRecord r;
    r.index = static_cast<int>(target);
    r.time_s = t_s;
    r.closest_m = closest_m_;
    r.reached = closest_m_ <= radius_m_;
    records_.push_back(r);
    closest_m_ = std::numeric_limits<double>::infinity();
  }

  const Path& path_;
  double radius_m_;                 ///< acceptance radius [m]
  double closest_m_{std::numeric_limits<double>::infinity()};  ///< closest approach to the target [m]
  bool done_{false};                ///< the last waypoint is recorded
  std::vector<WaypointRecord> records_;
};

/// Add the control period to the saturation times of the actuators whose command, held over
/// it, is at its limit.
void countSaturation(Summary& sum, const auvlos::ActuatorCommand<double>& c, double dt_s) {
  sum.rudder_saturated_s += c.rudder_saturated ? dt_s : 0.0;
  sum.stern_plane_saturated_s += c.stern_plane_saturated ? dt_s : 0.0;
  sum.propeller_saturated_s += c.rpm_saturated ? dt_s : 0.0;
}

/// The outcome of a plant failure, by its cause.
MissionStatus plantFailure(PlantStatus p) {
  switch (p) {
    case PlantStatus::kPitchSingular: return MissionStatus::kPlantSingularity;
    case PlantStatus::kIntegratorFailed: return MissionStatus::kPlantIntegrator;
    default: return MissionStatus::kPlantNonFinite;  // non-finite state (inputs are checked before)
  }
}

/// The host's own tick: the scenario's core Mission, set up by setUpMission.
class HostMissionSource final : public TickSource {
 public:
  void start(const Scenario& s, const SimPath& path) override {
    if (const auto refused = setUpMission(s, path, *mission_)) {
      throw std::invalid_argument(refused->key + ": " + refused->what);
    }
  }
  MissionOutput<double> update(const NavState<double>& nav, double /*t_s*/, double dt_s) override {
    return mission_->update(nav, dt_s);
  }

 private:
  std::unique_ptr<SimMission> mission_{std::make_unique<SimMission>()};  ///< large: on the heap
};

/// Integrate the plant over one control period in equal sub-steps of at most kMaxPlantStep_s,
/// the command and the current held over the period.
PlantStatus stepPlant(VehiclePlant& plant, const ActuatorCommand& cmd, const Current& c, double dt_s) {
  const auto n = static_cast<int>(std::ceil(dt_s / kMaxPlantStep_s - 1e-9));
  const double h = dt_s / static_cast<double>(std::max(1, n));
  for (int i = 0; i < std::max(1, n); ++i) {
    const PlantStatus st = plant.step(cmd, c, h);
    if (st != PlantStatus::kOk) {
      return st;
    }
  }
  return PlantStatus::kOk;
}

}  // namespace

RunResult runScenario(const Scenario& s, Observer& observer, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunResult result;
  Path path;
  if (s.path_source == PathSource::kPlanner) {
    const MissionStatus plan = planPathFor(s, path);
    if (plan != MissionStatus::kCompleted) {
      result.status = plan;
    }
  } else if (s.path_source == PathSource::kWaypoints) {
    path = waypointPath(s);
  }
  for (std::size_t i = 0; i < path.size(); ++i) {
    result.path_ned_m.push_back(path.position(i));
  }
  RunStart start{&s, result.path_ned_m};
  observer.onStart(start);

  Summary& sum = result.summary;
  sum.scenario = s.name;
  sum.vehicle = toString(s.vehicle.model);
  sum.waypoints_total = path.size() > 0 ? static_cast<int>(path.size()) - 1 : 0;
  if (s.path_source == PathSource::kPlanner && result.status != MissionStatus::kTimeLimit) {
    sum.status = toString(result.status);  // the plan failed: nothing to fly
    sum.exit_code = exitCode(result.status);
    sum.final_position_error_m = (s.initial.pos_ned_m - s.planner.goal_ned_m).norm();
    observer.onFinish(result);
    return result;
  }

  IntegratorOptions io;
  io.method = s.sim.integrator;
  VehiclePlant plant(s.vehicle, io);
  const auto [eta0, nu0] = initialState(s);
  if (plant.setState(eta0, nu0) != PlantStatus::kOk) {
    throw std::invalid_argument("initial: the plant refused the initial state");
  }
  CurrentModelParams cp = s.current;
  cp.seed = s.sim.seed;
  CurrentModel current(cp);
  HostMissionSource host_source;
  TickSource& source = options.tick_source != nullptr ? *options.tick_source : static_cast<TickSource&>(host_source);
  source.start(s, path);
  NavFaultInjector nav_source(s.navigation, s.sim.seed);

  const double dt = s.sim.dt_s;
  const auto steps_per_log = static_cast<long>(std::max(1.0, std::round(1.0 / (s.sim.log_rate_hz * dt))));
  const auto max_steps = static_cast<long>(std::ceil(s.sim.t_max_s / dt - 1e-9));
  TrackStats cross;
  TrackStats vertical;
  double flown_m = 0.0;
  MissionStatus status = MissionStatus::kTimeLimit;
  WaypointLedger ledger(path, s.mission.guidance.switch_radius_m);
  const bool waypoint_run = s.path_source != PathSource::kPathField;
  int last_segment = 0;
  bool leg_captured = false;
  const double hull_radius_m = 0.5 * s.vehicle.params.diameter_m;
  double surface_s = 0.0;  // time the hull has broken the surface, up to now [s]
  long k = 0;
  for (;; ++k) {
    const double t = static_cast<double>(k) * dt;
    const Vec3<double> pos = plant.eta().head<3>();
    // Navigation: truth -> noise and faults -> the core's tick (health check, path source,
    // controllers) -> commands.
    const NavState<double> nav_sample = nav_source.sample(t, navOf(plant.eta(), plant.nu()));
    const MissionOutput<double> out = source.update(nav_sample, t, dt);
    const NavCheck<double>& nav = out.navigation;
    countNav(sum, nav, nav_source.faultActive(t));
    const ActuatorCommand cmd = plantCommand(out.command);
    const int segment = static_cast<int>(out.guidance.segment);
    const bool finished = out.guidance.finished;
    const bool switched = segment != last_segment;
    if (waypoint_run) {
      ledger.tick(t, pos, last_segment, segment, finished);
    }
    last_segment = segment;
    const double y_e = out.guidance.cross_track_m;
    const double z_e = out.guidance.vertical_track_m;
    // Capture is re-armed on every leg: a corner's transient (the new leg's cross-track at the
    // switch) is the path's geometry, not a tracking error; from the leg's capture on, every
    // tick counts, overshoots included.
    // Re-armed too when a jumped navigation track is taken over: the guidance re-captures.
    leg_captured = leg_captured && !switched && nav.health != NavHealth::kJumpAccepted;
    if (!leg_captured && std::fabs(y_e) < s.capture_m && std::fabs(z_e) < s.capture_m) {
      leg_captured = true;
      if (!sum.captured) {
        sum.captured = true;
        sum.capture_time_s = t;
      }
    }
    if (leg_captured && !finished) {
      cross.add(y_e);
      vertical.add(z_e);
    }
    bool last = true;
    if (finished) {
      status = MissionStatus::kCompleted;
    } else if (out.guidance.track_error_exceeded || out.guidance.progress_stalled) {
      status = MissionStatus::kDivergence;
    } else if (options.stop != nullptr && *options.stop != 0) {
      status = MissionStatus::kInterrupted;
    } else if (source.lost()) {
      status = MissionStatus::kLinkLost;
    } else if (k >= max_steps) {
      status = MissionStatus::kTimeLimit;
    } else {
      last = false;
    }
    if (last || k % steps_per_log == 0 || source.logTick()) {
      observer.onSample(sampleOf(t, plant, nav_sample, out));
    }
    if (last) {
      sum.sim_time_s = t;
      if (waypoint_run) {
        ledger.fill(sum);
      } else {
        sum.waypoints_reached = finished ? 1 : 0;
      }
      if (s.path_source == PathSource::kPathField) {
        sum.final_position_error_m = std::hypot(y_e, z_e);
      } else {
        sum.final_position_error_m = (pos - path.position(path.size() - 1)).norm();
      }
      break;
    }
    countSaturation(sum, out.command, dt);
    const Current c = current.sample(dt);
    const PlantStatus plant_status = stepPlant(plant, cmd, c, dt);
    const double z_next = plant.eta()[2];
    const double seabed = s.environment.seabed_depth_m;
    surface_s = z_next < hull_radius_m ? surface_s + dt : 0.0;
    const bool surfaced = plant_status == PlantStatus::kOk && surface_s >= kSurfacedTime_s - 1e-9;
    const bool grounded = plant_status == PlantStatus::kOk && seabed > 0.0 && z_next >= seabed;
    if (plant_status != PlantStatus::kOk || surfaced || grounded) {
      // The plant models the free surface (buoyancy, fins and propeller lose their effect out of
      // the water) but no seabed: a run ends when the hull has stayed at the surface, or
      // touches the bottom; these are the mission's outcomes, reported at that tick.
      status = plant_status != PlantStatus::kOk ? plantFailure(plant_status)
               : surfaced                        ? MissionStatus::kSurfaced
                                                 : MissionStatus::kGrounded;
      sum.sim_time_s = plant_status == PlantStatus::kOk ? t + dt : t;
      if (waypoint_run) {
        ledger.fill(sum);
      }
      sum.final_position_error_m = path.size() > 0 ? (pos - path.position(path.size() - 1)).norm() : std::hypot(y_e, z_e);
      break;
    }
    flown_m += (plant.eta().head<3>() - pos).norm();
  }
  result.status = status;
  sum.status = toString(status);
  sum.reached = status == MissionStatus::kCompleted;
  sum.exit_code = exitCode(status);
  sum.path_length_m = flown_m;
  sum.cross_track_rms_m = cross.rms();
  sum.cross_track_max_m = cross.max();
  sum.vertical_track_rms_m = vertical.rms();
  sum.vertical_track_max_m = vertical.max();
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  sum.real_time_factor = sum.wall_time_s > 0.0 ? sum.sim_time_s / sum.wall_time_s : 0.0;
  observer.onFinish(result);
  return result;
}

}  // namespace auvlos::sim
