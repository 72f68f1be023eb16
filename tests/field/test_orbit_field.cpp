// Tests for include/auvlos/field/orbit_field.hpp (Nelson et al. 2007).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "auvlos/field/orbit_field.hpp"
#include "auvlos/math/angles.hpp"
#include "field/field_test_helpers.hpp"

using auvlos::OrbitDirection;
using auvlos::Status;
using Catch::Matchers::WithinAbs;
using field_test::angleDiff;

namespace {

template <class T>
auvlos::OrbitField<T> makeOrbit(OrbitDirection dir, T radius = T(10), T k = T(2)) {
  auvlos::OrbitField<T> f;
  auvlos::OrbitFieldParams<T> p;
  p.gain = k;
  REQUIRE(f.setParams(p) == Status::kOk);
  REQUIRE(f.setOrbit(auvlos::Vec3<T>(0, 0, 15), radius, dir) == Status::kOk);
  return f;
}

}  // namespace

TEMPLATE_TEST_CASE("orbit field is tangent on the circle in the commanded direction", "[field][orbit]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  const T pi = auvlos::kPi<T>;
  auto cw = makeOrbit<T>(OrbitDirection::kClockwise);
  auto ccw = makeOrbit<T>(OrbitDirection::kCounterClockwise);
  // Due north of the centre: clockwise (seen from above, north up) heads east, ccw west.
  CHECK_THAT(angleDiff(cw.compute(V(10, 0, 15)).course_rad, pi / T(2)), WithinAbs(0.0, 1e-5));
  CHECK_THAT(angleDiff(ccw.compute(V(10, 0, 15)).course_rad, -pi / T(2)), WithinAbs(0.0, 1e-5));
  // Due east: clockwise heads south, ccw north.
  CHECK_THAT(angleDiff(cw.compute(V(0, 10, 15)).course_rad, pi), WithinAbs(0.0, 1e-5));
  CHECK_THAT(angleDiff(ccw.compute(V(0, 10, 15)).course_rad, T(0)), WithinAbs(0.0, 1e-5));
  CHECK_THAT(double(cw.compute(V(0, 10, 15)).cross_track_m), WithinAbs(0.0, 1e-5));
}

TEMPLATE_TEST_CASE("orbit field points inward outside and outward inside the circle", "[field][orbit]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> bearing(-3.1, 3.1);
  std::uniform_real_distribution<double> range(0.0, 100.0);
  for (const OrbitDirection dir : {OrbitDirection::kClockwise, OrbitDirection::kCounterClockwise}) {
    auto field = makeOrbit<T>(dir);
    auto mirrored = makeOrbit<T>(dir == OrbitDirection::kClockwise ? OrbitDirection::kCounterClockwise
                                                                   : OrbitDirection::kClockwise);
    const double lambda = dir == OrbitDirection::kClockwise ? 1.0 : -1.0;
    for (int i = 0; i < 300; ++i) {
      const T g = T(bearing(rng));
      const T d = T(range(rng));
      const V radial(std::cos(g), std::sin(g), 0);
      const V tangent(-std::sin(g), std::cos(g), 0);  // clockwise direction of travel at bearing g
      const auto out = field.compute(V(d * radial + V(0, 0, 15)));
      REQUIRE(out.status == Status::kOk);
      REQUIRE(std::isfinite(out.course_rad));
      const V course_dir(std::cos(out.course_rad), std::sin(out.course_rad), 0);
      const double radial_part = double(course_dir.dot(radial));
      if (d > T(10.5)) {
        REQUIRE(radial_part < 0.0);
      } else if (d < T(9.5)) {
        REQUIRE(radial_part > 0.0);
      }
      // Never against the orbit direction.
      REQUIRE(lambda * double(course_dir.dot(tangent)) >= -1e-5);
      // Mirror in the north axis (y -> -y) swaps the direction: course -> -course.
      const auto m = mirrored.compute(V(d * radial.x(), -d * radial.y(), 15));
      REQUIRE_THAT(angleDiff(m.course_rad, T(-out.course_rad)), WithinAbs(0.0, 1e-4));
    }
    // Far outside the course points at the centre.
    const auto far = field.compute(V(1e5, 0, 15));
    CHECK_THAT(angleDiff(far.course_rad, auvlos::kPi<T>), WithinAbs(0.0, 1e-3));
  }
}

TEMPLATE_TEST_CASE("orbit field gain changes the approach and the centre stays finite", "[field][orbit]", float,
                   double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  auto soft = makeOrbit<T>(OrbitDirection::kClockwise, T(10), T(0.5));
  auto sharp = makeOrbit<T>(OrbitDirection::kClockwise, T(10), T(5));
  // At d = 2 rho: chi_d - gamma = pi/2 + atan(k), steeper inward for the larger gain.
  const double soft_off = angleDiff(soft.compute(V(20, 0, 15)).course_rad, T(0));
  const double sharp_off = angleDiff(sharp.compute(V(20, 0, 15)).course_rad, T(0));
  CHECK_THAT(soft_off, WithinAbs(M_PI / 2 + std::atan(0.5), 1e-5));
  CHECK_THAT(sharp_off, WithinAbs(M_PI / 2 + std::atan(5.0), 1e-5));
  const auto centre = soft.compute(V(0, 0, 15));
  CHECK(centre.status == Status::kOk);
  CHECK(std::isfinite(centre.course_rad));
  CHECK_THAT(double(centre.cross_track_m), WithinAbs(-10.0, 1e-6));
}

TEMPLATE_TEST_CASE("orbit field rejects bad parameters and holds its command on bad input", "[field][orbit]", float,
                   double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  auvlos::OrbitField<T> field;
  CHECK(field.compute(V(0, 0, 0)).status == Status::kNotInitialized);
  auvlos::OrbitFieldParams<T> p;
  p.gain = T(0);
  CHECK(field.setParams(p) == Status::kInvalidParameter);
  p.gain = T(-1);
  CHECK(field.setParams(p) == Status::kInvalidParameter);
  p.gain = nan;
  CHECK(field.setParams(p) == Status::kNonFiniteInput);
  p.gain = T(1);
  p.vertical.lookahead_m = T(-1);
  CHECK(field.setParams(p) == Status::kInvalidParameter);
  CHECK(field.setOrbit(V(0, 0, 0), T(0), OrbitDirection::kClockwise) == Status::kInvalidParameter);
  CHECK(field.setOrbit(V(0, 0, 0), T(-3), OrbitDirection::kClockwise) == Status::kInvalidParameter);
  CHECK(field.setOrbit(V(0, 0, 0), nan, OrbitDirection::kClockwise) == Status::kNonFiniteInput);
  CHECK(field.setOrbit(V(0, 0, 0), T(5), static_cast<OrbitDirection>(3)) == Status::kInvalidParameter);
  REQUIRE(field.setOrbit(V(0, 0, 0), T(5), OrbitDirection::kCounterClockwise) == Status::kOk);
  const auto good = field.compute(V(3, 4, 1));
  REQUIRE(good.status == Status::kOk);
  const auto held = field.compute(V(3, std::numeric_limits<T>::infinity(), 1));
  CHECK(held.status == Status::kNonFiniteInput);
  CHECK(held.course_rad == good.course_rad);
  CHECK(held.pitch_rad == good.pitch_rad);
}
