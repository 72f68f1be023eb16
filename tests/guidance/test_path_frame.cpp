// Tests for include/auvlos/guidance/path_frame.hpp: path angles, path frame, errors, p*.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "auvlos/guidance/path_frame.hpp"
#include "auvlos/math/rotation.hpp"

using Catch::Matchers::WithinAbs;

TEMPLATE_TEST_CASE("a climbing segment has a positive elevation and a nose-up path frame", "[guidance][path_frame]",
                   float, double) {
  using T = TestType;
  // 10 m north while climbing 10 m (dz < 0 in NED): 45 degrees up.
  const auvlos::Vec3<T> delta(T(10), T(0), T(-10));
  const auto a = auvlos::pathAngles(delta);
  CHECK_THAT(double(a.azimuth_rad), WithinAbs(0.0, 1e-7));
  CHECK_THAT(double(a.elevation_rad), WithinAbs(auvlos::kPi<double> / 4, 1e-6));
  // theta > 0 is nose up: a body pitched by the path elevation points up the segment.
  const auvlos::Vec3<T> forward = auvlos::rotY(a.elevation_rad) * auvlos::Vec3<T>::UnitX();
  CHECK(forward.z() < T(0));
  // A diving segment has a negative elevation.
  CHECK(auvlos::pathAngles(auvlos::Vec3<T>(T(3), T(4), T(5))).elevation_rad < T(0));
}

TEMPLATE_TEST_CASE("the path frame maps its forward axis onto the segment direction", "[guidance][path_frame]",
                   float, double) {
  using T = TestType;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  for (int i = 0; i < 2000; ++i) {
    const auvlos::Vec3<T> delta(T(u(rng)), T(u(rng)), T(u(rng)));
    if (delta.norm() < T(1)) {
      continue;
    }
    const auvlos::Mat3<T> r = auvlos::nedRotationPath(auvlos::pathAngles(delta));
    const auvlos::Vec3<T> forward = r * auvlos::Vec3<T>::UnitX();
    const auvlos::Vec3<T> unit = delta / delta.norm();
    REQUIRE_THAT(double((forward - unit).norm()), WithinAbs(0.0, 1e-5));
    // The path y axis is horizontal (starboard), the path z axis has a downward component.
    REQUIRE_THAT(double((r * auvlos::Vec3<T>::UnitY()).z()), WithinAbs(0.0, 1e-6));
    REQUIRE((r * auvlos::Vec3<T>::UnitZ()).z() >= T(0));
  }
}

TEMPLATE_TEST_CASE("path errors match hand-worked geometry", "[guidance][path_frame]", float, double) {
  using T = TestType;
  const auvlos::Vec3<T> origin = auvlos::Vec3<T>::Zero();
  {  // northbound level leg: east is starboard, negative z is above
    const auto a = auvlos::pathAngles(auvlos::Vec3<T>(T(10), T(0), T(0)));
    const auto e = auvlos::pathErrors(auvlos::Vec3<T>(T(5), T(3), T(-2)), origin, a);
    CHECK_THAT(double(e.along_track_m), WithinAbs(5.0, 1e-5));
    CHECK_THAT(double(e.cross_track_m), WithinAbs(3.0, 1e-5));
    CHECK_THAT(double(e.vertical_track_m), WithinAbs(-2.0, 1e-5));
  }
  {  // eastbound level leg from (0, 10, 0): south is starboard
    const auvlos::Vec3<T> start(T(0), T(10), T(0));
    const auto a = auvlos::pathAngles(auvlos::Vec3<T>(T(0), T(10), T(0)));
    const auto e = auvlos::pathErrors(auvlos::Vec3<T>(T(-3), T(14), T(1)), start, a);
    CHECK_THAT(double(e.along_track_m), WithinAbs(4.0, 1e-5));
    CHECK_THAT(double(e.cross_track_m), WithinAbs(3.0, 1e-5));
    CHECK_THAT(double(e.vertical_track_m), WithinAbs(1.0, 1e-5));
  }
  {  // 45-degree climb north: the point (10, 0, 0) lies 10 m below the line's point (10, 0, -10)
    const auto a = auvlos::pathAngles(auvlos::Vec3<T>(T(10), T(0), T(-10)));
    const auto e = auvlos::pathErrors(auvlos::Vec3<T>(T(10), T(0), T(0)), origin, a);
    CHECK_THAT(double(e.along_track_m), WithinAbs(10.0 / std::sqrt(2.0), 1e-5));
    CHECK_THAT(double(e.cross_track_m), WithinAbs(0.0, 1e-5));
    CHECK_THAT(double(e.vertical_track_m), WithinAbs(10.0 / std::sqrt(2.0), 1e-5));
  }
}

TEMPLATE_TEST_CASE("the along-track fraction is zero at the start and one at the end plane", "[guidance][path_frame]",
                   float, double) {
  using T = TestType;
  const auvlos::Vec3<T> w0(T(0), T(0), T(0));
  const auvlos::Vec3<T> w1(T(10), T(0), T(0));
  CHECK_THAT(double(auvlos::alongTrackFraction(w0, w0, w1)), WithinAbs(0.0, 1e-7));
  CHECK_THAT(double(auvlos::alongTrackFraction(auvlos::Vec3<T>(T(5), T(7), T(3)), w0, w1)), WithinAbs(0.5, 1e-6));
  CHECK_THAT(double(auvlos::alongTrackFraction(auvlos::Vec3<T>(T(10), T(-3), T(0)), w0, w1)), WithinAbs(1.0, 1e-6));
  // Divided by |delta|^2 (the seed's typo divides by |delta| once, which would give 20 here).
  const auvlos::Vec3<T> w2(T(20), T(0), T(0));
  CHECK_THAT(double(auvlos::alongTrackFraction(w2, w0, w2)), WithinAbs(1.0, 1e-6));
}
