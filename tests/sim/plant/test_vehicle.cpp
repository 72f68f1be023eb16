// Tests of the run-time vehicle (vehicle.hpp): the allocation path from the autopilot's
// generalised command to each vehicle's actuators, the actuator readout, and the published
// steady-state figures of the torpedo flown through it (the Python Vehicle Simulator's;
// docs/simulator.md, "Measured figures").
#include <cmath>
#include <cstdio>

#include <catch2/catch.hpp>

#include "auvlos/sim/plant/vehicle.hpp"

namespace {

using auvlos::Vec6;
using auvlos::sim::ActuatorCommand;
using auvlos::sim::ActuatorReadout;
using auvlos::sim::Current;
using auvlos::sim::IntegratorOptions;
using auvlos::sim::PlantStatus;
using auvlos::sim::VehicleConfig;
using auvlos::sim::VehicleModel;
using auvlos::sim::VehiclePlant;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

constexpr double kPi = 3.141592653589793;
constexpr double kDegToRad = kPi / 180.0;

VehicleConfig configOf(VehicleModel model, double length_m = 1.6, double diameter_m = 0.19) {
  VehicleConfig c;
  c.model = model;
  c.params.length_m = length_m;
  c.params.diameter_m = diameter_m;
  c.torpedo.hull.length_m = length_m;
  c.torpedo.hull.diameter_m = diameter_m;
  return c;
}

/// Steady state after `duration_s` at a constant generalised command from rest at 30 m depth.
struct Steady {
  double speed_mps;     ///< U = |[u, v, w]|
  double yaw_rate_dps;  ///< r [deg/s]
  double radius_m;      ///< horizontal speed / ψ̇ [m] (inf without a turn)
  double roll_deg;      ///< φ [deg]
};

Steady fly(const VehicleConfig& config, const ActuatorCommand& cmd, double duration_s = 300.0) {
  VehiclePlant plant(config, IntegratorOptions{});
  Vec6<double> eta = Vec6<double>::Zero();
  eta(2) = 30.0;
  REQUIRE(plant.setState(eta, Vec6<double>::Zero()) == PlantStatus::kOk);
  const int steps = static_cast<int>(std::lround(duration_s / 0.02));
  for (int k = 0; k < steps; ++k) {
    REQUIRE(plant.step(cmd, Current{}, 0.02) == PlantStatus::kOk);
  }
  const Vec6<double>& nu = plant.nu();
  const Vec6<double>& e = plant.eta();
  // ψ̇ = (sin φ q + cos φ r) / cos θ; horizontal speed from the body velocity rotated to NED.
  const double psi_dot = (std::sin(e(3)) * nu(4) + std::cos(e(3)) * nu(5)) / std::cos(e(4));
  const double ct = std::cos(e(4));
  const double st = std::sin(e(4));
  const double sp = std::sin(e(3));
  const double cp = std::cos(e(3));
  const double vx = ct * nu(0) + sp * st * nu(1) + cp * st * nu(2);  // in the yawed frame
  const double vy = cp * nu(1) - sp * nu(2);
  return {nu.head<3>().norm(), nu(5) / kDegToRad, std::hypot(vx, vy) / std::abs(psi_dot), e(3) / kDegToRad};
}

/// The actuators after `steps` steps of 0.02 s at a constant command, from 1.3 m/s level.
ActuatorReadout held(const VehicleConfig& config, const ActuatorCommand& cmd, int steps) {
  VehiclePlant plant(config, IntegratorOptions{});
  CHECK(plant.model() == config.model);
  Vec6<double> nu = Vec6<double>::Zero();
  nu(0) = 1.3;
  REQUIRE(plant.setState(Vec6<double>::Zero(), nu) == PlantStatus::kOk);
  for (int k = 0; k < steps; ++k) {
    REQUIRE(plant.step(cmd, Current{}, 0.02) == PlantStatus::kOk);
  }
  return plant.actuators(cmd);
}

}  // namespace

TEST_CASE("the REMUS 100's fins read out as the pairs of the per-fin convention", "[plant][vehicle]") {
  const ActuatorReadout a = held(configOf(VehicleModel::kRemus100), ActuatorCommand{0.1, -0.05, 800.0}, 50);
  CHECK(a.rudder_rad > 0.08);  // 1 s = 10 lags of 0.1 s towards 0.1 rad
  CHECK(a.fin_rad[0] == a.rudder_rad);
  CHECK(a.fin_rad[1] == -a.rudder_rad);
  CHECK(a.fin_rad[2] == -a.stern_plane_rad);
  CHECK(a.fin_rad[3] == a.stern_plane_rad);
  CHECK(a.fin_cmd_rad[0] == 0.1);
  CHECK(a.fin_cmd_rad[3] == -0.05);
}

TEST_CASE("the torpedo's fins follow the allocation and read back as the generalised deflections",
          "[plant][vehicle]") {
  const ActuatorCommand cmd{0.1, -0.05, 800.0};
  const ActuatorReadout a = held(configOf(VehicleModel::kTorpedo), cmd, 250);
  // 5 s = 50 lags: every fin at its allocated command (δ_r, −δ_r, −δ_s, δ_s).
  const double want[4] = {0.1, -0.1, 0.05, -0.05};
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK_THAT(a.fin_rad[k], WithinAbs(want[k], 1e-12));
    CHECK(a.fin_cmd_rad[k] == want[k]);
  }
  CHECK_THAT(a.rudder_rad, WithinAbs(0.1, 1e-12));
  CHECK_THAT(a.stern_plane_rad, WithinAbs(-0.05, 1e-12));
  CHECK_THAT(a.rpm, WithinRel(800.0, 1e-12));  // 50 lags of T_n = 0.1 s
  // A 45° tail (X tail) realises the same generalised deflections through all four fins.
  VehicleConfig x_tail = configOf(VehicleModel::kTorpedo);
  for (auto& fin : x_tail.torpedo.fins) {
    fin.mount_angle_rad += 45.0 * kDegToRad;
  }
  const ActuatorReadout x = held(x_tail, cmd, 250);
  CHECK_THAT(x.rudder_rad, WithinAbs(0.1, 1e-12));
  CHECK_THAT(x.stern_plane_rad, WithinAbs(-0.05, 1e-12));
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(std::abs(x.fin_rad[k]) > 0.035);  // every fin works on both axes: (0.1 -+ 0.05) / sqrt 2
  }
}

TEST_CASE("the torpedo's steady surge speed is the published one", "[plant][vehicle]") {
  // The Python Vehicle Simulator's published torpedo: 777 rpm -> 1.2997 m/s, 1525 rpm -> 2.554 m/s
  // with the fins at zero (50 Hz Euler there, RK4 here: the steady state does not depend on the
  // integrator).
  CHECK_THAT(fly(configOf(VehicleModel::kTorpedo), ActuatorCommand{0.0, 0.0, 777.0}).speed_mps, WithinAbs(1.2997, 5e-4));
  CHECK_THAT(fly(configOf(VehicleModel::kTorpedo), ActuatorCommand{0.0, 0.0, 1525.0}).speed_mps, WithinAbs(2.554, 5e-3));
}

TEST_CASE("the torpedo's full-rudder turn is the published one", "[plant][vehicle]") {
  // The Python Vehicle Simulator's published torpedo: fins 1 and 2 at +15 and -15 deg
  // (delta_r = 15 deg), 777 rpm: U = 1.291 m/s, r = 3.40 deg/s, radius 21.7 m, phi = 0.71 deg;
  // to starboard (r > 0).
  const Steady t = fly(configOf(VehicleModel::kTorpedo), ActuatorCommand{15.0 * kDegToRad, 0.0, 777.0});
  CHECK_THAT(t.speed_mps, WithinAbs(1.291, 0.005));
  CHECK_THAT(t.yaw_rate_dps, WithinAbs(3.40, 0.02));
  CHECK_THAT(t.radius_m, WithinAbs(21.7, 0.2));
  CHECK_THAT(t.roll_deg, WithinAbs(0.71, 0.03));
  // REMUS 100 turns slightly slower at the same rudder (its fin drag): 3.35 deg/s.
  const Steady r = fly(configOf(VehicleModel::kRemus100), ActuatorCommand{15.0 * kDegToRad, 0.0, 777.0});
  CHECK_THAT(r.yaw_rate_dps, WithinAbs(3.35, 0.02));
  CHECK(r.yaw_rate_dps < t.yaw_rate_dps);
}

// The figures docs/simulator.md states for each vehicle (not run by ctest):
//   build/release/tests/test_sim "[.measure]"
TEST_CASE("measure: steady speed and full-rudder turn of each vehicle", "[.measure]") {
  struct Case {
    const char* name;
    VehicleConfig config;
  };
  const Case cases[] = {{"remus100", configOf(VehicleModel::kRemus100)},
                        {"torpedo", configOf(VehicleModel::kTorpedo)},
                        {"torpedo L=2.5 d=0.3", configOf(VehicleModel::kTorpedo, 2.5, 0.3)},
                        {"torpedo L=1.2 d=0.15", configOf(VehicleModel::kTorpedo, 1.2, 0.15)}};
  for (const Case& c : cases) {
    for (const double rpm : {777.0, 1000.0, 1525.0}) {
      const Steady straight = fly(c.config, ActuatorCommand{0.0, 0.0, rpm}, 600.0);
      const Steady turn = fly(c.config, ActuatorCommand{15.0 * kDegToRad, 0.0, rpm}, 600.0);
      std::printf("%-22s %6.0f rpm  straight u %.4f m/s | 15 deg rudder U %.3f m/s r %.2f deg/s radius %.1f m roll %.2f deg\n",
                  c.name, rpm, straight.speed_mps, turn.speed_mps, turn.yaw_rate_dps, turn.radius_m, turn.roll_deg);
    }
  }
  SUCCEED();
}
