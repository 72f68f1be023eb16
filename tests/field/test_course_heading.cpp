// headingForCourse: the heading that makes good a course, psi = chi - atan2(v, u).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "auvlos/field/path_field_common.hpp"

using Catch::Matchers::WithinAbs;

TEMPLATE_TEST_CASE("the heading for a course subtracts the crab angle of the velocity", "[field]", float, double) {
  using T = TestType;
  const T pi = auvlos::kPi<T>;
  const T tol = std::is_same<T, float>::value ? T(1e-6) : T(1e-14);
  // No sway: heading = course.
  CHECK_THAT(auvlos::headingForCourse(T(0.5), T(1.3), T(0)), WithinAbs(0.5, double(tol)));
  // u = v: the velocity points 45 deg to starboard of the bow, so steer 45 deg to port of the course.
  CHECK_THAT(auvlos::headingForCourse(pi / T(2), T(1), T(1)), WithinAbs(double(pi) / 4, double(tol)));
  // Sway to port (v < 0): steer to starboard of the course.
  CHECK_THAT(auvlos::headingForCourse(T(0), T(1), -T(1)), WithinAbs(double(pi) / 4, double(tol)));
  // The result is wrapped: -170 deg course with 20 deg crab is a 170 deg heading.
  CHECK_THAT(auvlos::headingForCourse(-T(170) * pi / T(180), std::cos(T(20) * pi / T(180)),
                                      std::sin(T(20) * pi / T(180))),
             WithinAbs(double(T(170) * pi / T(180)), double(T(20) * tol)));
}

TEMPLATE_TEST_CASE("the heading for a course ignores an undefined crab angle", "[field]", float, double) {
  using T = TestType;
  // At rest the crab angle is undefined: keep the course.
  CHECK(auvlos::headingForCourse(T(1), T(0.01), T(0.05)) == T(1));
  CHECK(auvlos::headingForCourse(T(1), std::numeric_limits<T>::quiet_NaN(), T(0.5)) == T(1));
  CHECK(auvlos::headingForCourse(T(-1), T(1), std::numeric_limits<T>::infinity()) == T(-1));
}
