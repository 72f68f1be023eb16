// Tests for include/auvlos/control/pitch_smc.hpp and depth_hold.hpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "auvlos/control/depth_hold.hpp"
#include "auvlos/control/pitch_smc.hpp"
#include "control_test_support.hpp"

using Catch::Matchers::WithinAbs;
using auvlos::Status;
using auvlos_test::uniform;

namespace {
constexpr double kFinLimit = 0.2618;

template <class T>
double pitchAfter(const typename auvlos::PitchSmc<T>::Params& p, double theta_d, double theta, double q, int steps) {
  auvlos::PitchSmc<T> c;
  REQUIRE(c.setParams(p) == Status::kOk);
  typename auvlos::PitchSmc<T>::Output o;
  for (int i = 0; i < steps; ++i) {
    o = c.update(T(theta_d), T(theta), T(q), T(0.05));
  }
  return double(o.unsaturated_stern_plane_rad);
}

/// Pitch SMC (optionally fed by depth hold) on the pitch plant; returns the plant.
template <class T>
auvlos_test::PitchPlant runPitch(auvlos_test::PitchPlant plant, double theta_d, double t_end, double* max_fin,
                                 const auvlos::DepthHold<T>* depth_hold = nullptr, double depth_d = 0) {
  auvlos::PitchSmc<T> c;
  auvlos::DepthHold<T> d = depth_hold ? *depth_hold : auvlos::DepthHold<T>{};
  *max_fin = 0;
  for (int i = 0; i < static_cast<int>(t_end / 0.02); ++i) {
    const T cmd = depth_hold ? d.update(T(depth_d), T(plant.depth_m), T(0.02)).pitch_cmd_rad : T(theta_d);
    const auto o = c.update(cmd, T(plant.theta_rad), T(plant.q_radps), T(0.02));
    *max_fin = std::fmax(*max_fin, std::fabs(double(o.stern_plane_rad)));
    plant.step(double(o.stern_plane_rad), 0.02);
  }
  return plant;
}
}  // namespace

TEMPLATE_TEST_CASE("pitch smc puts the stern plane nose-up for a positive pitch error", "[control][pitch]", float,
                   double) {
  using T = TestType;
  auvlos::PitchSmc<T> c;
  typename auvlos::PitchSmc<T>::Output o;
  for (int i = 0; i < 50; ++i) {
    o = c.update(T(0.2), T(0), T(0), T(0.02));
  }
  CHECK(o.stern_plane_rad < T(0));  // delta_s < 0 raises the nose
  // Holding a nose-up attitude against the restoring moment needs a negative plane too.
  auvlos::PitchSmc<T> hold;
  const auto h = hold.update(T(0.1), T(0.1), T(0), T(0.02));
  CHECK(h.stern_plane_rad < T(0));
  CHECK_THAT(double(h.stern_plane_rad), WithinAbs(-0.69 * 0.815 * std::sin(0.1) / 0.6, 1e-4));
}

TEMPLATE_TEST_CASE("pitch smc outputs are finite bounded and mirror symmetric", "[control][pitch]", float, double) {
  using T = TestType;
  auvlos::PitchSmc<T> a;
  auvlos::PitchSmc<T> b;
  for (int i = 0; i < 5000; ++i) {
    const double cmd = uniform(-0.6, 0.6), th = uniform(-0.8, 0.8), q = uniform(-0.5, 0.5), dt = uniform(0.005, 0.2);
    const auto oa = a.update(T(cmd), T(th), T(q), T(dt));
    const auto ob = b.update(T(-cmd), T(-th), T(-q), T(dt));
    REQUIRE(oa.status == Status::kOk);
    REQUIRE(std::isfinite(double(oa.stern_plane_rad)));
    REQUIRE(std::fabs(double(oa.stern_plane_rad)) <= kFinLimit * (1 + 1e-6));
    REQUIRE_THAT(double(ob.stern_plane_rad), WithinAbs(-double(oa.stern_plane_rad), 1e-4));
  }
}

TEMPLATE_TEST_CASE("every pitch smc parameter changes the stern plane command", "[control][pitch]", float, double) {
  using T = TestType;
  using P = typename auvlos::PitchSmc<T>::Params;
  const P base{};
  const auto small = [](const P& p) { return pitchAfter<T>(p, 0.05, 0.02, 0.14, 10); };
  const auto large = [](const P& p) { return pitchAfter<T>(p, 0.6, 0.0, 0.0, 30); };
  const double s0 = small(base), l0 = large(base);
  const auto differs = [](double x, double y) { return std::fabs(x - y) > 1e-5; };
  P p = base; p.pitch_gain_1ps *= T(1.5); CHECK(differs(small(p), s0));
  p = base; p.pitch_time_constant_s *= T(1.5); CHECK(differs(small(p), s0));
  p = base; p.restoring_1ps2 *= T(1.5); CHECK(differs(small(p), s0));
  p = base; p.lambda_radps *= T(1.5); CHECK(differs(small(p), s0));
  p = base; p.damping_gain *= T(1.5); CHECK(differs(small(p), s0));
  p = base; p.switching_gain_radps *= T(1.5); CHECK(differs(small(p), s0));
  p = base; p.boundary_layer_radps *= T(1.5); CHECK(differs(small(p), s0));
  p = base; p.boundary_layer = auvlos::BoundaryLayer::kTanh; CHECK(differs(small(p), s0));
  p = base; p.reference.natural_frequency_radps *= T(1.5); CHECK(differs(small(p), s0));
  p = base; p.reference.damping_ratio *= T(1.5); CHECK(differs(small(p), s0));
  p = base; p.reference.rate_limit_radps *= T(0.5); CHECK(differs(large(p), l0));
  p = base; p.reference.accel_limit_radps2 *= T(0.5); CHECK(differs(large(p), l0));
  p = base; p.stern_plane_limit_rad = T(0.1);
  auvlos::PitchSmc<T> c;
  REQUIRE(c.setParams(p) == Status::kOk);
  CHECK_THAT(double(c.update(T(0), T(0), T(-1), T(0.05)).stern_plane_rad), WithinAbs(-0.1, 1e-6));
  p = base; p.restoring_1ps2 = T(-1);
  CHECK(c.setParams(p) == Status::kInvalidParameter);
  p = base; p.stern_plane_limit_rad = std::numeric_limits<T>::quiet_NaN();
  CHECK(c.setParams(p) == Status::kInvalidParameter);
  CHECK(c.params().stern_plane_limit_rad == T(0.1));
}

TEMPLATE_TEST_CASE("pitch smc holds its command on bad input", "[control][pitch]", float, double) {
  using T = TestType;
  auvlos::PitchSmc<T> c;
  const auto good = c.update(T(0.1), T(0), T(0), T(0.02));
  const T nan = std::numeric_limits<T>::quiet_NaN();
  for (const auto& o : {c.update(nan, T(0), T(0), T(0.02)), c.update(T(0.1), nan, T(0), T(0.02)),
                        c.update(T(0.1), T(0), std::numeric_limits<T>::infinity(), T(0.02))}) {
    CHECK(o.status == Status::kNonFiniteInput);
    CHECK(o.stern_plane_rad == good.stern_plane_rad);
  }
  CHECK(c.update(T(0.1), T(0), T(0), T(0)).status == Status::kInvalidParameter);
}

TEMPLATE_TEST_CASE("pitch smc converges on the nominal and on a 30 percent mismatched pitch model",
                   "[control][pitch][loop]", float, double) {
  using T = TestType;
  double max_fin = 0;
  const auto nominal = runPitch<T>(auvlos_test::PitchPlant{}, 0.15, 60.0, &max_fin);
  CHECK(std::fabs(nominal.theta_rad - 0.15) < 1e-3);
  CHECK(max_fin <= kFinLimit * (1 + 1e-6));
  for (const double kf : {0.7, 1.3}) {
    for (const double tf : {0.7, 1.3}) {
      auvlos_test::PitchPlant plant;
      plant.gain_1ps *= kf;
      plant.time_constant_s *= tf;
      plant.restoring_1ps2 *= 1.2;
      const auto end = runPitch<T>(plant, -0.1, 90.0, &max_fin);
      INFO("K x " << kf << " T x " << tf);
      CHECK(std::fabs(end.theta_rad + 0.1) < 2e-3);
    }
  }
}

TEMPLATE_TEST_CASE("depth hold commands nose down when shallow and nose up when deep", "[control][depth]", float,
                   double) {
  using T = TestType;
  auvlos::DepthHold<T> d;
  const auto shallow = d.update(T(20), T(10), T(0.02));
  CHECK(shallow.pitch_cmd_rad < T(0));
  CHECK(shallow.depth_error_m == T(-10));
  d.reset();
  const auto deep = d.update(T(20), T(30), T(0.02));
  CHECK(deep.pitch_cmd_rad > T(0));
  // atan2(2, 10) below the limit; far away the command is the limit.
  d.reset();
  CHECK_THAT(double(d.update(T(10), T(12), T(0.02)).pitch_cmd_rad), WithinAbs(std::atan2(2.0, 10.0), 1e-4));
  d.reset();
  const auto far = d.update(T(0), T(500), T(0.02));
  CHECK(far.saturated);
  CHECK_THAT(double(far.pitch_cmd_rad), WithinAbs(20.0 * 3.14159265358979323846 / 180.0, 1e-6));  // the 20 deg default
}

TEMPLATE_TEST_CASE("depth hold parameters act and bad input is held", "[control][depth]", float, double) {
  using T = TestType;
  using P = typename auvlos::DepthHold<T>::Params;
  const auto after = [](const P& p, double z, int steps) {
    auvlos::DepthHold<T> d;
    REQUIRE(d.setParams(p) == Status::kOk);
    typename auvlos::DepthHold<T>::Output o;
    for (int i = 0; i < steps; ++i) {
      o = d.update(T(0), T(z), T(0.1));
    }
    return double(o.pitch_cmd_rad);
  };
  const P base{};
  const double o0 = after(base, 2.0, 100);
  P p = base; p.look_ahead_m = T(5); CHECK(std::fabs(after(p, 2.0, 100) - o0) > 1e-4);
  p = base; p.integral_gain_1ps = T(0.05); CHECK(std::fabs(after(p, 2.0, 100) - o0) > 1e-4);
  p = base; p.integral_gain_1ps = T(0); CHECK(std::fabs(after(p, 2.0, 100) - o0) > 1e-4);
  p = base; p.max_pitch_rad = T(0.2); CHECK_THAT(after(p, 100.0, 1), WithinAbs(0.2, 1e-6));
  auvlos::DepthHold<T> d;
  p = base; p.look_ahead_m = T(0); CHECK(d.setParams(p) == Status::kInvalidParameter);
  p = base; p.max_pitch_rad = T(2); CHECK(d.setParams(p) == Status::kInvalidParameter);
  p = base; p.integral_gain_1ps = T(-1); CHECK(d.setParams(p) == Status::kInvalidParameter);
  const auto good = d.update(T(5), T(0), T(0.1));
  const auto bad = d.update(T(5), std::numeric_limits<T>::quiet_NaN(), T(0.1));
  CHECK(bad.status == Status::kNonFiniteInput);
  CHECK(bad.pitch_cmd_rad == good.pitch_cmd_rad);
  CHECK(d.update(T(5), T(0), T(-1)).status == Status::kInvalidParameter);
  // Long saturation: the integral stays within its bound and the command leaves the limit at once.
  typename auvlos::DepthHold<T>::Output o;
  for (int i = 0; i < 20000; ++i) {
    o = d.update(T(0), T(200), T(0.1));
  }
  CHECK(o.saturated);
  CHECK(std::fabs(double(o.depth_error_integral_m_s)) <= 10 * std::tan(0.35) / 0.01 * (1 + 1e-5));
  o = d.update(T(0), T(-200), T(0.1));
  CHECK(o.pitch_cmd_rad < T(0));
}

TEMPLATE_TEST_CASE("depth hold and pitch smc drive the depth to the set point", "[control][depth][loop]", float,
                   double) {
  using T = TestType;
  const auvlos::DepthHold<T> depth_hold;
  double max_fin = 0;
  const auto end = runPitch<T>(auvlos_test::PitchPlant{}, 0, 200.0, &max_fin, &depth_hold, 20.0);
  CHECK(std::fabs(end.depth_m - 20.0) < 0.05);
  CHECK(std::fabs(end.theta_rad) < 0.01);
  CHECK(max_fin <= kFinLimit * (1 + 1e-6));
}
