// One mission, every front end: a scenario flown by the simulator, replayed by the replay
// library from the simulator's own CSV log, and fed tick by tick through the C API, must give
// the same actuator commands bit for bit. Once with navigation faults (the navigation check
// holds, dead-reckons and accepts a jumped track), once with an orbit and once with a line
// vector field.
#include <catch2/catch.hpp>

#include <cstring>
#include <string>
#include <vector>

#include "auvlos/auvlos.h"
#include "auvlos/sim/log/csv_log.hpp"
#include "auvlos/sim/replay/navlog.hpp"
#include "auvlos/sim/replay/replay.hpp"
#include "auvlos/sim/scenario/loader.hpp"
#include "auvlos/sim/scenario/run.hpp"
#include "sim/sim_test_support.hpp"

namespace {

using namespace auvlos::sim;

static_assert(sizeof(auvlos_real_t) == sizeof(double), "the host C API is built for double");

/// Every tick the simulator logs, also written to a CSV log.
class Capture : public Observer {
 public:
  explicit Capture(const std::string& csv_path) : csv_(csv_path) {}
  void onSample(const TickSample& s) override {
    samples.push_back(s);
    csv_.write(s);
  }
  void onFinish(const RunResult&) override { csv_.commit(); }
  std::vector<TickSample> samples;

 private:
  CsvLog csv_;
};

/// The C parameters of the scenario's core parameters (the fields the scenarios below set;
/// the others are the defaults on both sides).
auvlos_params_t cParamsOf(const auvlos::MissionParams<double>& m) {
  auvlos_params_t c;
  auvlos_default_params(&c);
  c.lookahead_h_m = m.guidance.lookahead_h_m;
  c.lookahead_v_m = m.guidance.lookahead_v_m;
  c.max_pitch_rad = m.guidance.max_pitch_rad;
  c.field_lookahead_v_m = m.line.vertical.lookahead_m;
  c.field_max_pitch_rad = m.line.vertical.max_pitch_rad;
  c.orbit_gain = m.orbit.gain;
  c.line_gain_per_m = m.line.gain_per_m;
  c.heading_ref_frequency_radps = m.control.heading_smc.reference.natural_frequency_radps;
  c.default_speed_mps = m.guidance.default_speed_mps;
  c.lqr_sample_time_s = m.control.heading_lqr.sample_time_s;
  return c;
}

void flyThreeWays(const std::string& scenario_file, const std::vector<std::string>& overrides) {
  std::vector<std::string> all = overrides;
  all.push_back("sim.log_rate_hz=50");  // every tick at dt = 0.02 s
  const Scenario s = loadScenario(sim_test::sourceDir() + "/scenarios/" + scenario_file, all);
  const std::string dir = sim_test::freshDir("one_mission_" + s.name);
  Capture sim(dir + "/log.csv");
  (void)runScenario(s, sim);
  REQUIRE(sim.samples.size() > 1000);

  // The replay tool on the simulator's own log.
  const NavLog log = readNavLog(dir + "/log.csv");
  REQUIRE(log.rows.size() == sim.samples.size());
  const std::vector<ReplayRow> replayed = replayLog(s, log);

  // The C API, fed the navigation sample each tick was given.
  auvlos_state_t state;
  REQUIRE(auvlos_init(&state) == AUVLOS_OK);
  const auvlos_params_t params = cParamsOf(s.mission);
  REQUIRE(auvlos_set_params(&state, &params) == AUVLOS_OK);
  if (s.path_source == PathSource::kWaypoints) {
    for (const ScenarioWaypoint& w : s.waypoints) {
      REQUIRE(auvlos_add_waypoint(&state, w.pos_ned_m.x(), w.pos_ned_m.y(), w.pos_ned_m.z(), w.speed_mps) ==
              AUVLOS_OK);
    }
    REQUIRE(auvlos_start(&state) == AUVLOS_OK);
  } else if (s.path_field.shape == FieldShape::kOrbit) {
    const PathFieldConfig& f = s.path_field;
    REQUIRE(auvlos_start_orbit(&state, f.origin_ned_m.x(), f.origin_ned_m.y(), f.depth_m, f.radius_m,
                               f.clockwise ? 1 : 0, f.length_m) == AUVLOS_OK);
  } else {
    const PathFieldConfig& f = s.path_field;
    REQUIRE(auvlos_start_line(&state, f.origin_ned_m.x(), f.origin_ned_m.y(), f.depth_m, f.course_rad, f.length_m) ==
            AUVLOS_OK);
  }

  int held = 0;
  for (std::size_t k = 0; k < sim.samples.size(); ++k) {
    const TickSample& t = sim.samples[k];
    CAPTURE(k, t.t_s);
    const auvlos_nav_t nav{t.nav.pos_ned.x(), t.nav.pos_ned.y(), t.nav.pos_ned.z(),       t.nav.roll_rad,
                           t.nav.pitch_rad,   t.nav.heading_rad, t.nav.surge_mps,         t.nav.pitch_rate_radps,
                           t.nav.yaw_rate_radps, t.nav.sway_mps};
    auvlos_output_t c;
    (void)auvlos_step(&state, &nav, s.sim.dt_s, &c);
    const auvlos::MissionOutput<double>& r = replayed[k].tick;
    // Bit for bit: the same doubles, not close ones.
    REQUIRE(r.command.rudder_rad == t.commands[0]);
    REQUIRE(r.command.stern_plane_rad == t.commands[1]);
    REQUIRE(r.command.rpm == t.commands[2]);
    REQUIRE(c.rudder_rad == t.commands[0]);
    REQUIRE(c.stern_plane_rad == t.commands[1]);
    REQUIRE(c.propeller_rpm == t.commands[2]);
    REQUIRE(c.heading_cmd_rad == t.psi_d_rad);
    REQUIRE(std::string(auvlos::toString(r.navigation.health)) == t.nav_health);
    REQUIRE(std::string(auvlos::toString(static_cast<auvlos::NavHealth>(c.nav_health))) == t.nav_health);
    held += c.nav_action == AUVLOS_NAV_HOLD ? 1 : 0;
  }
  if (!s.navigation.faults.empty()) {
    CHECK(held > 0);  // the NaN fault was in the flown window
  }
}

}  // namespace

TEST_CASE("the simulator the replay tool and the C API give the same commands with navigation faults",
          "[capi][mission][replay]") {
  flyThreeWays("nav_faults.yaml", {"sim.t_max_s=230"});  // drop, freeze, NaN and the jump's start
}

TEST_CASE("the simulator the replay tool and the C API give the same commands on an orbit field",
          "[capi][mission][replay]") {
  flyThreeWays("orbit_field.yaml", {"sim.t_max_s=120"});
}

TEST_CASE("the simulator the replay tool and the C API give the same commands on a line field",
          "[capi][mission][replay]") {
  // The orbit scenario's start (30 m outside the circle) and depth, a line field instead: a
  // line through the circle's centre at course 30 deg, approached from 110 m west of it.
  flyThreeWays("orbit_field.yaml", {"path_field.shape=line", "path_field.course_deg=30", "path_field.k=0.05",
                                    "path_field.length_m=150", "sim.t_max_s=120"});
}
