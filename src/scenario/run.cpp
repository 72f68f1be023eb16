/// @file
/// runScenario: the closed loop plant -> guidance -> controllers -> plant, and the summary.
#include "auvlos/sim/scenario/run.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "auvlos/autopilot/path_follower.hpp"
#include "auvlos/guidance/nav_monitor.hpp"
#include "auvlos/sim/nav/nav_faults.hpp"
#include "auvlos/sim/scenario/core_params.hpp"
#include "auvlos/sim/plant/plant.hpp"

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
    case MissionStatus::kInterrupted: return "interrupted";
  }
  return "unknown";
}

int exitCode(MissionStatus s) noexcept { return s == MissionStatus::kCompleted ? 0 : 1; }

namespace {

using Path = SimPath;
using Follower = PathFollower<double, kSimMaxWaypoints>;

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

/// What one guidance-and-control tick produced, whichever reference the scenario uses.
struct Tick {
  auvlos::ActuatorCommand<double> command{};   ///< saturated commands of the core autopilot
  AttitudeReference<double> reference{};       ///< what the autopilot tracked
  int segment{0};                              ///< active leg (0 for a field)
  Vec3<double> track_error_m{Vec3<double>::Zero()};  ///< x_e (field: distance flown), y_e, z_e [m]
  double v_e_m2{0.0};                          ///< (y_e^2 + z_e^2) / 2 [m^2]
  bool finished{false};                        ///< last waypoint reached / path length flown
  bool diverged{false};                        ///< a guidance divergence monitor fired
  const char* status{"ok"};                    ///< guidance status name
};

/// The core tick: PathFollower (LOS + Autopilot) on a waypoint path, or a line/orbit field
/// feeding the same Autopilot.
class TickSource {
 public:
  TickSource(const Scenario& s, const Path& path) : scenario_(s) {
    if (s.path_source == PathSource::kPathField) {
      const auto& f = s.path_field;
      const Vec3<double> origin(f.origin_ned_m.x(), f.origin_ned_m.y(), f.depth_m);
      if (f.shape == FieldShape::kLine) {
        requireOk(line_.setParams(lineFieldParams(s)), "path_field parameters");
        requireOk(line_.setLine(origin, f.course_rad), "path_field line");
      } else {
        requireOk(orbit_.setParams(orbitFieldParams(s)), "path_field parameters");
        requireOk(orbit_.setOrbit(origin, f.radius_m,
                                f.clockwise ? OrbitDirection::kClockwise : OrbitDirection::kCounterClockwise),
                "path_field orbit");
      }
      requireOk(autopilot_.setParams(autopilotParams(s)), "control parameters");
      return;
    }
    follower_ = std::make_unique<Follower>();  // large: on the heap
    PathFollowerParams<double> p;
    p.guidance = losParams(s);
    p.control = autopilotParams(s);
    requireOk(follower_->setParams(p), "guidance or control parameters");
    requireOk(follower_->setPath(path), "guidance path");
  }

  /// @param sway_mps body-y velocity over ground, for the fields' course-to-heading conversion [m/s]
  Tick update(const NavState<double>& nav, double sway_mps, double flown_m, double dt_s) {
    Tick t;
    if (follower_) {
      const PathFollowerOutput<double> o = follower_->update(nav, dt_s);
      const LosOutput<double>& g = o.guidance;
      t.command = o.command;
      t.reference = o.reference;
      t.segment = static_cast<int>(g.segment);
      t.track_error_m = Vec3<double>(g.along_track_m, g.cross_track_m, g.vertical_track_m);
      t.v_e_m2 = g.lyapunov;
      t.finished = g.finished;
      t.diverged = g.track_error_exceeded || g.progress_stalled;
      t.status = auvlos::toString(o.status);
      return t;
    }
    const auto& f = scenario_.path_field;
    const PathFieldOutput<double> o = f.shape == FieldShape::kLine ? line_.compute(nav.pos_ned)
                                                                   : orbit_.compute(nav.pos_ned);
    t.reference.heading_rad = headingForCourse(o.course_rad, nav.surge_mps, sway_mps);
    t.reference.pitch_rad = o.pitch_rad;
    t.reference.depth_m = f.depth_m;
    t.reference.speed_mps = scenario_.speed_mps;
    t.command = autopilot_.update(t.reference, nav, dt_s);
    t.track_error_m = Vec3<double>(flown_m, o.cross_track_m, o.depth_error_m);
    t.v_e_m2 = 0.5 * (o.cross_track_m * o.cross_track_m + o.depth_error_m * o.depth_error_m);
    t.finished = flown_m >= f.length_m;
    const Status st = o.status != Status::kOk ? o.status : t.command.status;
    t.status = t.finished ? "finished" : auvlos::toString(st);
    return t;
  }

 private:
  const Scenario& scenario_;
  std::unique_ptr<Follower> follower_;
  LineField<double> line_{};
  OrbitField<double> orbit_{};
  Autopilot<double> autopilot_{};
};

/// The navigation state the tick sees, from the plant state.
NavState<double> navOf(const PlantState& x) {
  NavState<double> nav;
  nav.pos_ned = x.eta.head<3>();
  nav.roll_rad = x.eta[3];
  nav.pitch_rad = x.eta[4];
  nav.heading_rad = x.eta[5];
  nav.surge_mps = x.nu[0];
  nav.pitch_rate_radps = x.nu[4];
  nav.yaw_rate_radps = x.nu[5];
  return nav;
}

ActuatorCommand plantCommand(const auvlos::ActuatorCommand<double>& c) {
  ActuatorCommand p;
  p.rudder_rad = c.rudder_rad;
  p.stern_plane_rad = c.stern_plane_rad;
  p.rpm = c.rpm;
  return p;
}

PlantState initialState(const Scenario& s) {
  PlantState x;
  x.eta.head<3>() = s.initial.pos_ned_m;
  x.eta[4] = s.initial.pitch_rad;
  x.eta[5] = s.initial.heading_rad;
  x.nu[0] = s.initial.speed_mps;
  return x;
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

TickSample sampleOf(double t_s, const PlantState& x, const Tick& ref, const NavCheck<double>& nav) {
  const auvlos::ActuatorCommand<double>& c = ref.command;
  TickSample smp;
  smp.t_s = t_s;
  smp.eta = x.eta;
  smp.nu = x.nu;
  smp.actuators = Vec3<double>(x.rudder_rad, x.stern_plane_rad, x.rpm);
  smp.commands = Vec3<double>(c.rudder_rad, c.stern_plane_rad, c.rpm);
  smp.psi_d_rad = ref.reference.heading_rad;
  smp.theta_d_rad = c.pitch_cmd_rad;  // from guidance, or from depth hold
  smp.u_d_mps = ref.reference.speed_mps;
  smp.segment = ref.segment;
  smp.track_error_m = ref.track_error_m;
  smp.v_e_m2 = ref.v_e_m2;
  smp.status = ref.status;
  smp.nav_health = auvlos::toString(nav.health);
  smp.nav_action = auvlos::toString(nav.action);
  smp.nav_fix_age_s = nav.fix_age_s;
  return smp;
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
  sum.waypoints_total = path.size() > 0 ? static_cast<int>(path.size()) - 1 : 0;
  if (s.path_source == PathSource::kPlanner && result.status != MissionStatus::kTimeLimit) {
    sum.status = toString(result.status);  // the plan failed: nothing to fly
    sum.exit_code = exitCode(result.status);
    sum.final_position_error_m = (s.initial.pos_ned_m - s.planner.goal_ned_m).norm();
    observer.onFinish(result);
    return result;
  }

  const Remus100Model model = makeRemus100(s.vehicle.params);
  IntegratorOptions io;
  io.method = s.sim.integrator;
  Plant plant(model, io);
  if (plant.setState(initialState(s)) != PlantStatus::kOk) {
    throw std::invalid_argument("initial: the plant refused the initial state");
  }
  CurrentModelParams cp = s.current;
  cp.seed = s.sim.seed;
  CurrentModel current(cp);
  TickSource tick(s, path);
  NavFaultInjector nav_source(s.navigation, s.sim.seed);
  NavMonitor<double> nav_monitor;
  requireOk(nav_monitor.setParams(s.navigation.monitor), "navigation.monitor");

  const double dt = s.sim.dt_s;
  const auto steps_per_log = static_cast<long>(std::max(1.0, std::round(1.0 / (s.sim.log_rate_hz * dt))));
  const auto max_steps = static_cast<long>(std::ceil(s.sim.t_max_s / dt - 1e-9));
  TrackStats cross;
  TrackStats vertical;
  double flown_m = 0.0;
  MissionStatus status = MissionStatus::kTimeLimit;
  int switches = 0;
  int last_segment = 0;
  bool leg_captured = false;
  long k = 0;
  for (;; ++k) {
    const double t = static_cast<double>(k) * dt;
    const PlantState& x = plant.state();
    const Vec3<double> pos = x.eta.head<3>();
    // Navigation: truth -> noise and faults -> health check -> what the tick sees. On kHold
    // the non-finite sample itself goes in and the core holds its last valid command.
    const NavState<double> nav_sample = nav_source.sample(t, navOf(x));
    const NavCheck<double> nav = nav_monitor.update(nav_sample, dt);
    const Tick ref = tick.update(nav.action == NavAction::kHold ? nav_sample : nav.nav, x.nu[1], flown_m, dt);
    countNav(sum, nav, nav_source.faultActive(t));
    const ActuatorCommand cmd = plantCommand(ref.command);
    const bool switched = ref.segment != last_segment;
    switches += switched ? 1 : 0;
    last_segment = ref.segment;
    const double y_e = ref.track_error_m[1];
    const double z_e = ref.track_error_m[2];
    // Capture is re-armed on every leg: a corner's transient (the new leg's cross-track at the
    // switch) is the path's geometry, not a tracking error; from the leg's capture on, every
    // tick counts, overshoots included.
    // Re-armed too when a jumped navigation track is taken over: the guidance re-captures.
    leg_captured = leg_captured && !switched && nav.health != NavHealth::kJumpAccepted;
    if (!leg_captured && std::fabs(y_e) < s.guidance.capture_m && std::fabs(z_e) < s.guidance.capture_m) {
      leg_captured = true;
      if (!sum.captured) {
        sum.captured = true;
        sum.capture_time_s = t;
      }
    }
    if (leg_captured && !ref.finished) {
      cross.add(y_e);
      vertical.add(z_e);
    }
    bool last = true;
    if (ref.finished) {
      status = MissionStatus::kCompleted;
    } else if (ref.diverged) {
      status = MissionStatus::kDivergence;
    } else if (options.stop != nullptr && *options.stop != 0) {
      status = MissionStatus::kInterrupted;
    } else if (k >= max_steps) {
      status = MissionStatus::kTimeLimit;
    } else {
      last = false;
    }
    if (last || k % steps_per_log == 0) {
      observer.onSample(sampleOf(t, x, ref, nav));
    }
    if (last) {
      sum.sim_time_s = t;
      sum.waypoints_reached = switches + (ref.finished && s.path_source != PathSource::kPathField ? 1 : 0);
      if (s.path_source == PathSource::kPathField) {
        sum.final_position_error_m = std::hypot(y_e, z_e);
      } else {
        sum.final_position_error_m = (pos - path.position(path.size() - 1)).norm();
      }
      break;
    }
    const Current c = current.sample(dt);
    if (plant.step(cmd, c, dt) != PlantStatus::kOk) {
      status = MissionStatus::kPlantSingularity;
      sum.sim_time_s = t;
      sum.waypoints_reached = switches;
      sum.final_position_error_m = path.size() > 0 ? (pos - path.position(path.size() - 1)).norm() : std::hypot(y_e, z_e);
      break;
    }
    flown_m += (plant.state().eta.head<3>() - pos).norm();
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
