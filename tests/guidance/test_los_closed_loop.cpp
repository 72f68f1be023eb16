// Closed kinematic loop for include/auvlos/guidance/los_guidance.hpp: a vehicle flying at u_d
// along the commanded heading and pitch (seed eq. (9)), with and without a constant current.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "auvlos/guidance/los_guidance.hpp"
#include "guidance_support.hpp"

using Catch::Matchers::WithinAbs;
using guidance_test::kinematicStep;
using guidance_test::makePath;
using guidance_test::v3;

TEMPLATE_TEST_CASE("with no current V_e never increases on a leg and the vehicle converges onto the path",
                   "[guidance][closed_loop]", float, double) {
  using T = TestType;
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> heading(-3.14, 3.14);
  std::uniform_real_distribution<double> slope(-0.3, 0.3);  // within the 30-degree pitch limit
  std::uniform_real_distribution<double> length(80.0, 200.0);
  std::uniform_real_distribution<double> offset(-40.0, 40.0);
  const T dt = T(0.1);
  const T u = T(1.3);
  // Float accumulates rounding in V_e of a few ulps of its magnitude.
  const double tol = std::is_same<T, float>::value ? 2e-5 : 1e-9;
  for (int trial = 0; trial < 15; ++trial) {
    auvlos::WaypointPath<T, 8> path;
    Eigen::Vector3d w = Eigen::Vector3d::Zero();
    REQUIRE(path.add(w.cast<T>()) == auvlos::Status::kOk);
    for (int k = 0; k < 4; ++k) {
      const double a = heading(rng);
      const double e = slope(rng);
      w += length(rng) * Eigen::Vector3d(std::cos(a) * std::cos(e), std::sin(a) * std::cos(e), -std::sin(e));
      REQUIRE(path.add(w.cast<T>()) == auvlos::Status::kOk);
    }
    auvlos::LosGuidance<T, 8> g;
    REQUIRE(g.setPath(path) == auvlos::Status::kOk);
    auvlos::Vec3<T> pos = v3<T>(offset(rng), offset(rng), offset(rng));
    auto out = g.update(pos, dt);
    double v_prev = double(out.lyapunov);
    std::size_t segment = out.segment;
    int ticks = 0;
    while (!out.finished && ticks < 20000) {
      pos = kinematicStep<T>(pos, out.heading_rad, out.pitch_rad, u, dt, auvlos::Vec3<T>::Zero());
      out = g.update(pos, dt);
      ++ticks;
      if (!out.switched && out.segment == segment) {
        REQUIRE(double(out.lyapunov) <= v_prev + tol * (1.0 + v_prev));
        REQUIRE(double(out.lyapunov_rate) <= tol * (1.0 + v_prev) / double(dt));
      }
      segment = out.segment;
      v_prev = double(out.lyapunov);
    }
    REQUIRE(out.finished);
    // On the final leg, after its transient, the vehicle sits on the path.
    CHECK(out.lyapunov < T(0.5) * T(0.05) * T(0.05));
  }
}

namespace {
// Straight northbound level path, 3 km; a current across it; returns the final output.
template <class T>
auvlos::LosOutput<T> flyWithCurrent(const auvlos::LosParams<T>& params, const auvlos::Vec3<T>& current_ned,
                                    int ticks) {
  auvlos::LosGuidance<T, 4> g;
  REQUIRE(g.setParams(params) == auvlos::Status::kOk);
  REQUIRE(g.setPath(makePath<T, 4>({v3<T>(0, 0, 0), v3<T>(3000, 0, 0)})) == auvlos::Status::kOk);
  auvlos::Vec3<T> pos = v3<T>(0, 5, 3);
  auto out = g.update(pos, T(0.1));
  for (int i = 0; i < ticks; ++i) {
    pos = kinematicStep(pos, out.heading_rad, out.pitch_rad, T(1.3), T(0.1), current_ned);
    out = g.update(pos, T(0.1));
  }
  REQUIRE(out.status == auvlos::Status::kOk);
  return out;
}
}  // namespace

TEMPLATE_TEST_CASE("with a cross current plain LOS keeps a steady offset while ILOS and ALOS remove it",
                   "[guidance][closed_loop]", float, double) {
  using T = TestType;
  // 0.3 m/s east across a northbound path at u = 1.3 m/s, Delta_h = 10 m. Steady plain LOS:
  // u sin(chi) = -0.3 with chi = -atan(y_e / Delta) -> y_e = Delta tan(asin(0.3 / 1.3)).
  const auvlos::Vec3<T> current = v3<T>(0, 0.3, 0);
  const double steady = 10.0 * std::tan(std::asin(0.3 / 1.3));
  const int ticks = 15000;  // 1500 s
  auvlos::LosParams<T> p;
  const auto plain = flyWithCurrent(p, current, ticks);
  CHECK_THAT(double(plain.cross_track_m), WithinAbs(steady, 0.01));

  auvlos::LosParams<T> pi = p;
  pi.horizontal.law = auvlos::LosLaw::kIntegral;
  pi.horizontal.integral_gain = T(0.5);
  const auto ilos = flyWithCurrent(pi, current, ticks);
  CHECK(std::abs(ilos.cross_track_m) < T(0.02));

  auvlos::LosParams<T> pa = p;
  pa.horizontal.law = auvlos::LosLaw::kAdaptive;
  pa.horizontal.adaptive_gain = T(0.002);
  const auto alos = flyWithCurrent(pa, current, ticks);
  CHECK(std::abs(alos.cross_track_m) < T(0.02));
  // The crab estimate settles on the crab angle asin(0.3 / 1.3).
  CHECK_THAT(double(alos.beta_hat_rad), WithinAbs(std::asin(0.3 / 1.3), 0.01));
}

TEMPLATE_TEST_CASE("with a vertical current plain LOS keeps a depth offset while 3-D ALOS removes it",
                   "[guidance][closed_loop]", float, double) {
  using T = TestType;
  // 0.1 m/s downwards on a level path, decoupled Delta_v = 10 m: steady plain offset
  // z_e = Delta_v tan(asin(0.1 / 1.3)) (the vehicle pitches up to hold the path).
  const auvlos::Vec3<T> current = v3<T>(0, 0, 0.1);
  auvlos::LosParams<T> p;
  p.vertical_mode = auvlos::VerticalMode::kDecoupled;
  const auto plain = flyWithCurrent(p, current, 15000);
  CHECK_THAT(double(plain.vertical_track_m), WithinAbs(10.0 * std::tan(std::asin(0.1 / 1.3)), 0.01));
  auvlos::LosParams<T> pa = p;
  pa.horizontal.law = auvlos::LosLaw::kAdaptive;
  pa.vertical.law = auvlos::LosLaw::kAdaptive;
  pa.horizontal.adaptive_gain = T(0.002);
  pa.vertical.adaptive_gain = T(0.002);
  const auto alos = flyWithCurrent(pa, current, 15000);
  CHECK(std::abs(alos.vertical_track_m) < T(0.02));
  CHECK_THAT(double(alos.alpha_hat_rad), WithinAbs(std::asin(0.1 / 1.3), 0.01));
}
