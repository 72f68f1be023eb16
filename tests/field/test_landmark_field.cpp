// Tests for include/auvlos/field/landmark_field.hpp (seed eq. 3-5).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "auvlos/field/landmark_field.hpp"

using auvlos::Status;
using Catch::Matchers::WithinAbs;

namespace {

template <class T>
double tol() {
  return sizeof(T) == sizeof(float) ? 1e-5 : 1e-12;
}

}  // namespace

TEMPLATE_TEST_CASE("landmark potential and gradient of one landmark match hand geometry", "[field][landmark]", float,
                   double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  auvlos::LandmarkField<T, 4> field;
  REQUIRE(field.add(V(3, 4, 0)) == Status::kOk);
  // q at the origin: |q1 - q| = 5, Q = -(3, 4, 0)/5, the flow points at the landmark.
  const auto s = field.evaluate(V(0, 0, 0));
  REQUIRE(s.status == Status::kOk);
  CHECK_THAT(double(s.potential_m), WithinAbs(5.0, 10 * tol<T>()));
  CHECK_THAT(double(s.gradient_ned.x()), WithinAbs(-0.6, tol<T>()));
  CHECK_THAT(double(s.gradient_ned.y()), WithinAbs(-0.8, tol<T>()));
  CHECK_THAT(double(s.gradient_ned.z()), WithinAbs(0.0, tol<T>()));
  CHECK_THAT(double(s.direction_ned.x()), WithinAbs(0.6, tol<T>()));
  CHECK_THAT(double(s.direction_ned.y()), WithinAbs(0.8, tol<T>()));
}

TEMPLATE_TEST_CASE("landmark potential and gradient of two landmarks match hand geometry", "[field][landmark]", float,
                   double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  auvlos::LandmarkField<T, 2> field;
  REQUIRE(field.add(V(-1, 0, 0)) == Status::kOk);
  REQUIRE(field.add(V(1, 0, 0)) == Status::kOk);

  // q = (0, 1): both landmarks sqrt(2) away; the unit vectors (-1,-1)/sqrt2 and (1,-1)/sqrt2
  // sum to (0, -sqrt2), so Q = (0, sqrt2) and the flow heads straight south to the pair.
  const auto above = field.evaluate(V(0, 1, 0));
  REQUIRE(above.status == Status::kOk);
  CHECK_THAT(double(above.potential_m), WithinAbs(2.0 * std::sqrt(2.0), 10 * tol<T>()));
  CHECK_THAT(double(above.gradient_ned.x()), WithinAbs(0.0, tol<T>()));
  CHECK_THAT(double(above.gradient_ned.y()), WithinAbs(std::sqrt(2.0), tol<T>()));
  CHECK_THAT(double(above.direction_ned.y()), WithinAbs(-1.0, tol<T>()));

  // Midpoint: the unit vectors cancel; U = 2 is the minimum and the direction is undefined.
  const auto mid = field.evaluate(V(0, 0, 0));
  CHECK(mid.status == Status::kLocalMinimum);
  CHECK_THAT(double(mid.potential_m), WithinAbs(2.0, tol<T>()));
  CHECK(mid.direction_ned.norm() == T(0));

  // On a landmark its own term is singular and left out: Q = -(-2, 0, 0)/2 = (1, 0, 0).
  const auto on = field.evaluate(V(1, 0, 0));
  REQUIRE(on.status == Status::kOk);
  CHECK_THAT(double(on.potential_m), WithinAbs(2.0, tol<T>()));
  CHECK_THAT(double(on.gradient_ned.x()), WithinAbs(1.0, tol<T>()));
  CHECK_THAT(double(on.direction_ned.x()), WithinAbs(-1.0, tol<T>()));

  CHECK(field.add(V(5, 5, 5)) == Status::kCapacityExceeded);
  CHECK(field.size() == 2);
}

TEMPLATE_TEST_CASE("landmark field sampled along a straight line points back onto the line", "[field][landmark]",
                   float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  auvlos::LandmarkField<T, 101> line;
  for (int i = -50; i <= 50; ++i) {
    REQUIRE(line.add(V(T(i), 0, 0)) == Status::kOk);
  }
  // Symmetric about x = 0: the flow at (0, y) is exactly towards the line (seed Fig. 4).
  for (const T y : {T(-20), T(-1), T(0.5), T(10)}) {
    const auto s = line.evaluate(V(0, y, 0));
    REQUIRE(s.status == Status::kOk);
    CHECK_THAT(double(s.direction_ned.x()), WithinAbs(0.0, 1e-5));
    CHECK_THAT(double(s.direction_ned.y()), WithinAbs(y > 0 ? -1.0 : 1.0, 1e-5));
  }
}

TEMPLATE_TEST_CASE("landmark field properties hold over random inputs", "[field][landmark]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> coord(-50.0, 50.0);
  const double fd_tol = sizeof(T) == sizeof(float) ? 2e-2 : 1e-6;
  const T h = sizeof(T) == sizeof(float) ? T(1e-2) : T(1e-5);
  for (int trial = 0; trial < 200; ++trial) {
    auvlos::LandmarkField<T, 8> field;
    auvlos::LandmarkField<T, 8> mirrored;  // every point reflected in the plane y = 0
    for (int i = 0; i < 8; ++i) {
      const V p(T(coord(rng)), T(coord(rng)), T(coord(rng)));
      REQUIRE(field.add(p) == Status::kOk);
      REQUIRE(mirrored.add(V(p.x(), -p.y(), p.z())) == Status::kOk);
    }
    const V q(T(coord(rng)), T(coord(rng)), T(coord(rng)));
    const auto s = field.evaluate(q);
    REQUIRE(s.status == Status::kOk);
    REQUIRE(std::isfinite(s.potential_m));
    REQUIRE(s.gradient_ned.allFinite());
    REQUIRE_THAT(double(s.direction_ned.norm()), WithinAbs(1.0, 1e-5));
    // Q = grad U, checked by central differences.
    for (int a = 0; a < 3; ++a) {
      V dq = V::Zero();
      dq[a] = h;
      const double fd = double(field.evaluate(q + dq).potential_m - field.evaluate(q - dq).potential_m) / double(2 * h);
      REQUIRE_THAT(double(s.gradient_ned[a]), WithinAbs(fd, fd_tol));
    }
    // Mirror symmetry: U unchanged, the y component of Q flips.
    const auto m = mirrored.evaluate(V(q.x(), -q.y(), q.z()));
    REQUIRE_THAT(double(m.potential_m), WithinAbs(double(s.potential_m), 1e-3));
    REQUIRE_THAT(double(m.gradient_ned.x()), WithinAbs(double(s.gradient_ned.x()), 1e-4));
    REQUIRE_THAT(double(m.gradient_ned.y()), WithinAbs(-double(s.gradient_ned.y()), 1e-4));
    REQUIRE_THAT(double(m.gradient_ned.z()), WithinAbs(double(s.gradient_ned.z()), 1e-4));
  }
}

TEMPLATE_TEST_CASE("landmark field reports bad input without crashing", "[field][landmark]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  auvlos::LandmarkField<T, 3> field;
  CHECK(field.evaluate(V(0, 0, 0)).status == Status::kNotInitialized);
  CHECK(field.add(V(nan, 0, 0)) == Status::kNonFiniteInput);
  CHECK(field.add(V(0, std::numeric_limits<T>::infinity(), 0)) == Status::kNonFiniteInput);
  CHECK(field.size() == 0);
  REQUIRE(field.add(V(1, 2, 3)) == Status::kOk);
  const auto s = field.evaluate(V(0, nan, 0));
  CHECK(s.status == Status::kNonFiniteInput);
  CHECK(std::isfinite(s.potential_m));
  CHECK(s.direction_ned.allFinite());
  field.clear();
  CHECK(field.size() == 0);
}
