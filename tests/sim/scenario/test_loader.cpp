// Scenario loader: a known-answer file, defaults, every error class of the malformed corpus,
// command-line overrides, and the docs table covering every key.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>

#include "auvlos/sim/scenario/mission_setup.hpp"
#include "auvlos/sim/scenario/loader.hpp"
#include "sim/sim_test_support.hpp"

using auvlos::sim::loadScenario;
using auvlos::sim::loadScenarioFromString;
using auvlos::sim::Scenario;
using auvlos::sim::ScenarioError;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

using sim_test::sourceDir;

/// The message of the ScenarioError thrown by loading `text`, or "" when it loads.
std::string errorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    (void)loadScenarioFromString(text, "inline.yaml", overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

const char* const kFull = R"(name: full
description: every section once
vehicle:
  model: remus100
  rudder_limit_deg: 20
initial:
  position_ned_m: [1, -2, 3]
  heading_deg: 90
  pitch_deg: -10
  speed_mps: 1.1
waypoints:
  - [0, 0, 5]
  - {pos: [100, 0, 5], speed_mps: 1.5}
  - [100, 100, 15]
speed_mps: 1.2
guidance:
  law: alos
  lookahead_m: 12
  lookahead_vertical_m: 18
  vertical: decoupled
  max_pitch_deg: 30
  switching: sphere
  acceptance_radius_m: 4
  adaptive_gain_h: 0.001
  monitor:
    max_track_error_m: 80
control:
  heading:
    law: lqr
    nomoto_gain_1ps: 0.3
  pitch:
    smc: {lambda_radps: 0.7, damping_gain: 0.4, boundary_layer_radps: 0.15}
  speed: {kp_rpm_per_mps: 250, ki_rpm_per_m: 25}
current:
  speed_mps: 0.4
  direction_deg: 270
  variation: {time_constant_s: 200, speed_stddev_mps: 0.05, direction_stddev_deg: 10}
sim:
  dt_s: 0.05
  t_max_s: 300
  log_rate_hz: 5
  integrator: dopri5
  seed: 42
outputs:
  dir: out/elsewhere
  csv: false
  plots: no
)";

}  // namespace

TEST_CASE("a full scenario loads to the values written in it with degrees in radians", "[scenario]") {
  const Scenario s = loadScenarioFromString(kFull, "full.yaml");
  CHECK(s.name == "full");
  CHECK(s.description == "every section once");
  CHECK_THAT(s.vehicle.params.rudder_limit_rad, WithinRel(20 * kDeg, 1e-12));
  // One key, every core place that reads it: the plant's limit is its controllers' saturation.
  CHECK(s.mission.control.heading_smc.rudder_limit_rad == s.vehicle.params.rudder_limit_rad);
  CHECK(s.mission.control.heading_lqr.rudder_limit_rad == s.vehicle.params.rudder_limit_rad);
  CHECK(s.mission.control.heading_lqr.sample_time_s == s.sim.dt_s);  // the LQR is designed for the step flown
  CHECK(s.initial.pos_ned_m == auvlos::Vec3<double>(1, -2, 3));
  CHECK_THAT(s.initial.heading_rad, WithinRel(3.14159265358979323846 / 2, 1e-12));
  CHECK_THAT(s.initial.pitch_rad, WithinRel(-10 * kDeg, 1e-12));
  CHECK_THAT(s.initial.speed_mps, WithinAbs(1.1, 1e-15));
  REQUIRE(s.path_source == auvlos::sim::PathSource::kWaypoints);
  REQUIRE(s.waypoints.size() == 3);
  CHECK(s.waypoints[0].pos_ned_m == auvlos::Vec3<double>(0, 0, 5));
  CHECK(s.waypoints[0].speed_mps == 0.0);
  CHECK(s.waypoints[1].pos_ned_m == auvlos::Vec3<double>(100, 0, 5));
  CHECK_THAT(s.waypoints[1].speed_mps, WithinAbs(1.5, 1e-15));
  CHECK(s.waypoints[2].pos_ned_m == auvlos::Vec3<double>(100, 100, 15));
  CHECK_THAT(s.mission.guidance.default_speed_mps, WithinAbs(1.2, 1e-15));
  CHECK(s.mission.guidance.horizontal.law == auvlos::LosLaw::kAdaptive);
  CHECK(s.mission.guidance.vertical.law == auvlos::LosLaw::kAdaptive);  // guidance.law sets both axes
  CHECK_THAT(s.mission.guidance.lookahead_h_m, WithinAbs(12.0, 0.0));
  CHECK_THAT(s.mission.guidance.lookahead_v_m, WithinAbs(18.0, 0.0));
  CHECK(s.mission.guidance.vertical_mode == auvlos::VerticalMode::kDecoupled);
  CHECK_THAT(s.mission.guidance.max_pitch_rad, WithinRel(30 * kDeg, 1e-12));
  CHECK(s.mission.guidance.switch_rule == auvlos::SwitchRule::kAcceptanceSphere);
  CHECK_THAT(s.mission.guidance.switch_radius_m, WithinAbs(4.0, 0.0));
  CHECK_THAT(s.mission.guidance.horizontal.adaptive_gain, WithinAbs(0.001, 1e-18));
  CHECK_THAT(s.mission.guidance.divergence.max_track_error_m, WithinAbs(80.0, 0.0));
  CHECK(s.mission.control.heading_law == auvlos::sim::HeadingLaw::kLqr);
  CHECK_THAT(s.mission.control.heading_lqr.nomoto_gain_1ps, WithinAbs(0.3, 1e-15));
  CHECK_THAT(s.mission.control.pitch.lambda_radps, WithinAbs(0.7, 1e-15));
  CHECK_THAT(s.mission.control.pitch.damping_gain, WithinAbs(0.4, 1e-15));
  CHECK_THAT(s.mission.control.pitch.boundary_layer_radps, WithinAbs(0.15, 1e-15));
  CHECK_THAT(s.mission.control.speed.kp_rpm_per_mps, WithinAbs(250.0, 0.0));
  CHECK_THAT(s.mission.control.speed.ki_rpm_per_m, WithinAbs(25.0, 0.0));
  CHECK_THAT(s.current.mean_speed_mps, WithinAbs(0.4, 1e-15));
  CHECK_THAT(s.current.mean_direction_rad, WithinRel(270 * kDeg, 1e-12));
  CHECK_THAT(s.current.time_constant_s, WithinAbs(200.0, 0.0));
  CHECK_THAT(s.current.speed_stddev_mps, WithinAbs(0.05, 1e-15));
  CHECK_THAT(s.current.direction_stddev_rad, WithinRel(10 * kDeg, 1e-12));
  CHECK_THAT(s.sim.dt_s, WithinAbs(0.05, 1e-15));
  CHECK_THAT(s.sim.t_max_s, WithinAbs(300.0, 0.0));
  CHECK_THAT(s.sim.log_rate_hz, WithinAbs(5.0, 0.0));
  CHECK(s.sim.integrator == auvlos::sim::Integrator::kDopri5);
  CHECK(s.sim.seed == 42u);
  CHECK(s.outputs.dir == "out/elsewhere");
  CHECK_FALSE(s.outputs.csv);
  CHECK(s.outputs.summary_json);
  CHECK_FALSE(s.outputs.plots);
}

TEST_CASE("keys left out take the documented defaults", "[scenario]") {
  const Scenario s = loadScenarioFromString("waypoints: [[0, 0, 0], [300, 0, 0]]\n", "scenarios/mini.yaml");
  CHECK(s.name == "mini");  // the file stem
  CHECK_THAT(s.mission.guidance.default_speed_mps, WithinAbs(1.3, 1e-15));  // the seed's mission speed
  CHECK(s.vehicle.model == auvlos::sim::VehicleModel::kRemus100);
  CHECK(s.mission.guidance.horizontal.law == auvlos::LosLaw::kPlain);
  CHECK(s.mission.guidance.vertical_mode == auvlos::VerticalMode::kCoupled);
  CHECK(s.mission.guidance.switch_rule == auvlos::SwitchRule::kAlongTrackFraction);
  CHECK_THAT(s.mission.guidance.max_pitch_rad, WithinRel(30 * kDeg, 1e-12));  // the core's default
  CHECK(s.sim.integrator == auvlos::sim::Integrator::kRk4);
  CHECK(s.outputs.dir.empty());
  CHECK(s.outputs.csv);
  CHECK(s.outputs.summary_json);
}

TEST_CASE("a planner section and a path field section select their path source", "[scenario]") {
  const Scenario p = loadScenarioFromString(
      "planner:\n  goal_ned_m: [300, 0, 5]\n  obstacles:\n    - {center: [150, 0, 5], radius_m: 10}\n", "p.yaml");
  CHECK(p.path_source == auvlos::sim::PathSource::kPlanner);
  CHECK_FALSE(p.planner.has_start);
  REQUIRE(p.planner.obstacles.size() == 1);
  CHECK(p.planner.obstacles[0].center_ned_m == auvlos::Vec3<double>(150, 0, 5));
  CHECK(p.planner.obstacles[0].radius_m == 10.0);
  const Scenario f = loadScenarioFromString(
      "path_field:\n  shape: orbit\n  radius_m: 40\n  chi_inf_deg: 45\n", "f.yaml");
  CHECK(f.path_source == auvlos::sim::PathSource::kPathField);
  CHECK(f.path_field.shape == auvlos::sim::FieldShape::kOrbit);
  CHECK_THAT(f.mission.line.approach_angle_rad, WithinRel(45 * kDeg, 1e-12));
}

TEST_CASE("every file of the malformed corpus gives its one message with file line and key", "[scenario]") {
  // file, expected fragment (line numbers counted by hand in each file)
  const auto [file, fragment] = GENERATE(table<std::string, std::string>({
      {"unknown_key.yaml", "unknown_key.yaml:5: key 'guidance.lookahed_m': unknown key"},
      {"wrong_type.yaml", "wrong_type.yaml:4: key 'guidance.lookahead_m': must be a number (got 'fifteen')"},
      {"out_of_range.yaml", "out_of_range.yaml:5: key 'guidance.lookahead_m': must be > 0 (got -3)"},
      {"missing_required.yaml", "missing_required.yaml:2: key 'planner.goal_ned_m': missing required value"},
      {"no_path.yaml", "no_path.yaml:1: key 'waypoints': missing required value"},
      {"two_paths.yaml", "two_paths.yaml:3: key 'planner': conflicts with 'waypoints'"},
      {"degenerate_segment.yaml", "degenerate_segment.yaml:5: key 'waypoints[2]': degenerate segment: 0.2 m"},
      {"non_finite.yaml", "non_finite.yaml:4: key 'waypoints[1][1]': must be finite (got .nan)"},
      {"acceptance_radius.yaml",
       "acceptance_radius.yaml:8: key 'guidance.acceptance_radius_m': must be shorter than every segment (got 50"},
      {"bad_enum.yaml", "bad_enum.yaml:4: key 'guidance.law': must be one of los|ilos|alos (got pid)"},
      {"bad_vector.yaml",
       "bad_vector.yaml:4: key 'initial.position_ned_m': must be a list of 3 numbers [x, y, z] (got [1, 2])"},
      {"syntax_error.yaml", "syntax_error.yaml:3: YAML syntax error"},
      {"duplicate_key.yaml", "duplicate_key.yaml:5: key 'sim.dt_s': duplicate key"},
      {"too_few_waypoints.yaml", "too_few_waypoints.yaml:2: key 'waypoints': needs at least 2 waypoints (got 1)"},
      {"log_rate.yaml", "log_rate.yaml:5: key 'sim.log_rate_hz': must be <= 1/sim.dt_s = 10 (got 50)"},
      {"waypoint_item_key.yaml", "waypoint_item_key.yaml:4: key 'waypoints[1].speed': unknown key"},
      {"missing_value.yaml", "missing_value.yaml:4: key 'current.speed_mps': missing value"},
      {"not_a_section.yaml", "not_a_section.yaml:3: key 'guidance': must be a map of keys (got 3)"},
      {"bad_integer.yaml", "bad_integer.yaml:4: key 'sim.seed': must be an integer (got 1.5)"},
      {"bad_vehicle.yaml", "bad_vehicle.yaml:3: key 'vehicle.model': must be one of remus100|torpedo (got remus600)"},
      // Refused by the core's own validation (checkCoreParams), or beyond the sim's capacities.
      {"lqr_not_converged.yaml",
       "lqr_not_converged.yaml:6: key 'control.heading.lqr': rejected by the LQR heading controller"},
      {"too_many_waypoints.yaml", "too_many_waypoints.yaml:2: key 'waypoints': at most 256 waypoints (got 257)"},
      {"too_many_obstacles.yaml", "too_many_obstacles.yaml:4: key 'planner.obstacles': at most 16 obstacles (got 17)"},
      {"nav_fault_offset.yaml", "nav_fault_offset.yaml:5: key 'navigation.faults[1].offset_m': only a jump has an offset"},
      // Hostile or absurd input: refused before it can be misread, overflow or exhaust memory.
      {"multi_document.yaml", "multi_document.yaml:4: a second YAML document"},
      {"text_after_end.yaml", "text_after_end.yaml:4: a second YAML document"},
      {"deep_nesting.yaml", "deep_nesting.yaml:3: sequences or maps nested 500 levels deep, the parser's limit"},
      {"name_path_separator.yaml", "name_path_separator.yaml:2: key 'name': must be usable as a folder name "
                                   "(out/<name>): it contains a path separator '/' at byte 2"},
      {"name_nul.yaml", "name_nul.yaml:2: key 'name': must not contain a NUL character (at byte 1)"},
      {"name_control.yaml", "name_control.yaml:2: key 'name': must be usable as a folder name (out/<name>): it "
                            "contains a control character (\\x0A) at byte 4"},
      {"name_invalid_utf8.yaml", "name_invalid_utf8.yaml:2: key 'name': the text is not valid UTF-8 (byte 3 is \\xFF)"},
      {"huge_coordinate.yaml", "huge_coordinate.yaml:2: key 'waypoints[1][0]': must be [-1e+06, 1e+06] (got 1e300)"},
      {"huge_value.yaml", "huge_value.yaml:4: key 'guidance.lookahead_m': must be at most 1e+09 in magnitude"},
      {"tiny_dt.yaml", "tiny_dt.yaml:4: key 'sim.dt_s': must be [0.0001, 1] (got 1e-300)"},
      {"too_many_steps.yaml", "too_many_steps.yaml:5: key 'sim.t_max_s': needs more than 1e+09 steps"},
      {"block_value.yaml", "block_value.yaml:4: key 'guidance.lookahead_m': must be a number (got 'ten\\nmetres\\n')"},
      {"too_many_faults.yaml", "too_many_faults.yaml:4: key 'navigation.faults': at most 256 faults (got 257)"},
  }));
  CAPTURE(file);
  const std::string path = sourceDir() + "/tests/scenarios_bad/" + file;
  std::string message;
  try {
    (void)loadScenario(path);
  } catch (const ScenarioError& e) {
    message = e.what();
  }
  CHECK_THAT(message, Contains(fragment));
  CHECK(message.find('\n') == std::string::npos);  // one message, one line
}

TEST_CASE("an override replaces a file value before validation", "[scenario]") {
  const std::string text = "waypoints: [[0, 0, 0], [300, 0, 0]]\nguidance:\n  lookahead_m: 10\n";
  const Scenario s = loadScenarioFromString(
      text, "o.yaml",
      {"guidance.lookahead_m=15", "current.direction_deg=90", "sim.integrator=dopri5",
       "waypoints=[[0, 0, 0], [50, 0, 2], [50, 50, 2]]"});
  CHECK_THAT(s.mission.guidance.lookahead_h_m, WithinAbs(15.0, 0.0));
  CHECK_THAT(s.current.mean_direction_rad, WithinRel(90 * kDeg, 1e-12));  // a section the file lacks
  CHECK(s.sim.integrator == auvlos::sim::Integrator::kDopri5);
  REQUIRE(s.waypoints.size() == 3);
  CHECK(s.waypoints[2].pos_ned_m == auvlos::Vec3<double>(50, 50, 2));
  // Later overrides win.
  const Scenario t = loadScenarioFromString(text, "o.yaml", {"speed_mps=1.0", "speed_mps=1.5"});
  CHECK_THAT(t.mission.guidance.default_speed_mps, WithinAbs(1.5, 0.0));
}

TEST_CASE("a bad override is validated like the file and names the option", "[scenario]") {
  const std::string text = "waypoints: [[0, 0, 0], [300, 0, 0]]\n";
  CHECK_THAT(errorOf(text, {"guidance.lookahead_m=-3"}),
             Contains("inline.yaml: --set guidance.lookahead_m=-3: key 'guidance.lookahead_m': must be > 0 (got -3)"));
  CHECK_THAT(errorOf(text, {"guidance.lookahed_m=3"}),
             Contains("--set guidance.lookahed_m=3: key 'guidance.lookahed_m': unknown key"));
  CHECK_THAT(errorOf(text, {"guidance.law=pid"}), Contains("key 'guidance.law': must be one of los|ilos|alos"));
  CHECK_THAT(errorOf(text, {"lookahead"}), Contains("--set lookahead: expected KEY=VALUE"));
  CHECK_THAT(errorOf(text, {"waypoints=[[0, 0, 0], [0.5, 0, 0]]"}),
             Contains("--set waypoints=[[0, 0, 0], [0.5, 0, 0]]: key 'waypoints[1]': degenerate segment"));
}

TEST_CASE("a path source must be given and needs what it depends on", "[scenario]") {
  CHECK_THAT(errorOf(""), Contains("inline.yaml:1: key 'waypoints': missing required value"));
  CHECK_THAT(errorOf("path_field:\n  radius_m: 30\n"),
             Contains("inline.yaml:1: key 'path_field.shape': missing required value"));
  CHECK_THAT(errorOf("planner:\n  goal_ned_m: [1, 0, 0]\n"),
             Contains("key 'planner.goal_ned_m': must be farther than planner.goal_tolerance_m"));
  CHECK_THAT(errorOf("- 1\n- 2\n"), Contains("inline.yaml:1: the scenario must be a map of keys"));
}

TEST_CASE("the acceptance radius is only checked when a radius rule uses it", "[scenario]") {
  const std::string text = "waypoints: [[0, 0, 0], [30, 0, 0]]\nguidance: {acceptance_radius_m: 40}\n";
  CHECK(errorOf(text).empty());  // along_track ignores R
  CHECK_THAT(errorOf(text, {"guidance.switching=radius"}),
             Contains("key 'guidance.acceptance_radius_m': must be shorter than every segment (got 40"));
}

TEST_CASE("a missing file is one message naming it", "[scenario]") {
  try {
    (void)loadScenario("no/such/file.yaml");
    FAIL("loaded a file that does not exist");
  } catch (const ScenarioError& e) {
    CHECK_THAT(std::string(e.what()), Contains("no/such/file.yaml: cannot open"));
  }
}

TEST_CASE("the format document's key table is the schema's, defaults included", "[scenario]") {
  std::ifstream in(sourceDir() + "/docs/scenario-format.md");
  REQUIRE(in.good());
  std::stringstream doc;
  doc << in.rdbuf();
  const auto keys = auvlos::sim::scenarioKeys();
  REQUIRE(keys.size() > 50);
  for (const auto& k : keys) {
    CAPTURE(k.key);
    CHECK_THAT(doc.str(), Contains("| `" + k.key + "` |"));
  }
  // Row for row (regenerate with `auvsim --print-keys`): a default changed in the core shows
  // up here, since the schema reads its defaults from the core's parameter structs.
  std::istringstream table(auvlos::sim::scenarioKeysMarkdown());
  for (std::string row; std::getline(table, row);) {
    CAPTURE(row);
    CHECK_THAT(doc.str(), Contains(row + "\n"));
  }
  // The documented defaults are the core's own.
  const auvlos::MissionParams<double> core;
  CHECK_THAT(auvlos::sim::scenarioKeysMarkdown(),
             Contains("| `control.speed.kp_rpm_per_mps` | number | rpm/(m/s) | " +
                      std::to_string(static_cast<int>(core.control.speed.kp_rpm_per_mps)) + " |"));
}

TEST_CASE("the control guidance and planner keys set the core parameter structs", "[scenario]") {
  const Scenario s = loadScenarioFromString(R"(waypoints: [[0, 0, 5], [200, 0, 5]]
vehicle: {rudder_limit_deg: 20}
guidance: {law: alos, vertical_law: los}
control:
  vertical: depth
  depth: {look_ahead_m: 12, max_pitch_deg: 15, integral_gain_1ps: 0.02}
  heading:
    law: lqr
    lqr: {q_heading: 2, q_rate: 0.5, q_integral: 0, r_rudder: 3}
    reference: {natural_frequency_radps: 0.6, rate_limit_deg_s: 9, accel_limit_deg_s2: 4}
  pitch:
    reference: {rate_limit_deg_s: 6}
sim: {dt_s: 0.05, log_rate_hz: 5}
)",
                                            "core.yaml");
  const auto& a = s.mission.control;
  CHECK(a.vertical == auvlos::VerticalControl::kDepth);
  CHECK(a.heading_law == auvlos::HeadingLaw::kLqr);
  CHECK_THAT(a.depth.look_ahead_m, WithinAbs(12.0, 0.0));
  CHECK_THAT(a.depth.max_pitch_rad, WithinRel(15 * kDeg, 1e-12));
  CHECK_THAT(a.depth.integral_gain_1ps, WithinAbs(0.02, 1e-15));
  CHECK_THAT(a.heading_lqr.q_heading_per_rad2, WithinAbs(2.0, 0.0));
  CHECK_THAT(a.heading_lqr.q_rate_per_radps2, WithinAbs(0.5, 0.0));
  CHECK(a.heading_lqr.q_integral_per_rad2s2 == 0.0);
  CHECK_THAT(a.heading_lqr.r_rudder_per_rad2, WithinAbs(3.0, 0.0));
  CHECK_THAT(a.heading_lqr.sample_time_s, WithinAbs(0.05, 1e-15));  // the control step
  CHECK_THAT(a.heading_lqr.rudder_limit_rad, WithinRel(20 * kDeg, 1e-12));  // from the vehicle
  CHECK_THAT(a.heading_smc.rudder_limit_rad, WithinRel(20 * kDeg, 1e-12));
  CHECK_THAT(a.heading_lqr.reference.natural_frequency_radps, WithinAbs(0.6, 1e-15));
  CHECK_THAT(a.heading_lqr.reference.rate_limit_radps, WithinRel(9 * kDeg, 1e-12));
  CHECK_THAT(a.heading_lqr.reference.accel_limit_radps2, WithinRel(4 * kDeg, 1e-12));
  CHECK_THAT(a.pitch.reference.rate_limit_radps, WithinRel(6 * kDeg, 1e-12));
  const auto& g = s.mission.guidance;
  CHECK(g.horizontal.law == auvlos::LosLaw::kAdaptive);
  CHECK(g.vertical.law == auvlos::LosLaw::kPlain);
  // Without vertical_law both axes take guidance.law.
  const Scenario both = loadScenarioFromString("waypoints: [[0, 0, 5], [200, 0, 5]]\nguidance: {law: ilos}\n", "b.yaml");
  CHECK(both.mission.guidance.vertical.law == auvlos::LosLaw::kIntegral);
  const Scenario p = loadScenarioFromString(
      "planner:\n  goal_ned_m: [300, 0, 5]\n  stall_window_steps: 60\n  stall_fraction: 0.1\n"
      "  max_heading_change_deg: 20\n  min_segment_m: 8\n",
      "p.yaml");
  const auto pp = auvlos::sim::plannerParams(p);
  CHECK(pp.stall_window_steps == 60u);
  CHECK_THAT(pp.stall_fraction, WithinAbs(0.1, 1e-15));
  CHECK_THAT(pp.max_heading_change_rad, WithinRel(20 * kDeg, 1e-12));
  CHECK_THAT(pp.min_segment_m, WithinAbs(8.0, 0.0));
}

TEST_CASE("a core refusal caused by an override names the option", "[scenario]") {
  const std::string text = "waypoints: [[0, 0, 5], [200, 0, 5]]\ncontrol: {heading: {law: lqr}}\n";
  CHECK(errorOf(text).empty());
  const std::string e = errorOf(text, {"control.heading.lqr.r_rudder=1e-300"});
  CHECK_THAT(e, Contains("inline.yaml: --set control.heading.lqr.r_rudder=1e-300: "));
  CHECK_THAT(e, Contains("key 'control.heading.lqr': rejected by the LQR heading controller"));
  CHECK_THAT(e, Contains("(not_converged)"));
}

TEST_CASE("the navigation section loads noise faults and the health check limits", "[scenario]") {
  const Scenario s = loadScenarioFromString(R"(waypoints: [[0, 0, 5], [200, 0, 5]]
navigation:
  noise_pos_m: 0.3
  noise_heading_deg: 2
  faults:
    - {type: nan, t_s: 10, duration_s: 0.5}
    - {type: jump, t_s: 20, duration_s: 5, offset_m: [1, -2, 0]}
  monitor: {max_speed_mps: 2.5, confirm_samples: 25, stale_time_s: 0.5}
)",
                                            "nav.yaml");
  const auto& n = s.navigation;
  CHECK_THAT(n.noise_pos_m, WithinAbs(0.3, 1e-15));
  CHECK_THAT(n.noise_heading_rad, WithinRel(2 * kDeg, 1e-12));
  REQUIRE(n.faults.size() == 2);
  CHECK(n.faults[0].type == auvlos::sim::NavFaultType::kNan);
  CHECK_THAT(n.faults[0].duration_s, WithinAbs(0.5, 0.0));
  CHECK(n.faults[1].type == auvlos::sim::NavFaultType::kJump);
  CHECK(n.faults[1].offset_m == auvlos::Vec3<double>(1, -2, 0));
  CHECK_THAT(s.mission.navigation.max_speed_mps, WithinAbs(2.5, 0.0));
  CHECK(s.mission.navigation.confirm_samples == 25);
  CHECK_THAT(s.mission.navigation.stale_time_s, WithinAbs(0.5, 0.0));
  CHECK_THAT(errorOf("waypoints: [[0, 0, 5], [200, 0, 5]]\nnavigation: {faults: [{type: jump, t_s: 1, duration_s: 1}]}\n"),
             Contains("key 'navigation.faults[0].offset_m': missing required value (a jump needs its offset)"));
  CHECK_THAT(errorOf("waypoints: [[0, 0, 5], [200, 0, 5]]\nnavigation: {faults: [{type: stuck, t_s: 1, duration_s: 1}]}\n"),
             Contains("key 'navigation.faults[0].type': must be one of drop|freeze|nan|jump (got stuck)"));
}

TEST_CASE("the vehicle section selects the model and sets the geometry of both models", "[scenario][vehicle]") {
  const Scenario s = loadScenarioFromString(R"(waypoints: [[0, 0, 5], [200, 0, 5]]
vehicle:
  model: torpedo
  length_m: 2.5
  diameter_m: 0.3
  rudder_limit_deg: 20
  stern_plane_limit_deg: 12
  fin_area_m2: 0.01
  torpedo: {tail_roll_deg: 45, fin_speed: projected, propeller_time_constant_s: 0.5, fin_x_from_tail_m: 0.1}
)",
                                            "vehicle.yaml");
  using auvlos::sim::FinSpeed;
  using auvlos::sim::VehicleModel;
  const auto& t = s.vehicle.torpedo;
  CHECK(s.vehicle.model == VehicleModel::kTorpedo);
  CHECK(t.hull.length_m == 2.5);
  CHECK(s.vehicle.params.length_m == 2.5);  // a key both models have sets both
  CHECK(t.hull.diameter_m == 0.3);
  CHECK(t.fin_speed == FinSpeed::kProjected);
  CHECK(t.hull.propeller_time_constant_s == 0.5);
  CHECK(s.vehicle.params.propeller_time_constant_s == 1.0);  // the REMUS 100's own key, untouched
  const double mounts_deg[4] = {315, 135, 225, 45};  // the published 270, 90, 180, 0 turned by 45
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK_THAT(t.fins[k].mount_angle_rad, WithinAbs(mounts_deg[k] * kDeg, 1e-12));
    CHECK(t.fins[k].area_m2 == 0.01);
    CHECK(t.fins[k].x_from_tail_m == 0.1);
    CHECK_THAT(t.fins[k].limit_rad, WithinRel((k < 2 ? 20 : 12) * kDeg, 1e-12));  // rudders 1, 2; planes 3, 4
  }
  // The controllers saturate at the fins' limits.
  CHECK(s.mission.control.heading_smc.rudder_limit_rad == t.fins[0].limit_rad);
  CHECK(s.mission.control.pitch.stern_plane_limit_rad == t.fins[2].limit_rad);
  // Defaults: the REMUS 100, the published torpedo.
  const Scenario d = loadScenarioFromString("waypoints: [[0, 0, 5], [200, 0, 5]]\n", "default.yaml");
  CHECK(d.vehicle.model == VehicleModel::kRemus100);
  CHECK(d.vehicle.torpedo.hull.propeller_time_constant_s == 0.1);
  CHECK(d.vehicle.torpedo.fin_speed == FinSpeed::kSumOfSquares);
}

TEST_CASE("a bad vehicle key gives its file line and key", "[scenario][vehicle]") {
  const std::string head = "waypoints: [[0, 0, 5], [200, 0, 5]]\nvehicle:\n";
  CHECK(errorOf(head + "  length_m: 0.2\n") ==
        "inline.yaml:3: key 'vehicle.length_m': must be [0.5, 10] (got 0.2)");
  CHECK(errorOf(head + "  length_m: 1.0\n  diameter_m: 0.5\n") ==
        "inline.yaml:4: key 'vehicle.diameter_m': the hull must be slender, diameter_m <= length_m / 4 (got d = 0.5 m, L = 1 m)");
  CHECK(errorOf(head + "  torpedo: {fin_x_from_tail_m: 2}\n") ==
        "inline.yaml:3: key 'vehicle.torpedo.fin_x_from_tail_m': must be less than vehicle.length_m = 1.6 (got 2)");
  CHECK(errorOf(head + "  torpedo: {fin_speed: fast}\n") ==
        "inline.yaml:3: key 'vehicle.torpedo.fin_speed': must be one of published|projected (got fast)");
  CHECK(errorOf(head + "  torpedo: {tail_roll_deg: 120}\n") ==
        "inline.yaml:3: key 'vehicle.torpedo.tail_roll_deg': must be [-90, 90] (got 120)");
  CHECK(errorOf(head + "  torpedo: {fins: 4}\n") == "inline.yaml:3: key 'vehicle.torpedo.fins': unknown key");
}
