// Every way a mission can fail other than its time limit, flown through auvsim: exit code 1,
// the summary's status, and the figures that outcome implies, each derived from the physics
// of its set-up (comments), never copied from a run. Each set-up is a scenario a user could
// write (accepted by the loader), chosen so that the outcome is what really happens:
//   divergence        a current stronger than anything the vehicle can make through the water
//                     (head-on: the progress check; across the leg: the track-error check)
//   plant_singularity a lightly trimmed vehicle told to dive vertically reaches the plant's
//                     85 deg Euler-angle limit
//   plant_non_finite  a propeller lag faster than RK4 can integrate at the control period
//   planner_failed    a plan longer than its step budget, and one longer than the
//                     simulator's waypoint capacity
// plant_integrator_failed cannot be reached by any scenario (see the note at the end).
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "auvlos/sim/plant/performance.hpp"
#include "auvlos/sim/plant/vehicle.hpp"
#include "sim/sim_test_support.hpp"

#ifndef AUVSIM_EXE
#error "AUVSIM_EXE (path of the built auvsim) is set by tests/sim_scenarios/CMakeLists.txt"
#endif

namespace {

namespace sim = auvlos::sim;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

/// What auvsim did with one scenario: its exit code, stderr, summary.json and log.csv.
struct Flown {
  int exit_code{-1};
  std::string err;
  nlohmann::json summary;
  std::string log;
};

/// auvsim on `yaml` (written to a fresh folder) with `extra` arguments.
Flown fly(const std::string& stem, const std::string& yaml, const std::vector<std::string>& extra = {}) {
  const std::string dir = sim_test::freshDir("auvsim_outcome_" + stem);
  std::ofstream(dir + "/s.yaml") << yaml;
  std::vector<std::string> args{AUVSIM_EXE, dir + "/s.yaml", "--out", dir + "/out", "--quiet", "--no-plots"};
  args.insert(args.end(), extra.begin(), extra.end());
  const sim_test::CommandRun r = sim_test::runArgs(args, "auvsim_outcome");
  Flown f;
  f.exit_code = r.exit_code;
  f.err = r.err;
  const std::string text = sim_test::readAll(dir + "/out/summary.json");
  REQUIRE_FALSE(text.empty());
  f.summary = nlohmann::json::parse(text);
  f.log = sim_test::readAll(dir + "/out/log.csv");
  return f;
}

/// The field `column` of the last row of a CSV log.
double lastValue(const std::string& log, const std::string& column) {
  std::istringstream in(log);
  std::string header;
  std::string line;
  std::string last;
  std::getline(in, header);
  while (std::getline(in, line)) {
    last = line;
  }
  const auto field = [](const std::string& row, std::size_t k) {
    std::size_t start = 0;
    for (std::size_t i = 0; i < k; ++i) {
      start = row.find(',', start) + 1;
    }
    return row.substr(start, row.find(',', start) - start);
  };
  std::size_t k = 0;
  std::istringstream names(header);
  for (std::string name; std::getline(names, name, ','); ++k) {
    if (name == column) {
      return std::stod(field(last, k));
    }
  }
  FAIL("no column " << column);
  return 0.0;
}

/// A mission outcome: exit 1, the status in the summary, not reached, both files written.
void checkFailed(const Flown& f, const std::string& status) {
  INFO(f.err);
  CHECK(f.exit_code == 1);
  CHECK(f.summary.at("status") == status);
  CHECK(f.summary.at("exit_code") == 1);
  CHECK(f.summary.at("reached") == false);
  CHECK(f.log.rfind("t_s,", 0) == 0);
}

/// The fastest the vehicle can move through the water [m/s]: the head current in which it
/// holds still over ground with the propeller at its limit. The propeller's thrust falls with
/// the advance ratio J = V_a / (n D), and the published REMUS 100 model (reproduced here,
/// docs/simulator.md) takes V_a from the speed over ground, so a vehicle held still by the
/// current makes its largest thrust, K_T0 rho n^2 D^4: no speed through the water beyond this
/// one can be held, whatever the vehicle does. Bisection on the current: with the rpm at its
/// limit for 300 s from rest, the vehicle ends moving forward (current too weak) or backward.
double fastestThroughWater_mps(const sim::VehicleConfig& vehicle) {
  const auto drift = [&](double current_mps) {
    sim::VehiclePlant plant(vehicle, sim::IntegratorOptions{});
    auvlos::Vec6<double> eta = auvlos::Vec6<double>::Zero();
    eta[2] = 50.0;
    REQUIRE(plant.setState(eta, auvlos::Vec6<double>::Zero()) == sim::PlantStatus::kOk);
    sim::ActuatorCommand full;
    full.rpm = vehicle.params.rpm_limit;
    const sim::Current head{current_mps, kPi};  // flowing south, against a vehicle heading north
    for (int k = 0; k < 6000; ++k) {
      if (plant.step(full, head, 0.05) != sim::PlantStatus::kOk) {
        FAIL("the plant refused a step at " << current_mps << " m/s of current");
      }
    }
    return plant.nu()[0];
  };
  double lo = 0.0;
  double hi = 3.0;
  REQUIRE(drift(hi) < 0.0);
  while (hi - lo > 1e-4) {
    const double mid = 0.5 * (lo + hi);
    (drift(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST_CASE("a head current stronger than the vehicle ends as divergence within two progress windows",
          "[auvsim][outcome]") {
  // The REMUS 100 with its propeller limited to 500 rpm: in still water it makes U_s (0.83 m/s),
  // held still by a current its bollard thrust gives U_max (about 1.35 m/s; the advance-speed
  // quirk above). A current of 1.2 U_max against the leg carries it backwards whatever it does.
  // It starts on the leg (captured at t = 0), so the progress check applies: x_e - |e| must gain
  // min_progress_mps x progress_time_s = 0.05 x 60 = 3 m within each 60 s window. The start's
  // 0.8 m/s over ground fades within seconds against a relative flow of more than 2.4 m/s, so
  // the vehicle gains at most once, early, and never again once it moves backwards: the monitor
  // fires one window after that, between 60 s and 120 s, behind the first waypoint (the final
  // error is more than the 300 m leg).
  sim::VehicleConfig vehicle;
  vehicle.params.rpm_limit = 500.0;
  const double still_water_mps = sim::measureSteadySpeed(vehicle, 500.0).speed_mps;
  const double fastest_mps = fastestThroughWater_mps(vehicle);
  INFO("still water " << still_water_mps << " m/s, fastest through the water " << fastest_mps << " m/s");
  REQUIRE(fastest_mps > still_water_mps);  // the bollard thrust is the larger one
  const double current_mps = 1.2 * fastest_mps;
  const Flown f = fly("head_current", "vehicle: {rpm_limit: 500}\n"
                                      "initial: {position_ned_m: [0, 0, 10], heading_deg: 0, speed_mps: 0.8}\n"
                                      "waypoints: [[0, 0, 10], [300, 0, 10]]\n"
                                      "speed_mps: 0.8\n"
                                      "current: {speed_mps: " + std::to_string(current_mps) +
                                      ", direction_deg: 180}\n"
                                      "sim: {t_max_s: 900, dt_s: 0.05}\n");
  checkFailed(f, "divergence");
  CHECK(f.summary.at("sim_time_s").get<double>() > 60.0);
  CHECK(f.summary.at("sim_time_s").get<double>() <= 120.0);
  CHECK(f.summary.at("final_position_error_m").get<double>() > 300.0);
  CHECK(f.summary.at("waypoints_reached") == 0);
}

TEST_CASE("a cross current stronger than the vehicle ends as divergence once the track error has grown",
          "[auvsim][outcome]") {
  // The same vehicle and current, across the leg (flowing east, the leg north): to hold the
  // leg the vehicle would need a speed through the water of at least the current's, 1.2 U_max,
  // so it is swept east at no less than 0.2 U_max = 0.27 m/s (and no faster than the current
  // plus its own U_max). |e| passes the 25 m limit (guidance.monitor.max_track_error_m) within
  // 25 / 0.27 = 93 s, and not having decreased 30 s later (track_error_time_s) is divergence;
  // the progress check may fire first (60 s). So: between 25 / (2.2 U_max) + 30 = 38 s and
  // 93 + 30 = 123 s, with the cross-track error past the 25 m limit.
  sim::VehicleConfig vehicle;
  vehicle.params.rpm_limit = 500.0;
  const double fastest_mps = fastestThroughWater_mps(vehicle);
  const Flown f = fly("cross_current", "vehicle: {rpm_limit: 500}\n"
                                       "initial: {position_ned_m: [0, 0, 10], heading_deg: 0, speed_mps: 0.8}\n"
                                       "waypoints: [[0, 0, 10], [300, 0, 10]]\n"
                                       "speed_mps: 0.8\n"
                                       "current: {speed_mps: " + std::to_string(1.2 * fastest_mps) +
                                       ", direction_deg: 90}\n"
                                       "sim: {t_max_s: 900, dt_s: 0.05}\n");
  checkFailed(f, "divergence");
  const double t = f.summary.at("sim_time_s").get<double>();
  CHECK(t > 25.0 / (2.2 * fastest_mps) + 30.0);
  CHECK(t < 25.0 / (0.2 * fastest_mps) + 30.0);
  CHECK(f.summary.at("cross_track_max_m").get<double>() > 25.0);
}

TEST_CASE("a lightly trimmed vehicle told to dive vertically stops at the plant's pitch limit",
          "[auvsim][outcome]") {
  // The REMUS 100 (m = 31.0 kg, W = 304 N) with its centre of gravity 5 mm below the centre of
  // buoyancy (vehicle.cg_z_m): the restoring pitch moment W z_g sin(theta) is at most 1.5 N m,
  // less than its stern planes give at full deflection and 1.3 m/s (the pair's lift
  // rho A CL_ds delta U^2 = 1026 x 0.00665 x 0.7 x 0.262 x 1.69 = 2.1 N at L/2 = 0.8 m behind
  // the centre: 1.7 N m), so nothing holds the pitch back (with the default 20 mm, the same
  // fins hold it below asin(1.7 / 6.1) = 16 deg). A leg that drops 195 m over 5 m with a pitch
  // command limit of 89.9 deg (guidance.max_pitch_deg) asks for 88.5 deg nose down, and the
  // plant stops at its Euler-angle limit, |theta| = 85 deg (kPitchSingularLimitRad): exit 1,
  // plant_singularity. The pitch reference turns at most 5 deg/s
  // (control.pitch.reference.rate_limit_deg_s), so the limit is met no earlier than 85 / 5 = 17 s,
  // and within 10 s of the ramp's end (the pitch loop settles in about 5 s); the last logged
  // state is the last one the plant accepted, within a tick (at most 0.02 s x 10 deg/s) of it.
  const Flown f = fly("singularity", "vehicle: {cg_z_m: 0.005}\n"
                                     "initial: {position_ned_m: [0, 0, 5], heading_deg: 0, speed_mps: 1.3}\n"
                                     "waypoints: [[0, 0, 5], [5, 0, 200]]\n"
                                     "guidance: {max_pitch_deg: 89.9}\n"
                                     "sim: {t_max_s: 300, log_rate_hz: 50}\n");
  checkFailed(f, "plant_singularity");
  const double t = f.summary.at("sim_time_s").get<double>();
  CHECK(t >= 85.0 / 5.00192);
  CHECK(t < 85.0 / 5.00192 + 10.0);
  const double theta_deg = lastValue(f.log, "theta_rad") / kDegToRad;
  CHECK(theta_deg > -85.0);
  CHECK(theta_deg < -84.8);
  // The default trim holds the same vehicle on the same leg far from the limit: no singularity.
  const Flown trimmed = fly("trimmed", "initial: {position_ned_m: [0, 0, 5], heading_deg: 0, speed_mps: 1.3}\n"
                                       "waypoints: [[0, 0, 5], [5, 0, 200]]\n"
                                       "guidance: {max_pitch_deg: 89.9}\n"
                                       "sim: {t_max_s: 40}\n");
  CHECK(trimmed.summary.at("status") != "plant_singularity");
}

TEST_CASE("a propeller lag faster than RK4 can integrate at the control period ends as plant_non_finite",
          "[auvsim][outcome]") {
  // The torpedo with a 10 ms propeller lag (vehicle.torpedo.propeller_time_constant_s), flown
  // at sim.dt_s = 0.05 s: one RK4 step of h = 0.05 s on the lag's mode lambda = -1/T multiplies
  // its error by R(h lambda) = 1 + z + z^2/2 + z^3/6 + z^4/24 at z = -5: 13.708 (RK4 is stable
  // only for h < 2.785 T = 0.028 s). The torpedo's rpm state is not clipped (the published
  // model's, reproduced), so the error e grows without bound. Within a step the last stage's
  // derivative is lambda e (1 + z (1 + z/2 (1 + z/2))) = -100 x -22.75 e = 2275 e [rpm/s], the
  // first value to leave the double range (1.8e308): after k = (log10 1.8e308 - log10 2275 -
  // log10 e_0) / log10 13.708 steps, 265 to 268 for a first error e_0 of 10 to 10^4 rpm (it
  // starts as the first rpm command, about 780 rpm), i.e. 13.2 to 13.4 s: the plant refuses the
  // step, exit 1, plant_non_finite.
  const std::string yaml = "vehicle: {model: torpedo, torpedo: {propeller_time_constant_s: 0.01}}\n"
                           "initial: {position_ned_m: [0, 0, 10], heading_deg: 0, speed_mps: 1.3}\n"
                           "waypoints: [[0, 0, 10], [300, 0, 10]]\n"
                           "sim: {t_max_s: 400, dt_s: 0.05}\n";
  const Flown f = fly("non_finite", yaml);
  checkFailed(f, "plant_non_finite");
  const double z = -5.0;
  const double r = 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0;
  const double t = f.summary.at("sim_time_s").get<double>();
  const auto steps_to_overflow = [&](double e0_rpm) {
    return (std::log10(std::numeric_limits<double>::max()) - std::log10(2275.0) - std::log10(e0_rpm)) / std::log10(r);
  };
  INFO("R = " << r << ", t = " << t << " s");
  CHECK(t >= 0.05 * std::floor(steps_to_overflow(1e4)));
  CHECK(t <= 0.05 * std::ceil(steps_to_overflow(10.0)));
  // Within RK4's bound (h = 0.005 s < 0.028 s) the same vehicle flies on past that time.
  const Flown fine = fly("non_finite_fine", yaml, {"--set", "sim.dt_s=0.005", "--set", "sim.t_max_s=20"});
  CHECK(fine.summary.at("status") == "time_limit");
}

TEST_CASE("a plan that cannot be made ends as planner_failed before the vehicle moves", "[auvsim][outcome]") {
  // Two plans without an obstacle, each along a straight streamline of 1 m steps (planner.step_m)
  // from the start to a goal on the same depth:
  // - 400 m away: it needs 400 - 2 = 398 steps to come within planner.goal_tolerance_m, and may
  //   take 100 (planner.max_steps);
  // - 20 km away: cut into waypoints at most planner.waypoint_spacing_m = 40 m apart it needs
  //   500 legs, and the simulator holds 256 waypoints (kSimMaxWaypoints, 255 legs); its step
  //   budget (100000) is not what stops it.
  // Either way there is no plan to fly, so nothing moves: no simulated time, no path, and the
  // final error is the whole distance from the start to the goal.
  const auto [goal_m, max_steps] = GENERATE(table<double, int>({{400.0, 100}, {20000.0, 100000}}));
  CAPTURE(goal_m);
  const Flown f = fly("planner", "initial: {position_ned_m: [0, 0, 10], speed_mps: 1.3}\n"
                                 "planner: {goal_ned_m: [" + std::to_string(goal_m) + ", 0, 10], max_steps: " +
                                 std::to_string(max_steps) + "}\n"
                                 "sim: {t_max_s: 900}\n");
  checkFailed(f, "planner_failed");
  CHECK(f.summary.at("sim_time_s") == 0.0);
  CHECK(f.summary.at("path_length_m") == 0.0);
  CHECK(f.summary.at("final_position_error_m") == goal_m);
}

// plant_integrator_failed: the plant reports it when Boost.Odeint's dopri5 gives up, which it
// does only after 500 consecutive rejected steps. Each rejection shrinks the step by at most a
// factor 5 (its step adjuster), and only while the error estimate stays above the tolerance,
// which with the run's tolerances (1e-10) and sub-steps (at most kMaxPlantStep_s = 0.05 s) falls
// below it within a few rejections for every state the models reach; even driven on (an
// estimate that stays infinite), the step underflows to zero after 463 rejections, and a zero
// step is accepted. No accepted scenario reaches it, so it has no test through auvsim; the
// status is kept for the plant's own callers (BasicPlant::step).
