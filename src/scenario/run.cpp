/// @file
/// runScenario: the closed loop plant -> guidance -> controllers -> plant, and the summary.
#include "auvlos/sim/scenario/run.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "auvlos/control/heading_smc.hpp"
#include "auvlos/control/lqr_heading.hpp"
#include "auvlos/control/pitch_smc.hpp"
#include "auvlos/control/speed_controller.hpp"
#include "auvlos/field/line_field.hpp"
#include "auvlos/field/orbit_field.hpp"
#include "auvlos/field/potential_field.hpp"
#include "auvlos/guidance/los_guidance.hpp"
#include "auvlos/planner/field_planner.hpp"
#include "auvlos/sim/plant/plant.hpp"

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

using Path = WaypointPath<double, kSimMaxWaypoints>;
constexpr std::size_t kMaxObstacles = 16;

void require(Status s, const char* what) {
  if (s != Status::kOk) {
    throw std::invalid_argument(std::string(what) + ": " + toString(s));
  }
}

LosLaw axisLaw(GuidanceLaw law) {
  switch (law) {
    case GuidanceLaw::kIlos: return LosLaw::kIntegral;
    case GuidanceLaw::kAlos: return LosLaw::kAdaptive;
    case GuidanceLaw::kLos: break;
  }
  return LosLaw::kPlain;
}

LosParams<double> losParams(const Scenario& s) {
  LosParams<double> p = s.guidance.los;
  p.horizontal.law = axisLaw(s.guidance.law);
  p.vertical.law = axisLaw(s.guidance.law);
  p.vertical.integral_gain = p.horizontal.integral_gain;
  p.vertical.crab_bound_rad = p.horizontal.crab_bound_rad;
  p.default_speed_mps = s.speed_mps;
  return p;
}

/// Plan around the obstacles; the outcome's mission status on failure.
MissionStatus planPathFor(const Scenario& s, Path& path) {
  if (s.planner.obstacles.size() > kMaxObstacles) {
    throw std::invalid_argument("planner.obstacles: at most " + std::to_string(kMaxObstacles));
  }
  PotentialField<double, kMaxObstacles> field;
  PotentialFieldParams<double> fp;
  fp.attractive_gain = s.planner.attractive_gain;
  fp.switch_distance_m = s.planner.conic_distance_m;
  fp.repulsive_gain = s.planner.repulsive_gain;
  fp.influence_distance_m = s.planner.influence_m;
  require(field.setParams(fp), "planner field parameters");
  require(field.setGoal(s.planner.goal_ned_m), "planner.goal_ned_m");
  for (const auto& ob : s.planner.obstacles) {
    require(field.addObstacle(ob.center_ned_m, ob.radius_m), "planner.obstacles");
  }
  FieldPlannerParams<double> pp;
  pp.step_m = s.planner.step_m;
  pp.max_steps = static_cast<std::size_t>(s.planner.max_steps);
  pp.goal_tolerance_m = s.planner.goal_tolerance_m;
  pp.min_force = s.planner.min_force;
  pp.max_spacing_m = s.planner.waypoint_spacing_m;
  pp.min_segment_m = std::min(pp.min_segment_m, pp.max_spacing_m);
  const Vec3<double> start = s.planner.has_start ? s.planner.start_ned_m : s.initial.pos_ned_m;
  const FieldPlanResult<double> r = planPath(field, start, pp, path);
  if (r.status == Status::kLocalMinimum) {
    return MissionStatus::kLocalMinimum;
  }
  return r.status == Status::kOk ? MissionStatus::kCompleted : MissionStatus::kPlannerFailed;
}

Path waypointPath(const Scenario& s) {
  if (s.waypoints.size() > kSimMaxWaypoints) {
    throw std::invalid_argument("waypoints: at most " + std::to_string(kSimMaxWaypoints));
  }
  Path path;
  for (const auto& wp : s.waypoints) {
    require(wp.speed_mps > 0.0 ? path.add(wp.pos_ned_m, wp.speed_mps) : path.add(wp.pos_ned_m), "waypoints");
  }
  return path;
}

/// The commands of one tick from whichever reference the scenario uses.
struct Reference {
  double heading_rad{0.0};
  double pitch_rad{0.0};
  double speed_mps{0.0};
  int segment{0};
  Vec3<double> track_error_m{Vec3<double>::Zero()};
  double v_e_m2{0.0};
  bool finished{false};
  bool diverged{false};
  const char* status{"ok"};
};

/// LOS on a waypoint path, or a line/orbit field; one `update` per tick.
class ReferenceSource {
 public:
  ReferenceSource(const Scenario& s, const Path& path) : scenario_(s) {
    if (s.path_source == PathSource::kPathField) {
      const auto& f = s.path_field;
      VerticalLosParams<double> vertical;
      vertical.lookahead_m = s.guidance.los.lookahead_v_m;
      vertical.max_pitch_rad = s.guidance.los.max_pitch_rad;
      const Vec3<double> origin(f.origin_ned_m.x(), f.origin_ned_m.y(), f.depth_m);
      if (f.shape == FieldShape::kLine) {
        LineFieldParams<double> lp;
        lp.approach_angle_rad = f.chi_inf_rad;
        lp.gain_per_m = f.k;
        lp.vertical = vertical;
        require(line_.setParams(lp), "path_field parameters");
        require(line_.setLine(origin, f.course_rad), "path_field line");
      } else {
        OrbitFieldParams<double> op;
        op.gain = f.k;
        op.vertical = vertical;
        require(orbit_.setParams(op), "path_field parameters");
        require(orbit_.setOrbit(origin, f.radius_m,
                                f.clockwise ? OrbitDirection::kClockwise : OrbitDirection::kCounterClockwise),
                "path_field orbit");
      }
      return;
    }
    los_ = std::make_unique<LosGuidance<double, kSimMaxWaypoints>>();
    require(los_->setParams(losParams(s)), "guidance parameters");
    require(los_->setPath(path), "guidance path");
  }

  Reference update(const Vec3<double>& pos_ned, double flown_m, double dt_s) {
    Reference ref;
    if (los_) {
      const LosOutput<double> o = los_->update(pos_ned, dt_s);
      ref.heading_rad = o.heading_rad;
      ref.pitch_rad = o.pitch_rad;
      ref.speed_mps = o.speed_mps;
      ref.segment = static_cast<int>(o.segment);
      ref.track_error_m = Vec3<double>(o.along_track_m, o.cross_track_m, o.vertical_track_m);
      ref.v_e_m2 = o.lyapunov;
      ref.finished = o.finished;
      ref.diverged = o.track_error_exceeded || o.progress_stalled;
      ref.status = auvlos::toString(o.status);
      return ref;
    }
    const PathFieldOutput<double> o =
        scenario_.path_field.shape == FieldShape::kLine ? line_.compute(pos_ned) : orbit_.compute(pos_ned);
    ref.heading_rad = o.course_rad;
    ref.pitch_rad = o.pitch_rad;
    ref.speed_mps = scenario_.speed_mps;
    ref.track_error_m = Vec3<double>(flown_m, o.cross_track_m, o.depth_error_m);
    ref.v_e_m2 = 0.5 * (o.cross_track_m * o.cross_track_m + o.depth_error_m * o.depth_error_m);
    ref.finished = flown_m >= scenario_.path_field.length_m;
    ref.status = ref.finished ? "finished" : auvlos::toString(o.status);
    return ref;
  }

 private:
  const Scenario& scenario_;
  std::unique_ptr<LosGuidance<double, kSimMaxWaypoints>> los_;  // large: on the heap
  LineField<double> line_{};
  OrbitField<double> orbit_{};
};

/// The four sliding-mode gains shared by the heading and pitch controllers' parameters.
template <class Params>
void setSmcGains(Params& p, const SmcGains& g) {
  p.lambda_radps = g.lambda_radps;
  p.damping_gain = g.damping_gain;
  p.switching_gain_radps = g.switching_gain_radps;
  p.boundary_layer_radps = g.boundary_layer_radps;
}

/// Heading by SMC or LQR, pitch by SMC, speed by feed-forward + PI.
class Autopilot {
 public:
  Autopilot(const Scenario& s, const Remus100Params& vehicle) : law_(s.control.heading.law) {
    const auto& h = s.control.heading;
    HeadingSmc<double>::Params hp;
    hp.nomoto_gain_1ps = h.nomoto_gain_1ps;
    hp.nomoto_time_constant_s = h.nomoto_time_constant_s;
    setSmcGains(hp, h.smc);
    hp.rudder_limit_rad = vehicle.rudder_limit_rad;
    require(heading_smc_.setParams(hp), "control.heading");
    LqrHeading<double>::Params lp;
    lp.nomoto_gain_1ps = h.nomoto_gain_1ps;
    lp.nomoto_time_constant_s = h.nomoto_time_constant_s;
    lp.sample_time_s = s.sim.dt_s;
    lp.rudder_limit_rad = vehicle.rudder_limit_rad;
    if (law_ == HeadingLaw::kLqr) {
      require(heading_lqr_.setParams(lp), "control.heading (lqr)");
    }
    const auto& pc = s.control.pitch;
    PitchSmc<double>::Params pp;
    pp.pitch_gain_1ps = pc.pitch_gain_1ps;
    pp.pitch_time_constant_s = pc.pitch_time_constant_s;
    setSmcGains(pp, pc.smc);
    pp.stern_plane_limit_rad = vehicle.stern_plane_limit_rad;
    require(pitch_.setParams(pp), "control.pitch");
    const auto& sc = s.control.speed;
    SpeedController<double>::Params sp;
    sp.feedforward_slope_rpm_per_mps = sc.feedforward_slope_rpm_per_mps;
    sp.feedforward_offset_rpm = sc.feedforward_offset_rpm;
    sp.kp_rpm_per_mps = sc.kp_rpm_per_mps;
    sp.ki_rpm_per_m = sc.ki_rpm_per_m;
    sp.rpm_limit = vehicle.rpm_limit;
    require(speed_.setParams(sp), "control.speed");
  }

  ActuatorCommand update(const Reference& ref, const PlantState& x, double dt_s) {
    ActuatorCommand c;
    const double psi = x.eta[5];
    const double r = x.nu[5];
    c.rudder_rad = law_ == HeadingLaw::kLqr ? heading_lqr_.update(ref.heading_rad, psi, r, dt_s).rudder_rad
                                            : heading_smc_.update(ref.heading_rad, psi, r, dt_s).rudder_rad;
    c.stern_plane_rad = pitch_.update(ref.pitch_rad, x.eta[4], x.nu[4], dt_s).stern_plane_rad;
    c.rpm = speed_.update(ref.speed_mps, x.nu[0], dt_s).rpm;
    return c;
  }

 private:
  HeadingLaw law_;
  HeadingSmc<double> heading_smc_{};
  LqrHeading<double> heading_lqr_{};
  PitchSmc<double> pitch_{};
  SpeedController<double> speed_{};
};

PlantState initialState(const Scenario& s) {
  PlantState x;
  x.eta.head<3>() = s.initial.pos_ned_m;
  x.eta[4] = s.initial.pitch_rad;
  x.eta[5] = s.initial.heading_rad;
  x.nu[0] = s.initial.speed_mps;
  return x;
}

TickSample sampleOf(double t_s, const PlantState& x, const ActuatorCommand& c, const Reference& ref) {
  TickSample smp;
  smp.t_s = t_s;
  smp.eta = x.eta;
  smp.nu = x.nu;
  smp.actuators = Vec3<double>(x.rudder_rad, x.stern_plane_rad, x.rpm);
  smp.commands = Vec3<double>(c.rudder_rad, c.stern_plane_rad, c.rpm);
  smp.psi_d_rad = ref.heading_rad;
  smp.theta_d_rad = ref.pitch_rad;
  smp.u_d_mps = ref.speed_mps;
  smp.segment = ref.segment;
  smp.track_error_m = ref.track_error_m;
  smp.v_e_m2 = ref.v_e_m2;
  smp.status = ref.status;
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
  ReferenceSource reference(s, path);
  Autopilot autopilot(s, model.params);

  const double dt = s.sim.dt_s;
  const auto steps_per_log = static_cast<long>(std::max(1.0, std::round(1.0 / (s.sim.log_rate_hz * dt))));
  const auto max_steps = static_cast<long>(std::ceil(s.sim.t_max_s / dt - 1e-9));
  TrackStats cross;
  TrackStats vertical;
  double flown_m = 0.0;
  MissionStatus status = MissionStatus::kTimeLimit;
  int switches = 0;
  int last_segment = 0;
  long k = 0;
  for (;; ++k) {
    const double t = static_cast<double>(k) * dt;
    const PlantState& x = plant.state();
    const Vec3<double> pos = x.eta.head<3>();
    const Reference ref = reference.update(pos, flown_m, dt);
    const ActuatorCommand cmd = autopilot.update(ref, x, dt);
    switches += ref.segment != last_segment ? 1 : 0;
    last_segment = ref.segment;
    const double y_e = ref.track_error_m[1];
    const double z_e = ref.track_error_m[2];
    if (!sum.captured && std::fabs(y_e) < s.guidance.capture_m && std::fabs(z_e) < s.guidance.capture_m) {
      sum.captured = true;
      sum.capture_time_s = t;
    }
    if (sum.captured && !ref.finished) {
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
      observer.onSample(sampleOf(t, x, cmd, ref));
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
