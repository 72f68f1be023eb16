// The trigonometry-free path rotation (from the segment direction) against the one built
// from the path angles, Rz(pi_h) Ry(pi_v), over random segments and the vertical case.
#include <catch2/catch.hpp>

#include <random>

#include "auvlos/guidance/path_frame.hpp"

using Catch::Matchers::WithinAbs;

TEMPLATE_TEST_CASE("the path rotation from the direction equals the one from the angles",
                   "[path_frame]", float, double) {
  using T = TestType;
  const double tol = sizeof(T) == 4 ? 2e-6 : 1e-14;
  std::mt19937 rng(20240605u);
  std::uniform_real_distribution<double> coord(-100.0, 100.0);
  for (int i = 0; i < 500; ++i) {
    const auvlos::Vec3<T> delta(static_cast<T>(coord(rng)), static_cast<T>(coord(rng)),
                                static_cast<T>(coord(rng)));
    const auvlos::Mat3<T> from_angles = auvlos::nedRotationPath(auvlos::pathAngles(delta));
    const auvlos::Mat3<T> from_direction = auvlos::nedRotationPath(delta);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        CHECK_THAT(static_cast<double>(from_direction(r, c)),
                   WithinAbs(static_cast<double>(from_angles(r, c)), tol));
      }
    }
  }
}

TEMPLATE_TEST_CASE("a descending vertical segment points the path axis straight down",
                   "[path_frame]", float, double) {
  using T = TestType;
  const auvlos::Mat3<T> r = auvlos::nedRotationPath(auvlos::Vec3<T>(T(0), T(0), T(5)));
  // pi_h = 0, pi_v = -pi/2: forward axis = +z (down), cross axis = +y (east).
  CHECK_THAT(static_cast<double>(r(2, 0)), WithinAbs(1.0, 1e-7));
  CHECK_THAT(static_cast<double>(r(0, 0)), WithinAbs(0.0, 1e-7));
  CHECK_THAT(static_cast<double>(r(1, 1)), WithinAbs(1.0, 1e-7));
}
