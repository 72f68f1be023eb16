// NavMonitor: non-finite samples are held, still fixes are dead-reckoned and reported stale,
// jumps are rejected until a consistent track confirms them; every output stays finite.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "auvlos/nav/nav_monitor.hpp"

using auvlos::NavAction;
using auvlos::NavHealth;
using auvlos::NavMonitor;
using auvlos::NavMonitorParams;
using auvlos::NavState;
using auvlos::Status;
using Catch::Matchers::WithinAbs;

namespace {

/// A vehicle at `x` m north heading north at u m/s.
template <class T>
NavState<T> northbound(T x, T u = T(1)) {
  NavState<T> s;
  s.pos_ned = auvlos::Vec3<T>(x, T(0), T(5));
  s.surge_mps = u;
  return s;
}

template <class T>
NavMonitor<T> monitor(NavMonitorParams<T> p = {}) {
  NavMonitor<T> m;
  REQUIRE(m.setParams(p) == Status::kOk);
  return m;
}

}  // namespace

TEMPLATE_TEST_CASE("plausible fixes are used as they are", "[nav_monitor]", float, double) {
  using T = TestType;
  auto m = monitor<T>();
  for (int k = 0; k < 50; ++k) {
    const auto s = northbound<T>(T(0.1) * static_cast<T>(k));
    const auto c = m.update(s, T(0.1));
    CHECK(c.health == NavHealth::kOk);
    CHECK(c.action == NavAction::kUse);
    CHECK(c.status == Status::kOk);
    CHECK(c.nav.pos_ned == s.pos_ned);
  }
}

TEMPLATE_TEST_CASE("a non-finite sample is held with the last good state", "[nav_monitor]", float, double) {
  using T = TestType;
  auto m = monitor<T>();
  (void)m.update(northbound<T>(T(0)), T(0.1));
  (void)m.update(northbound<T>(T(0.1)), T(0.1));
  for (const T bad : {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity()}) {
    auto s = northbound<T>(T(0.2));
    s.pos_ned.y() = bad;
    const auto c = m.update(s, T(0.1));
    CHECK(c.health == NavHealth::kNonFinite);
    CHECK(c.action == NavAction::kHold);
    CHECK(c.status == Status::kNonFiniteInput);
    CHECK(auvlos::isFinite(c.nav));
    CHECK_THAT(static_cast<double>(c.nav.pos_ned.x()), WithinAbs(0.1, 1e-6));
    auto r = northbound<T>(T(0.2));
    r.yaw_rate_radps = bad;  // any field
    CHECK(m.update(r, T(0.1)).action == NavAction::kHold);
  }
  // A non-finite time step is held too; a zero one is a parameter error.
  CHECK(m.update(northbound<T>(T(0.2)), std::numeric_limits<T>::quiet_NaN()).action == NavAction::kHold);
  const auto z = m.update(northbound<T>(T(0.2)), T(0));
  CHECK(z.action == NavAction::kHold);
  CHECK(z.status == Status::kInvalidParameter);
  // The next good fix is accepted: 0.1 m in 0.3 s is well within reach.
  CHECK(m.update(northbound<T>(T(0.2)), T(0.1)).action == NavAction::kUse);
}

TEMPLATE_TEST_CASE("a still fix while moving is dead-reckoned and reported stale after the stale time", "[nav_monitor]",
                   float, double) {
  using T = TestType;
  NavMonitorParams<T> p;
  p.stale_time_s = T(0.95);  // away from a multiple of the step
  auto m = monitor<T>(p);
  (void)m.update(northbound<T>(T(10)), T(0.1));
  // The fix sticks at 10 m north while the vehicle heads east (psi = 90 deg) at 2 m/s:
  // dead reckoning moves the position 0.2 m east per 0.1 s step.
  auto stuck = northbound<T>(T(10), T(2));
  stuck.heading_rad = auvlos::kPi<T> / T(2);
  int stale = 0;
  for (int k = 1; k <= 15; ++k) {
    const auto c = m.update(stuck, T(0.1));
    CHECK(c.action == NavAction::kDeadReckon);
    CHECK_THAT(static_cast<double>(c.nav.pos_ned.y()), WithinAbs(0.2 * k, 1e-4));
    CHECK_THAT(static_cast<double>(c.nav.pos_ned.x()), WithinAbs(10.0, 1e-4));
    CHECK_THAT(static_cast<double>(c.fix_age_s), WithinAbs(0.1 * k, 1e-5));
    stale += c.health == NavHealth::kStale ? 1 : 0;
  }
  CHECK(stale == 6);  // ages 1.0 .. 1.5 s are older than 0.95 s
  // The next new fix (3 m east after 1.6 s, reach 3 * 1.6 + 2 m) is used again.
  auto fresh = stuck;
  fresh.pos_ned.y() = T(3);
  const auto c = m.update(fresh, T(0.1));
  CHECK(c.health == NavHealth::kOk);
  CHECK(c.action == NavAction::kUse);
}

TEMPLATE_TEST_CASE("a dead-reckoning step past the scalar's range is held, not fed", "[nav_monitor]", float, double) {
  using T = TestType;
  // A still fix with a finite but absurd surge (max / 2 m/s) over 4 s: the step is 2 max, past
  // the range. The tick must not be fed an infinite position (found by fuzz_guidance_tick).
  NavMonitor<T> m = monitor<T>();
  REQUIRE(m.update(northbound<T>(T(10)), T(0.1)).action == NavAction::kUse);
  const T absurd = std::numeric_limits<T>::max() / T(2);
  const auvlos::NavCheck<T> c = m.update(northbound<T>(T(10), absurd), T(4));
  CHECK(c.action == NavAction::kHold);
  CHECK(c.health == NavHealth::kNonFinite);
  CHECK(c.status == Status::kNonFiniteInput);
  CHECK(auvlos::isFinite(c.nav));
  CHECK(c.nav.pos_ned.x() == T(10));  // the last good state
  // A sane still fix afterwards is dead-reckoned from where the track was.
  const auvlos::NavCheck<T> next = m.update(northbound<T>(T(10)), T(0.1));
  CHECK(next.action == NavAction::kDeadReckon);
  CHECK_THAT(static_cast<double>(next.nav.pos_ned.x()), WithinAbs(10.1, 1e-5));
}

TEMPLATE_TEST_CASE("a still fix at rest is not stale", "[nav_monitor]", float, double) {
  using T = TestType;
  auto m = monitor<T>();
  for (int k = 0; k < 100; ++k) {
    const auto c = m.update(northbound<T>(T(3), T(0.05)), T(0.1));
    CHECK(c.health == NavHealth::kOk);
    CHECK(c.action == NavAction::kUse);
  }
}

TEMPLATE_TEST_CASE("a single outlier is rejected and the track goes on", "[nav_monitor]", float, double) {
  using T = TestType;
  auto m = monitor<T>();
  (void)m.update(northbound<T>(T(0)), T(0.1));
  (void)m.update(northbound<T>(T(0.1)), T(0.1));
  // 50 m away after 0.1 s: farther than 3 m/s * 0.1 s + 2 m.
  const auto j = m.update(northbound<T>(T(50)), T(0.1));
  CHECK(j.health == NavHealth::kJump);
  CHECK(j.action == NavAction::kDeadReckon);
  CHECK_THAT(static_cast<double>(j.nav.pos_ned.x()), WithinAbs(0.2, 1e-5));  // 0.1 m + 1 m/s * 0.1 s
  const auto back = m.update(northbound<T>(T(0.3)), T(0.1));
  CHECK(back.health == NavHealth::kOk);
  CHECK(back.action == NavAction::kUse);
}

TEMPLATE_TEST_CASE("a persistent jump is taken over after the confirming samples", "[nav_monitor]", float, double) {
  using T = TestType;
  NavMonitorParams<T> p;
  p.confirm_samples = 5;
  auto m = monitor<T>(p);
  (void)m.update(northbound<T>(T(0)), T(0.1));
  int rejected = 0;
  int k = 1;
  for (; k < 20; ++k) {
    const auto c = m.update(northbound<T>(T(30) + T(0.1) * static_cast<T>(k)), T(0.1));
    if (c.health == NavHealth::kJumpAccepted) {
      CHECK(c.action == NavAction::kUse);
      break;
    }
    CHECK(c.health == NavHealth::kJump);
    ++rejected;
  }
  CHECK(rejected == 4);  // the fifth consistent fix confirms the new track
  const auto after = m.update(northbound<T>(T(30) + T(0.1) * static_cast<T>(k + 1)), T(0.1));
  CHECK(after.health == NavHealth::kOk);
}

TEMPLATE_TEST_CASE("the monitor refuses limits out of range and keeps its own", "[nav_monitor]", float, double) {
  using T = TestType;
  NavMonitor<T> m;
  NavMonitorParams<T> p;
  p.max_speed_mps = T(0);
  CHECK(m.setParams(p) == Status::kInvalidParameter);
  p = {};
  p.stale_time_s = T(0);
  CHECK(m.setParams(p) == Status::kInvalidParameter);
  p = {};
  p.confirm_samples = 0;
  CHECK(m.setParams(p) == Status::kInvalidParameter);
  p = {};
  p.jump_margin_m = std::numeric_limits<T>::quiet_NaN();
  CHECK(m.setParams(p) == Status::kNonFiniteInput);
  CHECK(m.params().confirm_samples == NavMonitorParams<T>{}.confirm_samples);
}

TEMPLATE_TEST_CASE("random samples with faults never give a non-finite state", "[nav_monitor]", float, double) {
  using T = TestType;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto m = monitor<T>();
  T x = T(0);
  for (int k = 0; k < 5000; ++k) {
    x += T(0.13);
    auto s = northbound<T>(x, T(1.3));
    const double r = u(rng);
    if (r < 0.05) {
      s.pos_ned.z() = std::numeric_limits<T>::quiet_NaN();
    } else if (r < 0.10) {
      s.pos_ned.y() += T(40);
    } else if (r < 0.15) {
      s.heading_rad = std::numeric_limits<T>::infinity();
    }
    const auto c = m.update(s, T(0.1));
    REQUIRE(auvlos::isFinite(c.nav));
    REQUIRE(std::isfinite(c.fix_age_s));
  }
}

TEST_CASE("health and action names are the ones the simulator log documents", "[nav_monitor]") {
  CHECK(std::string(auvlos::toString(NavHealth::kOk)) == "ok");
  CHECK(std::string(auvlos::toString(NavHealth::kNonFinite)) == "non_finite");
  CHECK(std::string(auvlos::toString(NavHealth::kStale)) == "stale");
  CHECK(std::string(auvlos::toString(NavHealth::kJump)) == "jump");
  CHECK(std::string(auvlos::toString(NavHealth::kJumpAccepted)) == "jump_accepted");
  CHECK(std::string(auvlos::toString(NavAction::kUse)) == "use");
  CHECK(std::string(auvlos::toString(NavAction::kDeadReckon)) == "dead_reckon");
  CHECK(std::string(auvlos::toString(NavAction::kHold)) == "hold");
}
