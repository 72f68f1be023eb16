// Tests for include/auvlos/guidance/los_guidance.hpp: the composed guidance class.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <tuple>

#include <Eigen/Geometry>

#include "auvlos/guidance/los_guidance.hpp"
#include "guidance_support.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using guidance_test::makePath;
using guidance_test::v3;

// Every member of both instantiations compiles.
template class auvlos::LosGuidance<float, 8>;
template class auvlos::LosGuidance<double, 8>;

using guidance_test::kPiD;

namespace {

// North 100 m, then east 100 m, level at 0 m depth.
template <class T>
auvlos::LosGuidance<T, 8> makeLGuidance(const auvlos::LosParams<T>& params = auvlos::LosParams<T>{}) {
  auvlos::LosGuidance<T, 8> g;
  REQUIRE(g.setParams(params) == auvlos::Status::kOk);
  REQUIRE(g.setPath(makePath<T, 8>({v3<T>(0, 0, 0), v3<T>(100, 0, 0), v3<T>(100, 100, 0)})) == auvlos::Status::kOk);
  return g;
}
}  // namespace

TEMPLATE_TEST_CASE("plain LOS commands match hand-worked geometry", "[guidance][los]", float, double) {
  using T = TestType;
  auto g = makeLGuidance<T>();
  // 10 m starboard (east) of a northbound leg with Delta_h = 10: 45 degrees to port.
  auto out = g.update(v3<T>(10, 10, 0), T(0.1));
  CHECK(out.status == auvlos::Status::kOk);
  CHECK_THAT(double(out.heading_rad), WithinAbs(-kPiD / 4, 1e-6));
  CHECK_THAT(double(out.pitch_rad), WithinAbs(0.0, 1e-6));
  CHECK_THAT(double(out.cross_track_m), WithinAbs(10.0, 1e-5));
  CHECK_THAT(double(out.along_track_m), WithinAbs(10.0, 1e-5));
  CHECK_THAT(double(out.lyapunov), WithinAbs(50.0, 1e-4));
  CHECK(out.segment == 0);
  CHECK_THAT(double(out.speed_mps), WithinAbs(1.3, 1e-6));
  // 5 m below (z = 5), coupled with y_e = 0: atan(5/10) nose up.
  out = g.update(v3<T>(10, 0, 5), T(0.1));
  CHECK_THAT(double(out.pitch_rad), WithinAbs(std::atan(0.5), 1e-6));
  CHECK_THAT(double(out.heading_rad), WithinAbs(0.0, 1e-6));
  // V_e went from 50 to 12.5 in 0.1 s.
  CHECK_THAT(double(out.lyapunov_rate), WithinRel(-375.0, 1e-4));
}

TEMPLATE_TEST_CASE("the command uses the current estimate and the estimate then advances one Euler step",
                   "[guidance][los]", float, double) {
  using T = TestType;
  const T dt = T(0.1);
  SECTION("integral LOS") {
    auvlos::LosParams<T> p;
    p.horizontal.law = auvlos::LosLaw::kIntegral;
    p.horizontal.integral_gain = T(0.5);
    auto g = makeLGuidance<T>(p);
    auto out = g.update(v3<T>(10, 10, 0), dt);
    CHECK_THAT(double(out.heading_rad), WithinAbs(-kPiD / 4, 1e-6));  // y_int = 0 still
    CHECK(out.integral_h_s == T(0));
    // y_int = 0.1 * 10 * 10 / (100 + 100) = 0.05; kappa y_int = 0.025.
    out = g.update(v3<T>(10, 10, 0), dt);
    CHECK_THAT(double(out.integral_h_s), WithinRel(0.05, 1e-5));
    CHECK_THAT(double(out.heading_rad), WithinAbs(-std::atan(10.025 / 10.0), 1e-6));
  }
  SECTION("adaptive LOS in the horizontal plane") {
    auvlos::LosParams<T> p;
    p.horizontal.law = auvlos::LosLaw::kAdaptive;
    p.horizontal.adaptive_gain = T(0.01);
    auto g = makeLGuidance<T>(p);
    auto out = g.update(v3<T>(10, 10, 0), dt);
    CHECK_THAT(double(out.heading_rad), WithinAbs(-kPiD / 4, 1e-6));
    // beta_hat = 0.1 * 0.01 * 10 * 10 / sqrt(200).
    const double beta = 0.1 * 0.01 * 100.0 / std::sqrt(200.0);
    out = g.update(v3<T>(10, 10, 0), dt);
    CHECK_THAT(double(out.beta_hat_rad), WithinRel(beta, 1e-5));
    CHECK_THAT(double(out.heading_rad), WithinAbs(-beta - kPiD / 4, 1e-6));
    CHECK(out.alpha_hat_rad == T(0));
  }
  SECTION("adaptive LOS in 3-D") {
    auvlos::LosParams<T> p;
    p.horizontal.law = auvlos::LosLaw::kAdaptive;
    p.vertical.law = auvlos::LosLaw::kAdaptive;
    p.vertical.adaptive_gain = T(0.02);
    p.vertical_mode = auvlos::VerticalMode::kDecoupled;
    auto g = makeLGuidance<T>(p);
    auto out = g.update(v3<T>(10, 0, 4), dt);
    CHECK_THAT(double(out.pitch_rad), WithinAbs(std::atan(0.4), 1e-6));
    // alpha_hat = 0.1 * 0.02 * 10 * 4 / sqrt(116); below the path -> alpha_hat > 0 -> more nose up.
    const double alpha = 0.1 * 0.02 * 40.0 / std::sqrt(116.0);
    out = g.update(v3<T>(10, 0, 4), dt);
    CHECK_THAT(double(out.alpha_hat_rad), WithinRel(alpha, 1e-5));
    CHECK_THAT(double(out.pitch_rad), WithinAbs(alpha + std::atan(0.4), 1e-6));
  }
}

TEMPLATE_TEST_CASE("each switching rule moves to the next leg where the geometry says", "[guidance][switching]",
                   float, double) {
  using T = TestType;
  using auvlos::SwitchRule;
  using Row = std::tuple<SwitchRule, double, double, bool>;
  const auto row = GENERATE(table<SwitchRule, double, double, bool>({
      Row{SwitchRule::kAlongTrackFraction, 95, 0, false},
      Row{SwitchRule::kAlongTrackFraction, 100, 3, true},
      Row{SwitchRule::kAlongTrackDistance, 91, 20, true},
      Row{SwitchRule::kAlongTrackDistance, 89, 0, false},
      Row{SwitchRule::kAcceptanceSphere, 91, 0, true},
      Row{SwitchRule::kAcceptanceSphere, 91, 20, false},
      Row{SwitchRule::kAcceptanceSphere, 101, -30, true},  // passed wide of the sphere: end plane
  }));
  auvlos::LosParams<T> p;
  p.switch_rule = std::get<0>(row);
  p.switch_radius_m = T(10);
  auto g = makeLGuidance<T>(p);
  const auto out = g.update(v3<T>(std::get<1>(row), std::get<2>(row), 0), T(0.1));
  CHECK(out.switched == std::get<3>(row));
  CHECK(out.segment == (std::get<3>(row) ? 1u : 0u));
  if (std::get<3>(row)) {
    // Errors are those of the new eastbound leg: along = y - 0, cross = 100 - x (south is starboard).
    CHECK_THAT(double(out.along_track_m), WithinAbs(std::get<2>(row), 1e-4));
    CHECK_THAT(double(out.cross_track_m), WithinAbs(100.0 - std::get<1>(row), 1e-4));
    CHECK_THAT(double(out.lyapunov_rate), WithinAbs(0.0, 1e-12));
    // The next update on the new leg does not report a switch again.
    CHECK_FALSE(g.update(v3<T>(std::get<1>(row), std::get<2>(row) + 1.0, 0), T(0.1)).switched);
  }
}

TEMPLATE_TEST_CASE("at most one waypoint is passed per update and the last one finishes", "[guidance][switching]",
                   float, double) {
  using T = TestType;
  auvlos::LosGuidance<T, 8> g;
  REQUIRE(g.setPath(makePath<T, 8>({v3<T>(0, 0, 0), v3<T>(10, 0, 0), v3<T>(20, 0, 0), v3<T>(30, 0, -5)})) ==
          auvlos::Status::kOk);
  const auto far = v3<T>(60, 0, -5);  // beyond every end plane at once
  auto out = g.update(far, T(0.1));
  CHECK((out.switched && out.segment == 1 && !out.finished));
  out = g.update(far, T(0.1));
  CHECK((out.switched && out.segment == 2 && !out.finished));
  out = g.update(far, T(0.1));
  CHECK((out.switched && out.segment == 2 && out.finished));
  CHECK(out.status == auvlos::Status::kFinished);
  // The final leg (20,0,0)->(30,0,-5) is held: north and climbing atan(5/10).
  out = g.update(far + v3<T>(0, 0, 0), T(0.1));
  CHECK((!out.switched && out.finished && out.segment == 2));
  CHECK(out.status == auvlos::Status::kFinished);
  CHECK_THAT(double(out.path_azimuth_rad), WithinAbs(0.0, 1e-6));
  CHECK_THAT(double(out.path_elevation_rad), WithinAbs(std::atan(0.5), 1e-6));
  CHECK_THAT(double(out.heading_rad), WithinAbs(0.0, 1e-5));
}

TEMPLATE_TEST_CASE("the leg speed is the end waypoint's own speed or the default", "[guidance][los]", float, double) {
  using T = TestType;
  auvlos::WaypointPath<T, 4> path;
  REQUIRE(path.add(v3<T>(0, 0, 0)) == auvlos::Status::kOk);
  REQUIRE(path.add(v3<T>(50, 0, 0), T(2)) == auvlos::Status::kOk);
  REQUIRE(path.add(v3<T>(100, 0, 0)) == auvlos::Status::kOk);
  auvlos::LosGuidance<T, 4> g;
  auvlos::LosParams<T> p;
  p.default_speed_mps = T(1.5);
  REQUIRE(g.setParams(p) == auvlos::Status::kOk);
  REQUIRE(g.setPath(path) == auvlos::Status::kOk);
  CHECK_THAT(double(g.lastOutput().speed_mps), WithinAbs(2.0, 1e-6));
  CHECK_THAT(double(g.update(v3<T>(10, 0, 0), T(0.1)).speed_mps), WithinAbs(2.0, 1e-6));
  CHECK_THAT(double(g.update(v3<T>(60, 0, 0), T(0.1)).speed_mps), WithinAbs(1.5, 1e-6));
}

TEMPLATE_TEST_CASE("starboard of the path turns to port and below the path pitches up", "[guidance][signs]", float,
                   double) {
  using T = TestType;
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> az(-3.1, 3.1);
  std::uniform_real_distribution<double> el(-0.4, 0.4);
  std::uniform_real_distribution<double> off(0.5, 40.0);
  for (int i = 0; i < 500; ++i) {
    const double a = az(rng);
    const double e = el(rng);
    const Eigen::Vector3d dir(std::cos(a) * std::cos(e), std::sin(a) * std::cos(e), -std::sin(e));
    const Eigen::Vector3d starboard(-std::sin(a), std::cos(a), 0.0);
    const Eigen::Vector3d down = dir.cross(starboard);  // path z axis = x cross y
    auvlos::LosGuidance<T, 4> g;
    REQUIRE(g.setPath(makePath<T, 4>({v3<T>(0, 0, 0), v3<T>(100 * dir.x(), 100 * dir.y(), 100 * dir.z())})) ==
            auvlos::Status::kOk);
    const Eigen::Vector3d mid = 30.0 * dir;
    const double d = off(rng);
    const Eigen::Vector3d side = mid + d * starboard;
    const auto o1 = g.update(auvlos::Vec3<T>(side.cast<T>()), T(0.1));
    REQUIRE(o1.cross_track_m > T(0));
    REQUIRE(auvlos::ssa(o1.heading_rad - o1.path_azimuth_rad) < T(0));  // to port
    REQUIRE_THAT(double(o1.vertical_track_m), WithinAbs(0.0, 1e-3));
    const Eigen::Vector3d below = mid + d * down;
    REQUIRE(below.z() > mid.z());
    const auto o2 = g.update(auvlos::Vec3<T>(below.cast<T>()), T(0.1));
    REQUIRE(o2.vertical_track_m > T(0));
    REQUIRE(o2.pitch_rad > o2.path_elevation_rad);  // nose up relative to the path
  }
}
