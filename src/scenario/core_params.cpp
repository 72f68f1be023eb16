/// @file
/// Scenario -> core parameter structs, and the core's own validation of them.
#include "auvlos/sim/scenario/core_params.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "auvlos/control/reference_model.hpp"

namespace auvlos::sim {

namespace {

LosLaw axisLaw(GuidanceLaw law) {
  switch (law) {
    case GuidanceLaw::kIlos: return LosLaw::kIntegral;
    case GuidanceLaw::kAlos: return LosLaw::kAdaptive;
    case GuidanceLaw::kLos: break;
  }
  return LosLaw::kPlain;
}

/// The four sliding-mode gains shared by the heading and pitch controllers' parameters.
template <class Params>
void setSmcGains(Params& p, const SmcGains& g) {
  p.lambda_radps = g.lambda_radps;
  p.damping_gain = g.damping_gain;
  p.switching_gain_radps = g.switching_gain_radps;
  p.boundary_layer_radps = g.boundary_layer_radps;
}

AngleReferenceModel<double>::Params referenceParams(const ReferenceConfig& r) {
  AngleReferenceModel<double>::Params p;
  p.natural_frequency_radps = r.natural_frequency_radps;
  p.damping_ratio = r.damping_ratio;
  p.rate_limit_radps = r.rate_limit_radps;
  p.accel_limit_radps2 = r.accel_limit_radps2;
  return p;
}

std::string refused(const char* stage, Status s) {
  return std::string("rejected by the ") + stage + " (" + toString(s) + ")";
}

}  // namespace

AutopilotParams<double> autopilotParams(const Scenario& s) {
  const auto& h = s.control.heading;
  const auto& vehicle = s.vehicle.params;
  AutopilotParams<double> p;
  p.heading_law = h.law;
  p.heading_smc.nomoto_gain_1ps = h.nomoto_gain_1ps;
  p.heading_smc.nomoto_time_constant_s = h.nomoto_time_constant_s;
  setSmcGains(p.heading_smc, h.smc);
  p.heading_smc.rudder_limit_rad = vehicle.rudder_limit_rad;
  p.heading_smc.reference = referenceParams(h.reference);
  p.heading_lqr.nomoto_gain_1ps = h.nomoto_gain_1ps;
  p.heading_lqr.nomoto_time_constant_s = h.nomoto_time_constant_s;
  p.heading_lqr.sample_time_s = s.sim.dt_s;
  p.heading_lqr.q_heading_per_rad2 = h.lqr.q_heading_per_rad2;
  p.heading_lqr.q_rate_per_radps2 = h.lqr.q_rate_per_radps2;
  p.heading_lqr.q_integral_per_rad2s2 = h.lqr.q_integral_per_rad2s2;
  p.heading_lqr.r_rudder_per_rad2 = h.lqr.r_rudder_per_rad2;
  p.heading_lqr.rudder_limit_rad = vehicle.rudder_limit_rad;
  p.heading_lqr.reference = referenceParams(h.reference);
  p.vertical = s.control.vertical;
  p.depth.look_ahead_m = s.control.depth.look_ahead_m;
  p.depth.max_pitch_rad = s.control.depth.max_pitch_rad;
  p.depth.integral_gain_1ps = s.control.depth.integral_gain_1ps;
  const auto& pc = s.control.pitch;
  p.pitch.pitch_gain_1ps = pc.pitch_gain_1ps;
  p.pitch.pitch_time_constant_s = pc.pitch_time_constant_s;
  setSmcGains(p.pitch, pc.smc);
  p.pitch.stern_plane_limit_rad = vehicle.stern_plane_limit_rad;
  p.pitch.reference = referenceParams(pc.reference);
  const auto& sc = s.control.speed;
  p.speed.feedforward_slope_rpm_per_mps = sc.feedforward_slope_rpm_per_mps;
  p.speed.feedforward_offset_rpm = sc.feedforward_offset_rpm;
  p.speed.kp_rpm_per_mps = sc.kp_rpm_per_mps;
  p.speed.ki_rpm_per_m = sc.ki_rpm_per_m;
  p.speed.rpm_limit = vehicle.rpm_limit;
  return p;
}

LosParams<double> losParams(const Scenario& s) {
  LosParams<double> p = s.guidance.los;
  p.horizontal.law = axisLaw(s.guidance.law);
  p.vertical.law = axisLaw(s.guidance.has_vertical_law ? s.guidance.vertical_law : s.guidance.law);
  p.vertical.integral_gain = p.horizontal.integral_gain;
  p.vertical.crab_bound_rad = p.horizontal.crab_bound_rad;
  p.default_speed_mps = s.speed_mps;
  return p;
}

VerticalLosParams<double> fieldVerticalParams(const Scenario& s) {
  VerticalLosParams<double> v;
  v.lookahead_m = s.guidance.los.lookahead_v_m;
  v.max_pitch_rad = s.guidance.los.max_pitch_rad;
  return v;
}

LineFieldParams<double> lineFieldParams(const Scenario& s) {
  LineFieldParams<double> p;
  p.approach_angle_rad = s.path_field.chi_inf_rad;
  p.gain_per_m = s.path_field.k;
  p.vertical = fieldVerticalParams(s);
  return p;
}

OrbitFieldParams<double> orbitFieldParams(const Scenario& s) {
  OrbitFieldParams<double> p;
  p.gain = s.path_field.k;
  p.vertical = fieldVerticalParams(s);
  return p;
}

PotentialFieldParams<double> potentialFieldParams(const Scenario& s) {
  PotentialFieldParams<double> p;
  p.attractive_gain = s.planner.attractive_gain;
  p.switch_distance_m = s.planner.conic_distance_m;
  p.repulsive_gain = s.planner.repulsive_gain;
  p.influence_distance_m = s.planner.influence_m;
  return p;
}

FieldPlannerParams<double> plannerParams(const Scenario& s) {
  FieldPlannerParams<double> p;
  p.step_m = s.planner.step_m;
  p.max_steps = static_cast<std::size_t>(s.planner.max_steps);
  p.goal_tolerance_m = s.planner.goal_tolerance_m;
  p.min_force = s.planner.min_force;
  p.stall_window_steps = static_cast<std::size_t>(s.planner.stall_window_steps);
  p.stall_fraction = s.planner.stall_fraction;
  p.max_heading_change_rad = s.planner.max_heading_change_rad;
  p.max_spacing_m = s.planner.waypoint_spacing_m;
  p.min_segment_m = std::min(s.planner.min_segment_m, p.max_spacing_m);
  return p;
}

std::optional<CoreParamError> checkCoreParams(const Scenario& s) {
  const AutopilotParams<double> a = autopilotParams(s);
  const char* heading_key = a.heading_law == HeadingLaw::kLqr ? "control.heading.lqr" : "control.heading.smc";
  if (const Status st = AngleReferenceModel<double>().setParams(a.heading_smc.reference); st != Status::kOk) {
    return CoreParamError{"control.heading.reference", refused("heading reference model", st)};
  }
  if (a.heading_law == HeadingLaw::kLqr) {
    if (const Status st = LqrHeading<double>().setParams(a.heading_lqr); st != Status::kOk) {
      return CoreParamError{heading_key, refused("LQR heading controller (with sim.dt_s as its sample time)", st)};
    }
  } else if (const Status st = HeadingSmc<double>().setParams(a.heading_smc); st != Status::kOk) {
    return CoreParamError{heading_key, refused("heading sliding-mode controller", st)};
  }
  if (const Status st = AngleReferenceModel<double>().setParams(a.pitch.reference); st != Status::kOk) {
    return CoreParamError{"control.pitch.reference", refused("pitch reference model", st)};
  }
  if (const Status st = PitchSmc<double>().setParams(a.pitch); st != Status::kOk) {
    return CoreParamError{"control.pitch", refused("pitch sliding-mode controller", st)};
  }
  if (a.vertical == VerticalControl::kDepth) {
    if (const Status st = DepthHold<double>().setParams(a.depth); st != Status::kOk) {
      return CoreParamError{"control.depth", refused("depth-hold loop", st)};
    }
  }
  if (const Status st = SpeedController<double>().setParams(a.speed); st != Status::kOk) {
    return CoreParamError{"control.speed", refused("speed controller", st)};
  }
  if (const Status st = Autopilot<double>().setParams(a); st != Status::kOk) {
    return CoreParamError{"control", refused("autopilot", st)};
  }
  if (const Status st = NavMonitor<double>().setParams(s.navigation.monitor); st != Status::kOk) {
    return CoreParamError{"navigation.monitor", refused("navigation-health check", st)};
  }
  switch (s.path_source) {
    case PathSource::kWaypoints: {
      if (s.waypoints.size() > kSimMaxWaypoints) {
        return CoreParamError{"waypoints", "at most " + std::to_string(kSimMaxWaypoints) + " waypoints (got " +
                                               std::to_string(s.waypoints.size()) + ")"};
      }
      double shortest = 0.0;
      for (std::size_t i = 1; i < s.waypoints.size(); ++i) {
        const double len = (s.waypoints[i].pos_ned_m - s.waypoints[i - 1].pos_ned_m).norm();
        shortest = i == 1 ? len : std::min(shortest, len);
      }
      if (const Status st = LosGuidance<double, 2>::validate(losParams(s), shortest); st != Status::kOk) {
        return CoreParamError{"guidance", refused("LOS guidance", st)};
      }
      break;
    }
    case PathSource::kPlanner: {
      if (s.planner.obstacles.size() > kSimMaxObstacles) {
        return CoreParamError{"planner.obstacles", "at most " + std::to_string(kSimMaxObstacles) +
                                                       " obstacles (got " +
                                                       std::to_string(s.planner.obstacles.size()) + ")"};
      }
      PotentialField<double, kSimMaxObstacles> field;
      if (const Status st = field.setParams(potentialFieldParams(s)); st != Status::kOk) {
        return CoreParamError{"planner", refused("potential field", st)};
      }
      for (std::size_t i = 0; i < s.planner.obstacles.size(); ++i) {
        const auto& ob = s.planner.obstacles[i];
        if (const Status st = field.addObstacle(ob.center_ned_m, ob.radius_m); st != Status::kOk) {
          return CoreParamError{"planner.obstacles[" + std::to_string(i) + "]", refused("potential field", st)};
        }
      }
      if (const Status st = validateFieldPlannerParams(plannerParams(s)); st != Status::kOk) {
        return CoreParamError{"planner", refused("field planner", st)};
      }
      if (const Status st = LosGuidance<double, 2>::validate(losParams(s), 0.0); st != Status::kOk) {
        return CoreParamError{"guidance", refused("LOS guidance", st)};
      }
      break;
    }
    case PathSource::kPathField: {
      const auto& f = s.path_field;
      const Vec3<double> origin(f.origin_ned_m.x(), f.origin_ned_m.y(), f.depth_m);
      if (f.shape == FieldShape::kLine) {
        LineField<double> line;
        Status st = line.setParams(lineFieldParams(s));
        st = st == Status::kOk ? line.setLine(origin, f.course_rad) : st;
        if (st != Status::kOk) {
          return CoreParamError{"path_field", refused("line field", st)};
        }
      } else {
        OrbitField<double> orbit;
        Status st = orbit.setParams(orbitFieldParams(s));
        st = st == Status::kOk ? orbit.setOrbit(origin, f.radius_m,
                                                f.clockwise ? OrbitDirection::kClockwise
                                                            : OrbitDirection::kCounterClockwise)
                               : st;
        if (st != Status::kOk) {
          return CoreParamError{"path_field", refused("orbit field", st)};
        }
      }
      break;
    }
  }
  return std::nullopt;
}

SimPath waypointPath(const Scenario& s) {
  if (s.waypoints.size() > kSimMaxWaypoints) {
    throw std::invalid_argument("waypoints: at most " + std::to_string(kSimMaxWaypoints));
  }
  SimPath path;
  for (const auto& wp : s.waypoints) {
    const Status st = wp.speed_mps > 0.0 ? path.add(wp.pos_ned_m, wp.speed_mps) : path.add(wp.pos_ned_m);
    if (st != Status::kOk) {
      throw std::invalid_argument(std::string("waypoints: ") + toString(st));
    }
  }
  return path;
}

}  // namespace auvlos::sim
