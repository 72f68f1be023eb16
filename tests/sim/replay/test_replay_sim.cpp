// Replay against the simulator: the simulator's own log, replayed through the scenario's
// guidance and controllers, gives back the commands the simulator gave.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "auvlos/sim/log/csv_log.hpp"
#include "auvlos/sim/replay/replay.hpp"
#include "auvlos/sim/scenario/loader.hpp"
#include "auvlos/sim/scenario/run.hpp"

namespace {

using namespace auvlos::sim;

std::string sourceDir() {
  const char* dir = std::getenv("AUVLOS_SOURCE_DIR");
  REQUIRE(dir != nullptr);
  return dir;
}

/// Every sample the simulator logs.
class Capture : public Observer {
 public:
  void onSample(const TickSample& s) override { samples.push_back(s); }
  std::vector<TickSample> samples;
};

/// three_wp in a cross current with the law's gain set, the first `t_max_s` seconds, logged
/// at `log_rate_hz`.
Scenario threeWp(const std::string& law, double log_rate_hz, double t_max_s) {
  return loadScenario(sourceDir() + "/scenarios/three_wp.yaml",
                      {"guidance.law=" + law, "guidance.integral_gain_mps=0.5", "guidance.adaptive_gain_h=0.002",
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

/// Rows whose printed value of one column differs, and the largest difference.
struct Mismatch {
  std::size_t rows{0};
  double max_abs{0.0};
  void add(double sim, double replay) {
    if (printed(sim) != printed(replay)) {
      ++rows;
      max_abs = std::max(max_abs, std::fabs(sim - replay));
    }
  }
};

}  // namespace

TEST_CASE("a log of every tick replays to the simulator's printed commands for every law", "[replay]") {
  const std::string law = GENERATE(as<std::string>{}, "los", "ilos", "alos");
  CAPTURE(law);
  const Scenario s = threeWp(law, 50.0, 200.0);
  Capture cap;
  runScenario(s, cap);
  REQUIRE(cap.samples.size() == 10001);  // 200 s at 50 Hz, both ends
  const std::vector<ReplayRow> rows = replayLog(s, navLogOf(cap.samples));
  REQUIRE(rows.size() == cap.samples.size());
  int switches = 0;
  Mismatch psi, theta, speed, xe, ye, ze, ve, rudder, stern, rpm;
  std::size_t segment_or_status = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TickSample& a = cap.samples[i];
    const ReplayRow& b = rows[i];
    psi.add(a.psi_d_rad, b.tick.reference.heading_rad);
    theta.add(a.theta_d_rad, b.tick.command.pitch_cmd_rad);
    speed.add(a.u_d_mps, b.tick.reference.speed_mps);
    xe.add(a.track_error_m[0], b.tick.guidance.along_track_m);
    ye.add(a.track_error_m[1], b.tick.guidance.cross_track_m);
    ze.add(a.track_error_m[2], b.tick.guidance.vertical_track_m);
    ve.add(a.v_e_m2, b.tick.guidance.lyapunov);
    rudder.add(a.commands[0], b.tick.command.rudder_rad);
    stern.add(a.commands[1], b.tick.command.stern_plane_rad);
    rpm.add(a.commands[2], b.tick.command.rpm);
    segment_or_status += (a.segment != static_cast<int>(b.tick.guidance.segment) ||
                          std::string(a.status) != auvlos::toString(b.tick.status)) ? 1 : 0;
    switches += b.tick.guidance.switched ? 1 : 0;
  }
  CHECK(switches == 1);  // the first leg (200 m) ends within 200 s: switching is exercised
  CHECK(segment_or_status == 0);
  CHECK(psi.rows == 0);
  CHECK(theta.rows == 0);
  CHECK(speed.rows == 0);
  CHECK(xe.rows == 0);
  CHECK(ye.rows == 0);
  CHECK(ze.rows == 0);
  CHECK(ve.rows == 0);
  CHECK(rudder.rows == 0);
  CHECK(stern.rows == 0);
  CHECK(rpm.rows == 0);
  INFO("rudder " << rudder.max_abs << " stern " << stern.max_abs << " rpm " << rpm.max_abs);
}
