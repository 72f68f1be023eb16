// runScenario with the control modes the scenario exposes: depth hold feeds the pitch SMC its
// own command; the LQR heading law flies the same mission.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "auvlos/sim/scenario/loader.hpp"
#include "auvlos/sim/scenario/run.hpp"

using Catch::Matchers::WithinAbs;

namespace {

struct Capture : auvlos::sim::Observer {
  void onSample(const auvlos::sim::TickSample& s) override { samples.push_back(s); }
  std::vector<auvlos::sim::TickSample> samples;
};

constexpr double kDeg = 3.14159265358979323846 / 180.0;

}  // namespace

TEST_CASE("depth hold dives at its pitch limit and holds the leg depth", "[run]") {
  // Start 8 m above a level leg at 10 m: the depth loop asks atan(8 / 10) = 38.7 deg nose
  // down, beyond its 20 deg limit, so the first pitch command is exactly -20 deg.
  const auto s = auvlos::sim::loadScenarioFromString(R"(initial: {position_ned_m: [0, 0, 2], speed_mps: 1.3}
waypoints: [[0, 0, 10], [250, 0, 10]]
control:
  vertical: depth
  depth: {look_ahead_m: 10, max_pitch_deg: 20}
guidance: {capture_m: 0.5}
sim: {t_max_s: 400}
)",
                                                     "depth.yaml");
  Capture cap;
  const auto r = auvlos::sim::runScenario(s, cap);
  REQUIRE(r.status == auvlos::sim::MissionStatus::kCompleted);
  REQUIRE_FALSE(cap.samples.empty());
  CHECK_THAT(cap.samples.front().theta_d_rad, WithinAbs(-20 * kDeg, 1e-9));
  // At the end of the leg the vehicle is at the leg's depth.
  CHECK_THAT(cap.samples.back().eta[2], WithinAbs(10.0, 0.5));
  CHECK(r.summary.vertical_track_max_m < 1.0);  // no overshoot beyond 1 m once within 0.5 m
}

TEST_CASE("the LQR heading law flies the seed's first leg", "[run]") {
  const auto s = auvlos::sim::loadScenarioFromString(R"(initial: {position_ned_m: [0, 20, 5], speed_mps: 1.3}
waypoints: [[0, 0, 5], [250, 0, 5]]
control: {heading: {law: lqr}}
sim: {t_max_s: 400}
)",
                                                     "lqr.yaml");
  Capture cap;
  const auto r = auvlos::sim::runScenario(s, cap);
  REQUIRE(r.status == auvlos::sim::MissionStatus::kCompleted);
  CHECK(r.summary.captured);
  CHECK(std::fabs(cap.samples.back().eta[1]) < 1.0);  // converged from 20 m off the leg
}
