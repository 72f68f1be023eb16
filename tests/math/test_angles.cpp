// Tests for include/auvlos/math/angles.hpp, rotation.hpp, saturation.hpp, finite.hpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/LU>

#include "auvlos/math/angles.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/math/rotation.hpp"
#include "auvlos/math/saturation.hpp"

using Catch::Matchers::WithinAbs;

TEMPLATE_TEST_CASE("ssa wraps every angle into the half-open interval from -pi to pi", "[math][ssa]", float, double) {
  using T = TestType;
  const T pi = auvlos::kPi<T>;
  CHECK(auvlos::ssa(pi) == -pi);
  CHECK(auvlos::ssa(-pi) == -pi);
  CHECK_THAT(double(auvlos::ssa(T(3) * pi / T(2))), WithinAbs(double(-pi / T(2)), 1e-6));
  CHECK_THAT(double(auvlos::ssa(T(-7) * pi / T(4))), WithinAbs(double(pi / T(4)), 1e-5));
  CHECK(auvlos::ssa(T(0.25)) == T(0.25));

  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(-100.0, 100.0);
  for (int i = 0; i < 10000; ++i) {
    const T a = T(angle(rng));
    const T w = auvlos::ssa(a);
    REQUIRE(w >= -pi);
    REQUIRE(w < pi);
    // Same direction: sin and cos agree.
    REQUIRE_THAT(double(std::sin(w)), WithinAbs(double(std::sin(a)), 1e-4));
    REQUIRE_THAT(double(std::cos(w)), WithinAbs(double(std::cos(a)), 1e-4));
  }
}

TEST_CASE("ssa is invariant under a 2 pi shift of its input", "[math][ssa]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  for (int i = 0; i < 1000; ++i) {
    const double a = angle(rng);
    REQUIRE_THAT(auvlos::ssa(a + 2 * M_PI), WithinAbs(auvlos::ssa(a), 1e-12));
    REQUIRE_THAT(auvlos::ssa(a - 2 * M_PI), WithinAbs(auvlos::ssa(a), 1e-12));
  }
}

TEST_CASE("principal rotations follow the NED / ZYX conventions", "[math][rotation]") {
  const Eigen::Vector3d north(1, 0, 0);
  // Yaw +90 deg: the body x axis points east.
  CHECK((auvlos::rotZ(M_PI / 2) * north - Eigen::Vector3d(0, 1, 0)).norm() < 1e-12);
  // Pitch +90 deg (nose up): the body x axis points up, i.e. -z in NED.
  CHECK((auvlos::rotY(M_PI / 2) * north - Eigen::Vector3d(0, 0, -1)).norm() < 1e-12);
  // Roll +90 deg: the body y axis (starboard) points down.
  CHECK((auvlos::rotX(M_PI / 2) * Eigen::Vector3d(0, 1, 0) - Eigen::Vector3d(0, 0, 1)).norm() < 1e-12);
  const Eigen::Matrix3d r = auvlos::rotZyx(0.3, -0.2, 1.1);
  CHECK((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-12);
  CHECK_THAT(r.determinant(), WithinAbs(1.0, 1e-12));
  CHECK((r - auvlos::rotZ(1.1) * auvlos::rotY(-0.2) * auvlos::rotX(0.3)).norm() < 1e-15);
}

TEMPLATE_TEST_CASE("saturation and boundary layers stay within their bounds", "[math][sat]", float, double) {
  using T = TestType;
  CHECK(auvlos::sat(T(3)) == T(1));
  CHECK(auvlos::sat(T(-3)) == T(-1));
  CHECK(auvlos::sat(T(0.5)) == T(0.5));
  CHECK(auvlos::saturate(T(2), T(1.5)) == T(1.5));
  CHECK(auvlos::clamp(T(-4), T(-2), T(5)) == T(-2));
  CHECK(auvlos::switching(T(0.05), T(0.1), auvlos::BoundaryLayer::kSat) == T(0.5));
  CHECK(auvlos::switching(T(5), T(0.1), auvlos::BoundaryLayer::kSat) == T(1));
  CHECK_THAT(double(auvlos::switching(T(0.1), T(0.1), auvlos::BoundaryLayer::kTanh)),
             WithinAbs(std::tanh(1.0), 1e-6));
}

TEST_CASE("finite checks catch NaN and infinity in scalars and vectors", "[math][finite]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(auvlos::isFinite(1.0));
  CHECK_FALSE(auvlos::isFinite(nan));
  CHECK_FALSE(auvlos::isFinite(-inf));
  CHECK(auvlos::allFinite(1.0, 2.0, 3.0));
  CHECK_FALSE(auvlos::allFinite(1.0, nan, 3.0));
  CHECK(auvlos::isFinite(Eigen::Vector3d(1, 2, 3)));
  CHECK_FALSE(auvlos::isFinite(Eigen::Vector3d(1, inf, 3)));
}

TEMPLATE_TEST_CASE("allFinite finds one non-finite value at any position, whatever the magnitudes", "[math][finite]",
                   float, double) {
  using T = TestType;
  using L = std::numeric_limits<T>;
  // Finite extremes: the largest value, the smallest normal and subnormal, signed zeros.
  const T finite[] = {L::max(), -L::max(), L::min(), L::denorm_min(), T(0), -T(0), T(1)};
  const T bad[] = {L::quiet_NaN(), L::infinity(), -L::infinity()};
  CHECK(auvlos::allFinite(finite[0], finite[1], finite[2], finite[3], finite[4], finite[5], finite[6]));
  for (const T b : bad) {
    for (int pos = 0; pos < 7; ++pos) {
      T v[7];
      for (int i = 0; i < 7; ++i) {
        v[i] = i == pos ? b : finite[i];
      }
      CHECK_FALSE(auvlos::allFinite(v[0], v[1], v[2], v[3], v[4], v[5], v[6]));
    }
    CHECK_FALSE(auvlos::allFinite(b));
    CHECK_FALSE(auvlos::allFinite(L::max(), b));
    // An infinity of each sign together must not cancel.
    CHECK_FALSE(auvlos::allFinite(L::infinity(), -L::infinity()));
  }
  // Mixed argument types are tested one by one.
  CHECK(auvlos::allFinite(T(1), 2.0, 3.0f));
  CHECK_FALSE(auvlos::allFinite(T(1), std::numeric_limits<double>::infinity(), 3.0f));
}
