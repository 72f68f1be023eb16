// The navigation-log reader and the replay on hand-made logs: columns by name and alias,
// malformed files, hand-worked LOS headings, rows the guidance refuses.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>

#include "auvlos/sim/replay/navlog.hpp"
#include "auvlos/sim/replay/replay.hpp"
#include "auvlos/sim/scenario/loader.hpp"

namespace {

using namespace auvlos::sim;
using Catch::Matchers::WithinAbs;

constexpr double kPi = 3.14159265358979323846;

NavLog parse(const std::string& text) {
  std::istringstream in(text);
  return parseNavLog(in, "nav.csv");
}

std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const NavLogError& e) {
    return e.what();
  }
  return "(no error)";
}

/// North 100 m, then east 100 m, at 5 m depth; plain LOS with a 10 m look-ahead.
/// The hand-worked rows below hop tens of metres per second to probe the LOS geometry; the
/// navigation check would take such hops for jumps (3 m/s default), so it is opened up here.
Scenario lShape() {
  return loadScenarioFromString(R"(
name: l_shape
waypoints: [[0, 0, 5], [100, 0, 5], [100, 100, 5]]
guidance: {law: los, lookahead_m: 10, lookahead_vertical_m: 10}
navigation: {monitor: {max_speed_mps: 1000}}
sim: {dt_s: 1, log_rate_hz: 1}
)",
                                "l_shape.yaml");
}

}  // namespace

TEST_CASE("columns are found by name in any order with aliases and extra columns ignored", "[replay]") {
  const NavLog log = parse("status,depth_m,east_m,north_m,time,heading_deg\nok,5,2,1,0.5,90\n");
  REQUIRE(log.rows.size() == 1);
  const NavSample& r = log.rows[0];
  CHECK(r.t_s == 0.5);
  CHECK(r.nav.pos_ned.x() == 1.0);
  CHECK(r.nav.pos_ned.y() == 2.0);
  CHECK(r.nav.pos_ned.z() == 5.0);
  CHECK_THAT(r.nav.heading_rad, WithinAbs(kPi / 2, 1e-15));
  CHECK(log.has_heading);
  CHECK_FALSE(log.hasControlInputs());
  CHECK(log.missingControlInputs() == std::vector<std::string>{"theta_rad", "u_mps", "q_radps", "r_radps"});
}

TEST_CASE("every controller input present enables the commands", "[replay]") {
  const NavLog log = parse("t_s,x_m,y_m,z_m,psi_rad,theta_rad,u_mps,q_radps,r_radps\r\n0,0,0,5,0,0,1.3,0,0\r\n\r\n");
  CHECK(log.rows.size() == 1);
  CHECK(log.hasControlInputs());
  CHECK(log.missingControlInputs().empty());
}

TEST_CASE("a malformed navigation log is one message naming file line and column", "[replay]") {
  const auto [text, message] = GENERATE(table<std::string, std::string>({
      {"t_s,x_m,y_m\n0,0,0\n", "nav.csv:1: missing required column 'z_m' (accepted names: z_m, depth_m, down_m)"},
      {"t_s,x_m,y_m,z_m\n0,0,0,5\n0.1,abc,0,5\n", "nav.csv:3: column 'x_m': not a number (got 'abc')"},
      {"t_s,x_m,y_m,z_m\n0,0,,5\n", "nav.csv:2: column 'y_m': empty cell"},
      {"t_s,x_m,y_m,z_m\n0,0,0,5,7\n", "nav.csv:2: expected 4 cells as in the header, got 5"},
      {"t_s,time,x_m,y_m,z_m\n0,0,0,0,5\n", "nav.csv:1: columns 't_s' and 'time' both give t_s"},
      {"t_s,x_m,x_m,y_m,z_m\n0,0,0,0,5\n", "nav.csv:1: column 'x_m' appears twice"},
      {"t_s,x_m,y_m,z_m\n", "nav.csv:1: no data rows"},
      {"", "nav.csv:1: no header line"},
      {"t_s,x_m,y_m,z_m\n0,0,0,5 m\n", "nav.csv:2: column 'z_m': not a number (got '5 m')"},
  }));
  CAPTURE(text);
  CHECK(errorOf(text) == message);
}

TEST_CASE("nan and signed cells are numbers", "[replay]") {
  const NavLog log = parse("t_s,x_m,y_m,z_m\n+1,nan,-2.5e1, 5 \n");
  REQUIRE(log.rows.size() == 1);
  CHECK(log.rows[0].t_s == 1.0);
  CHECK(std::isnan(log.rows[0].nav.pos_ned.x()));
  CHECK(log.rows[0].nav.pos_ned.y() == -25.0);
  CHECK(log.rows[0].nav.pos_ned.z() == 5.0);
}

TEST_CASE("a five-row log gives the hand-worked LOS headings and the switch", "[replay]") {
  // Leg 0 points north (pi_h = 0): psi_d = -atan(y_e / 10) with y_e = east offset.
  // Row 5 is past the end of leg 0 (p* = 1.005): leg 1 points east (pi_h = pi/2), the vehicle is
  // 0.5 m north of it, i.e. to port (y_e = -0.5): psi_d = pi/2 + atan(0.05).
  const NavLog log = parse(
      "time,north_m,east_m,depth_m\n"
      "0,0,0,5\n"
      "1,10,10,5\n"
      "2,20,-10,5\n"
      "3,50,-17.320508075688775,5\n"
      "4,100.5,50,5\n");
  const std::vector<ReplayRow> rows = replayLog(lShape(), log);
  REQUIRE(rows.size() == 5);
  const double expected[] = {0.0, -kPi / 4, kPi / 4, kPi / 3, kPi / 2 + std::atan(0.05)};
  for (std::size_t i = 0; i < 5; ++i) {
    CAPTURE(i);
    CHECK_THAT(rows[i].tick.reference.heading_rad, WithinAbs(expected[i], 1e-12));
    CHECK_THAT(rows[i].tick.command.pitch_cmd_rad, WithinAbs(0.0, 1e-12));  // on the depth of the path
    CHECK(rows[i].tick.status == auvlos::Status::kOk);
    CHECK(rows[i].dt_s == 1.0);
  }
  CHECK(rows[3].tick.guidance.segment == 0);
  CHECK(rows[4].tick.guidance.segment == 1);
  CHECK(rows[4].tick.guidance.switched);
  CHECK_THAT(rows[4].tick.guidance.cross_track_m, WithinAbs(-0.5, 1e-12));
  CHECK_THAT(rows[4].tick.guidance.along_track_m, WithinAbs(50.0, 1e-12));
  CHECK_THAT(rows[1].tick.guidance.lyapunov, WithinAbs(50.0, 1e-12));  // (10^2 + 0^2) / 2
}

TEST_CASE("rows with time going back or nan carry the core's status and the held output", "[replay]") {
  const NavLog log = parse(
      "t_s,x_m,y_m,z_m\n"
      "0,0,0,5\n"
      "1,10,10,5\n"
      "0.5,20,-10,5\n"   // time goes back
      "2,nan,0,5\n"      // no position fix
      "nan,30,0,5\n"     // no time stamp
      "3,20,-10,5\n");   // fine again: dt from the last usable time stamp (t = 2)
  const std::vector<ReplayRow> rows = replayLog(lShape(), log);
  REQUIRE(rows.size() == 6);
  CHECK(rows[2].tick.status == auvlos::Status::kInvalidParameter);
  CHECK(rows[3].tick.status == auvlos::Status::kNonFiniteInput);
  CHECK(rows[4].tick.status == auvlos::Status::kNonFiniteInput);
  for (std::size_t i = 2; i < 5; ++i) {
    CAPTURE(i);
    CHECK_THAT(rows[i].tick.reference.heading_rad, WithinAbs(-kPi / 4, 1e-12));  // held from row 1
    CHECK(std::isfinite(rows[i].tick.command.rudder_rad));
  }
  CHECK(rows[5].tick.status == auvlos::Status::kOk);
  CHECK(rows[5].dt_s == 1.0);  // from the held row at t = 2 (its time stamp was usable) ...
  CHECK_THAT(rows[5].tick.reference.heading_rad, WithinAbs(kPi / 4, 1e-12));
}

TEST_CASE("a refused first row holds the first leg's heading", "[replay]") {
  const std::vector<ReplayRow> rows = replayLog(lShape(), parse("t_s,x_m,y_m,z_m\n0,nan,0,5\n"));
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].tick.status == auvlos::Status::kNonFiniteInput);
  CHECK(rows[0].tick.reference.heading_rad == 0.0);
}

TEST_CASE("intervals within time stamp precision of the control period snap to it", "[replay]") {
  const std::vector<ReplayRow> rows =
      replayLog(lShape(), parse("t_s,x_m,y_m,z_m\n100,0,0,5\n101.000000001,1,0,5\n103.5,2,0,5\n"));
  CHECK(rows[0].dt_s == 1.0);  // sim.dt_s for the first row
  CHECK(rows[1].dt_s == 1.0);  // 1.000000001 is within 1e-8 * 101 s of 1
  CHECK_THAT(rows[2].dt_s, WithinAbs(2.499999999, 1e-12));  // not near a multiple: as logged
}

TEST_CASE("the replay csv has the documented columns", "[replay]") {
  CHECK(replayCsvHeader(false) ==
        "t_s,psi_d_rad,theta_d_rad,u_d_mps,segment,x_e_m,y_e_m,z_e_m,V_e_m2,switched,finished,status\n");
  CHECK(replayCsvHeader(true) ==
        "t_s,psi_d_rad,theta_d_rad,u_d_mps,segment,x_e_m,y_e_m,z_e_m,V_e_m2,switched,finished,status,"
        "delta_r_cmd_rad,delta_s_cmd_rad,n_cmd_rpm,command_status\n");
  const std::vector<ReplayRow> rows = replayLog(lShape(), parse("t_s,x_m,y_m,z_m\n0,10,10,5\n"));
  CHECK(replayCsvRow(rows[0], false) == "0,-0.785398163,0,1.3,0,10,10,0,50,0,0,ok\n");
}

TEST_CASE("a planner scenario is refused and a path-field scenario replays its field", "[replay]") {
  const Scenario p = loadScenarioFromString("planner: {goal_ned_m: [300, 0, 5]}\n", "plan.yaml");
  CHECK_THROWS_WITH(Replayer(p), Catch::Matchers::Contains("this one has a planner"));
  // A line north through the origin at 5 m depth: 10 m east of it (starboard), the field
  // turns the course to port.
  const Scenario f = loadScenarioFromString("path_field: {shape: line, course_deg: 0, depth_m: 5}\n", "field.yaml");
  const std::vector<ReplayRow> rows = replayLog(f, parse("t_s,x_m,y_m,z_m\n0,0,10,5\n"));
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].tick.source == auvlos::PathSourceKind::kLineField);
  CHECK_THAT(rows[0].tick.guidance.cross_track_m, WithinAbs(10.0, 1e-12));
  CHECK(rows[0].tick.reference.heading_rad < 0.0);
}
