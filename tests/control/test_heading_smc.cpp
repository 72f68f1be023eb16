// Tests for include/auvlos/control/heading_smc.hpp (and reference_model.hpp through it).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "auvlos/control/heading_smc.hpp"
#include "control_test_support.hpp"

using Catch::Matchers::WithinAbs;
using auvlos::Status;
using auvlos_test::uniform;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRudderLimit = 0.2618;

template <class T>
typename auvlos::HeadingSmc<T>::Output runFixed(const typename auvlos::HeadingSmc<T>::Params& p, double psi_d,
                                                double psi, double r, int steps, double dt = 0.05) {
  auvlos::HeadingSmc<T> c;
  REQUIRE(c.setParams(p) == Status::kOk);
  typename auvlos::HeadingSmc<T>::Output o;
  for (int i = 0; i < steps; ++i) {
    o = c.update(T(psi_d), T(psi), T(r), T(dt));
  }
  return o;
}
}  // namespace

TEMPLATE_TEST_CASE("heading smc turns a starboard error into a starboard rudder", "[control][heading]", float,
                   double) {
  using T = TestType;
  auvlos::HeadingSmc<T> c;
  // Desired heading 30 deg to starboard of the current one: delta_r > 0 (turn to starboard).
  auto o = c.update(T(0.5), T(0), T(0), T(0.02));
  for (int i = 0; i < 50; ++i) {
    o = c.update(T(0.5), T(0), T(0), T(0.02));
  }
  CHECK(o.status == Status::kOk);
  CHECK(o.rudder_rad > T(0));
  CHECK(o.reference.rate_radps > T(0));
  CHECK(o.heading_error_rad < T(0));  // psi - psi_ref < 0
}

TEMPLATE_TEST_CASE("heading reference takes the shorter turn across north", "[control][heading]", float, double) {
  using T = TestType;
  auvlos::HeadingSmc<T> c;
  // From 170 deg to -170 deg: 20 deg to starboard through 180, not 340 deg to port.
  typename auvlos::HeadingSmc<T>::Output o;
  for (int i = 0; i < 100; ++i) {
    o = c.update(T(-170 * kPi / 180), T(170 * kPi / 180), T(0), T(0.02));
  }
  CHECK(o.reference.rate_radps > T(0));
  CHECK(o.rudder_rad > T(0));
}

TEMPLATE_TEST_CASE("heading smc outputs stay finite and within the rudder limit over random inputs",
                   "[control][heading]", float, double) {
  using T = TestType;
  auvlos::HeadingSmc<T> c;
  for (int i = 0; i < 20000; ++i) {
    if (i % 500 == 0) {
      c.reset();
    }
    const auto o = c.update(T(uniform(-10, 10)), T(uniform(-10, 10)), T(uniform(-1, 1)), T(uniform(1e-3, 0.5)));
    REQUIRE(o.status == Status::kOk);
    REQUIRE(std::isfinite(double(o.rudder_rad)));
    REQUIRE(std::fabs(double(o.rudder_rad)) <= kRudderLimit * (1 + 1e-6));
    REQUIRE(std::isfinite(double(o.sliding_radps)));
    REQUIRE(o.reference.angle_rad >= -auvlos::kPi<T>);
    REQUIRE(o.reference.angle_rad < auvlos::kPi<T>);
  }
}

TEMPLATE_TEST_CASE("mirrored heading inputs give the mirrored rudder", "[control][heading]", float, double) {
  using T = TestType;
  auvlos::HeadingSmc<T> a;
  auvlos::HeadingSmc<T> b;
  for (int i = 0; i < 5000; ++i) {
    const double psi_d = uniform(-3, 3), psi = uniform(-3, 3), r = uniform(-0.3, 0.3), dt = uniform(0.01, 0.1);
    const auto oa = a.update(T(psi_d), T(psi), T(r), T(dt));
    const auto ob = b.update(T(-psi_d), T(-psi), T(-r), T(dt));
    REQUIRE_THAT(double(ob.rudder_rad), WithinAbs(-double(oa.rudder_rad), 1e-4));
    REQUIRE_THAT(double(ob.sliding_radps), WithinAbs(-double(oa.sliding_radps), 1e-4));
  }
}

TEMPLATE_TEST_CASE("heading smc is invariant under 2 pi shifts of heading and command", "[control][heading]", float,
                   double) {
  using T = TestType;
  auvlos::HeadingSmc<T> a;
  auvlos::HeadingSmc<T> b;
  const double tol = std::is_same<T, float>::value ? 2e-3 : 1e-9;
  for (int i = 0; i < 3000; ++i) {
    const double psi_d = uniform(-3, 3), psi = uniform(-3, 3), r = uniform(-0.3, 0.3);
    const double k1 = 2 * kPi * ((i % 3) - 1), k2 = 2 * kPi * (((i / 3) % 3) - 1);
    const auto oa = a.update(T(psi_d), T(psi), T(r), T(0.05));
    const auto ob = b.update(T(psi_d + k1), T(psi + k2), T(r), T(0.05));
    REQUIRE_THAT(double(ob.rudder_rad), WithinAbs(double(oa.rudder_rad), tol));
  }
}

TEMPLATE_TEST_CASE("every heading smc parameter changes the rudder command", "[control][heading]", float, double) {
  using T = TestType;
  using P = typename auvlos::HeadingSmc<T>::Params;
  const P base{};
  // Small, unsaturated situation: every gain and the reference frequency and damping matter.
  const auto small = [](const P& p) { return double(runFixed<T>(p, 0.05, 0.0, 0.03, 20).rudder_rad); };
  // Large turn: the reference rate and acceleration limits matter (seen before saturation).
  const auto large = [](const P& p) { return double(runFixed<T>(p, 1.5, 0.0, 0.0, 60).unsaturated_rudder_rad); };
  const double s0 = small(base), l0 = large(base);
  REQUIRE(std::fabs(s0) < 0.2);
  const auto differs = [](double a, double b) { return std::fabs(a - b) > 1e-5; };
  P p = base; p.nomoto_gain_1ps *= T(1.5); CHECK(differs(small(p), s0));
  p = base; p.nomoto_time_constant_s *= T(1.5); CHECK(differs(small(p), s0));
  p = base; p.lambda_radps *= T(1.5); CHECK(differs(small(p), s0));
  p = base; p.damping_gain *= T(1.5); CHECK(differs(small(p), s0));
  p = base; p.switching_gain_radps *= T(1.5); CHECK(differs(small(p), s0));
  p = base; p.boundary_layer_radps *= T(1.5); CHECK(differs(small(p), s0));
  p = base; p.boundary_layer = auvlos::BoundaryLayer::kTanh; CHECK(differs(small(p), s0));
  p = base; p.reference.natural_frequency_radps *= T(1.5); CHECK(differs(small(p), s0));
  p = base; p.reference.damping_ratio *= T(1.5); CHECK(differs(small(p), s0));
  p = base; p.reference.rate_limit_radps *= T(0.5); CHECK(differs(large(p), l0));
  p = base; p.reference.accel_limit_radps2 *= T(0.5); CHECK(differs(large(p), l0));
  // The rudder limit: a saturated command (fast swing to starboard, r = 1 rad/s) moves with it.
  p = base;
  const double sat0 = double(runFixed<T>(p, 0.0, 0.0, 1.0, 1).rudder_rad);
  CHECK_THAT(sat0, WithinAbs(-kRudderLimit, 1e-6));
  p.rudder_limit_rad = T(0.1);
  CHECK_THAT(double(runFixed<T>(p, 0.0, 0.0, 1.0, 1).rudder_rad), WithinAbs(-0.1, 1e-6));
}

TEMPLATE_TEST_CASE("heading smc integral stays bounded in a long saturation and unwinds at once", "[control][heading]",
                   float, double) {
  using T = TestType;
  auvlos::HeadingSmc<T> c;
  // Vehicle stuck at psi = 0 while 1 rad is commanded for 10 minutes: rudder saturated to starboard.
  typename auvlos::HeadingSmc<T>::Output o;
  for (int i = 0; i < 30000; ++i) {
    o = c.update(T(1), T(0), T(0), T(0.02));
  }
  CHECK(o.saturated);
  CHECK_THAT(double(o.rudder_rad), WithinAbs(kRudderLimit, 1e-6));
  const auto g = auvlos::HeadingSmc<T>::toGains(c.params());
  const double bound = kRudderLimit / double(auvlos::nomotoSmcIntegralSensitivity(g));
  CHECK(std::fabs(double(o.heading_error_integral_rad_s)) <= bound * (1 + 1e-5));
  // A naive integral would hold 600 s * 1 rad; the frozen one holds almost nothing.
  CHECK(std::fabs(double(o.heading_error_integral_rad_s)) < 1.0);
  // The error reverses (the vehicle is now 1 rad past the reference): the rudder leaves
  // saturation and reverses within one second.
  bool reversed = false;
  for (int i = 0; i < 50 && !reversed; ++i) {
    o = c.update(T(1), T(2), T(0), T(0.02));
    reversed = o.rudder_rad < T(0);
  }
  CHECK(reversed);
}

TEMPLATE_TEST_CASE("heading smc rejects bad input with a status and holds its command", "[control][heading]", float,
                   double) {
  using T = TestType;
  auvlos::HeadingSmc<T> c;
  const auto good = c.update(T(0.3), T(0), T(0.01), T(0.02));
  REQUIRE(good.status == Status::kOk);
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  const auto check_held = [&](const typename auvlos::HeadingSmc<T>::Output& o, Status s) {
    CHECK(o.status == s);
    CHECK(o.rudder_rad == good.rudder_rad);
    CHECK(std::isfinite(double(o.rudder_rad)));
  };
  check_held(c.update(nan, T(0), T(0), T(0.02)), Status::kNonFiniteInput);
  check_held(c.update(T(0.3), inf, T(0), T(0.02)), Status::kNonFiniteInput);
  check_held(c.update(T(0.3), T(0), -inf, T(0.02)), Status::kNonFiniteInput);
  check_held(c.update(T(0.3), T(0), T(0), nan), Status::kNonFiniteInput);
  check_held(c.update(T(0.3), T(0), T(0), T(0)), Status::kInvalidParameter);
  check_held(c.update(T(0.3), T(0), T(0), T(-0.02)), Status::kInvalidParameter);
  // A bad command on the very first call holds a zero rudder.
  auvlos::HeadingSmc<T> fresh;
  const auto first = fresh.update(nan, T(0), T(0), T(0.02));
  CHECK(first.status == Status::kNonFiniteInput);
  CHECK(first.rudder_rad == T(0));
}

TEMPLATE_TEST_CASE("heading smc rejects invalid parameters and keeps the old ones", "[control][heading]", float,
                   double) {
  using T = TestType;
  using P = typename auvlos::HeadingSmc<T>::Params;
  auvlos::HeadingSmc<T> c;
  const P base{};
  const T nan = std::numeric_limits<T>::quiet_NaN();
  P p = base; p.nomoto_gain_1ps = T(0); CHECK(c.setParams(p) == Status::kInvalidParameter);
  p = base; p.nomoto_time_constant_s = T(-1); CHECK(c.setParams(p) == Status::kInvalidParameter);
  p = base; p.lambda_radps = nan; CHECK(c.setParams(p) == Status::kInvalidParameter);
  p = base; p.damping_gain = T(-1); CHECK(c.setParams(p) == Status::kInvalidParameter);
  p = base; p.switching_gain_radps = T(-1); CHECK(c.setParams(p) == Status::kInvalidParameter);
  p = base; p.boundary_layer_radps = T(0); CHECK(c.setParams(p) == Status::kInvalidParameter);
  p = base; p.rudder_limit_rad = T(0); CHECK(c.setParams(p) == Status::kInvalidParameter);
  p = base; p.reference.natural_frequency_radps = T(0); CHECK(c.setParams(p) == Status::kInvalidParameter);
  p = base; p.reference.damping_ratio = nan; CHECK(c.setParams(p) == Status::kInvalidParameter);
  p = base; p.reference.rate_limit_radps = T(-1); CHECK(c.setParams(p) == Status::kInvalidParameter);
  p = base; p.reference.accel_limit_radps2 = T(0); CHECK(c.setParams(p) == Status::kInvalidParameter);
  CHECK(c.params().nomoto_gain_1ps == base.nomoto_gain_1ps);
  CHECK(c.params().reference.accel_limit_radps2 == base.reference.accel_limit_radps2);
}

TEMPLATE_TEST_CASE("heading smc brings the nominal nomoto model onto a heading step", "[control][heading][loop]",
                   float, double) {
  using T = TestType;
  auvlos::HeadingSmc<T> c;
  const auto res = auvlos_test::runHeadingStep(c, auvlos_test::NomotoPlant{}, 1.0, 120.0);
  CHECK(res.all_finite);
  CHECK(std::fabs(res.final_error) < 1e-3);      // within 0.06 deg after 2 minutes
  CHECK(res.overshoot < 2.0 * kPi / 180);        // overshoot below 2 deg
  CHECK(res.max_abs_cmd <= kRudderLimit * (1 + 1e-6));
}

TEMPLATE_TEST_CASE("heading smc still converges with nomoto gain and time constant off by 30 percent",
                   "[control][heading][loop]", float, double) {
  using T = TestType;
  for (const double kf : {0.7, 1.3}) {
    for (const double tf : {0.7, 1.3}) {
      auvlos::HeadingSmc<T> c;
      auvlos_test::NomotoPlant plant;
      plant.gain_1ps *= kf;
      plant.time_constant_s *= tf;
      for (const double step : {1.0, -2.0}) {
        c.reset();
        const auto res = auvlos_test::runHeadingStep(c, plant, step, 150.0);
        INFO("K x " << kf << " T x " << tf << " step " << step);
        CHECK(std::fabs(res.final_error) < 2e-3);
        CHECK(res.overshoot < 5.0 * kPi / 180);
      }
    }
  }
}
