// Tests for include/auvlos/guidance/los_laws.hpp, projection.hpp, switching.hpp, monitor.hpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "auvlos/guidance/los_laws.hpp"
#include "auvlos/guidance/monitor.hpp"
#include "auvlos/guidance/projection.hpp"
#include "auvlos/guidance/switching.hpp"
#include "guidance_support.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

using guidance_test::kPiD;

TEMPLATE_TEST_CASE("plain LOS turns to port of a starboard offset and pitches up below the path", "[guidance][laws]",
                   float, double) {
  using T = TestType;
  // y_e = Delta: the look-ahead point is 45 degrees to port.
  const T c_h = auvlos::plainLosAngle(T(10), T(10));
  CHECK_THAT(double(auvlos::headingCommand(T(0), c_h)), WithinAbs(-kPiD / 4, 1e-6));
  CHECK_THAT(double(auvlos::headingCommand(T(1), c_h)), WithinAbs(1.0 - kPiD / 4, 1e-6));
  // z_e = Delta below a level path: 45 degrees nose up (limit 60 degrees).
  const T c_v = auvlos::plainLosAngle(T(10), T(10));
  CHECK_THAT(double(auvlos::pitchCommand(T(0), c_v, auvlos::degToRad(T(60)))), WithinAbs(kPiD / 4, 1e-6));
  // The pitch limit applies.
  CHECK_THAT(double(auvlos::pitchCommand(T(0), c_v, auvlos::degToRad(T(30)))), WithinAbs(kPiD / 6, 1e-6));
  CHECK_THAT(double(auvlos::pitchCommand(T(0), -c_v, auvlos::degToRad(T(30)))), WithinAbs(-kPiD / 6, 1e-6));
}

TEMPLATE_TEST_CASE("the coupled vertical look-ahead grows with the cross-track error", "[guidance][laws]", float,
                   double) {
  using T = TestType;
  CHECK_THAT(double(auvlos::verticalLookahead(auvlos::VerticalMode::kCoupled, T(10), T(10))),
             WithinRel(std::sqrt(200.0), 1e-6));
  CHECK_THAT(double(auvlos::verticalLookahead(auvlos::VerticalMode::kDecoupled, T(10), T(10))),
             WithinRel(10.0, 1e-6));
  // seed eq. (10b): z_e = sqrt(200) with y_e = Delta_v = 10 gives 45 degrees.
  const T d = auvlos::verticalLookahead(auvlos::VerticalMode::kCoupled, T(10), T(10));
  CHECK_THAT(double(auvlos::plainLosAngle(std::sqrt(T(200)), d)), WithinAbs(kPiD / 4, 1e-6));
}

TEMPLATE_TEST_CASE("integral and adaptive LOS match their formulas on hand-worked numbers", "[guidance][laws]", float,
                   double) {
  using T = TestType;
  // ILOS: y_e = 2, y_int = 4, kappa = 0.5, Delta = 10 -> atan(4/10), rate 10*2/(100+16).
  CHECK_THAT(double(auvlos::integralLosAngle(T(2), T(4), T(10), T(0.5))), WithinAbs(std::atan(0.4), 1e-6));
  CHECK_THAT(double(auvlos::integralLosRate(T(2), T(4), T(10), T(0.5))), WithinRel(20.0 / 116.0, 1e-5));
  // ALOS: c_hat = 0.1, y_e = Delta = 10 -> 0.1 + pi/4; rate gamma * 100 / sqrt(200).
  CHECK_THAT(double(auvlos::adaptiveLosAngle(T(10), T(0.1), T(10))), WithinAbs(0.1 + kPiD / 4, 1e-6));
  CHECK_THAT(double(auvlos::adaptiveLosRate(T(10), T(10), T(0.02))), WithinRel(0.02 * 100.0 / std::sqrt(200.0), 1e-5));

  // One axis step: command from the current state, state advances by dt * rate.
  auvlos::LosAxisLaw<T> law;
  law.law = auvlos::LosLaw::kIntegral;
  law.integral_gain = T(0.5);
  auvlos::LosAxisState<T> s;
  s.integral_s = T(4);
  CHECK_THAT(double(auvlos::axisCorrection(law, s, T(2), T(10))), WithinAbs(std::atan(0.4), 1e-6));
  const auto next = auvlos::advanceAxis(law, s, T(2), T(10), T(0.1));
  CHECK_THAT(double(next.integral_s), WithinRel(4.0 + 0.1 * 20.0 / 116.0, 1e-6));
  law.law = auvlos::LosLaw::kPlain;
  CHECK(auvlos::advanceAxis(law, s, T(2), T(10), T(0.1)).integral_s == s.integral_s);
}

TEMPLATE_TEST_CASE("the heading command is invariant under a 2 pi shift of the path azimuth", "[guidance][laws]",
                   float, double) {
  using T = TestType;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> a(-3.0, 3.0);
  std::uniform_real_distribution<double> e(-50.0, 50.0);
  const T two_pi = T(2) * auvlos::kPi<T>;
  for (int i = 0; i < 2000; ++i) {
    const T az = T(a(rng));
    const T c = auvlos::plainLosAngle(T(e(rng)), T(10));
    const T base = auvlos::headingCommand(az, c);
    for (const T shift : {two_pi, -two_pi}) {
      const T shifted = auvlos::headingCommand(az + shift, c);
      // Same direction; values equal except where the wrap lands on the -pi/+pi seam.
      REQUIRE_THAT(double(std::abs(auvlos::ssa(shifted - base))), WithinAbs(0.0, 1e-5));
    }
  }
}

TEMPLATE_TEST_CASE("the smooth projection leaves inward and interior rates alone and stops at the bound",
                   "[guidance][projection]", float, double) {
  using T = TestType;
  const T m = T(1);
  const T eps = T(0.1);
  // Interior |theta| <= M / sqrt(1 + eps): unchanged.
  CHECK(auvlos::smoothProjection(T(0.9), T(2), m, eps) == T(2));
  // Inward rates: unchanged everywhere, even at the bound.
  CHECK(auvlos::smoothProjection(T(1), T(-2), m, eps) == T(-2));
  CHECK(auvlos::smoothProjection(T(-1), T(2), m, eps) == T(2));
  // On the bound, an outward rate is cancelled.
  CHECK_THAT(double(auvlos::smoothProjection(T(1), T(2), m, eps)), WithinAbs(0.0, 1e-6));
  CHECK_THAT(double(auvlos::smoothProjection(T(-1), T(-2), m, eps)), WithinAbs(0.0, 1e-6));
  // In the band: f(0.98) = (1.1 * 0.9604 - 1) / 0.1 = 0.5644, rate scaled by 1 - f.
  CHECK_THAT(double(auvlos::smoothProjection(T(0.98), T(2), m, eps)), WithinAbs(2.0 * (1.0 - 0.5644), 1e-5));
}

TEST_CASE("the smooth projection is continuous in the estimate", "[guidance][projection]") {
  // Lipschitz: a small change of theta gives a proportionally small change of the rate
  // (freezing the estimate at a threshold would jump by the whole rate).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> th(-1.2, 1.2);
  for (int i = 0; i < 10000; ++i) {
    const double t = th(rng);
    const double a = auvlos::smoothProjection(t, 1.0, 1.0, 0.1);
    const double b = auvlos::smoothProjection(t + 1e-6, 1.0, 1.0, 0.1);
    REQUIRE(std::abs(a - b) <= 1e-6 * 2.0 * 1.1 * 1.2 / 0.1 + 1e-12);
  }
}

TEMPLATE_TEST_CASE("a projected estimate approaches its bound without crossing it", "[guidance][projection]", float,
                   double) {
  using T = TestType;
  // Small steps, no clamp: the projection alone keeps the bound.
  T theta = T(0);
  for (int i = 0; i < 20000; ++i) {
    theta += T(0.001) * auvlos::smoothProjection(theta, T(1), T(0.5), T(0.1));
    REQUIRE(theta <= T(0.5) * (T(1) + T(1e-6)));
  }
  // It does not freeze where the band starts: it goes well beyond M / sqrt(1.1) = 0.4767.
  CHECK(theta > T(0.495));
  // Huge Euler steps: the step helper still never leaves [-M, M].
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> rate(-100.0, 100.0);
  T est = T(0);
  for (int i = 0; i < 5000; ++i) {
    est = auvlos::projectedEulerStep(est, T(rate(rng)), T(0.5), T(0.3), T(0.1));
    REQUIRE(std::abs(est) <= T(0.3));
  }
}

TEMPLATE_TEST_CASE("each switching rule decides as hand-worked geometry says", "[guidance][switching]", float,
                   double) {
  using T = TestType;
  using auvlos::SwitchRule;
  const auvlos::Vec3<T> next(T(100), T(0), T(0));
  const T len = T(100);
  const T r = T(10);
  auto decide = [&](SwitchRule rule, double x, double y) {
    const auvlos::Vec3<T> p(T(x), T(y), T(0));
    return auvlos::shouldSwitch(rule, p.x() / len, p.x(), len, p, next, r);
  };
  CHECK_FALSE(decide(SwitchRule::kAlongTrackFraction, 95, 0));
  CHECK(decide(SwitchRule::kAlongTrackFraction, 100, 3));
  CHECK(decide(SwitchRule::kAlongTrackDistance, 91, 20));   // 9 m left along track
  CHECK_FALSE(decide(SwitchRule::kAlongTrackDistance, 89, 0));
  CHECK(decide(SwitchRule::kAcceptanceSphere, 91, 0));      // 9 m from the waypoint
  CHECK_FALSE(decide(SwitchRule::kAcceptanceSphere, 91, 20));  // 21.9 m away
  // The end plane always switches, however far off the waypoint.
  CHECK(decide(SwitchRule::kAcceptanceSphere, 101, 50));
  CHECK(decide(SwitchRule::kAlongTrackDistance, 101, 50));
}

TEMPLATE_TEST_CASE("the monitor helpers compute V_e and its windows", "[guidance][monitor]", float, double) {
  using T = TestType;
  CHECK_THAT(double(auvlos::lyapunovValue(T(3), T(4))), WithinAbs(12.5, 1e-6));
  auvlos::DivergenceLimits<T> lim;
  lim.max_track_error_m = T(10);
  lim.track_error_time_s = T(5);
  // Captured at once (|e| = 2 m), then |e| grows past 10 m and keeps growing: flagged 5 s on.
  auto t = auvlos::monitorStep(lim, auvlos::DivergenceTimers<T>{}, true, false, T(0), T(2), T(1));
  CHECK(t.phase == auvlos::MonitorPhase::kTracking);
  for (int i = 1; i <= 20; ++i) {
    t = auvlos::monitorStep(lim, t, false, false, T(i), T(2 + i), T(1));  // |e| = 3 .. 22 m
    CHECK(auvlos::trackErrorFlag(lim, t, T(2 + i)) == (i >= 9 + 5));     // above 10 m from i = 9
  }
  // Large but falling: never flagged.
  t = auvlos::monitorStep(lim, auvlos::DivergenceTimers<T>{}, true, false, T(0), T(2), T(1));
  t = auvlos::monitorStep(lim, t, false, false, T(0), T(40), T(1));  // a jump past the limit
  for (int i = 1; i <= 20; ++i) {
    t = auvlos::monitorStep(lim, t, false, false, T(i), T(40 - i), T(1));
    CHECK_FALSE(auvlos::trackErrorFlag(lim, t, T(40 - i)));
  }
}