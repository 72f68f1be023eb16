// Tests for include/auvlos/field/potential_terms.hpp and potential_field.hpp (seed eq. 1-2).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "auvlos/field/potential_field.hpp"

using auvlos::Status;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

template <class T>
auvlos::PotentialFieldParams<T> gains(T zeta, T d_star, T eta, T rho0) {
  auvlos::PotentialFieldParams<T> p;
  p.attractive_gain = zeta;
  p.switch_distance_m = d_star;
  p.repulsive_gain = eta;
  p.influence_distance_m = rho0;
  return p;
}

}  // namespace

TEMPLATE_TEST_CASE("attractive potential is quadratic inside the switch distance and conic beyond", "[field][potential]",
                   float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  // zeta = 2, d* = 3: U(1) = 1, U(3) = 9, U(5) = 3*2*5 - 0.5*2*9 = 21; |grad U(5)| = zeta d* = 6.
  CHECK_THAT(double(auvlos::attractivePotential(T(1), T(2), T(3))), WithinAbs(1.0, 1e-6));
  CHECK_THAT(double(auvlos::attractivePotential(T(3), T(2), T(3))), WithinAbs(9.0, 1e-6));
  CHECK_THAT(double(auvlos::attractivePotential(T(5), T(2), T(3))), WithinAbs(21.0, 1e-5));
  const V g_far = auvlos::attractiveGradient(V(0, 5, 0), T(2), T(3));
  CHECK_THAT(double(g_far.y()), WithinAbs(6.0, 1e-6));
  const V g_near = auvlos::attractiveGradient(V(1, 0, 0), T(2), T(3));
  CHECK_THAT(double(g_near.x()), WithinAbs(2.0, 1e-6));
}

TEMPLATE_TEST_CASE("attractive potential value and gradient are continuous at the switch distance",
                   "[field][potential]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  const T zeta = T(1.7);
  const T d_star = T(4);
  const T eps = T(1e-3);
  const V dir = V(1, 2, -2) / T(3);
  const T u_in = auvlos::attractivePotential(d_star - eps, zeta, d_star);
  const T u_out = auvlos::attractivePotential(d_star + eps, zeta, d_star);
  // Both sides approach 0.5 zeta d*^2 and differ by about 2 eps |dU/dd| = 2 eps zeta d*.
  CHECK_THAT(double(u_out - u_in), WithinAbs(double(T(2) * eps * zeta * d_star), 1e-3));
  const V g_in = auvlos::attractiveGradient(V((d_star - eps) * dir), zeta, d_star);
  const V g_out = auvlos::attractiveGradient(V((d_star + eps) * dir), zeta, d_star);
  CHECK_THAT(double((g_out - g_in).norm()), WithinAbs(0.0, 2e-3));
  CHECK_THAT(double(g_out.norm()), WithinRel(double(zeta * d_star), 1e-5));
}

TEMPLATE_TEST_CASE("repulsive potential vanishes outside the influence distance and matches hand values inside",
                   "[field][potential]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  auvlos::PotentialField<T, 2> field;
  REQUIRE(field.setParams(gains(T(1), T(10), T(9), T(3))) == Status::kOk);
  REQUIRE(field.setGoal(V(0, 0, 0)) == Status::kOk);
  REQUIRE(field.addObstacle(V(20, 0, 0), T(2)) == Status::kOk);
  // Outside rho0: surface distance 3.5 > 3, so only the attraction remains.
  const auto out = field.evaluate(V(20, 5.5, 0));
  REQUIRE(out.status == Status::kOk);
  CHECK(out.force_ned == out.attractive_force_ned);
  CHECK_THAT(double(out.clearance_m), WithinAbs(3.5, 1e-5));
  // Inside: centre distance 3, rho = 1: U_rep = 0.5*9*(1 - 1/3)^2 = 2, |F_rep| = 9*(2/3)/1 = 6, outward (+y).
  const auto in = field.evaluate(V(20, 3, 0));
  const T u_att = auvlos::attractivePotential(V(20, 3, 0).norm(), T(1), T(10));
  CHECK_THAT(double(in.potential - u_att), WithinAbs(2.0, 1e-4));
  const V f_rep = in.force_ned - in.attractive_force_ned;
  CHECK_THAT(double(f_rep.x()), WithinAbs(0.0, 1e-5));
  CHECK_THAT(double(f_rep.y()), WithinAbs(6.0, 1e-4));
  CHECK_THAT(double(in.clearance_m), WithinAbs(1.0, 1e-5));
}

TEMPLATE_TEST_CASE("total force is minus the gradient of the total potential", "[field][potential]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  const bool is_float = sizeof(T) == sizeof(float);
  const T h = is_float ? T(2e-3) : T(1e-6);
  const double rel = is_float ? 2e-2 : 1e-5;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-30.0, 30.0);
  auvlos::PotentialField<T, 3> field;
  REQUIRE(field.setParams(gains(T(0.5), T(8), T(40), T(6))) == Status::kOk);
  REQUIRE(field.setGoal(V(25, -5, 2)) == Status::kOk);
  REQUIRE(field.addObstacle(V(0, 0, 0), T(4)) == Status::kOk);
  REQUIRE(field.addObstacle(V(10, 8, 0), T(3)) == Status::kOk);
  REQUIRE(field.addObstacle(V(-12, -6, 3), T(5)) == Status::kOk);
  int checked_inside_influence = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const V q(T(coord(rng)), T(coord(rng)), T(coord(rng) / 5));
    const auto s = field.evaluate(q);
    REQUIRE(s.status == Status::kOk);
    REQUIRE(s.force_ned.allFinite());
    REQUIRE(std::isfinite(s.potential));
    if (s.clearance_m < T(0.5)) {
      continue;  // too close to a surface for a finite difference (and inside obstacles)
    }
    checked_inside_influence += s.clearance_m < T(6) ? 1 : 0;
    for (int a = 0; a < 3; ++a) {
      V dq = V::Zero();
      dq[a] = h;
      const double fd =
          -(double(field.evaluate(q + dq).potential) - double(field.evaluate(q - dq).potential)) / (2.0 * double(h));
      REQUIRE_THAT(double(s.force_ned[a]), WithinAbs(fd, rel * (1.0 + std::abs(fd))));
    }
  }
  CHECK(checked_inside_influence > 20);  // the repulsive terms were exercised
}

TEMPLATE_TEST_CASE("potential field is symmetric under a mirror of the plane", "[field][potential]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  auvlos::PotentialField<T, 2> field;
  REQUIRE(field.setGoal(V(50, 0, 0)) == Status::kOk);
  REQUIRE(field.addObstacle(V(20, 4, 0), T(3)) == Status::kOk);
  REQUIRE(field.addObstacle(V(20, -4, 0), T(3)) == Status::kOk);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coord(-10.0, 40.0);
  for (int trial = 0; trial < 200; ++trial) {
    const V q(T(coord(rng)), T(coord(rng) / 2), 0);
    const auto a = field.evaluate(q);
    const auto b = field.evaluate(V(q.x(), -q.y(), 0));
    REQUIRE_THAT(double(a.potential), WithinRel(double(b.potential), 1e-4));
    REQUIRE_THAT(double(a.force_ned.x()), WithinAbs(double(b.force_ned.x()), 1e-3 * (1 + std::abs(double(a.force_ned.x())))));
    REQUIRE_THAT(double(a.force_ned.y()), WithinAbs(-double(b.force_ned.y()), 1e-3 * (1 + std::abs(double(a.force_ned.y())))));
  }
  // On the mirror line the lateral forces cancel exactly.
  CHECK_THAT(double(field.evaluate(V(15, 0, 0)).force_ned.y()), WithinAbs(0.0, 1e-6));
}

TEMPLATE_TEST_CASE("potential field rejects bad parameters obstacles and goals", "[field][potential]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  auvlos::PotentialField<T, 2> field;
  CHECK(field.evaluate(V(0, 0, 0)).status == Status::kNotInitialized);
  CHECK(field.setParams(gains(T(0), T(1), T(1), T(1))) == Status::kInvalidParameter);
  CHECK(field.setParams(gains(T(1), T(-1), T(1), T(1))) == Status::kInvalidParameter);
  CHECK(field.setParams(gains(T(1), T(1), T(0), T(1))) == Status::kInvalidParameter);
  CHECK(field.setParams(gains(T(1), T(1), T(1), T(0))) == Status::kInvalidParameter);
  CHECK(field.setParams(gains(T(1), T(1), T(1), T(-2))) == Status::kInvalidParameter);
  CHECK(field.setParams(gains(nan, T(1), T(1), T(1))) == Status::kNonFiniteInput);
  CHECK(field.params().influence_distance_m == auvlos::PotentialFieldParams<T>{}.influence_distance_m);

  CHECK(field.addObstacle(V(0, 0, 0), T(0)) == Status::kInvalidParameter);
  CHECK(field.addObstacle(V(0, 0, 0), T(-1)) == Status::kInvalidParameter);
  CHECK(field.addObstacle(V(0, 0, 0), nan) == Status::kNonFiniteInput);
  CHECK(field.addObstacle(V(nan, 0, 0), T(1)) == Status::kNonFiniteInput);
  REQUIRE(field.addObstacle(V(10, 0, 0), T(2)) == Status::kOk);
  CHECK(field.setGoal(V(11, 0, 0)) == Status::kInvalidParameter);  // inside the obstacle
  CHECK(field.setGoal(V(0, nan, 0)) == Status::kNonFiniteInput);
  CHECK_FALSE(field.hasGoal());
  REQUIRE(field.setGoal(V(0, 0, 0)) == Status::kOk);
  CHECK(field.addObstacle(V(0, 1, 0), T(3)) == Status::kInvalidParameter);  // would swallow the goal
  REQUIRE(field.addObstacle(V(-10, 0, 0), T(2)) == Status::kOk);
  CHECK(field.addObstacle(V(20, 0, 0), T(2)) == Status::kCapacityExceeded);
  CHECK(field.obstacleCount() == 2);

  // Samples inside an obstacle and at its centre stay finite (for plots).
  for (const V& q : {V(10, 0, 0), V(10.5, 0.5, 0), V(T(8.0005), 0, 0)}) {
    const auto s = field.evaluate(q);
    CHECK(s.status == Status::kOk);
    CHECK(std::isfinite(s.potential));
    CHECK(s.force_ned.allFinite());
    CHECK(s.clearance_m <= T(0.001));
  }
  const auto bad = field.evaluate(V(nan, 0, 0));
  CHECK(bad.status == Status::kNonFiniteInput);
  CHECK(bad.force_ned.allFinite());
}

TEMPLATE_TEST_CASE("segment clearance detects a segment that cuts an obstacle", "[field][potential]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  auvlos::PotentialField<T, 1> field;
  CHECK(field.segmentClearance(V(0, 0, 0), V(1, 0, 0)) == auvlos::PotentialField<T, 1>::kNoObstacleClearance);
  REQUIRE(field.addObstacle(V(10, 0, 0), T(2)) == Status::kOk);
  // Segment along y = 3 passes 3 m from the centre: clearance 1; along y = 1 it cuts the sphere.
  CHECK_THAT(double(field.segmentClearance(V(0, 3, 0), V(20, 3, 0))), WithinAbs(1.0, 1e-5));
  CHECK(field.segmentClearance(V(0, 1, 0), V(20, 1, 0)) < T(0));
  // Segment ending before the sphere: clearance from its end point, |(5,0) - (10,0)| - 2 = 3.
  CHECK_THAT(double(field.segmentClearance(V(0, 0, 0), V(5, 0, 0))), WithinAbs(3.0, 1e-5));
}
