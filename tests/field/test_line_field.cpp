// Tests for include/auvlos/field/line_field.hpp and path_field_common.hpp (Nelson et al. 2007).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "auvlos/field/line_field.hpp"
#include "auvlos/math/angles.hpp"
#include "field/field_test_helpers.hpp"

using auvlos::Status;
using Catch::Matchers::WithinAbs;
using field_test::angleDiff;

namespace {

template <class T>
auvlos::LineField<T> makeLine(T course_rad, T chi_inf = auvlos::kPi<T> / T(3), T k = T(0.1)) {
  auvlos::LineField<T> f;
  auvlos::LineFieldParams<T> p;
  p.approach_angle_rad = chi_inf;
  p.gain_per_m = k;
  REQUIRE(f.setParams(p) == Status::kOk);
  REQUIRE(f.setLine(auvlos::Vec3<T>(0, 0, 20), course_rad) == Status::kOk);
  return f;
}

}  // namespace

TEMPLATE_TEST_CASE("line field course equals the line course on the line", "[field][line]", float, double) {
  using T = TestType;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-3.1, 3.1);
  std::uniform_real_distribution<double> along(-500.0, 500.0);
  for (int i = 0; i < 200; ++i) {
    const T course = T(angle(rng));
    auto field = makeLine(course);
    const T s = T(along(rng));
    const auto out = field.compute(auvlos::Vec3<T>(s * std::cos(course), s * std::sin(course), 20));
    REQUIRE(out.status == Status::kOk);
    REQUIRE_THAT(double(out.cross_track_m), WithinAbs(0.0, 1e-3));
    REQUIRE_THAT(angleDiff(out.course_rad, course), WithinAbs(0.0, 1e-4));
  }
}

TEMPLATE_TEST_CASE("line field approaches at chi_inf from the correct side far from the line", "[field][line]", float,
                   double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  const T chi_inf = auvlos::kPi<T> / T(3);
  const T half_pi = auvlos::kPi<T> / T(2);
  {
    // Line heading north; a vehicle 100 km east is to starboard and must head north-west.
    auto field = makeLine(T(0), chi_inf);
    const auto east = field.compute(V(0, 1e5, 20));
    CHECK(east.cross_track_m > T(0));
    CHECK_THAT(angleDiff(east.course_rad, -chi_inf), WithinAbs(0.0, 2e-4));
    const auto west = field.compute(V(0, -1e5, 20));
    CHECK(west.cross_track_m < T(0));
    CHECK_THAT(angleDiff(west.course_rad, chi_inf), WithinAbs(0.0, 2e-4));
  }
  {
    // Line heading east; starboard is south. From the south it must turn towards north-east.
    auto field = makeLine(half_pi, chi_inf);
    const auto south = field.compute(V(-1e5, 0, 20));
    CHECK_THAT(double(south.cross_track_m), WithinAbs(1e5, 1.0));
    CHECK_THAT(angleDiff(south.course_rad, half_pi - chi_inf), WithinAbs(0.0, 2e-4));
    CHECK(std::cos(south.course_rad) > T(0));  // has a northward component, towards the line
  }
  {
    // e_y = 1/k gives atan(1) = pi/4, so chi_d = chi_q - chi_inf / 2.
    auto field = makeLine(T(0), chi_inf, T(0.1));
    CHECK_THAT(angleDiff(field.compute(V(3, 10, 20)).course_rad, -chi_inf / T(2)), WithinAbs(0.0, 1e-5));
  }
}

TEMPLATE_TEST_CASE("line field is antisymmetric about the line and its outputs are finite", "[field][line]", float,
                   double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> angle(-3.1, 3.1);
  std::uniform_real_distribution<double> offset(-300.0, 300.0);
  for (int i = 0; i < 300; ++i) {
    const T course = T(angle(rng));
    auto field = makeLine(course);
    const T s = T(offset(rng));
    const T e = T(offset(rng));
    const V along(std::cos(course), std::sin(course), 0);
    const V starboard(-std::sin(course), std::cos(course), 0);
    const auto a = field.compute(V(s * along + e * starboard + V(0, 0, 20)));
    const auto b = field.compute(V(s * along - e * starboard + V(0, 0, 20)));
    REQUIRE(a.status == Status::kOk);
    REQUIRE(std::isfinite(a.course_rad));
    REQUIRE(std::isfinite(a.pitch_rad));
    REQUIRE_THAT(double(a.cross_track_m), WithinAbs(double(e), 1e-3 * (1 + std::abs(double(e)))));
    REQUIRE_THAT(angleDiff(a.course_rad, course), WithinAbs(-angleDiff(b.course_rad, course), 1e-4));
    // Never more than chi_inf off the line course, and always turning towards the line.
    REQUIRE(std::abs(angleDiff(a.course_rad, course)) <= double(field.params().approach_angle_rad) + 1e-5);
    if (std::abs(e) > T(1)) {
      REQUIRE(angleDiff(a.course_rad, course) * double(e) < 0.0);
    }
  }
}

TEMPLATE_TEST_CASE("depth LOS pitches up below the desired depth and is limited", "[field][line]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  auto field = makeLine(T(0));
  // Desired depth 20 m, look-ahead 10 m: 30 m depth is 10 m below -> atan2(10, 10) = pi/4,
  // limited to the default 30 deg.
  const auto below = field.compute(V(0, 0, 30));
  CHECK(below.depth_error_m == T(10));
  CHECK_THAT(double(below.pitch_rad), WithinAbs(double(auvlos::kPi<T> / T(6)), 1e-6));
  const auto little_above = field.compute(V(0, 0, 18));
  CHECK_THAT(double(little_above.pitch_rad), WithinAbs(std::atan2(-2.0, 10.0), 1e-6));
  CHECK(field.compute(V(0, 0, 20)).pitch_rad == T(0));
  CHECK_THAT(double(auvlos::depthLosPitch(T(5), T(5), T(1.5))), WithinAbs(double(auvlos::kPi<T> / T(4)), 1e-6));
}

TEMPLATE_TEST_CASE("line field rejects bad parameters and holds its command on bad input", "[field][line]", float,
                   double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  auvlos::LineField<T> field;
  CHECK(field.compute(V(0, 0, 0)).status == Status::kNotInitialized);
  auvlos::LineFieldParams<T> p;
  p.approach_angle_rad = T(0);
  CHECK(field.setParams(p) == Status::kInvalidParameter);
  p.approach_angle_rad = auvlos::kPi<T> / T(2) + T(0.01);
  CHECK(field.setParams(p) == Status::kInvalidParameter);
  p.approach_angle_rad = auvlos::kPi<T> / T(2);  // the boundary is allowed
  CHECK(field.setParams(p) == Status::kOk);
  p.gain_per_m = T(0);
  CHECK(field.setParams(p) == Status::kInvalidParameter);
  p.gain_per_m = nan;
  CHECK(field.setParams(p) == Status::kNonFiniteInput);
  p = auvlos::LineFieldParams<T>{};
  p.vertical.lookahead_m = T(0);
  CHECK(field.setParams(p) == Status::kInvalidParameter);
  p.vertical.lookahead_m = T(10);
  p.vertical.max_pitch_rad = auvlos::kPi<T> / T(2);
  CHECK(field.setParams(p) == Status::kInvalidParameter);
  p.vertical.max_pitch_rad = nan;
  CHECK(field.setParams(p) == Status::kNonFiniteInput);
  CHECK(field.params().approach_angle_rad == auvlos::kPi<T> / T(2));  // the last accepted set

  CHECK(field.setLine(V(nan, 0, 0), T(0)) == Status::kNonFiniteInput);
  CHECK(field.setLine(V(0, 0, 0), nan) == Status::kNonFiniteInput);
  REQUIRE(field.setLine(V(0, 0, 5), T(1)) == Status::kOk);
  const auto good = field.compute(V(10, 3, 8));
  REQUIRE(good.status == Status::kOk);
  const auto held = field.compute(V(nan, 3, 8));
  CHECK(held.status == Status::kNonFiniteInput);
  CHECK(held.course_rad == good.course_rad);
  CHECK(held.pitch_rad == good.pitch_rad);
}
