// Hostile but legal scenarios flown with default parameters through runScenario (the loop of
// auvsim), each with its criterion from the physics. Short paths and dt = 0.05 s keep them quick.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "auvlos/sim/scenario/loader.hpp"
#include "auvlos/sim/scenario/run.hpp"

namespace {

using auvlos::sim::MissionStatus;

struct Track : auvlos::sim::Observer {
  void onSample(const auvlos::sim::TickSample& s) override { samples.push_back(s); }
  std::vector<auvlos::sim::TickSample> samples;
};

auvlos::sim::RunResult fly(const std::string& yaml, Track& track) {
  return auvlos::sim::runScenario(auvlos::sim::loadScenarioFromString(yaml, "hostile.yaml"), track);
}

/// No waypoint is reported reached unless it was within the acceptance radius (default 5 m).
void checkHonest(const auvlos::sim::Summary& s) {
  for (const auto& w : s.waypoints) {
    CHECK(w.reached == (w.closest_m <= 5.0));
  }
}

}  // namespace

TEST_CASE("a start 200 m beside the leg heading away completes", "[run][hostile]") {
  // LOS is UGAS: the vehicle turns back (180 deg at 3 deg/s: 60 s) and closes 200 m at
  // 1.3 m/s; 600 m of leg after that: done within 1200 s, never flagged as divergence.
  Track t;
  const auto r = fly(R"(initial: {position_ned_m: [0, 200, 10], heading_deg: 90, speed_mps: 1.3}
waypoints: [[0, 0, 10], [600, 0, 10]]
sim: {t_max_s: 1200, dt_s: 0.05, log_rate_hz: 1}
)", t);
  CHECK(r.status == MissionStatus::kCompleted);
  CHECK(r.summary.waypoints_reached == 1);
  checkHonest(r.summary);
}

TEST_CASE("a start behind the first waypoint heading away completes", "[run][hostile]") {
  // 100 m behind w_0 on the leg's extension: a U-turn (about 2 turning radii off) and 400 m
  // of flight, well inside 900 s.
  Track t;
  const auto r = fly(R"(initial: {position_ned_m: [-100, 0, 10], heading_deg: 180, speed_mps: 1.3}
waypoints: [[0, 0, 10], [300, 0, 10]]
sim: {t_max_s: 900, dt_s: 0.05, log_rate_hz: 1}
)", t);
  CHECK(r.status == MissionStatus::kCompleted);
  checkHonest(r.summary);
}

TEST_CASE("a 160 deg U-turn onto a 35 m leg completes and reports the corner honestly", "[run][hostile]") {
  // The turning circle (about 21 m radius at full rudder) is wider than the short leg allows:
  // the vehicle overshoots; the monitor's transient phase lets it, and the second waypoint is
  // reached or passed by what it really came within.
  Track t;
  const auto r = fly(R"(initial: {position_ned_m: [0, 0, 10], heading_deg: 0, speed_mps: 1.3}
waypoints: [[0, 0, 10], [150, 0, 10], [117, 12, 10], [300, 12, 10]]
sim: {t_max_s: 1200, dt_s: 0.05, log_rate_hz: 1}
)", t);
  CHECK(r.status == MissionStatus::kCompleted);
  CHECK(r.summary.waypoints.size() == 3);
  checkHonest(r.summary);
}

TEST_CASE("a 45 deg dive, steeper than the 30 deg pitch limit, completes without surfacing", "[run][hostile]") {
  // The vehicle descends at most U sin(30 deg) = 0.65 m/s against 0.92 m/s needed: it meets
  // the dive's end plane high, then levels at 35 m on the last leg; no tick above z = 0.
  Track t;
  const auto r = fly(R"(initial: {position_ned_m: [0, 0, 5], heading_deg: 0, speed_mps: 1.3}
waypoints: [[0, 0, 5], [100, 0, 5], [130, 0, 35], [230, 0, 35]]
sim: {t_max_s: 900, dt_s: 0.05, log_rate_hz: 20}
)", t);
  CHECK(r.status == MissionStatus::kCompleted);
  CHECK(r.summary.final_position_error_m < 1.0);
  checkHonest(r.summary);
}

TEST_CASE("a 0.5 m/s cross current: each law completes, ILOS and ALOS with default gains without the LOS offset",
          "[run][hostile][current]") {
  // 0.5 m/s < 1.3 m/s: every law can crab against it, so each completes.
  // Leg north, 0.5 m/s current east (to starboard). Steady on a line, the hull moves through
  // the water along its heading (no side force, v_r = 0) at U_r, crabbing by psi into the
  // current: U_r sin psi = V_c; the speed loop holds the body surge over ground
  // u = U_r - V_c sin psi = U_r - V_c^2 / U_r = 1.3 m/s, so U_r = (1.3 + sqrt(1.3^2 + 4 x 0.25)) / 2
  // = 1.470 m/s and psi = asin(0.5 / 1.470) = 19.9 deg. Plain LOS needs atan(y_e / D) = psi:
  // y_e = D tan(psi) = 10 x 0.362 = 3.62 m to starboard. ILOS and ALOS integrate that error into
  // kappa e_int = D tan(psi), resp. c_hat = psi, and hold the leg: with the default gains
  // (critically damped, natural period about 110 s, los_laws.hpp) they have settled within
  // 400 s of flight; their steady error is under a tenth of LOS's.
  const double u_r = 0.5 * (1.3 + std::sqrt(1.3 * 1.3 + 4.0 * 0.25));
  const double los_steady_m = 10.0 * std::tan(std::asin(0.5 / u_r));
  double steady[3] = {0.0, 0.0, 0.0};
  int i = 0;
  for (const char* law : {"los", "ilos", "alos"}) {
    Track t;
    const auto r = fly(std::string(R"(initial: {position_ned_m: [0, 0, 10], heading_deg: 0, speed_mps: 1.3}
waypoints: [[0, 0, 10], [900, 0, 10]]
guidance: {law: )") + law + R"(}
current: {speed_mps: 0.5, direction_deg: 90}
sim: {t_max_s: 1200, dt_s: 0.05, log_rate_hz: 1}
)", t);
    INFO(law);
    REQUIRE(r.status == MissionStatus::kCompleted);
    CHECK(r.summary.final_position_error_m < 5.0);
    checkHonest(r.summary);
    double sum = 0.0;
    int n = 0;
    for (const auto& smp : t.samples) {
      if (smp.track_error_m[0] > 550.0 && smp.track_error_m[0] < 850.0) {  // after 400 s
        sum += smp.track_error_m[1];
        ++n;
      }
    }
    REQUIRE(n > 100);
    steady[i++] = sum / n;
  }
  INFO("steady y_e: los " << steady[0] << " m, ilos " << steady[1] << " m, alos " << steady[2] << " m; LOS theory "
                          << los_steady_m << " m");
  CHECK_THAT(steady[0], Catch::Matchers::WithinRel(los_steady_m, 0.10));
  CHECK(std::fabs(steady[1]) < 0.1 * los_steady_m);
  CHECK(std::fabs(steady[2]) < 0.1 * los_steady_m);
}

TEST_CASE("a speed the propeller cannot reach shows as the speed loop's saturation time", "[run][hostile][saturation]") {
  // Propeller limited to 800 rpm, where the REMUS 100's steady speed is 1.338 m/s (the
  // published table of test_plant.cpp), and 2 m/s asked: the feed-forward alone asks
  // 594.52 x 2 + 5.48 = 1195 rpm, so the speed loop sits at its limit from the first control
  // period to the last: the propeller's saturation time is the mission time; a straight leg
  // flown from on it needs no full rudder.
  Track t;
  const auto r = fly(R"(vehicle: {rpm_limit: 800}
initial: {position_ned_m: [0, 0, 10], heading_deg: 0, speed_mps: 1.3}
waypoints: [[0, 0, 10], [300, 0, 10]]
speed_mps: 2.0
sim: {t_max_s: 400, dt_s: 0.05, log_rate_hz: 1}
)", t);
  REQUIRE(r.status == MissionStatus::kCompleted);
  CHECK_THAT(r.summary.propeller_saturated_s, Catch::Matchers::WithinAbs(r.summary.sim_time_s, 1e-6));
  CHECK(r.summary.rudder_saturated_s == 0.0);
  CHECK(r.summary.sim_time_s > 300.0 / 1.34 * 0.98);  // flown at the speed 800 rpm gives
  for (const auto& smp : t.samples) {
    CHECK(smp.propeller_saturated);
  }
}

TEST_CASE("a buoyant vehicle started slow near the surface ends as surfaced, never in the air", "[run][hostile]") {
  // +50 N net buoyancy at 0.3 m/s: the fins make almost no lift (it scales with u^2), so the
  // vehicle rises 1 m within seconds and breaks the surface. There its buoyancy falls with the
  // submerged share of the hull (free_surface.hpp): it can never leave the water entirely
  // (every sample deeper than -r, r = 0.095 m the hull's radius) and floats with its top out;
  // after 10 s at the surface (kSurfacedTime_s) the run ends as surfaced.
  Track t;
  const auto r = fly(R"(vehicle: {net_buoyancy_n: 50}
initial: {position_ned_m: [0, 0, 1], heading_deg: 0, speed_mps: 0.3}
waypoints: [[0, 0, 2], [200, 0, 2]]
sim: {t_max_s: 400, dt_s: 0.05, log_rate_hz: 20}
)", t);
  CHECK(r.status == MissionStatus::kSurfaced);
  CHECK(r.summary.waypoints_reached == 0);
  double first_at_surface_s = -1.0;
  for (const auto& s : t.samples) {
    CHECK(s.eta[2] > -0.095);
    if (first_at_surface_s < 0.0 && s.eta[2] < 0.095) {
      first_at_surface_s = s.t_s;
    }
  }
  REQUIRE(first_at_surface_s >= 0.0);
  CHECK(r.summary.sim_time_s >= first_at_surface_s + auvlos::sim::kSurfacedTime_s - 0.06);
}

TEST_CASE("a neutrally buoyant vehicle started half out of the water dives and completes", "[run][hostile]") {
  // Centre 0.03 m deep, hull radius 0.095 m: about 60 % of the hull is under water, so its
  // buoyancy is 0.6 W and the net weight 0.4 W = 120 N pulls it under within a second or two,
  // the pitch loop noses it down towards the 5 m legs: it leaves the surface long before
  // kSurfacedTime_s (10 s) and flies the mission; no sample is ever fully out of the water.
  Track t;
  const auto r = fly(R"(initial: {position_ned_m: [0, 0, 0.03], heading_deg: 0, speed_mps: 1.3}
waypoints: [[0, 0, 5], [200, 0, 5]]
sim: {t_max_s: 400, dt_s: 0.05, log_rate_hz: 20}
)", t);
  CHECK(r.status == MissionStatus::kCompleted);
  double last_at_surface_s = 0.0;
  for (const auto& s : t.samples) {
    CHECK(s.eta[2] > -0.095);
    last_at_surface_s = s.eta[2] < 0.095 ? s.t_s : last_at_surface_s;
  }
  CHECK(last_at_surface_s < auvlos::sim::kSurfacedTime_s);
}

TEST_CASE("a vehicle diving 20 deg nose down 0.5 m above the seabed ends as grounded", "[run][hostile]") {
  // 1.3 m/s at 20 deg sinks 0.44 m/s: the bottom is about 1 s away, less than the pitch loop
  // needs to level; the run ends as grounded.
  Track t;
  const auto r = fly(R"(initial: {position_ned_m: [0, 0, 5], heading_deg: 0, speed_mps: 1.3, pitch_deg: -20}
waypoints: [[0, 0, 5], [100, 0, 5]]
environment: {seabed_depth_m: 5.5}
sim: {t_max_s: 200, dt_s: 0.05}
)", t);
  CHECK(r.status == MissionStatus::kGrounded);
  CHECK(r.summary.sim_time_s < 5.0);
}

TEST_CASE("control periods at both ends fly the same corner", "[run][hostile]") {
  // The plant is integrated in sub-steps of at most 0.05 s whatever the control period, so a
  // 1 s period (beyond RK4's 0.28 s stability bound on the 0.1 s fin lag) is as stable as
  // 0.005 s; the fin states stay within their 15 deg limits (docs/simulator.md).
  for (const char* dt : {"0.005", "1.0"}) {
    Track t;
    const auto r = fly(std::string(R"(initial: {position_ned_m: [0, 0, 10], heading_deg: 0, speed_mps: 1.3}
waypoints: [[0, 0, 10], [100, 0, 10], [150, 50, 10]]
sim: {t_max_s: 400, dt_s: )") + dt + ", log_rate_hz: 1}\n", t);
    INFO(dt);
    CHECK(r.status == MissionStatus::kCompleted);
    CHECK(r.summary.waypoints_reached == 2);
    for (const auto& s : t.samples) {
      CHECK(std::abs(s.actuators[0]) <= 15.0 * 3.14159265358979 / 180.0 + 1e-9);
      CHECK(std::abs(s.actuators[1]) <= 15.0 * 3.14159265358979 / 180.0 + 1e-9);
    }
  }
}

TEST_CASE("waypoints above the surface or below the seabed are refused", "[run][hostile]") {
  CHECK_THROWS_WITH(auvlos::sim::loadScenarioFromString("waypoints: [[0, 0, 5], [100, 0, -20]]\n", "air.yaml"),
                    Catch::Contains("above the sea surface"));
  CHECK_THROWS_WITH(auvlos::sim::loadScenarioFromString(
                        "waypoints: [[0, 0, 5], [100, 0, 30]]\nenvironment: {seabed_depth_m: 25}\n", "deep.yaml"),
                    Catch::Contains("seabed"));
}
