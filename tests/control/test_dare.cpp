// Tests for include/auvlos/control/dare.hpp: closed-form scalar Riccati solution, a double
// integrator against the plain Riccati recursion run to its fixed point, the DARE residual,
// closed-loop stability, and the status of bad or unsolvable problems.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "auvlos/control/dare.hpp"
#include "control_test_support.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
template <class T>
double relTol() {
  return std::is_same<T, float>::value ? 2e-3 : 1e-8;
}
}  // namespace

TEMPLATE_TEST_CASE("scalar riccati iteration matches the closed-form root", "[control][dare]", float, double) {
  using T = TestType;
  // x+ = a x + b u, cost q x^2 + r u^2: b^2 P^2 + (r (1 - a^2) - q b^2) P - q r = 0, positive root.
  const double a = 1.2, b = 0.5, q = 1.0, r = 2.0;
  const double c1 = r * (1 - a * a) - q * b * b;
  const double p_exact = (-c1 + std::sqrt(c1 * c1 + 4 * b * b * q * r)) / (2 * b * b);
  const double k_exact = a * b * p_exact / (r + b * b * p_exact);
  using M1 = Eigen::Matrix<T, 1, 1>;
  const auto res = auvlos::solveDare<T, 1, 1>(M1::Constant(T(a)), M1::Constant(T(b)), M1::Constant(T(q)),
                                              M1::Constant(T(r)));
  REQUIRE(res.status == auvlos::Status::kOk);
  CHECK(res.iterations > 1);
  CHECK_THAT(double(res.cost(0, 0)), WithinRel(p_exact, relTol<T>()));
  CHECK_THAT(double(res.gain(0, 0)), WithinRel(k_exact, relTol<T>()));
  CHECK(std::abs(a - b * k_exact) < 1.0);  // the unstable plant is stabilised
}

TEMPLATE_TEST_CASE("double integrator riccati solution matches the converged riccati recursion", "[control][dare]",
                   float, double) {
  using T = TestType;
  const double h = 0.5;
  Eigen::Matrix2d a;
  a << 1, h, 0, 1;
  const Eigen::Vector2d b(h * h / 2, h);
  const Eigen::Matrix2d q = Eigen::Vector2d(1.0, 0.5).asDiagonal();
  const double r = 0.1;

  // Independent solution: the plain recursion, many small steps instead of doubling.
  const Eigen::Matrix2d p_ref =
      auvlos_test::riccatiRecursion<2, 1>(a, b, q, Eigen::Matrix<double, 1, 1>::Constant(r));
  REQUIRE(p_ref.allFinite());
  REQUIRE(p_ref.determinant() > 0);

  const auto res = auvlos::solveDare<T, 2, 1>(a.cast<T>(), b.cast<T>(), q.cast<T>(),
                                              Eigen::Matrix<T, 1, 1>::Constant(T(r)));
  REQUIRE(res.status == auvlos::Status::kOk);
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      CHECK_THAT(double(res.cost(i, j)), WithinRel(p_ref(i, j), relTol<T>()));
    }
  }
  // The DARE residual vanishes and the gain is (R + B'PB)^-1 B'PA for the same P.
  const Eigen::Matrix2d p = res.cost.template cast<double>();
  const Eigen::RowVector2d k_ref = (b.transpose() * p * a) / (r + b.dot(p * b));
  const Eigen::Matrix2d residual =
      q + a.transpose() * p * a - a.transpose() * p * b * k_ref - p;
  CHECK(residual.cwiseAbs().maxCoeff() < relTol<T>() * 10 * p.cwiseAbs().maxCoeff());
  CHECK((res.gain.template cast<double>() - k_ref).cwiseAbs().maxCoeff() < relTol<T>() * 10 * k_ref.norm());
  // Closed loop stable.
  const Eigen::Matrix2d acl = a - b * res.gain.template cast<double>();
  CHECK(auvlos_test::isSchurStable<2>(acl));
  CHECK_FALSE(auvlos_test::isSchurStable<2>(a));  // the open loop is not
}

TEST_CASE("riccati iteration reports not converged when the budget is too small or the plant unstabilisable",
          "[control][dare]") {
  using M1 = Eigen::Matrix<double, 1, 1>;
  const auto tight = auvlos::solveDare<double, 1, 1>(M1::Constant(1.2), M1::Constant(0.5), M1::Constant(1.0),
                                                     M1::Constant(2.0), 3);
  CHECK(tight.status == auvlos::Status::kNotConverged);
  CHECK(tight.iterations == 3);
  CHECK(tight.cost.allFinite());
  const auto unstab = auvlos::solveDare<double, 1, 1>(M1::Constant(2.0), M1::Constant(0.0), M1::Constant(1.0),
                                                      M1::Constant(1.0));
  CHECK(unstab.status == auvlos::Status::kNotConverged);
}

TEST_CASE("riccati iteration rejects bad weights and non-finite matrices", "[control][dare]") {
  using M2 = Eigen::Matrix2d;
  using V2 = Eigen::Vector2d;
  using M1 = Eigen::Matrix<double, 1, 1>;
  M2 a;
  a << 1, 0.1, 0, 1;
  const V2 b(0.005, 0.1);
  const M2 q = M2::Identity();
  CHECK(auvlos::solveDare<double, 2, 1>(a, b, q, M1::Constant(1.0)).status == auvlos::Status::kOk);
  CHECK(auvlos::solveDare<double, 2, 1>(a, b, q, M1::Constant(0.0)).status == auvlos::Status::kInvalidParameter);
  CHECK(auvlos::solveDare<double, 2, 1>(a, b, q, M1::Constant(-1.0)).status == auvlos::Status::kInvalidParameter);
  M2 q_asym = q;
  q_asym(0, 1) = 0.5;
  CHECK(auvlos::solveDare<double, 2, 1>(a, b, q_asym, M1::Constant(1.0)).status ==
        auvlos::Status::kInvalidParameter);
  CHECK(auvlos::solveDare<double, 2, 1>(a, b, -q, M1::Constant(1.0)).status == auvlos::Status::kInvalidParameter);
  CHECK(auvlos::solveDare<double, 2, 1>(a, b, q, M1::Constant(1.0), 0).status == auvlos::Status::kInvalidParameter);
  CHECK(auvlos::solveDare<double, 2, 1>(a, b, q, M1::Constant(1.0), 10, 0.0).status ==
        auvlos::Status::kInvalidParameter);
  M2 a_nan = a;
  a_nan(1, 0) = std::numeric_limits<double>::quiet_NaN();
  const auto r_nan = auvlos::solveDare<double, 2, 1>(a_nan, b, q, M1::Constant(1.0));
  CHECK(r_nan.status == auvlos::Status::kNonFiniteInput);
  CHECK(r_nan.gain.allFinite());
  CHECK(auvlos::solveDare<double, 2, 1>(a, V2(INFINITY, 0), q, M1::Constant(1.0)).status ==
        auvlos::Status::kNonFiniteInput);
  // Positive semidefinite Q (a zero weight) is allowed.
  const M2 q_psd = V2(1.0, 0.0).asDiagonal();
  CHECK(auvlos::solveDare<double, 2, 1>(a, b, q_psd, M1::Constant(1.0)).status == auvlos::Status::kOk);
}
