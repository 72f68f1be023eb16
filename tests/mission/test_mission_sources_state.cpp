// Tests for include/auvlos/mission/mission.hpp: vector-field missions, the navigation check in
// the tick, what state survives a retune or a replan, and that no work is done that was not
// asked for (the DARE solver is entered only with the LQR heading law: counted, not timed).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "auvlos/mission/mission.hpp"
#include "autopilot/kinematic_vehicle.hpp"

using auvlos::Status;

namespace {

template <class T>
using TestMission = auvlos::Mission<T, 8>;

template <class T>
auvlos::WaypointPath<T, 8> straightLeg(T east_m) {
  auvlos::WaypointPath<T, 8> path;
  REQUIRE(path.add(auvlos::Vec3<T>(0, east_m, 5)) == Status::kOk);
  REQUIRE(path.add(auvlos::Vec3<T>(400, east_m, 5)) == Status::kOk);
  return path;
}

/// A mission on the default parameters flying `path` from the origin at 1.3 m/s.
template <class T>
void startOn(TestMission<T>& m, const auvlos::WaypointPath<T, 8>& path) {
  REQUIRE(m.setParams({}) == Status::kOk);
  REQUIRE(m.setPath(path) == Status::kOk);
}

template <class T>
bool sameCommand(const auvlos::ActuatorCommand<T>& a, const auvlos::ActuatorCommand<T>& b) {
  return a.rudder_rad == b.rudder_rad && a.stern_plane_rad == b.stern_plane_rad && a.rpm == b.rpm &&
         a.pitch_cmd_rad == b.pitch_cmd_rad;
}

}  // namespace

TEMPLATE_TEST_CASE("a line-field mission converges onto the line and finishes after its length", "[mission][field]",
                   float, double) {
  using T = TestType;
  TestMission<T> m;
  REQUIRE(m.setParams({}) == Status::kOk);
  // Line through (0, 50) heading north at 10 m depth; the vehicle starts 50 m to port of it.
  REQUIRE(m.setLine(auvlos::Vec3<T>(0, 50, 10), T(0), T(400)) == Status::kOk);
  test_vehicle::Vehicle<T> v;
  v.nav.pos_ned = auvlos::Vec3<T>(0, 0, 5);
  v.nav.surge_mps = T(1.3);
  const T dt = T(0.05);
  auvlos::MissionOutput<T> out;
  int ticks = 0;
  // 400 m at about 1.3 m/s is about 310 s; allow 450 s.
  for (; ticks < 9000 && !out.guidance.finished; ++ticks) {
    out = m.update(v.nav, dt);
    REQUIRE(isValid(out.status));
    REQUIRE(out.source == auvlos::PathSourceKind::kLineField);
    REQUIRE(out.reference.depth_m == T(10));
    v.step(out.command, dt);
  }
  REQUIRE(out.guidance.finished);
  CHECK(out.status == Status::kFinished);
  CHECK(m.fieldDistanceFlown() >= T(400));
  CHECK(m.fieldDistanceFlown() < T(402));  // one tick's travel past the length at most
  // Nelson's line field converges exponentially once inside its transition region (1/k = 20 m);
  // with rate about U k chi_inf 2/pi = 0.043 1/s the 20 m have decayed to centimetres long
  // before the end: what is left is the heading loop's lag, well under a metre.
  CHECK(std::fabs(out.guidance.cross_track_m) < T(1));
  CHECK(std::fabs(out.guidance.vertical_track_m) < T(0.5));
  CHECK(std::fabs(out.guidance.cross_track_m - (v.nav.pos_ned.y() - T(50))) < T(1e-3));  // > 0 to starboard (east)
}

TEMPLATE_TEST_CASE("an orbit-field mission settles on its circle", "[mission][field]", float, double) {
  using T = TestType;
  TestMission<T> m;
  auvlos::MissionParams<T> p;
  p.orbit.gain = T(4);
  p.control.heading_smc.reference.natural_frequency_radps = T(1);
  REQUIRE(m.setParams(p) == Status::kOk);
  REQUIRE(m.setOrbit(auvlos::Vec3<T>(0, 0, 8), T(80), auvlos::OrbitDirection::kClockwise, T(800)) == Status::kOk);
  test_vehicle::Vehicle<T> v;
  v.nav.pos_ned = auvlos::Vec3<T>(0, -110, 8);
  v.nav.surge_mps = T(1.3);
  const T dt = T(0.05);
  auvlos::MissionOutput<T> out;
  for (int i = 0; i < 16000 && !out.guidance.finished; ++i) {
    out = m.update(v.nav, dt);
    REQUIRE(isValid(out.status));
    v.step(out.command, dt);
  }
  REQUIRE(out.guidance.finished);
  // On the circle the course turns at U / rho; a heading reference model of natural frequency
  // w lags that ramp by 2 U / (w rho), which the field corrects at k e / rho: the vehicle
  // settles e = 2 U / (w k) = 2 * 1.3 / (1 * 4) = 0.65 m outside. Allow twice that.
  const T radius_error = std::hypot(v.nav.pos_ned.x(), v.nav.pos_ned.y()) - T(80);
  CHECK(std::fabs(radius_error) < T(1.3));
  CHECK(std::fabs(out.guidance.cross_track_m - radius_error) < T(0.1));
}

TEMPLATE_TEST_CASE("the mission's navigation check holds dead-reckons and reports in the output",
                   "[mission][navigation]", float, double) {
  using T = TestType;
  TestMission<T> m;
  startOn(m, straightLeg(T(0)));
  auvlos::NavState<T> nav;
  nav.pos_ned = auvlos::Vec3<T>(0, 0, 5);
  nav.surge_mps = T(1.3);
  const T dt = T(0.1);
  auvlos::MissionOutput<T> good;
  for (int i = 0; i < 20; ++i) {
    nav.pos_ned.x() += T(0.13);  // 1.3 m/s north
    good = m.update(nav, dt);
    REQUIRE(good.navigation.health == auvlos::NavHealth::kOk);
  }
  // A NaN sample: nothing advances, the last command is held, the output says why.
  auvlos::NavState<T> bad = nav;
  bad.yaw_rate_radps = std::numeric_limits<T>::quiet_NaN();
  const auto held = m.update(bad, dt);
  CHECK(held.status == Status::kNonFiniteInput);
  CHECK(held.navigation.health == auvlos::NavHealth::kNonFinite);
  CHECK(held.navigation.action == auvlos::NavAction::kHold);
  CHECK(sameCommand(held.command, good.command));
  // A frozen position while the vehicle moves: dead-reckoned at once, reported stale once the
  // fix is older than stale_time_s (1 s by default).
  auvlos::MissionOutput<T> frozen;
  for (int i = 0; i < 15; ++i) {
    frozen = m.update(nav, dt);
    REQUIRE(frozen.navigation.action == auvlos::NavAction::kDeadReckon);
  }
  CHECK(frozen.navigation.health == auvlos::NavHealth::kStale);
  // The guidance saw the dead-reckoned position: 1.3 m/s north on top of the last fix for the
  // 15 frozen ticks and the held one before them, whose 0.1 s the next tick carried over.
  CHECK(std::fabs(frozen.navigation.nav.pos_ned.x() - (nav.pos_ned.x() + T(16) * T(0.13))) < T(1e-3));
  CHECK(std::fabs(frozen.navigation.fix_age_s - T(1.6)) < T(1e-4));
  CHECK(std::fabs(frozen.guidance.along_track_m - frozen.navigation.nav.pos_ned.x()) < T(1e-3));
}

TEMPLATE_TEST_CASE("a retune keeps the controller states and a replan keeps or resets them as asked",
                   "[mission][state]", float, double) {
  using T = TestType;
  test_vehicle::Vehicle<T> v;
  v.nav.pos_ned = auvlos::Vec3<T>(0, -20, 5);
  v.nav.surge_mps = T(1.0);  // slower than asked: the speed integrator winds up
  TestMission<T> a;
  startOn(a, straightLeg(T(0)));
  const T dt = T(0.05);
  for (int i = 0; i < 400; ++i) {
    v.step(a.update(v.nav, dt).command, dt);
  }
  const TestMission<T> twin = a;
  // One tick of a retuned copy of the twin and one of the untouched twin, on the same sample.
  const auto retunedAndTwin = [&](auto&& retune) {
    TestMission<T> b = twin;
    auvlos::MissionParams<T> p = b.params();
    retune(p);
    REQUIRE(b.setParams(p) == Status::kOk);
    TestMission<T> c = twin;
    const auvlos::MissionOutput<T> ob = b.update(v.nav, dt);
    return std::make_pair(ob, c.update(v.nav, dt));
  };

  SECTION("retuning with the same parameters changes nothing") {
    TestMission<T> b = twin;
    REQUIRE(b.setParams(b.params()) == Status::kOk);
    TestMission<T> c = twin;
    for (int i = 0; i < 50; ++i) {
      REQUIRE(sameCommand(b.update(v.nav, dt).command, c.update(v.nav, dt).command));
    }
  }
  SECTION("a new speed gain acts on the kept integrator; the other loops carry on untouched") {
    const auto [ob, oc] = retunedAndTwin([](auvlos::MissionParams<T>& p) { p.control.speed.kp_rpm_per_mps *= T(2); });
    CHECK(ob.command.rudder_rad == oc.command.rudder_rad);
    CHECK(ob.command.stern_plane_rad == oc.command.stern_plane_rad);
    // n = ff + kp e + ki I with the same I: doubling kp adds exactly kp e once more.
    const T e = ob.reference.speed_mps - v.nav.surge_mps;
    CHECK(std::fabs((ob.command.rpm - oc.command.rpm) - twin.params().control.speed.kp_rpm_per_mps * e) < T(1e-2));
  }
  SECTION("changing the heading law restarts the heading loop only") {
    const auto [ob, oc] =
        retunedAndTwin([](auvlos::MissionParams<T>& p) { p.control.heading_law = auvlos::HeadingLaw::kLqr; });
    CHECK(ob.command.rpm == oc.command.rpm);
    CHECK(ob.command.stern_plane_rad == oc.command.stern_plane_rad);
    CHECK(ob.command.rudder_rad != oc.command.rudder_rad);
  }
  SECTION("a replan with kResetControl flies like a new mission, with kKeepControl it does not") {
    TestMission<T> reset = twin;
    TestMission<T> keep = twin;
    TestMission<T> fresh;
    const auto path = straightLeg(T(30));
    REQUIRE(reset.setPath(path, auvlos::Replan::kResetControl) == Status::kOk);
    REQUIRE(keep.setPath(path, auvlos::Replan::kKeepControl) == Status::kOk);
    startOn(fresh, path);
    CHECK(sameCommand(keep.lastOutput().command, twin.lastOutput().command));  // held until the next tick
    for (int i = 0; i < 20; ++i) {
      const auto o_reset = reset.update(v.nav, dt);
      const auto o_fresh = fresh.update(v.nav, dt);
      REQUIRE(sameCommand(o_reset.command, o_fresh.command));
      REQUIRE(o_reset.guidance.segment == 0);
    }
    // The kept speed integrator (the vehicle is slow) pushes the propeller harder.
    CHECK(keep.update(v.nav, dt).command.rpm > fresh.update(v.nav, dt).command.rpm);
  }
}

TEMPLATE_TEST_CASE("the DARE is solved only when the LQR heading law is chosen and designed", "[mission][work]",
                   float, double) {
  using T = TestType;
  static_assert(std::is_nothrow_default_constructible<TestMission<T>>::value, "a Mission is made without work");
  int& solves = auvlos::detail::dare_solves;
  const int before = solves;
  TestMission<T> m;  // constructing does nothing
  CHECK(solves == before);
  startOn(m, straightLeg(T(0)));  // SMC heading: validation only
  CHECK(solves == before);
  test_vehicle::Vehicle<T> v;
  v.nav.surge_mps = T(1.3);
  for (int i = 0; i < 200; ++i) {
    v.step(m.update(v.nav, T(0.05)).command, T(0.05));
  }
  CHECK(TestMission<T>::validate(m.params()) == Status::kOk);
  CHECK(solves == before);  // ticks and a pure validate run no design

  auvlos::MissionParams<T> lqr = m.params();
  lqr.control.heading_law = auvlos::HeadingLaw::kLqr;
  CHECK(TestMission<T>::validate(lqr) == Status::kOk);
  CHECK(solves == before);
  TestMission<T> designed = m;
  REQUIRE(designed.setParams(lqr) == Status::kOk);
  CHECK(solves == before + 1);  // one design, not one per controller copy

  // The gain designed offline and given directly flies the same, without a solve.
  const auvlos::LqrHeadingDesign<T> offline = auvlos::designLqrHeading(lqr.control.heading_lqr);
  REQUIRE(offline.status == Status::kOk);
  CHECK(solves == before + 2);
  auvlos::MissionParams<T> given = lqr;
  given.control.heading_lqr.gain_source = auvlos::LqrGainSource::kGiven;
  given.control.heading_lqr.gain = offline.gain;
  TestMission<T> handed = m;
  REQUIRE(handed.setParams(given) == Status::kOk);
  CHECK(solves == before + 2);
  for (int i = 0; i < 100; ++i) {
    REQUIRE(sameCommand(designed.update(v.nav, T(0.05)).command, handed.update(v.nav, T(0.05)).command));
  }
}

TEMPLATE_TEST_CASE("field and path setters refuse bad input and change nothing", "[mission][bad-input]", float,
                   double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  TestMission<T> m;
  CHECK(m.setLine(auvlos::Vec3<T>(0, 0, 5), T(0), T(100)) == Status::kNotInitialized);
  startOn(m, straightLeg(T(0)));
  CHECK(m.setLine(auvlos::Vec3<T>(0, 0, 5), T(0), T(0)) == Status::kInvalidParameter);
  CHECK(m.setLine(auvlos::Vec3<T>(0, nan, 5), T(0), T(100)) == Status::kNonFiniteInput);
  CHECK(m.setOrbit(auvlos::Vec3<T>(0, 0, 5), T(-1), auvlos::OrbitDirection::kClockwise, T(100)) ==
        Status::kInvalidParameter);
  CHECK(m.setOrbit(auvlos::Vec3<T>(0, 0, 5), T(50), auvlos::OrbitDirection::kClockwise, nan) ==
        Status::kNonFiniteInput);
  CHECK(m.source() == auvlos::PathSourceKind::kWaypoints);  // still on the waypoint path
  auvlos::MissionParams<T> bad;
  bad.navigation.max_speed_mps = T(0);
  CHECK(m.setParams(bad) == Status::kInvalidParameter);
  bad = {};
  bad.line.gain_per_m = nan;
  CHECK(m.setParams(bad) == Status::kNonFiniteInput);
  auvlos::NavState<T> nav;
  nav.surge_mps = T(1.3);
  CHECK(m.update(nav, nan).status == Status::kNonFiniteInput);
  CHECK(m.update(nav, T(0.05)).status == Status::kOk);
}

TEMPLATE_TEST_CASE("a field error too large to square is held, never output as infinity", "[mission][field][bad-input]",
                   float, double) {
  using T = TestType;
  // V_e = 1/2 e^2 overflows once |e| > sqrt(2 max) ~ 1.8e19 m (float) or 1.3e154 m (double):
  // a line 1e30 m (float) / 1e160 m (double) away is finite to set but not to fly.
  const T far = std::is_same_v<T, float> ? T(1e30) : T(1e160);
  TestMission<T> m;
  REQUIRE(m.setParams({}) == Status::kOk);
  REQUIRE(m.setLine(auvlos::Vec3<T>(0, 0, 10), T(0), T(400)) == Status::kOk);
  auvlos::NavState<T> nav;
  nav.pos_ned = auvlos::Vec3<T>(0, 5, 10);
  nav.surge_mps = T(1.3);
  const auvlos::MissionOutput<T> flying = m.update(nav, T(0.1));
  REQUIRE(flying.status == Status::kOk);

  for (const auvlos::Vec3<T>& origin : {auvlos::Vec3<T>(0, far, 10), auvlos::Vec3<T>(0, 0, -far)}) {
    REQUIRE(m.setLine(origin, T(0), T(400), auvlos::Replan::kKeepControl) == Status::kOk);
    const auvlos::MissionOutput<T> out = m.update(nav, T(0.1));
    CHECK(out.status == Status::kNonFiniteInput);
    CHECK(std::isfinite(out.guidance.lyapunov));
    CHECK(std::isfinite(out.guidance.cross_track_m));
    CHECK(sameCommand(out.command, flying.command));  // the vehicle keeps its last command
    CHECK(m.fieldDistanceFlown() == T(0));              // nothing advanced on the new line
  }
  REQUIRE(m.setLine(auvlos::Vec3<T>(0, 0, 10), T(0), T(400), auvlos::Replan::kKeepControl) == Status::kOk);
  CHECK(m.update(nav, T(0.1)).status == Status::kOk);  // flies again on a line it can square
}

TEMPLATE_TEST_CASE("a field mission of the shortest positive length finishes with a finite fraction", "[mission][field][bad-input]",
                   float, double) {
  using T = TestType;
  // The length is accepted (> 0); the first step flown finishes it, and flown / length would
  // be 0.13 m / denorm_min = inf: the fraction of a finished field mission is 1.
  TestMission<T> m;
  REQUIRE(m.setParams({}) == Status::kOk);
  const T tiny = std::numeric_limits<T>::denorm_min();
  REQUIRE(m.setLine(auvlos::Vec3<T>(0, 0, 10), T(0), tiny) == Status::kOk);
  auvlos::NavState<T> nav;
  nav.pos_ned = auvlos::Vec3<T>(0, 2, 10);
  nav.surge_mps = T(1.3);
  REQUIRE(isValid(m.update(nav, T(0.1)).status));
  nav.pos_ned.x() += T(0.13);
  const auvlos::MissionOutput<T> out = m.update(nav, T(0.1));
  CHECK(out.status == Status::kFinished);
  CHECK(out.guidance.finished);
  CHECK(out.guidance.along_track_fraction == T(1));
}

TEMPLATE_TEST_CASE("pitch constants whose restoring term overflows are refused at set-up", "[mission][bad-input]",
                   float, double) {
  using T = TestType;
  // T_theta and omega_theta^2 are each finite, their product is not: the pitch SMC's restoring
  // disturbance -T w^2 sin(theta) would be non-finite in the tick and its NaN would reach the
  // loop's integrator (found by fuzz_guidance_tick). Refused by setParams; nothing changes.
  const T big = T(2) * std::sqrt(std::numeric_limits<T>::max());
  TestMission<T> m;
  REQUIRE(m.setParams({}) == Status::kOk);
  REQUIRE(m.setPath(straightLeg(T(0))) == Status::kOk);
  auvlos::MissionParams<T> extreme;
  extreme.control.pitch.pitch_time_constant_s = big;
  extreme.control.pitch.restoring_1ps2 = big;
  CHECK(auvlos::Autopilot<T>::validate(extreme.control) == Status::kInvalidParameter);
  CHECK(m.setParams(extreme) == Status::kInvalidParameter);
  CHECK(m.params().control.pitch.restoring_1ps2 == auvlos::MissionParams<T>{}.control.pitch.restoring_1ps2);
  extreme.control.pitch.restoring_1ps2 = T(1);  // each alone is accepted
  CHECK(m.setParams(extreme) == Status::kOk);
  auvlos::NavState<T> nav;
  nav.pos_ned = auvlos::Vec3<T>(0, 1, 5);
  nav.pitch_rad = T(0.05);
  nav.surge_mps = T(1.3);
  const auvlos::MissionOutput<T> out = m.update(nav, T(0.1));
  CHECK(std::isfinite(out.command.stern_plane_rad));
}
