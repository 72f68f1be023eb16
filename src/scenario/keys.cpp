/// @file
/// The key table of the scenario format: every key with its type, unit, default, range,
/// meaning, parser and emitter, in the order of the docs table (docs/scenario-format.md is
/// printed from it); the `vehicle:` keys are in keys_vehicle.cpp.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "schema.hpp"

namespace auvlos::sim {

namespace loader {

namespace {

/// The speed commands' range, for a leg's `speed_mps` and the top-level `speed_mps` alike.
Range speedCommandRange() { return openClosed(0.0, kMaxSpeedCommand_mps); }

ScenarioWaypoint parseWaypoint(const Node& item, const std::string& key, Context& ctx) {
  ScenarioWaypoint wp;
  if (!item.IsMap()) {
    wp.pos_ned_m = parseVec3(item, key, ctx);
    return wp;
  }
  checkItemKeys(item, key, ctx, {"pos", "speed_mps"}, {"pos"});
  wp.pos_ned_m = parseVec3(item["pos"], key + ".pos", ctx);
  if (item["speed_mps"]) {
    wp.speed_mps = parseNumber(item["speed_mps"], key + ".speed_mps", ctx, speedCommandRange());
  }
  return wp;
}

ScenarioObstacle parseObstacle(const Node& item, const std::string& key, Context& ctx) {
  if (!item.IsMap()) {
    ctx.fail(key, item, "must be a map {center: [x, y, z], radius_m: r} (got " + shown(item) + ")");
  }
  checkItemKeys(item, key, ctx, {"center", "radius_m"}, {"center", "radius_m"});
  ScenarioObstacle ob;
  ob.center_ned_m = parseVec3(item["center"], key + ".center", ctx);
  ob.radius_m = parseNumber(item["radius_m"], key + ".radius_m", ctx, positive());
  return ob;
}

NavFault parseFault(const Node& item, const std::string& key, Context& ctx) {
  if (!item.IsMap()) {
    ctx.fail(key, item, "must be a map {type: drop|freeze|nan|jump, t_s: t, duration_s: d} (got " + shown(item) + ")");
  }
  checkItemKeys(item, key, ctx, {"type", "t_s", "duration_s", "offset_m"}, {"type", "t_s", "duration_s"});
  NavFault f;
  f.type = parseChoice<NavFaultType>(item["type"], key + ".type", ctx);
  f.t_s = parseNumber(item["t_s"], key + ".t_s", ctx, nonNegative());
  f.duration_s = parseNumber(item["duration_s"], key + ".duration_s", ctx, positive());
  if (f.type == NavFaultType::kJump) {
    if (!item["offset_m"]) {
      ctx.fail(key + ".offset_m", item, "missing required value (a jump needs its offset)");
    }
    f.offset_m = parseVec3(item["offset_m"], key + ".offset_m", ctx);
  } else if (item["offset_m"]) {
    ctx.fail(key + ".offset_m", item["offset_m"], "only a jump has an offset");
  }
  return f;
}

/// The four keys of a sliding-mode block under `prefix`: the gains of a core SMC controller's
/// parameters (HeadingSmc::Params or PitchSmc::Params, which name them alike).
template <class Params>
void smcKeys(std::vector<Entry>& t, const std::string& prefix, const Ref<Params>& params, const std::string& axis) {
  const auto field = [params](double Params::*m) -> Ref<double> {
    return [params, m](Scenario& s) -> double& { return params(s).*m; };
  };
  t.push_back(number(prefix + ".lambda_radps", "1/s", positive(), field(&Params::lambda_radps),
                     axis + " error-dynamics bandwidth lambda"));
  t.push_back(number(prefix + ".damping_gain", "-", nonNegative(), field(&Params::damping_gain),
                     axis + " linear gain K_d on the sliding variable"));
  t.push_back(number(prefix + ".switching_gain_radps", "rad/s", nonNegative(), field(&Params::switching_gain_radps),
                     axis + " switching gain K_sigma"));
  t.push_back(number(prefix + ".boundary_layer_radps", "rad/s", positive(), field(&Params::boundary_layer_radps),
                     axis + " boundary-layer thickness phi"));
}

/// The keys of an angle reference model under `prefix` (rates in deg/s in the file), set in
/// every controller of the axis that has one (the heading's SMC and LQR share the key).
void referenceKeys(std::vector<Entry>& t, const std::string& prefix,
                   const std::vector<Ref<AngleReferenceModel<double>::Params>>& refs, const std::string& axis) {
  using RefParams = AngleReferenceModel<double>::Params;
  const auto field = [&refs](double RefParams::*m) {
    Refs<double> out;
    for (const auto& ref : refs) {
      out.push_back([ref, m](Scenario& s) -> double& { return ref(s).*m; });
    }
    return out;
  };
  t.push_back(number(prefix + ".natural_frequency_radps", "rad/s", positive(), field(&RefParams::natural_frequency_radps),
                     axis + " reference model natural frequency"));
  t.push_back(number(prefix + ".damping_ratio", "-", positive(), field(&RefParams::damping_ratio),
                     axis + " reference model damping ratio"));
  t.push_back(degrees(prefix + ".rate_limit_deg_s", openClosed(0, 90), field(&RefParams::rate_limit_radps),
                      axis + " reference model rate limit"));
  t.back().doc.unit = "deg/s";
  t.push_back(degrees(prefix + ".accel_limit_deg_s2", openClosed(0, 90), field(&RefParams::accel_limit_radps2),
                      axis + " reference model acceleration limit"));
  t.back().doc.unit = "deg/s^2";
}

}  // namespace

const std::vector<Entry>& schema() {
  static const std::vector<Entry> table = [] {
    const double kHuge = 1e9;
    std::vector<Entry> t;
    t.push_back(withDefaultText(text("name", "", AUVLOS_REF(name), "scenario name (summary, plots)"),
                                "file stem"));
    t.push_back(text("description", "", AUVLOS_REF(description), "free text"));
    // vehicle
    t.push_back(choice<VehicleModel>("vehicle.model", AUVLOS_REF(vehicle.model),
                                     "plant model: REMUS 100, or the torpedo with four fins (docs/simulator.md)"));
    vehicleKeys(t);
    // initial state
    t.push_back(vec3("initial.position_ned_m", AUVLOS_REF(initial.pos_ned_m), "start position, NED (z = depth)"));
    t.push_back(degrees("initial.heading_deg", closed(-360, 360), AUVLOS_REF(initial.heading_rad),
                        "start heading psi (0 = north, 90 = east)"));
    t.push_back(degrees("initial.pitch_deg", closed(-60, 60), AUVLOS_REF(initial.pitch_rad),
                        "start pitch theta (> 0 nose up)"));
    t.push_back(number("initial.speed_mps", "m/s", closed(0, 5), AUVLOS_REF(initial.speed_mps), "start surge speed u"));
    // path sources
    t.push_back({{"waypoints", "list of [x, y, z] or {pos: [x, y, z], speed_mps: u}", "m", "-",
                  ">= 2 waypoints, segments >= 1 m",
                  "waypoints flown by LOS guidance (one of waypoints, planner, path_field)"},
                 false,
                 [](const Node& n, const std::string& k, Scenario& s, Context& c) {
                   s.waypoints = parseList<ScenarioWaypoint>(n, k, c, "waypoints", parseWaypoint);
                 },
                 [](Scenario& s) {
                   Json list = Json::array();
                   for (const auto& w : s.waypoints) {
                     // A leg without its own speed flies speed_mps: written as flown.
                     const double speed = w.speed_mps > 0.0 ? w.speed_mps : s.mission.guidance.default_speed_mps;
                     list.push_back(Json{{"pos", jsonVec(w.pos_ned_m)}, {"speed_mps", speed}});
                   }
                   return list;
                 }});
    t.push_back(withDefaultText(vec3("planner.start_ned_m", AUVLOS_REF(planner.start_ned_m), "plan start"),
                                "initial.position_ned_m"));
    t.back().parse = [](const Node& n, const std::string& k, Scenario& s, Context& c) {
      s.planner.start_ned_m = parseVec3(n, k, c);
      s.planner.has_start = true;
    };
    t.back().emit = [](Scenario& s) {
      return jsonVec(s.planner.has_start ? s.planner.start_ned_m : s.initial.pos_ned_m);
    };
    t.push_back(required(vec3("planner.goal_ned_m", AUVLOS_REF(planner.goal_ned_m), "plan goal")));
    t.push_back({{"planner.obstacles", "list of {center: [x, y, z], radius_m: r}", "m", "[]", "radius_m > 0",
                  "spherical obstacles"},
                 false,
                 [](const Node& n, const std::string& k, Scenario& s, Context& c) {
                   s.planner.obstacles = parseList<ScenarioObstacle>(n, k, c, "obstacles", parseObstacle);
                 },
                 [](Scenario& s) {
                   Json list = Json::array();
                   for (const auto& o : s.planner.obstacles) {
                     list.push_back(Json{{"center", jsonVec(o.center_ned_m)}, {"radius_m", o.radius_m}});
                   }
                   return list;
                 }});
    t.push_back(number("planner.attractive_gain", "-", positive(), AUVLOS_REF(planner.field.attractive_gain),
                       "attractive gain zeta of U_att"));
    t.push_back(number("planner.conic_distance_m", "m", positive(), AUVLOS_REF(planner.field.switch_distance_m),
                       "distance d* where U_att turns from quadratic to conic"));
    t.push_back(number("planner.repulsive_gain", "-", positive(), AUVLOS_REF(planner.field.repulsive_gain),
                       "repulsive gain eta of U_rep"));
    t.push_back(number("planner.influence_m", "m", positive(), AUVLOS_REF(planner.field.influence_distance_m),
                       "influence distance rho0 of each obstacle"));
    t.push_back(number("planner.step_m", "m", openClosed(0, 100), AUVLOS_REF(planner.plan.step_m),
                       "streamline step ds"));
    t.push_back(number("planner.waypoint_spacing_m", "m", positive(), AUVLOS_REF(planner.plan.max_spacing_m),
                       "spacing of the waypoints taken from the streamline"));
    t.push_back(number("planner.goal_tolerance_m", "m", positive(), AUVLOS_REF(planner.plan.goal_tolerance_m),
                       "the plan ends this close to the goal"));
    t.push_back(number("planner.min_force", "-", positive(), AUVLOS_REF(planner.plan.min_force),
                       "|F| below this away from the goal is a local minimum"));
    t.push_back({{"planner.max_steps", "integer", "-", std::to_string(defaults().planner.plan.max_steps),
                  "[1, 1000000]", "streamline step budget"},
                 false,
                 [](const Node& n, const std::string& k, Scenario& s, Context& c) {
                   s.planner.plan.max_steps = static_cast<std::size_t>(parseInteger(n, k, c, closed(1, 1e6)));
                 },
                 [](Scenario& s) { return Json(s.planner.plan.max_steps); }});
    t.push_back({{"planner.stall_window_steps", "integer", "-", std::to_string(defaults().planner.plan.stall_window_steps),
                  "[2, 1000000]", "stall check: steps per window W"},
                 false,
                 [](const Node& n, const std::string& k, Scenario& s, Context& c) {
                   s.planner.plan.stall_window_steps = static_cast<std::size_t>(parseInteger(n, k, c, closed(2, 1e6)));
                 },
                 [](Scenario& s) { return Json(s.planner.plan.stall_window_steps); }});
    t.push_back(number("planner.stall_fraction", "-", Range{0, 1, true, true}, AUVLOS_REF(planner.plan.stall_fraction),
                       "stalled when the net displacement over a window is below this times W * step_m"));
    t.push_back(degrees("planner.max_heading_change_deg", openClosed(0, 180),
                        AUVLOS_REF(planner.plan.max_heading_change_rad), "streamline turn that starts a new waypoint"));
    t.push_back(number("planner.min_segment_m", "m", positive(), AUVLOS_REF(planner.plan.min_segment_m),
                       "shortest planned segment (capped at waypoint_spacing_m)"));
    t.push_back(required(choice<FieldShape>("path_field.shape", AUVLOS_REF(path_field.shape),
                                            "vector field: straight line or circular orbit")));
    t.push_back(vec3("path_field.origin_ned_m", AUVLOS_REF(path_field.origin_ned_m),
                     "line: a point on it; orbit: its centre (z ignored, see depth_m)"));
    t.push_back(degrees("path_field.course_deg", closed(-360, 360), AUVLOS_REF(path_field.course_rad),
                        "line: its course chi_q"));
    t.push_back(number("path_field.radius_m", "m", positive(), AUVLOS_REF(path_field.radius_m), "orbit radius rho"));
    t.push_back(boolean("path_field.clockwise", AUVLOS_REF(path_field.clockwise), "orbit direction seen from above"));
    t.push_back(degrees("path_field.chi_inf_deg", openClosed(0, 90), AUVLOS_REF(mission.line.approach_angle_rad),
                        "line: course offset far from the line chi_inf"));
    t.push_back({{"path_field.k", "number", "1/m (line), - (orbit)",
                  formatNumber(defaults().mission.line.gain_per_m) + " (line), " +
                      formatNumber(defaults().mission.orbit.gain) + " (orbit)",
                  "> 0", "convergence gain k of the field"},
                 false,
                 [](const Node& n, const std::string& k, Scenario& s, Context& c) {
                   const double v = parseNumber(n, k, c, positive());
                   s.mission.line.gain_per_m = v;  // the shape decides which field flies
                   s.mission.orbit.gain = v;
                 },
                 [](Scenario& s) {
                   return Json(s.path_field.shape == FieldShape::kLine ? s.mission.line.gain_per_m : s.mission.orbit.gain);
                 }});
    t.push_back(number("path_field.depth_m", "m", closed(0, 100), AUVLOS_REF(path_field.depth_m), "depth held"));
    t.push_back(number("path_field.length_m", "m", positive(), AUVLOS_REF(path_field.length_m),
                       "mission ends after this distance flown along the path"));
    t.push_back(number("speed_mps", "m/s", speedCommandRange(), AUVLOS_REF(mission.guidance.default_speed_mps),
                       "desired surge speed u_d (legs without their own, and path_field missions)"));
    // guidance
    t.push_back(choice<LosLaw>("guidance.law", AUVLOS_REF(mission.guidance.horizontal.law),
                                    "LOS, integral LOS or adaptive LOS (current compensation); both axes "
                                    "unless vertical_law is given"));
    t.push_back(withDefaultText(choice<LosLaw>("guidance.vertical_law", AUVLOS_REF(mission.guidance.vertical.law),
                                               "law of the vertical axis (overrides guidance.law there)"),
                                "guidance.law"));
    t.push_back(number("guidance.lookahead_m", "m", positive(), AUVLOS_REF(mission.guidance.lookahead_h_m),
                       "horizontal look-ahead distance Delta_h"));
    t.push_back(number("guidance.lookahead_vertical_m", "m", positive(), {AUVLOS_REF(mission.guidance.lookahead_v_m), AUVLOS_REF(mission.line.vertical.lookahead_m),
                        AUVLOS_REF(mission.orbit.vertical.lookahead_m)},
                       "vertical look-ahead distance Delta_v (also of path_field depth keeping)"));
    t.push_back(choice<VerticalMode>("guidance.vertical", AUVLOS_REF(mission.guidance.vertical_mode),
                                     "vertical LOS: coupled (seed eq. 10b) or decoupled"));
    t.push_back(degrees("guidance.max_pitch_deg", Range{0, 90, true, true}, {AUVLOS_REF(mission.guidance.max_pitch_rad), AUVLOS_REF(mission.line.vertical.max_pitch_rad),
                         AUVLOS_REF(mission.orbit.vertical.max_pitch_rad)},
                        "limit of the pitch command |theta_d| (also of path_field depth keeping)"));
    t.push_back(choice<SwitchRule>("guidance.switching", AUVLOS_REF(mission.guidance.switch_rule),
                                   "waypoint switching: along-track fraction p* >= 1, remaining along-track "
                                   "distance <= R, sphere of radius R, or turn anticipation at the wheel-over "
                                   "point turn_radius_m x tan(turn / 2) before the waypoint (at most half the leg)"));
    t.push_back(number("guidance.acceptance_radius_m", "m", positive(), AUVLOS_REF(mission.guidance.switch_radius_m),
                       "acceptance radius R: a waypoint is reached when the vehicle comes within R of it (3-D), "
                       "else passed; the radius/sphere rules switch at R (then shorter than every segment)"));
    t.push_back(number("guidance.turn_radius_m", "m", positive(), AUVLOS_REF(mission.guidance.turn_radius_m),
                       "radius of the turn the wheel_over rule anticipates (REMUS 100: 21 m at full rudder, "
                       "24.8 m at 1.3 m/s and the 3 deg/s heading rate limit)"));
    t.push_back(number("guidance.integral_gain_mps", "m/s", nonNegative(),
                       {AUVLOS_REF(mission.guidance.horizontal.integral_gain), AUVLOS_REF(mission.guidance.vertical.integral_gain)},
                       "ILOS integral gain kappa (both axes)"));
    t.push_back(number("guidance.adaptive_gain_h", "1/(m s)", nonNegative(),
                       AUVLOS_REF(mission.guidance.horizontal.adaptive_gain), "ALOS horizontal adaptation gain gamma_h"));
    t.push_back(number("guidance.adaptive_gain_v", "1/(m s)", nonNegative(),
                       AUVLOS_REF(mission.guidance.vertical.adaptive_gain), "ALOS vertical adaptation gain gamma_v"));
    t.push_back(degrees("guidance.crab_bound_deg", Range{0, 90, true, true},
                        {AUVLOS_REF(mission.guidance.horizontal.crab_bound_rad), AUVLOS_REF(mission.guidance.vertical.crab_bound_rad)},
                        "bound M of the ALOS crab estimates (both axes)"));
    t.push_back(number("guidance.capture_m", "m", positive(), AUVLOS_REF(capture_m),
                       "|y_e| and |z_e| below this count as captured (summary statistics start there)"));
    t.push_back(number("guidance.monitor.max_track_error_m", "m", positive(),
                       AUVLOS_REF(mission.guidance.divergence.max_track_error_m),
                       "divergence: capture bound on |e| = sqrt(y_e^2 + z_e^2); once captured, |e| above this "
                       "and not decreased over track_error_time_s is divergence"));
    t.push_back(number("guidance.monitor.track_error_time_s", "s", nonNegative(),
                       AUVLOS_REF(mission.guidance.divergence.track_error_time_s),
                       "divergence: window over which a large |e| must decrease"));
    t.push_back(number("guidance.monitor.min_progress_mps", "m/s", nonNegative(),
                       AUVLOS_REF(mission.guidance.divergence.min_progress_mps),
                       "divergence: least mean gain of x_e - |e| (advance along or closing on the leg) over a window"));
    t.push_back(number("guidance.monitor.progress_time_s", "s", nonNegative(),
                       AUVLOS_REF(mission.guidance.divergence.progress_time_s),
                       "divergence: progress window once the leg is captured"));
    t.push_back(number("guidance.monitor.approach_time_s", "s", nonNegative(),
                       AUVLOS_REF(mission.guidance.divergence.approach_time_s),
                       "divergence: progress window before capture and after a switch (a 180 deg turn-around fits)"));
    t.push_back(number("guidance.monitor.transient_time_s", "s", nonNegative(),
                       AUVLOS_REF(mission.guidance.divergence.transient_time_s),
                       "divergence: post-switch transient, progress checked only (a U-turn at 3 deg/s fits)"));
    // control
    t.push_back(choice<VerticalControl>("control.vertical", AUVLOS_REF(mission.control.vertical),
                                        "vertical loop: pitch command from guidance, or depth hold on the "
                                        "path's depth (control.depth)"));
    t.push_back(choice<HeadingLaw>("control.heading.law", AUVLOS_REF(mission.control.heading_law),
                                   "heading controller: sliding mode or LQR"));
    t.push_back(number("control.heading.nomoto_gain_1ps", "1/s", positive(),
                       {AUVLOS_REF(mission.control.heading_smc.nomoto_gain_1ps),
                        AUVLOS_REF(mission.control.heading_lqr.nomoto_gain_1ps)}, "Nomoto gain K (steady yaw rate per rudder angle)"));
    t.push_back(number("control.heading.nomoto_time_constant_s", "s", positive(),
                       {AUVLOS_REF(mission.control.heading_smc.nomoto_time_constant_s),
                        AUVLOS_REF(mission.control.heading_lqr.nomoto_time_constant_s)}, "Nomoto time constant T"));
    smcKeys<HeadingSmc<double>::Params>(
        t, "control.heading.smc",
        [](Scenario& s) -> HeadingSmc<double>::Params& { return s.mission.control.heading_smc; }, "heading");
    t.push_back(number("control.heading.lqr.q_heading", "1/rad^2", positive(),
                       AUVLOS_REF(mission.control.heading_lqr.q_heading_per_rad2), "LQR weight on the heading error squared"));
    t.push_back(number("control.heading.lqr.q_rate", "1/(rad/s)^2", nonNegative(),
                       AUVLOS_REF(mission.control.heading_lqr.q_rate_per_radps2), "LQR weight on the yaw-rate error squared"));
    t.push_back(number("control.heading.lqr.q_integral", "1/(rad s)^2", nonNegative(),
                       AUVLOS_REF(mission.control.heading_lqr.q_integral_per_rad2s2),
                       "LQR weight on the heading-error integral squared (0: no integral state)"));
    t.push_back(number("control.heading.lqr.r_rudder", "1/rad^2", positive(),
                       AUVLOS_REF(mission.control.heading_lqr.r_rudder_per_rad2), "LQR weight on the rudder angle squared"));
    referenceKeys(t, "control.heading.reference",
                  {[](Scenario& s) -> AngleReferenceModel<double>::Params& { return s.mission.control.heading_smc.reference; },
                   [](Scenario& s) -> AngleReferenceModel<double>::Params& { return s.mission.control.heading_lqr.reference; }},
                  "heading");
    t.push_back(number("control.pitch.pitch_gain_1ps", "1/s", positive(), AUVLOS_REF(mission.control.pitch.pitch_gain_1ps),
                       "pitch model gain K_theta (nose-down rate per stern-plane angle)"));
    t.push_back(number("control.pitch.pitch_time_constant_s", "s", positive(),
                       AUVLOS_REF(mission.control.pitch.pitch_time_constant_s), "pitch model time constant T_theta"));
    smcKeys<PitchSmc<double>::Params>(
        t, "control.pitch.smc", [](Scenario& s) -> PitchSmc<double>::Params& { return s.mission.control.pitch; },
        "pitch");
    referenceKeys(t, "control.pitch.reference",
                  {[](Scenario& s) -> AngleReferenceModel<double>::Params& { return s.mission.control.pitch.reference; }},
                  "pitch");
    t.push_back(number("control.depth.look_ahead_m", "m", positive(), AUVLOS_REF(mission.control.depth.look_ahead_m),
                       "depth hold: depth error that asks for 45 deg (before the limit)"));
    t.push_back(degrees("control.depth.max_pitch_deg", openClosed(0, 60), AUVLOS_REF(mission.control.depth.max_pitch_rad),
                        "depth hold: pitch command limit"));
    t.push_back(number("control.depth.integral_gain_1ps", "1/s", nonNegative(),
                       AUVLOS_REF(mission.control.depth.integral_gain_1ps), "depth hold: integral gain (0: none)"));
    t.push_back(number("control.speed.feedforward_slope_rpm_per_mps", "rpm/(m/s)", positive(),
                       AUVLOS_REF(mission.control.speed.feedforward_slope_rpm_per_mps), "steady-state rpm map slope a"));
    t.push_back(number("control.speed.feedforward_offset_rpm", "rpm", any(),
                       AUVLOS_REF(mission.control.speed.feedforward_offset_rpm), "steady-state rpm map offset b"));
    t.push_back(number("control.speed.kp_rpm_per_mps", "rpm/(m/s)", nonNegative(),
                       AUVLOS_REF(mission.control.speed.kp_rpm_per_mps), "speed loop proportional gain"));
    t.push_back(number("control.speed.ki_rpm_per_m", "rpm/m", nonNegative(), AUVLOS_REF(mission.control.speed.ki_rpm_per_m),
                       "speed loop integral gain"));
    // current
    t.push_back(number("environment.seabed_depth_m", "m", nonNegative(), AUVLOS_REF(environment.seabed_depth_m),
                       "depth of a flat seabed; reaching it ends the run as grounded (0: no seabed)"));
    t.push_back(number("current.speed_mps", "m/s", closed(0, 3), AUVLOS_REF(current.mean_speed_mps),
                       "current speed V_c (mean, with variation)"));
    t.push_back(degrees("current.direction_deg", closed(-360, 360), AUVLOS_REF(current.mean_direction_rad),
                        "direction the water flows toward, beta_c (0 = north, 90 = east)"));
    t.push_back(number("current.variation.time_constant_s", "s", positive(), AUVLOS_REF(current.time_constant_s),
                       "Gauss-Markov correlation time tau of speed and direction"));
    t.push_back(number("current.variation.speed_stddev_mps", "m/s", closed(0, 3), AUVLOS_REF(current.speed_stddev_mps),
                       "stationary standard deviation of the speed (0 = constant)"));
    t.push_back(degrees("current.variation.direction_stddev_deg", closed(0, 90),
                        AUVLOS_REF(current.direction_stddev_rad),
                        "stationary standard deviation of the direction (0 = constant)"));
    t.push_back(number("current.variation.max_speed_deviation_mps", "m/s", closed(0, 3),
                       AUVLOS_REF(current.max_speed_deviation_mps), "bound on |V_c - mean|"));
    t.push_back(degrees("current.variation.max_direction_deviation_deg", closed(0, 180),
                        AUVLOS_REF(current.max_direction_deviation_rad), "bound on |beta_c - mean|"));
    // navigation
    t.push_back(number("navigation.noise_pos_m", "m", closed(0, 100), AUVLOS_REF(navigation.noise_pos_m),
                       "standard deviation of the white position noise, per axis"));
    t.push_back(degrees("navigation.noise_heading_deg", closed(0, 90), AUVLOS_REF(navigation.noise_heading_rad),
                        "standard deviation of the white heading noise"));
    t.push_back({{"navigation.faults", "list of {type: drop|freeze|nan|jump, t_s, duration_s, offset_m}", "s, m",
                  "[]", "t_s >= 0, duration_s > 0; offset_m [x, y, z] for jump only",
                  "scheduled navigation faults (docs/simulator.md)"},
                 false,
                 [](const Node& n, const std::string& k, Scenario& s, Context& c) {
                   s.navigation.faults = parseList<NavFault>(n, k, c, "faults", parseFault);
                 },
                 [](Scenario& s) {
                   Json list = Json::array();
                   for (const auto& f : s.navigation.faults) {
                     Json item{{"type", detail::nameOf(f.type)}, {"t_s", f.t_s}, {"duration_s", f.duration_s}};
                     if (f.type == NavFaultType::kJump) {
                       item["offset_m"] = jsonVec(f.offset_m);
                     }
                     list.push_back(item);
                   }
                   return list;
                 }});
    t.push_back(number("navigation.monitor.max_speed_mps", "m/s", positive(),
                       AUVLOS_REF(mission.navigation.max_speed_mps),
                       "health check: fastest credible speed (a farther fix is a jump)"));
    t.push_back(number("navigation.monitor.jump_margin_m", "m", nonNegative(),
                       AUVLOS_REF(mission.navigation.jump_margin_m),
                       "health check: noise allowed on top of max speed times the fix age"));
    t.push_back(number("navigation.monitor.still_tolerance_m", "m", nonNegative(),
                       AUVLOS_REF(mission.navigation.still_tolerance_m),
                       "health check: a fix this close to the last one is not new"));
    t.push_back(number("navigation.monitor.min_moving_speed_mps", "m/s", nonNegative(),
                       AUVLOS_REF(mission.navigation.min_moving_speed_mps),
                       "health check: below this surge a still fix is not stale"));
    t.push_back(number("navigation.monitor.stale_time_s", "s", positive(), AUVLOS_REF(mission.navigation.stale_time_s),
                       "health check: a fix older than this is reported stale"));
    t.push_back({{"navigation.monitor.confirm_samples", "integer", "-",
                  std::to_string(defaults().mission.navigation.confirm_samples), "[1, 65535]",
                  "health check: consistent fixes that accept a jumped track"},
                 false,
                 [](const Node& n, const std::string& k, Scenario& s, Context& c) {
                   s.mission.navigation.confirm_samples =
                       static_cast<std::uint16_t>(parseInteger(n, k, c, closed(1, 65535)));
                 },
                 [](Scenario& s) { return Json(s.mission.navigation.confirm_samples); }});
    // sim
    t.push_back(number("sim.dt_s", "s", closed(1e-4, 1),
                       {AUVLOS_REF(sim.dt_s), AUVLOS_REF(mission.control.heading_lqr.sample_time_s)},
                       "control period; the plant is integrated in sub-steps of at most 0.05 s within it "
                       "(also the LQR heading design's sample time)"));
    t.push_back(number("sim.t_max_s", "s", openClosed(0, kHuge), AUVLOS_REF(sim.t_max_s), "time limit"));
    t.push_back(number("sim.log_rate_hz", "Hz", positive(), AUVLOS_REF(sim.log_rate_hz),
                       "CSV rows per simulated second (<= 1/dt_s)"));
    t.push_back(choice<Integrator>("sim.integrator", AUVLOS_REF(sim.integrator),
                                   "plant integrator: fixed-step RK4 or adaptive Dormand-Prince 5"));
    t.push_back({{"sim.seed", "integer", "-", std::to_string(defaults().sim.seed), "[0, 4294967295]",
                  "random seed (current variation)"},
                 false,
                 [](const Node& n, const std::string& k, Scenario& s, Context& c) {
                   s.sim.seed = static_cast<std::uint32_t>(parseInteger(n, k, c, closed(0, 4294967295.0)));
                 },
                 [](Scenario& s) { return Json(s.sim.seed); }});
    // outputs
    t.push_back(text("outputs.dir", "out/<name>", AUVLOS_REF(outputs.dir),
                     "output folder (relative to the working directory)"));
    t.push_back(boolean("outputs.csv", AUVLOS_REF(outputs.csv), "write log.csv"));
    t.push_back(boolean("outputs.summary_json", AUVLOS_REF(outputs.summary_json), "write summary.json"));
    t.push_back(boolean("outputs.plots", AUVLOS_REF(outputs.plots), "run the plot script and write view.html after the run"));
    for (const auto& e : t) {
      if (!e.emit) {
        throw std::logic_error("scenario schema: key '" + e.doc.key + "' has no emitter");
      }
    }
    return t;
  }();
  return table;
}

}  // namespace loader

std::vector<KeyDoc> scenarioKeys() {
  std::vector<KeyDoc> docs;
  for (const auto& e : loader::schema()) {
    docs.push_back(e.doc);
  }
  return docs;
}

std::string scenarioKeysMarkdown() {
  std::string md = "| key | type | unit | default | range | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& e : loader::schema()) {
    const auto& d = e.doc;
    const auto cell = [](std::string v) {
      for (std::size_t at = v.find('|'); at != std::string::npos; at = v.find('|', at + 2)) {
        v.insert(at, "\\");
      }
      return v;
    };
    md += "| `" + d.key + "` | " + cell(d.type) + " | " + d.unit + " | " + (d.def.empty() ? "\"\"" : d.def) +
          " | " + cell(d.range) + " | " + cell(d.meaning) + " |\n";
  }
  return md;
}

}  // namespace auvlos::sim
