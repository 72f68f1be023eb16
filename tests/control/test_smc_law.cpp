// Tests for include/auvlos/control/smc_law.hpp and anti_windup.hpp: hand-worked terms of the
// integral SMC law, the designed closed loop T s' = −(1 + K_d) s − K_σ sw(s/φ), anti-windup.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "auvlos/control/anti_windup.hpp"
#include "auvlos/control/smc_law.hpp"

using Catch::Matchers::WithinAbs;

namespace {
template <class T>
auvlos::NomotoSmcGains<T> handGains() {
  // K = 0.5, T = 2, lambda = 0.2, K_d = 0.5, K_sigma = 0.1, phi = 0.06
  return auvlos::NomotoSmcGains<T>{T(0.5), T(2), T(0.2), T(0.5), T(0.1), T(0.06), auvlos::BoundaryLayer::kSat};
}
}  // namespace

TEMPLATE_TEST_CASE("smc law terms match hand-worked values at a chosen state", "[control][smc]", float, double) {
  using T = TestType;
  const auto g = handGains<T>();
  // e = 0.1, e' = -0.05, int e = 1, r_ref = 0.02, r_ref' = 0.01, lambda = 0.2.
  const T s = auvlos::slidingVariable(T(0.1), T(-0.05), T(1), g.lambda_radps);
  CHECK_THAT(double(s), WithinAbs(-0.05 + 0.04 + 0.04, 1e-6));  // 0.03
  const T vr = auvlos::virtualReferenceRate(T(0.02), T(0.1), T(1), g.lambda_radps);
  CHECK_THAT(double(vr), WithinAbs(0.02 - 0.04 - 0.04, 1e-6));  // -0.06
  const T vr_dot = auvlos::virtualReferenceAccel(T(0.01), T(0.1), T(-0.05), g.lambda_radps);
  CHECK_THAT(double(vr_dot), WithinAbs(0.01 + 0.02 - 0.004, 1e-6));  // 0.026
  // u = (2*0.026 - 0.06 - d - 0.5*0.03 - 0.1*sat(0.5)) / 0.5 with d = 0.01 -> -0.166
  CHECK_THAT(double(auvlos::nomotoSmcCommand(g, vr_dot, vr, s, T(0.01))), WithinAbs(-0.166, 1e-5));
  auto g_tanh = g;
  g_tanh.shape = auvlos::BoundaryLayer::kTanh;
  CHECK_THAT(double(auvlos::nomotoSmcCommand(g_tanh, vr_dot, vr, s, T(0.01))),
             WithinAbs((0.052 - 0.06 - 0.01 - 0.015 - 0.1 * std::tanh(0.5)) / 0.5, 1e-5));
  // Outside the boundary layer the switching term is the full K_sigma: s = 0.3 -> sat = 1.
  CHECK_THAT(double(auvlos::nomotoSmcCommand(g, T(0), T(0), T(0.3), T(0))),
             WithinAbs((-0.5 * 0.3 - 0.1) / 0.5, 1e-5));
  // Integral sensitivity lambda^2 (1 + K_d + K_sigma/phi) / K = 0.04 * (1.5 + 1.6667) / 0.5.
  CHECK_THAT(double(auvlos::nomotoSmcIntegralSensitivity(g)), WithinAbs(0.04 * (1.5 + 0.1 / 0.06) / 0.5, 1e-5));
}

TEMPLATE_TEST_CASE("the smc command gives the designed sliding dynamics on the model", "[control][smc]", float,
                   double) {
  using T = TestType;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    auvlos::NomotoSmcGains<T> g{T(0.2 + 0.5 * (u(rng) + 1)), T(0.5 + (u(rng) + 1)), T(0.05 + 0.3 * (u(rng) + 1)),
                                T(0.5 * (u(rng) + 1)), T(0.1 * (u(rng) + 1)), T(0.02 + 0.2 * (u(rng) + 1)),
                                i % 2 ? auvlos::BoundaryLayer::kSat : auvlos::BoundaryLayer::kTanh};
    REQUIRE(auvlos::gainsAreValid(g));
    const T e = T(u(rng)), e_dot = T(0.2 * u(rng)), z = T(3 * u(rng));
    const T r_ref = T(0.1 * u(rng)), a_ref = T(0.05 * u(rng)), d = T(0.05 * u(rng));
    const T s = auvlos::slidingVariable(e, e_dot, z, g.lambda_radps);
    const T vr = auvlos::virtualReferenceRate(r_ref, e, z, g.lambda_radps);
    const T vr_dot = auvlos::virtualReferenceAccel(a_ref, e, e_dot, g.lambda_radps);
    const T cmd = auvlos::nomotoSmcCommand(g, vr_dot, vr, s, d);
    // Plant T r' + r = K u + d with r = r_ref + e'; s' = r' - vr' (since s = r - vr).
    const double r = double(r_ref) + double(e_dot);
    const double r_dot = (double(g.model_gain_1ps) * double(cmd) + double(d) - r) / double(g.model_time_constant_s);
    const double s_dot = r_dot - double(vr_dot);
    const double sw = double(auvlos::switching(s, g.boundary_layer_radps, g.shape));
    const double expected = -(1 + double(g.damping_gain)) * double(s) - double(g.switching_gain_radps) * sw;
    REQUIRE_THAT(double(g.model_time_constant_s) * s_dot, WithinAbs(expected, 2e-4));
    REQUIRE_THAT(double(vr), WithinAbs(r - double(s), 1e-5));
  }
}

TEST_CASE("smc gains outside their ranges are rejected", "[control][smc]") {
  const auvlos::NomotoSmcGains<double> good{};
  CHECK(auvlos::gainsAreValid(good));
  auto bad = good;
  bad.model_gain_1ps = 0;
  CHECK_FALSE(auvlos::gainsAreValid(bad));
  bad = good;
  bad.model_time_constant_s = -1;
  CHECK_FALSE(auvlos::gainsAreValid(bad));
  bad = good;
  bad.lambda_radps = std::nan("");
  CHECK_FALSE(auvlos::gainsAreValid(bad));
  bad = good;
  bad.damping_gain = -0.1;
  CHECK_FALSE(auvlos::gainsAreValid(bad));
  bad = good;
  bad.switching_gain_radps = std::numeric_limits<double>::infinity();
  CHECK_FALSE(auvlos::gainsAreValid(bad));
  bad = good;
  bad.boundary_layer_radps = 0;
  CHECK_FALSE(auvlos::gainsAreValid(bad));
}

TEMPLATE_TEST_CASE("conditional integration freezes only when it would deepen saturation", "[control][antiwindup]",
                   float, double) {
  using T = TestType;
  // Command rises with the integral (positive sensitivity), limit 1, integral bound 10.
  CHECK(auvlos::integrateWithAntiWindup(T(2), T(1), T(0.5), T(0.5), T(1), T(1), T(10)) == T(2.5));  // unsaturated
  CHECK(auvlos::integrateWithAntiWindup(T(2), T(1), T(0.5), T(1.5), T(1), T(1), T(10)) == T(2));    // deeper: frozen
  CHECK(auvlos::integrateWithAntiWindup(T(2), T(-1), T(0.5), T(1.5), T(1), T(1), T(10)) == T(1.5)); // unwinds
  CHECK(auvlos::integrateWithAntiWindup(T(2), T(-1), T(0.5), T(-1.5), T(1), T(1), T(10)) == T(2));  // deeper low
  // Negative sensitivity flips which direction is "deeper".
  CHECK(auvlos::integrateWithAntiWindup(T(2), T(-1), T(0.5), T(1.5), T(1), T(-1), T(10)) == T(2));
  CHECK(auvlos::integrateWithAntiWindup(T(2), T(1), T(0.5), T(1.5), T(1), T(-1), T(10)) == T(2.5));
  // The bound holds.
  CHECK(auvlos::integrateWithAntiWindup(T(9.9), T(1), T(0.5), T(0), T(1), T(1), T(10)) == T(10));
  CHECK(auvlos::integrateWithAntiWindup(T(-9.9), T(-1), T(0.5), T(0), T(1), T(1), T(10)) == T(-10));
}
