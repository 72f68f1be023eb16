// Replay against the simulator: the simulator's own log, replayed through the scenario's
// guidance and controllers, gives back the commands the simulator gave.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "auvlos/sim/log/csv_log.hpp"
#include "auvlos/sim/replay/replay.hpp"
#include "auvlos/sim/scenario/loader.hpp"
#include "auvlos/sim/scenario/run.hpp"
#include "sim/sim_test_support.hpp"

namespace {

using namespace auvlos::sim;

using sim_test::sourceDir;

/// Every sample the simulator logs.
class Capture : public Observer {
 public:
  void onSample(const TickSample& s) override { samples.push_back(s); }
  std::vector<TickSample> samples;
};

/// three_wp in a cross current with the law's gain set, the first `t_max_s` seconds, logged
/// at `log_rate_hz`.
Scenario threeWp(const std::string& law, double log_rate_hz, double t_max_s,
                 const std::string& vertical_control = "pitch") {
  return loadScenario(sourceDir() + "/scenarios/three_wp.yaml",
                      {"control.vertical=" + vertical_control, "guidance.law=" + law, "guidance.integral_gain_mps=0.5", "guidance.adaptive_gain_h=0.002",
                       "guidance.adaptive_gain_v=0.002", "current.speed_mps=0.3", "current.direction_deg=90",
                       "sim.log_rate_hz=" + std::to_string(log_rate_hz), "sim.t_max_s=" + std::to_string(t_max_s)});
}

/// The navigation log the samples make, at full precision, with every controller input.
NavLog navLogOf(const std::vector<TickSample>& samples) {
  NavLog log;
  log.origin = "in-process";
  log.has_roll = log.has_heading = log.has_pitch = log.has_surge = log.has_pitch_rate = log.has_yaw_rate = true;
  for (const TickSample& s : samples) {
    NavSample n;
    n.t_s = s.t_s;
    n.nav.pos_ned = s.eta.head<3>();
    n.nav.roll_rad = s.eta[3];
    n.nav.pitch_rad = s.eta[4];
    n.nav.heading_rad = s.eta[5];
    n.nav.surge_mps = s.nu[0];
    n.nav.pitch_rate_radps = s.nu[4];
    n.nav.yaw_rate_radps = s.nu[5];
    log.rows.push_back(n);
  }
  return log;
}

std::string printed(double v) {
  std::string out;
  appendNumber(out, v);
  return out;
}

}  // namespace

namespace {

/// Largest |difference| of the guidance outputs between the simulator's samples and a replay.
struct GuidanceGap {
  std::size_t printed_geometry_rows{0};  ///< rows where printed u_d, x_e, y_e, z_e or V_e differ
  std::size_t printed_command_rows{0};   ///< rows where printed psi_d or theta_d differ
  double heading_rad{0.0};
  double pitch_rad{0.0};
  double cross_track_m{0.0};
  double vertical_track_m{0.0};
  std::size_t printed_actuator_rows{0};  ///< rows where printed rudder, stern plane or rpm commands differ
  std::size_t segment_rows{0};  ///< rows with another segment or status
  int switches{0};              ///< waypoint switches in the replay
};

GuidanceGap gapOf(const std::vector<TickSample>& sim, const std::vector<ReplayRow>& rows) {
  REQUIRE(rows.size() == sim.size());
  GuidanceGap g;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TickSample& a = sim[i];
    const auvlos::MissionOutput<double>& b = rows[i].tick;
    const double d[] = {a.psi_d_rad - b.reference.heading_rad, a.theta_d_rad - b.command.pitch_cmd_rad,
                        a.track_error_m[1] - b.guidance.cross_track_m, a.track_error_m[2] - b.guidance.vertical_track_m};
    g.heading_rad = std::max(g.heading_rad, std::fabs(auvlos::ssa(d[0])));
    g.pitch_rad = std::max(g.pitch_rad, std::fabs(d[1]));
    g.cross_track_m = std::max(g.cross_track_m, std::fabs(d[2]));
    g.vertical_track_m = std::max(g.vertical_track_m, std::fabs(d[3]));
    const bool geometry_differs =
        printed(a.u_d_mps) != printed(b.reference.speed_mps) || printed(a.track_error_m[0]) != printed(b.guidance.along_track_m) ||
        printed(a.track_error_m[1]) != printed(b.guidance.cross_track_m) ||
        printed(a.track_error_m[2]) != printed(b.guidance.vertical_track_m) || printed(a.v_e_m2) != printed(b.guidance.lyapunov);
    const bool command_differs = printed(a.psi_d_rad) != printed(b.reference.heading_rad) ||
                                 printed(a.theta_d_rad) != printed(b.command.pitch_cmd_rad);
    g.printed_geometry_rows += geometry_differs ? 1 : 0;
    g.printed_command_rows += command_differs ? 1 : 0;
    const bool actuator_differs = printed(a.commands[0]) != printed(b.command.rudder_rad) ||
                                  printed(a.commands[1]) != printed(b.command.stern_plane_rad) ||
                                  printed(a.commands[2]) != printed(b.command.rpm);
    g.printed_actuator_rows += actuator_differs ? 1 : 0;
    g.switches += b.guidance.switched ? 1 : 0;
    g.segment_rows += (a.segment != static_cast<int>(b.guidance.segment) ||
                       std::string(a.status) != auvlos::toString(b.status)) ? 1 : 0;
  }
  return g;
}

/// The samples of a run of `s`.
std::vector<TickSample> flown(const Scenario& s) {
  Capture cap;
  runScenario(s, cap);
  return cap.samples;
}

}  // namespace

TEST_CASE("a log of every tick replays to the simulator's printed commands for every law", "[replay]") {
  const std::string law = GENERATE(as<std::string>{}, "los", "ilos", "alos");
  CAPTURE(law);
  const Scenario s = threeWp(law, 50.0, 170.0);
  const std::vector<TickSample> sim = flown(s);
  REQUIRE(sim.size() == 8501);  // 170 s at 50 Hz, both ends
  const GuidanceGap g = gapOf(sim, replayLog(s, navLogOf(sim)));
  CHECK(g.switches == 1);  // the first leg (200 m) ends within 170 s: switching is exercised
  CHECK(g.segment_rows == 0);
  CHECK(g.printed_geometry_rows == 0);
  CHECK(g.printed_command_rows == 0);
  CHECK(g.printed_actuator_rows == 0);
}

TEST_CASE("a log of every tick replays depth hold to the simulator's printed pitch commands", "[replay]") {
  const Scenario s = threeWp("ilos", 50.0, 170.0, "depth");
  const std::vector<TickSample> sim = flown(s);
  const GuidanceGap g = gapOf(sim, replayLog(s, navLogOf(sim)));
  CHECK(g.segment_rows == 0);
  CHECK(g.printed_geometry_rows == 0);
  CHECK(g.printed_command_rows == 0);  // theta_d here is depth hold's, from the leg's depth
  CHECK(g.printed_actuator_rows == 0);
}

TEST_CASE("a log at a fifth of the control rate replays plain LOS exactly and ILOS and ALOS within tolerance", "[replay]") {
  const std::string law = GENERATE(as<std::string>{}, "los", "ilos", "alos");
  CAPTURE(law);
  const Scenario s = threeWp(law, 10.0, 170.0);
  const std::vector<TickSample> sim = flown(s);
  REQUIRE(sim.size() == 1701);  // every 5th tick of 50 Hz
  const GuidanceGap g = gapOf(sim, replayLog(s, navLogOf(sim)));
  INFO(law << " max |d psi_d| " << g.heading_rad << " rad, max |d theta_d| " << g.pitch_rad << " rad");
  // Segment, errors and V_e depend on the position alone: exact for every law.
  CHECK(g.segment_rows == 0);
  CHECK(g.printed_geometry_rows == 0);
  if (law == "los") {
    CHECK(g.printed_command_rows == 0);  // memoryless apart from the segment
  } else {
    // The law state integrates 5 ticks at once (forward Euler over 0.1 s instead of 5 x 0.02 s):
    // documented tolerance (docs/replay.md) 2e-3 rad on psi_d and 1e-4 rad on theta_d; measured
    // 5.4e-4 / 1.3e-5 rad (ilos) and 6.7e-4 / 1.3e-5 rad (alos).
    CHECK(g.printed_command_rows > 0);  // the law state does matter here
    CHECK(g.heading_rad < 2e-3);
    CHECK(g.pitch_rad < 1e-4);
  }
}

TEST_CASE("the simulator's CSV log read back replays within the printing precision of its positions", "[replay]") {
  const std::string law = "ilos";  // the bound comes from the printed positions, whatever the law
  const Scenario s = threeWp(law, 50.0, 170.0);
  const std::string path = "/tmp/auvlos_replay_sim_" + law + ".csv";
  Capture cap;
  {
    class Logging : public Observer {
     public:
      Logging(const std::string& p, Capture& c) : log_(p), cap_(c) {}
      void onSample(const TickSample& smp) override {
        log_.write(smp);
        cap_.onSample(smp);
      }
      void onFinish(const RunResult&) override { log_.commit(); }

     private:
      CsvLog log_;
      Capture& cap_;
    } logging(path, cap);
    runScenario(s, logging);
  }
  const NavLog log = readNavLog(path);
  std::remove(path.c_str());
  REQUIRE(log.hasControlInputs());
  const GuidanceGap g = gapOf(cap.samples, replayLog(s, log));
  INFO(law << " max |d psi_d| " << g.heading_rad << " rad, max |d y_e| " << g.cross_track_m << " m");
  CHECK(g.segment_rows == 0);
  // Positions are printed with 9 significant digits: below 1000 m each coordinate is off by at
  // most 5e-7 m, so y_e and z_e by at most 7.1e-7 m and psi_d by at most 7.1e-7 / 15 m look-ahead
  // = 4.7e-8 rad (theta_d likewise over its coupled look-ahead). Measured: 3.9e-7 m, 2.6e-8 rad.
  CHECK(g.cross_track_m < 1e-6);
  CHECK(g.vertical_track_m < 1e-6);
  CHECK(g.heading_rad < 1e-7);
  CHECK(g.pitch_rad < 1e-7);
}
