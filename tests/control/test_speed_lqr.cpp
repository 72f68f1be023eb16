// Tests for include/auvlos/control/speed_controller.hpp and lqr_heading.hpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "auvlos/control/lqr_heading.hpp"
#include "auvlos/control/speed_controller.hpp"
#include "control_test_support.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using auvlos::Status;

TEMPLATE_TEST_CASE("speed feed-forward reproduces the published REMUS 100 rpm to speed points",
                   "[control][speed]", float, double) {
  using T = TestType;
  const typename auvlos::SpeedController<T>::Params p{};
  const double rpm[] = {400, 600, 777, 800, 1000, 1200, 1525};
  const double speed[] = {0.660, 1.001, 1.2996, 1.338, 1.674, 2.009, 2.554};
  for (int i = 0; i < 7; ++i) {
    const double ff = double(auvlos::speedFeedforwardRpm(T(speed[i]), p.feedforward_slope_rpm_per_mps,
                                                         p.feedforward_offset_rpm));
    CHECK_THAT(ff, WithinAbs(rpm[i], 3.0));  // within 3 rpm (0.5 percent at 600 rpm)
  }
}

TEMPLATE_TEST_CASE("speed controller reaches the commanded speed on a first-order surge model",
                   "[control][speed][loop]", float, double) {
  using T = TestType;
  for (const double scale : {1.0, 0.8, 1.2}) {
    auvlos::SpeedController<T> c;
    auvlos_test::SurgePlant plant;
    plant.speed_scale = scale;
    double peak = 0;
    for (int i = 0; i < 6000; ++i) {
      const auto o = c.update(T(1.3), T(plant.u_mps), T(0.02));
      REQUIRE(std::fabs(double(o.rpm)) <= 1525.0);
      plant.step(double(o.rpm), 0.02);
      peak = std::fmax(peak, plant.u_mps);
    }
    INFO("steady-map scale " << scale);
    CHECK_THAT(plant.u_mps, WithinAbs(1.3, 0.005));
    // The feed-forward error of a mismatched map shows before the integral removes it.
    CHECK(peak < 1.3 * (1.1 + std::fabs(scale - 1.0)));
  }
}

TEMPLATE_TEST_CASE("speed controller parameters act saturation winds back and bad input is held", "[control][speed]",
                   float, double) {
  using T = TestType;
  using P = typename auvlos::SpeedController<T>::Params;
  const auto after = [](const P& p, int steps) {
    auvlos::SpeedController<T> c;
    REQUIRE(c.setParams(p) == Status::kOk);
    typename auvlos::SpeedController<T>::Output o;
    for (int i = 0; i < steps; ++i) {
      o = c.update(T(1.3), T(1.2), T(0.1));
    }
    return double(o.rpm);
  };
  const P base{};
  // Hand value after one step: 594.52*1.3 + 5.48 + 400*0.1 + 30*0 = 818.356 rpm.
  CHECK_THAT(after(base, 1), WithinRel(818.356, 1e-5));
  const double o0 = after(base, 5);
  P p = base; p.feedforward_slope_rpm_per_mps *= T(1.1); CHECK(std::fabs(after(p, 5) - o0) > 1);
  p = base; p.feedforward_offset_rpm += T(10); CHECK(std::fabs(after(p, 5) - o0) > 1);
  p = base; p.kp_rpm_per_mps *= T(2); CHECK(std::fabs(after(p, 5) - o0) > 1);
  p = base; p.ki_rpm_per_m *= T(2); CHECK(std::fabs(after(p, 5) - o0) > 1);
  p = base; p.rpm_limit = T(700); CHECK_THAT(after(p, 5), WithinAbs(700, 1e-3));
  auvlos::SpeedController<T> c;
  p = base; p.feedforward_slope_rpm_per_mps = T(0); CHECK(c.setParams(p) == Status::kInvalidParameter);
  p = base; p.kp_rpm_per_mps = T(-1); CHECK(c.setParams(p) == Status::kInvalidParameter);
  p = base; p.ki_rpm_per_m = std::numeric_limits<T>::infinity(); CHECK(c.setParams(p) == Status::kInvalidParameter);
  p = base; p.rpm_limit = T(0); CHECK(c.setParams(p) == Status::kInvalidParameter);
  // Long saturation (vehicle held still while 3 m/s is asked): integral bounded, quick release.
  typename auvlos::SpeedController<T>::Output o;
  for (int i = 0; i < 20000; ++i) {
    o = c.update(T(3), T(0), T(0.05));
  }
  CHECK(o.saturated);
  CHECK(std::fabs(double(o.speed_error_integral_m)) <= 1525.0 / 30.0 * (1 + 1e-5));
  o = c.update(T(0.5), T(1.5), T(0.05));  // now too fast: the command drops below the limit at once
  CHECK(o.rpm < T(1000));
  const auto bad = c.update(std::numeric_limits<T>::quiet_NaN(), T(1), T(0.05));
  CHECK(bad.status == Status::kNonFiniteInput);
  CHECK(bad.rpm == o.rpm);
  CHECK(c.update(T(1), T(1), T(0)).status == Status::kInvalidParameter);
}

TEST_CASE("nomoto zero-order-hold discretisation matches a fine integration of the model", "[control][lqr]") {
  const double k = 0.3, tc = 1.7, h = 0.4, delta = 0.2;
  const auto m = auvlos::discretizeNomotoHeading(k, tc, h);
  // Integrate psi' = r, r' = (K delta - r)/T from psi = 0.1, r = -0.05 over h with tiny
  // trapezoidal steps (second order, error far below the tolerance).
  double psi = 0.1, r = -0.05;
  const int n = 20000;
  const double c = (h / n) / (2 * tc);
  for (int i = 0; i < n; ++i) {
    const double r_next = (r * (1 - c) + 2 * c * k * delta) / (1 + c);
    psi += (h / n) * 0.5 * (r + r_next);
    r = r_next;
  }
  const Eigen::Vector3d x(0.1, -0.05, 0.0);
  const Eigen::Vector3d next = m.a * x + m.b * delta;
  CHECK_THAT(next(0), WithinAbs(psi, 1e-8));
  CHECK_THAT(next(1), WithinAbs(r, 1e-8));
  CHECK_THAT(next(2), WithinAbs(h * 0.1, 1e-15));  // forward-Euler error integral
}

TEMPLATE_TEST_CASE("lqr heading converges on the nominal and on a mismatched nomoto model", "[control][lqr][loop]",
                   float, double) {
  using T = TestType;
  auvlos::LqrHeading<T> c;
  CHECK(c.update(T(0.1), T(0), T(0), T(0.02)).status == auvlos::Status::kNotInitialized);  // made without a design
  REQUIRE(c.setParams({}) == auvlos::Status::kOk);
  REQUIRE(c.dareIterations() > 0);
  // The design model closed with the gain is stable.
  const auto m = auvlos::discretizeNomotoHeading(0.25, 1.0, 0.02);
  const Eigen::Matrix3d acl = m.a - m.b * c.gain().template cast<double>();
  CHECK(auvlos_test::isSchurStable<3>(acl));
  const auto nominal = auvlos_test::runHeadingStep(c, auvlos_test::NomotoPlant{}, 1.0, 120.0);
  CHECK(std::fabs(nominal.final_error) < 1e-3);
  CHECK(nominal.overshoot < 2.0 * 3.14159265 / 180);
  CHECK(nominal.max_abs_cmd <= 0.2618 * (1 + 1e-6));
  auvlos_test::NomotoPlant off;
  off.gain_1ps *= 0.7;
  off.time_constant_s *= 1.3;
  c.reset();
  const auto mismatched = auvlos_test::runHeadingStep(c, off, -1.0, 150.0);
  CHECK(std::fabs(mismatched.final_error) < 2e-3);
}

TEMPLATE_TEST_CASE("lqr heading parameters act and invalid ones are rejected", "[control][lqr]", float, double) {
  using T = TestType;
  using P = typename auvlos::LqrHeading<T>::Params;
  const P base{};
  const auto after = [](const P& p) {
    auvlos::LqrHeading<T> c;
    REQUIRE(c.setParams(p) == Status::kOk);
    typename auvlos::LqrHeading<T>::Output o;
    for (int i = 0; i < 20; ++i) {
      o = c.update(T(0.05), T(0), T(0.03), T(0.05));
    }
    return double(o.unsaturated_rudder_rad);
  };
  const double o0 = after(base);
  const auto differs = [o0](double x) { return std::fabs(x - o0) > 1e-5; };
  P p = base; p.nomoto_gain_1ps *= T(1.5); CHECK(differs(after(p)));
  p = base; p.nomoto_time_constant_s *= T(1.5); CHECK(differs(after(p)));
  p = base; p.sample_time_s *= T(2); CHECK(differs(after(p)));
  p = base; p.q_heading_per_rad2 *= T(2); CHECK(differs(after(p)));
  p = base; p.q_rate_per_radps2 *= T(2); CHECK(differs(after(p)));
  p = base; p.q_integral_per_rad2s2 *= T(2); CHECK(differs(after(p)));
  p = base; p.q_integral_per_rad2s2 = T(0); CHECK(differs(after(p)));
  p = base; p.r_rudder_per_rad2 *= T(2); CHECK(differs(after(p)));
  p = base; p.reference.natural_frequency_radps *= T(1.5); CHECK(differs(after(p)));
  auvlos::LqrHeading<T> c;
  p = base; p.rudder_limit_rad = T(0.01);
  REQUIRE(c.setParams(p) == Status::kOk);
  CHECK_THAT(double(c.update(T(0), T(0), T(1), T(0.05)).rudder_rad), WithinAbs(-0.01, 1e-7));
  p = base; p.max_iterations = 2; CHECK(c.setParams(p) == Status::kNotConverged);
  p = base; p.q_heading_per_rad2 = T(0); CHECK(c.setParams(p) == Status::kInvalidParameter);
  p = base; p.r_rudder_per_rad2 = T(-1); CHECK(c.setParams(p) == Status::kInvalidParameter);
  p = base; p.sample_time_s = std::numeric_limits<T>::quiet_NaN(); CHECK(c.setParams(p) == Status::kInvalidParameter);
  p = base; p.reference.rate_limit_radps = T(0); CHECK(c.setParams(p) == Status::kInvalidParameter);
  CHECK(c.params().rudder_limit_rad == T(0.01));
  const auto good = c.update(T(0.2), T(0), T(0), T(0.05));
  const auto bad = c.update(T(0.2), std::numeric_limits<T>::infinity(), T(0), T(0.05));
  CHECK(bad.status == Status::kNonFiniteInput);
  CHECK(bad.rudder_rad == good.rudder_rad);
  CHECK(c.update(T(0.2), T(0), T(0), T(-1)).status == Status::kInvalidParameter);
}

TEMPLATE_TEST_CASE("lqr heading is mirror symmetric and bounded over random inputs", "[control][lqr]", float, double) {
  using T = TestType;
  auvlos::LqrHeading<T> a;
  auvlos::LqrHeading<T> b;
  for (int i = 0; i < 5000; ++i) {
    const double psi_d = auvlos_test::uniform(-3, 3), psi = auvlos_test::uniform(-3, 3);
    const double r = auvlos_test::uniform(-0.3, 0.3), dt = auvlos_test::uniform(0.01, 0.1);
    const auto oa = a.update(T(psi_d), T(psi), T(r), T(dt));
    const auto ob = b.update(T(-psi_d), T(-psi), T(-r), T(dt));
    REQUIRE(std::isfinite(double(oa.rudder_rad)));
    REQUIRE(std::fabs(double(oa.rudder_rad)) <= 0.2618 * (1 + 1e-6));
    REQUIRE_THAT(double(ob.rudder_rad), WithinAbs(-double(oa.rudder_rad), 1e-4));
  }
}
