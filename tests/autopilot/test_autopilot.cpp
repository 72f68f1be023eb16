// Tests for include/auvlos/autopilot/autopilot.hpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "auvlos/autopilot/autopilot.hpp"
#include "auvlos/math/angles.hpp"
#include "autopilot/kinematic_vehicle.hpp"

using auvlos::Status;
using Catch::Matchers::WithinAbs;

namespace {

template <class T>
auvlos::Autopilot<T> configured(const auvlos::AutopilotParams<T>& p = {}) {
  auvlos::Autopilot<T> ap;
  REQUIRE(ap.setParams(p) == Status::kOk);
  return ap;
}

template <class T>
auvlos::NavState<T> cruising(T heading_rad = T(0)) {
  auvlos::NavState<T> nav;
  nav.pos_ned = auvlos::Vec3<T>(0, 0, 10);
  nav.heading_rad = heading_rad;
  nav.surge_mps = T(1.3);
  return nav;
}

}  // namespace

TEMPLATE_TEST_CASE("autopilot commands follow the actuator sign conventions", "[autopilot]", float, double) {
  using T = TestType;
  auvlos::Autopilot<T> ap = configured<T>();
  auvlos::AttitudeReference<T> ref;
  ref.heading_rad = T(0.5);   // desired heading to starboard of the current one
  ref.pitch_rad = T(0.2);     // desired nose up
  ref.speed_mps = T(1.6);     // faster than now
  auvlos::ActuatorCommand<T> cmd;
  for (int i = 0; i < 50; ++i) {
    cmd = ap.update(ref, cruising<T>(), T(0.02));
  }
  REQUIRE(cmd.status == Status::kOk);
  CHECK(cmd.rudder_rad > T(0));        // turn to starboard
  CHECK(cmd.stern_plane_rad < T(0));   // nose up needs a negative stern plane
  const typename auvlos::SpeedController<T>::Params speed_defaults{};
  CHECK(cmd.rpm > T(1.6) * speed_defaults.feedforward_slope_rpm_per_mps);
  CHECK(std::fabs(cmd.rudder_rad) <= T(0.2618));
  CHECK(std::fabs(cmd.stern_plane_rad) <= T(0.2618));
  CHECK(cmd.pitch_cmd_rad == ref.pitch_rad);
}

TEMPLATE_TEST_CASE("depth hold pitches a vehicle that is too shallow nose down", "[autopilot][depth]", float, double) {
  using T = TestType;
  auvlos::AutopilotParams<T> p;
  p.vertical = auvlos::VerticalControl::kDepth;
  auvlos::Autopilot<T> ap = configured<T>(p);
  auvlos::AttitudeReference<T> ref;
  ref.depth_m = T(30);  // the vehicle is at 10 m: too shallow
  ref.speed_mps = T(1.3);
  ref.pitch_rad = T(0.3);  // ignored in depth mode
  auvlos::ActuatorCommand<T> cmd;
  for (int i = 0; i < 100; ++i) {
    cmd = ap.update(ref, cruising<T>(), T(0.02));
  }
  REQUIRE(cmd.status == Status::kOk);
  CHECK(cmd.pitch_cmd_rad < T(0));
  CHECK(cmd.pitch_cmd_rad >= -p.depth.max_pitch_rad);
  CHECK(cmd.stern_plane_rad > T(0));
}

TEMPLATE_TEST_CASE("autopilot holds its last command on bad input", "[autopilot][bad-input]", float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  auvlos::Autopilot<T> unconfigured;
  CHECK(unconfigured.update({}, cruising<T>(), T(0.02)).status == Status::kNotInitialized);

  auvlos::Autopilot<T> ap = configured<T>();
  auvlos::AttitudeReference<T> ref;
  ref.heading_rad = T(0.3);
  ref.speed_mps = T(1.3);
  const auvlos::ActuatorCommand<T> good = ap.update(ref, cruising<T>(), T(0.02));
  REQUIRE(good.status == Status::kOk);

  auvlos::NavState<T> bad = cruising<T>();
  bad.yaw_rate_radps = nan;
  auvlos::ActuatorCommand<T> held = ap.update(ref, bad, T(0.02));
  CHECK(held.status == Status::kNonFiniteInput);
  CHECK(held.rudder_rad == good.rudder_rad);
  CHECK(held.rpm == good.rpm);
  held = ap.update(ref, cruising<T>(), T(0));
  CHECK(held.status == Status::kInvalidParameter);
  CHECK(held.stern_plane_rad == good.stern_plane_rad);
  ref.speed_mps = std::numeric_limits<T>::infinity();
  CHECK(ap.update(ref, cruising<T>(), T(0.02)).status == Status::kNonFiniteInput);
}

TEMPLATE_TEST_CASE("finite input with extreme accepted gains never lets a non-finite command out",
                   "[autopilot][bad-input]", float, double) {
  using T = TestType;
  // Every gain below is finite and passes its range check, yet the speed loop's sum
  // a u_d + k_p (u_d - u) is inf + (-inf) = NaN for u_d = 2, u = 4 m/s: the autopilot must hold
  // its last command and say so (first found by fuzz_guidance_tick).
  const T big = std::numeric_limits<T>::max();
  auvlos::AutopilotParams<T> p;
  p.speed.feedforward_slope_rpm_per_mps = big;
  p.speed.kp_rpm_per_mps = big;
  auvlos::Autopilot<T> ap = configured<T>(p);
  auvlos::AttitudeReference<T> ref;
  ref.speed_mps = T(2);
  auvlos::NavState<T> nav = cruising<T>();
  nav.surge_mps = T(2);  // no speed error: a u_d alone is inf, saturated to the limit
  const auvlos::ActuatorCommand<T> good = ap.update(ref, nav, T(0.02));
  REQUIRE(good.status == Status::kOk);
  REQUIRE(std::isfinite(good.rpm));
  nav.surge_mps = T(4);
  const auvlos::ActuatorCommand<T> held = ap.update(ref, nav, T(0.02));
  CHECK(held.status == Status::kNonFiniteInput);
  CHECK(held.rpm == good.rpm);
  CHECK(held.rudder_rad == good.rudder_rad);
  CHECK(held.stern_plane_rad == good.stern_plane_rad);
}

TEST_CASE("a rejected parameter set leaves the autopilot unchanged", "[autopilot][params]") {
  auvlos::AutopilotParams<double> p;
  auvlos::Autopilot<double> a = configured<double>(p);
  auvlos::Autopilot<double> b = configured<double>(p);
  auvlos::AutopilotParams<double> bad = p;
  bad.heading_smc.lambda_radps = 2.0;  // a valid change in an early stage ...
  bad.speed.rpm_limit = -1.0;          // ... and an invalid one in the last stage
  CHECK(b.setParams(bad) == Status::kInvalidParameter);
  auvlos::AttitudeReference<double> ref;
  ref.heading_rad = 0.005;  // small enough that neither gain saturates the rudder
  ref.speed_mps = 1.3;
  for (int i = 0; i < 20; ++i) {
    const auto ca = a.update(ref, cruising<double>(), 0.02);
    const auto cb = b.update(ref, cruising<double>(), 0.02);
    REQUIRE(ca.rudder_rad == cb.rudder_rad);
  }
  bad.speed.rpm_limit = 1525.0;
  CHECK(b.setParams(bad) == Status::kOk);
  const auto ca = a.update(ref, cruising<double>(), 0.02);
  const auto cb = b.update(ref, cruising<double>(), 0.02);
  CHECK(ca.rudder_rad != cb.rudder_rad);  // the accepted change is now in effect
}

TEST_CASE("the heading law selection changes the rudder command", "[autopilot][params]") {
  auvlos::AutopilotParams<double> smc;
  auvlos::AutopilotParams<double> lqr;
  lqr.heading_law = auvlos::HeadingLaw::kLqr;
  auvlos::Autopilot<double> a = configured<double>(smc);
  auvlos::Autopilot<double> b = configured<double>(lqr);
  auvlos::AttitudeReference<double> ref;
  ref.heading_rad = 0.4;
  ref.speed_mps = 1.3;
  double differ = 0.0;
  for (int i = 0; i < 50; ++i) {
    differ += std::fabs(a.update(ref, cruising<double>(), 0.02).rudder_rad -
                        b.update(ref, cruising<double>(), 0.02).rudder_rad);
  }
  CHECK(differ > 1e-3);
}

TEMPLATE_TEST_CASE("autopilot commands stay finite and within limits for random inputs", "[autopilot][property]",
                   float, double) {
  using T = TestType;
  auvlos::AutopilotParams<T> p;
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> angle(-10.0, 10.0);
  std::uniform_real_distribution<double> small(-1.0, 1.0);
  std::uniform_real_distribution<double> speed(-3.0, 3.0);
  for (const auto law : {auvlos::HeadingLaw::kSmc, auvlos::HeadingLaw::kLqr}) {
    for (const auto vertical : {auvlos::VerticalControl::kPitch, auvlos::VerticalControl::kDepth}) {
      p.heading_law = law;
      p.vertical = vertical;
      auvlos::Autopilot<T> ap = configured<T>(p);
      for (int i = 0; i < 2000; ++i) {
        auvlos::AttitudeReference<T> ref{T(angle(rng)), T(small(rng)), T(50 * small(rng)), T(speed(rng))};
        auvlos::NavState<T> nav;
        nav.pos_ned = auvlos::Vec3<T>(T(100 * small(rng)), T(100 * small(rng)), T(50 * small(rng)));
        nav.pitch_rad = T(small(rng));
        nav.heading_rad = T(angle(rng));
        nav.surge_mps = T(speed(rng));
        nav.pitch_rate_radps = T(small(rng));
        nav.yaw_rate_radps = T(small(rng));
        const auto cmd = ap.update(ref, nav, T(0.02));
        REQUIRE(cmd.status == Status::kOk);
        REQUIRE(std::isfinite(cmd.rudder_rad));
        REQUIRE(std::isfinite(cmd.stern_plane_rad));
        REQUIRE(std::isfinite(cmd.rpm));
        REQUIRE(std::fabs(cmd.rudder_rad) <= p.heading_smc.rudder_limit_rad);
        REQUIRE(std::fabs(cmd.stern_plane_rad) <= p.pitch.stern_plane_limit_rad);
        REQUIRE(std::fabs(cmd.rpm) <= p.speed.rpm_limit);
      }
    }
  }
}

TEMPLATE_TEST_CASE("the autopilot brings a mismatched vehicle to heading depth and speed", "[autopilot][closed-loop]",
                   float, double) {
  using T = TestType;
  auvlos::AutopilotParams<T> p;
  p.vertical = auvlos::VerticalControl::kDepth;
  auvlos::Autopilot<T> ap = configured<T>(p);
  test_vehicle::Vehicle<T> v;  // K, T differ from the controller's defaults (0.25, 1.0)
  v.nav = cruising<T>();
  auvlos::AttitudeReference<T> ref;
  ref.heading_rad = T(1.5);  // about 86 deg to starboard
  ref.depth_m = T(20);
  ref.speed_mps = T(1.3);
  const T dt = T(0.05);
  for (int i = 0; i < 6000; ++i) {  // 300 s
    const auvlos::ActuatorCommand<T> cmd = ap.update(ref, v.nav, dt);
    REQUIRE(cmd.status == Status::kOk);
    v.step(cmd, dt);
  }
  CHECK_THAT(double(auvlos::ssa(v.nav.heading_rad - ref.heading_rad)), WithinAbs(0.0, 0.02));
  CHECK_THAT(double(v.nav.pos_ned.z()), WithinAbs(20.0, 0.3));
  CHECK_THAT(double(v.nav.surge_mps), WithinAbs(1.3, 0.02));
}
