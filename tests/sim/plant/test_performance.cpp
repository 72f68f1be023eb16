// Tests of the open-loop manoeuvring trials (include/auvlos/sim/plant/performance.hpp): the
// steady speed at the propeller limit (the top of the scenarios' speed range) and the steady
// turn at full rudder (the turning radius of turn anticipation, docs/simulator.md).
#include <cmath>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "auvlos/sim/plant/performance.hpp"
#include "auvlos/sim/scenario/scenario.hpp"

namespace {

using auvlos::sim::VehicleConfig;
using auvlos::sim::measureFullRudderTurn;
using auvlos::sim::measureSteadySpeed;
using auvlos::sim::rpmForSteadySpeed;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

constexpr double kRadToDeg = 180.0 / 3.141592653589793;

}  // namespace

TEST_CASE("the steady speed at the rpm limit is the published one and above the speed range", "[plant][performance]") {
  const VehicleConfig remus;
  const auto top = measureSteadySpeed(remus, 1.0e6);  // clipped to the limit
  CHECK(top.rpm == remus.params.rpm_limit);
  // The reference remus100 model's published steady speed at 1525 rpm is 2.554 m/s (the table
  // of test_plant.cpp).
  CHECK_THAT(top.speed_mps, WithinRel(2.554, 0.005));
  // Every speed command the loader accepts can be held with the propeller off its limit.
  CHECK(top.speed_mps > auvlos::sim::kMaxSpeedCommand_mps);
}

TEST_CASE("the rpm of a steady speed inverts the published table", "[plant][performance]") {
  const VehicleConfig model;  // the REMUS 100
  // Published: 777 rpm gives 1.2996 m/s, 1200 rpm 2.009 m/s (reference remus100 model).
  CHECK_THAT(rpmForSteadySpeed(model, 1.2996), WithinRel(777.0, 0.005));
  CHECK_THAT(rpmForSteadySpeed(model, 2.009), WithinRel(1200.0, 0.005));
  CHECK_THROWS_AS(rpmForSteadySpeed(model, 3.0), std::invalid_argument);
  CHECK_THROWS_AS(rpmForSteadySpeed(model, 0.0), std::invalid_argument);
}

TEST_CASE("full rudder turns the REMUS 100 at about 3.4 deg/s on a 22 m radius", "[plant][performance]") {
  const VehicleConfig model;  // the REMUS 100
  const auto turn = measureFullRudderTurn(model, 1.3);
  INFO("rate " << turn.yaw_rate_radps * kRadToDeg << " deg/s, radius " << turn.radius_m << " m, speed "
               << turn.speed_mps << " m/s");
  // Starboard rudder turns to starboard (remus100.hpp signs).
  CHECK(turn.yaw_rate_radps > 0.0);
  // The turn costs speed: the rudder's drag and the cross-flow drag of the yawing hull.
  CHECK(turn.speed_mps < 1.3);
  CHECK(turn.speed_mps > 0.8 * 1.3);
  // Bounded by the linear Nomoto model of the heading autopilot, r = K delta (K = 0.25 1/s,
  // heading_smc.hpp): the quadratic cross-flow drag only slows a turn, so the full-rudder rate
  // lies below K x 15 deg = 3.75 deg/s, and within 15 % of it (the fin force is linear in delta).
  const double nomoto_rate_degps = 0.25 * 15.0;
  CHECK(turn.yaw_rate_radps * kRadToDeg < nomoto_rate_degps);
  CHECK(turn.yaw_rate_radps * kRadToDeg > 0.85 * nomoto_rate_degps);
  CHECK_THAT(turn.radius_m, WithinRel(turn.speed_mps / turn.yaw_rate_radps, 1e-12));
}

TEST_CASE("the full-rudder radius hardly depends on the speed", "[plant][performance]") {
  // Fin, hull and cross-flow forces all scale with U^2 and the turning rate with U, so
  // R = U / r would not depend on U but for the linear damping: the yaw damping N_r r
  // (T_yaw = 1 s, remus100.hpp) does not fade with speed, so it slows the turn more at low
  // speed. The radius shrinks as the speed grows, by less than 15 % from 1.3 to 2 m/s.
  const VehicleConfig model;  // the REMUS 100
  const double r13 = measureFullRudderTurn(model, 1.3).radius_m;
  const double r20 = measureFullRudderTurn(model, 2.0).radius_m;
  INFO("radius at 1.3 m/s " << r13 << " m, at 2 m/s " << r20 << " m");
  CHECK(r20 < r13);
  CHECK(r20 > 0.85 * r13);
}
