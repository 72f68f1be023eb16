// Tests for include/auvlos/mission/mission.hpp: the whole guidance-and-control tick flown
// on waypoints, and its response to bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "auvlos/mission/mission.hpp"
#include "autopilot/kinematic_vehicle.hpp"

using auvlos::Status;

namespace {

template <class T>
auvlos::WaypointPath<T, 8> threeLegs() {
  // Three consecutive legs, a turn to starboard, a dive, a turn to port.
  auvlos::WaypointPath<T, 8> path;
  REQUIRE(path.add(auvlos::Vec3<T>(0, 0, 5)) == Status::kOk);
  REQUIRE(path.add(auvlos::Vec3<T>(150, 0, 5)) == Status::kOk);
  REQUIRE(path.add(auvlos::Vec3<T>(250, 120, 15)) == Status::kOk);
  REQUIRE(path.add(auvlos::Vec3<T>(400, 120, 15), T(1.0)) == Status::kOk);
  return path;
}

}  // namespace

TEMPLATE_TEST_CASE("the mission flies a mismatched vehicle through every waypoint", "[mission]",
                   float, double) {
  using T = TestType;
  auvlos::Mission<T, 8> follower;
  auvlos::MissionParams<T> p;
  p.guidance.lookahead_h_m = T(15);
  p.guidance.lookahead_v_m = T(15);
  REQUIRE(follower.setParams(p) == Status::kOk);
  REQUIRE(follower.setPath(threeLegs<T>()) == Status::kOk);

  test_vehicle::Vehicle<T> v;
  v.nav.pos_ned = auvlos::Vec3<T>(0, -20, 5);  // start 20 m to port of the first leg
  v.nav.surge_mps = T(1.3);
  const T dt = T(0.05);
  std::size_t last_segment = 0;
  T worst_late_cross_track = T(0);
  bool finished = false;
  for (int i = 0; i < 20000 && !finished; ++i) {  // at most 1000 s
    const auvlos::MissionOutput<T> out = follower.update(v.nav, dt);
    REQUIRE(isValid(out.status));
    REQUIRE(out.guidance.segment >= last_segment);
    REQUIRE(out.guidance.segment <= last_segment + 1);  // never skips a waypoint
    last_segment = out.guidance.segment;
    finished = out.guidance.finished;
    // The last leg carries its own speed: the speed command follows it.
    if (out.guidance.segment == 2) {
      REQUIRE(out.reference.speed_mps == T(1.0));
      if (out.guidance.along_track_fraction > T(0.5)) {
        worst_late_cross_track = std::max(worst_late_cross_track, T(std::fabs(out.guidance.cross_track_m)));
      }
    }
    v.step(out.command, dt);
  }
  CHECK(finished);
  CHECK(last_segment == 2);
  CHECK(worst_late_cross_track < T(1.0));
  CHECK((v.nav.pos_ned - auvlos::Vec3<T>(400, 120, 15)).norm() < T(3));
}

TEMPLATE_TEST_CASE("depth hold in the mission tracks the leg's depth profile", "[mission][depth]",
                   float, double) {
  using T = TestType;
  auvlos::Mission<T, 8> follower;
  auvlos::MissionParams<T> p;
  p.control.vertical = auvlos::VerticalControl::kDepth;
  REQUIRE(follower.setParams(p) == Status::kOk);
  auvlos::WaypointPath<T, 8> path;
  REQUIRE(path.add(auvlos::Vec3<T>(0, 0, 0)) == Status::kOk);
  REQUIRE(path.add(auvlos::Vec3<T>(100, 0, 20)) == Status::kOk);
  REQUIRE(follower.setPath(path) == Status::kOk);
  auvlos::NavState<T> nav;
  // p* = (26 * 100 + 0 * 20) / (100^2 + 20^2) = 0.25: a quarter along the leg, depth 5 m.
  nav.pos_ned = auvlos::Vec3<T>(26, 0, 0);
  const auto out = follower.update(nav, T(0.05));
  REQUIRE(out.status == Status::kOk);
  CHECK(std::fabs(out.reference.depth_m - T(5)) < T(1e-4));
  CHECK(out.command.pitch_cmd_rad < T(0));  // too shallow: nose down
  // A position 66 m away 0.05 s later is a navigation jump: the check dead-reckons instead.
  nav.pos_ned = auvlos::Vec3<T>(-40, 0, 3);
  const auto jumped = follower.update(nav, T(0.05));
  CHECK(jumped.navigation.health == auvlos::NavHealth::kJump);
  CHECK(std::fabs(jumped.reference.depth_m - T(5)) < T(1e-2));
  follower.reset();  // a fresh start accepts any first fix: before the leg, clamped to its start depth
  CHECK(follower.update(nav, T(0.05)).reference.depth_m == T(0));
}

TEMPLATE_TEST_CASE("the mission reports bad input and holds a finite command", "[mission][bad-input]",
                   float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  auvlos::Mission<T, 8> follower;
  auvlos::NavState<T> nav;
  nav.surge_mps = T(1.3);
  CHECK(follower.update(nav, T(0.05)).status == Status::kNotInitialized);  // no parameters yet
  CHECK(follower.setPath(threeLegs<T>()) == Status::kNotInitialized);       // parameters come first
  REQUIRE(follower.setParams({}) == Status::kOk);
  CHECK(follower.update(nav, T(0.05)).status == Status::kNotInitialized);
  REQUIRE(follower.setPath(threeLegs<T>()) == Status::kOk);

  const auto good = follower.update(nav, T(0.05));
  REQUIRE(good.status == Status::kOk);
  auvlos::NavState<T> bad = nav;
  bad.pos_ned.x() = nan;
  const auto held = follower.update(bad, T(0.05));
  CHECK(held.status == Status::kNonFiniteInput);
  CHECK(held.command.rudder_rad == good.command.rudder_rad);
  CHECK(held.guidance.heading_rad == good.guidance.heading_rad);
  CHECK(std::isfinite(held.command.rpm));
  CHECK(follower.update(nav, T(-1)).status == Status::kInvalidParameter);
  bad = nav;
  bad.heading_rad = std::numeric_limits<T>::infinity();
  CHECK(follower.update(bad, T(0.05)).status == Status::kNonFiniteInput);

  auvlos::MissionParams<T> invalid;
  invalid.guidance.lookahead_h_m = T(0);
  CHECK(follower.setParams(invalid) == Status::kInvalidParameter);
  invalid = {};
  invalid.control.pitch.stern_plane_limit_rad = T(-1);
  CHECK(follower.setParams(invalid) == Status::kInvalidParameter);
  CHECK(follower.update(nav, T(0.05)).status == Status::kOk);  // still flying on the old set
}

TEMPLATE_TEST_CASE("the mission's tick equals its stages' checked updates chained by hand", "[mission][stages]",
                   float, double) {
  // The Mission calls its stages without repeating their input checks (updatePrechecked, down
  // to the SMC and speed loops); that must be the same arithmetic as their public, checked
  // updates: here the navigation check, LOS and the autopilot's SMC pitch path (heading SMC,
  // pitch SMC, speed loop) chained by hand.
  using T = TestType;
  auvlos::MissionParams<T> p;
  p.guidance.lookahead_h_m = T(15);
  p.guidance.lookahead_v_m = T(15);
  p.guidance.horizontal.law = auvlos::LosLaw::kAdaptive;
  p.guidance.vertical.law = auvlos::LosLaw::kIntegral;
  auvlos::Mission<T, 8> mission;
  REQUIRE(mission.setParams(p) == Status::kOk);
  REQUIRE(mission.setPath(threeLegs<T>()) == Status::kOk);
  auvlos::NavMonitor<T> nav_check;
  auvlos::LosGuidance<T, 8> los;
  auvlos::HeadingSmc<T> heading;
  auvlos::PitchSmc<T> pitch;
  auvlos::SpeedController<T> speed;
  REQUIRE(nav_check.setParams(p.navigation) == Status::kOk);
  REQUIRE(los.setParams(p.guidance) == Status::kOk);
  REQUIRE(los.setPath(threeLegs<T>()) == Status::kOk);
  REQUIRE(p.control.heading_law == auvlos::HeadingLaw::kSmc);
  REQUIRE(p.control.vertical == auvlos::VerticalControl::kPitch);
  REQUIRE(heading.setParams(p.control.heading_smc) == Status::kOk);
  REQUIRE(pitch.setParams(p.control.pitch) == Status::kOk);
  REQUIRE(speed.setParams(p.control.speed) == Status::kOk);

  test_vehicle::Vehicle<T> v;
  v.nav.pos_ned = auvlos::Vec3<T>(0, -20, 5);
  v.nav.surge_mps = T(1.3);
  const T dt = T(0.05);
  auvlos::NavState<T> frozen = v.nav;
  int compared = 0;
  for (int i = 0; i < 8000; ++i) {
    // Every 500 ticks the position freezes for 30 ticks: the navigation check dead-reckons.
    auvlos::NavState<T> sample = v.nav;
    if (i % 500 >= 470) {
      sample.pos_ned = frozen.pos_ned;
    } else {
      frozen = v.nav;
    }
    const auvlos::MissionOutput<T> out = mission.update(sample, dt);
    const auvlos::NavCheck<T> check = nav_check.update(sample, dt);
    const auvlos::LosOutput<T> g = los.update(check.nav.pos_ned, dt);
    const auvlos::NavState<T>& n = check.nav;
    const auto h = heading.update(g.heading_rad, n.heading_rad, n.yaw_rate_radps, dt);
    const auto q = pitch.update(g.pitch_rad, n.pitch_rad, n.pitch_rate_radps, dt);
    const auto u = speed.update(g.speed_mps, n.surge_mps, dt);
    REQUIRE(out.navigation.action == check.action);
    REQUIRE(out.navigation.nav.pos_ned == check.nav.pos_ned);
    REQUIRE(out.guidance.heading_rad == g.heading_rad);
    REQUIRE(out.guidance.pitch_rad == g.pitch_rad);
    REQUIRE(out.guidance.lyapunov_rate == g.lyapunov_rate);
    REQUIRE(out.guidance.beta_hat_rad == g.beta_hat_rad);
    REQUIRE(out.guidance.integral_v_s == g.integral_v_s);
    REQUIRE(out.guidance.segment == g.segment);
    REQUIRE(out.guidance.status == g.status);
    REQUIRE(out.command.rudder_rad == h.rudder_rad);
    REQUIRE(out.command.stern_plane_rad == q.stern_plane_rad);
    REQUIRE(out.command.rpm == u.rpm);
    REQUIRE(out.command.rudder_saturated == h.saturated);
    REQUIRE(out.command.status == Status::kOk);
    ++compared;
    if (g.finished) {
      break;
    }
    v.step(out.command, dt);
  }
  CHECK(compared > 1000);
}
