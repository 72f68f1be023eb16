// Per-waypoint records: "reached" only within the acceptance radius (3-D), otherwise "passed",
// each with its closest approach, checked against the closest approach measured here from the
// logged track (every tick logged); and turn anticipation (guidance.switching: wheel_over) on
// the seed's mission, scenarios/three_wp, with the corner overshoot measured from the track.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "auvlos/math/angles.hpp"
#include "auvlos/types.hpp"
#include "auvlos/sim/scenario/loader.hpp"
#include "auvlos/sim/scenario/run.hpp"

namespace {

struct Track : auvlos::sim::Observer {
  void onStart(const auvlos::sim::RunStart& s) override { path = s.path_ned_m; }
  void onSample(const auvlos::sim::TickSample& s) override { samples.push_back(s); }
  std::vector<auvlos::Vec3<double>> path;
  std::vector<auvlos::sim::TickSample> samples;
};

/// Closest approach to each waypoint over the ticks it was the target, from the log alone: the
/// active leg before the tick's update (the previous tick's segment + 1), and after a switch
/// the new leg's end from the switching tick's position on.
std::vector<double> closestFromLog(const Track& t) {
  std::vector<double> closest(t.path.size(), std::numeric_limits<double>::infinity());
  int before = 0;
  for (const auto& s : t.samples) {
    const auto target = static_cast<std::size_t>(before) + 1;
    if (target < t.path.size()) {
      const auvlos::Vec3<double> pos = s.eta.head<3>();
      closest[target] = std::min(closest[target], (pos - t.path[target]).norm());
    }
    const auto next = static_cast<std::size_t>(s.segment) + 1;
    if (s.segment != before && next < t.path.size()) {
      const auvlos::Vec3<double> pos = s.eta.head<3>();
      closest[next] = std::min(closest[next], (pos - t.path[next]).norm());
    }
    before = s.segment;
  }
  return closest;
}

void checkHonest(const auvlos::sim::Scenario& s, const auvlos::sim::RunResult& r, const Track& t) {
  const double radius = s.mission.guidance.switch_radius_m;
  const std::vector<double> closest = closestFromLog(t);
  int reached = 0;
  int passed = 0;
  int index = 0;
  for (const auto& w : r.summary.waypoints) {
    CHECK(w.index == ++index);  // one record per waypoint, in order: none skipped
    REQUIRE(static_cast<std::size_t>(w.index) < closest.size());
    CHECK(std::fabs(w.closest_m - closest[static_cast<std::size_t>(w.index)]) < 1e-9);
    CHECK(w.reached == (closest[static_cast<std::size_t>(w.index)] <= radius));
    reached += w.reached ? 1 : 0;
    passed += w.reached ? 0 : 1;
  }
  CHECK(r.summary.waypoints_reached == reached);
  CHECK(r.summary.waypoints_passed == passed);
}

double azimuth(const auvlos::Vec3<double>& a, const auvlos::Vec3<double>& b) {
  return std::atan2(b.y() - a.y(), b.x() - a.x());
}

/// Largest overshoot of a corner: on each leg after the first, the cross-track error to the
/// outside of the turn (to port after a starboard turn), within its first 150 m.
double worstOvershoot(const Track& t) {
  double worst = 0.0;
  for (const auto& s : t.samples) {
    const auto k = static_cast<std::size_t>(s.segment);
    if (k == 0 || k + 1 >= t.path.size() || s.track_error_m[0] > 150.0) {
      continue;
    }
    const double turn = auvlos::ssa(azimuth(t.path[k], t.path[k + 1]) - azimuth(t.path[k - 1], t.path[k]));
    worst = std::max(worst, -std::copysign(1.0, turn) * s.track_error_m[1]);
  }
  return worst;
}

auvlos::sim::RunResult flyThreeWp(const std::string& switching, Track& t) {
  const auto s = auvlos::sim::loadScenario(std::string(std::getenv("AUVLOS_SOURCE_DIR")) + "/scenarios/three_wp.yaml",
                                           {"sim.dt_s=0.05", "sim.log_rate_hz=20", "guidance.switching=" + switching});
  return auvlos::sim::runScenario(s, t);
}

}  // namespace

TEST_CASE("radius switching on short zig-zag legs reports the waypoints it passed", "[run][waypoints]") {
  // Legs of 30 m turning 120 deg, radius rule with R = 12 m: the REMUS 100 turns on a radius
  // of about 21 m at full rudder (docs/simulator.md), so it cannot fly within 12 m of every
  // corner when each switch happens 12 m before it along the leg; the vehicle gets there anyway.
  const auto s = auvlos::sim::loadScenarioFromString(R"(initial: {position_ned_m: [0, 0, 5], speed_mps: 1.3}
waypoints: [[0, 0, 5], [30, 0, 5], [15, 26, 5], [45, 26, 5], [30, 52, 5], [60, 52, 5]]
guidance: {switching: radius, acceptance_radius_m: 12}
sim: {t_max_s: 400, dt_s: 0.05, log_rate_hz: 20}
)",
                                                     "zigzag.yaml");
  Track t;
  const auto r = auvlos::sim::runScenario(s, t);
  checkHonest(s, r, t);
  CHECK(r.summary.waypoints.size() == 5);
  CHECK(r.summary.waypoints_passed > 0);  // some corner is missed by more than R
  CHECK(r.summary.worst_miss_m > 12.0);
}

TEST_CASE("along-track switching on the seed's mission reaches every waypoint", "[run][waypoints]") {
  // On track at each end plane (the legs are captured long before), so each closest approach
  // is the cross-track error there: well inside R = 5 m.
  const auto s = auvlos::sim::loadScenario(std::string(std::getenv("AUVLOS_SOURCE_DIR")) + "/scenarios/three_wp.yaml",
                                     {"sim.dt_s=0.05", "sim.log_rate_hz=20"});
  Track t;
  const auto r = auvlos::sim::runScenario(s, t);
  REQUIRE(r.status == auvlos::sim::MissionStatus::kCompleted);
  checkHonest(s, r, t);
  CHECK(r.summary.waypoints_reached == 3);
  CHECK(r.summary.worst_miss_m < 1.0);
}

TEST_CASE("turn anticipation cuts the corner overshoot of the seed's mission", "[run][waypoints][wheel_over]") {
  // Switched at the corner, the vehicle starts its 45 deg turn there and can turn no tighter
  // than its full-rudder circle (R = 21 m, docs/simulator.md): it ends the turn at least
  // R (1 - cos 45 deg) = 6.2 m outside the new leg. The wheel-over rule starts the turn
  // R_turn tan(22.5 deg) = 25 x 0.414 = 10.4 m before the corner, on the circle tangent to both
  // legs: ideally no overshoot; the heading loop's lag leaves some, under half the other's.
  Track along;
  const auto a = flyThreeWp("along_track", along);
  REQUIRE(a.status == auvlos::sim::MissionStatus::kCompleted);
  Track wheel;
  const auto w = flyThreeWp("wheel_over", wheel);
  REQUIRE(w.status == auvlos::sim::MissionStatus::kCompleted);
  const double along_m = worstOvershoot(along);
  const double wheel_m = worstOvershoot(wheel);
  INFO("corner overshoot: along_track " << along_m << " m, wheel_over " << wheel_m << " m");
  CHECK(along_m > 21.0 * (1.0 - std::cos(auvlos::degToRad(45.0))));
  CHECK(wheel_m < 0.5 * along_m);
}

TEST_CASE("a waypoint switched at its wheel-over point is passed, with its closest approach", "[run][waypoints][wheel_over]") {
  // The switch comes 10.4 m before each 45 deg corner (above): while it was the target the
  // vehicle came no closer than that, more than the 5 m acceptance radius, so the two corners
  // are passed, not reached; the last waypoint has no turn after it (end-plane switch): reached.
  Track t;
  const auto r = flyThreeWp("wheel_over", t);
  REQUIRE(r.status == auvlos::sim::MissionStatus::kCompleted);
  REQUIRE(r.summary.waypoints.size() == 3);
  const double wheel_over_m = 25.0 * std::tan(auvlos::degToRad(22.5));
  for (int i = 0; i < 2; ++i) {
    CHECK_FALSE(r.summary.waypoints[static_cast<std::size_t>(i)].reached);
    CHECK(r.summary.waypoints[static_cast<std::size_t>(i)].closest_m > 0.8 * wheel_over_m);
  }
  CHECK(r.summary.waypoints[2].reached);
  CHECK(r.summary.waypoints_passed == 2);
  CHECK(r.summary.waypoints_reached == 1);
}
