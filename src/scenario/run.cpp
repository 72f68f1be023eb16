/// @file
/// runScenario: the closed loop plant -> guidance -> controllers -> plant, and the summary.
/// The set-up and the summary recorder are run_setup.cpp and summary_recorder.cpp (run_parts.hpp).
#include "auvlos/sim/scenario/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "auvlos/mission/mission.hpp"
#include "auvlos/sim/nav/nav_faults.hpp"
#include "auvlos/sim/plant/plant.hpp"
#include "auvlos/sim/plant/vehicle.hpp"
#include "run_parts.hpp"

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

using run_detail::Path;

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

/// The outcome of a plant failure, by its cause.
MissionStatus plantFailure(PlantStatus p) {
  switch (p) {
    case PlantStatus::kPitchSingular: return MissionStatus::kPlantSingularity;
    case PlantStatus::kIntegratorFailed: return MissionStatus::kPlantIntegrator;
    default: return MissionStatus::kPlantNonFinite;  // non-finite state (inputs are checked before)
  }
}

/// The host's own tick: the scenario's core Mission, set up as the loader validated it.
class HostMissionSource final : public TickSource {
 public:
  void start(const Scenario& s, const SimPath& path) override { mission_ = run_detail::missionOf(s, path); }
  MissionOutput<double> update(const NavState<double>& nav, double /*t_s*/, double dt_s) override {
    return mission_->update(nav, dt_s);
  }

 private:
  std::unique_ptr<SimMission> mission_;  ///< large: on the heap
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
  MissionStatus plan = MissionStatus::kCompleted;
  const Path path = run_detail::scenarioPath(s, plan);
  if (plan != MissionStatus::kCompleted) {
    result.status = plan;
  }
  for (std::size_t i = 0; i < path.size(); ++i) {
    result.path_ned_m.push_back(path.position(i));
  }
  RunStart start{&s, result.path_ned_m};
  observer.onStart(start);

  run_detail::SummaryRecorder recorder(s, path, result.summary);
  if (s.path_source == PathSource::kPlanner && result.status != MissionStatus::kTimeLimit) {
    recorder.endUnflown(result.status);
    observer.onFinish(result);
    return result;
  }

  const std::unique_ptr<VehiclePlant> plant_owner = run_detail::initialPlant(s);
  VehiclePlant& plant = *plant_owner;
  CurrentModel current = run_detail::currentOf(s);
  HostMissionSource host_source;
  TickSource& source = options.tick_source != nullptr ? *options.tick_source : static_cast<TickSource&>(host_source);
  source.start(s, path);
  NavFaultInjector nav_source(s.navigation, s.sim.seed);

  const double dt = s.sim.dt_s;
  const auto steps_per_log = static_cast<long>(std::max(1.0, std::round(1.0 / (s.sim.log_rate_hz * dt))));
  const auto max_steps = static_cast<long>(std::ceil(s.sim.t_max_s / dt - 1e-9));
  MissionStatus status = MissionStatus::kTimeLimit;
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
    recorder.tick(t, pos, out, nav_source.faultActive(t));
    const ActuatorCommand cmd = plantCommand(out.command);
    const bool finished = out.guidance.finished;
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
      recorder.endAtTick(t, pos, out);
      break;
    }
    recorder.step(out.command, dt);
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
      recorder.endInStep(plant_status == PlantStatus::kOk ? t + dt : t, pos, out);
      break;
    }
    recorder.moved((plant.eta().head<3>() - pos).norm());
  }
  result.status = status;
  recorder.finish(status, wall_start);
  observer.onFinish(result);
  return result;
}

}  // namespace auvlos::sim
