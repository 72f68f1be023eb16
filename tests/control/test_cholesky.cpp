// Tests for include/auvlos/control/detail/cholesky.hpp (the allocation-free solver of the DARE).
#include <catch2/catch.hpp>

#include <random>

#include <Eigen/Cholesky>

#include "auvlos/control/detail/cholesky.hpp"

TEMPLATE_TEST_CASE("cholesky factor reproduces a hand-worked factor", "[control][cholesky]", float, double) {
  using T = TestType;
  // A = L L^T with L = [[2,0,0],[1,3,0],[-1,2,1]] (worked by hand).
  Eigen::Matrix<T, 3, 3> l_true;
  l_true << 2, 0, 0, 1, 3, 0, -1, 2, 1;
  const Eigen::Matrix<T, 3, 3> a = l_true * l_true.transpose();
  Eigen::Matrix<T, 3, 3> l;
  REQUIRE(auvlos::detail::choleskyFactor(a, l));
  CHECK((l - l_true).cwiseAbs().maxCoeff() < T(1e-5));
  Eigen::Matrix<T, 3, 2> b;
  b << 1, 0, 0, 1, 2, -1;
  const Eigen::Matrix<T, 3, 2> x = auvlos::detail::choleskySolve(l, b);
  CHECK((a * x - b).cwiseAbs().maxCoeff() < T(1e-4));
}

TEST_CASE("cholesky solve agrees with Eigen on random positive-definite systems", "[control][cholesky]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix4d m;
    for (int i = 0; i < 16; ++i) {
      m(i) = u(rng);
    }
    const Eigen::Matrix4d a = m * m.transpose() + 0.1 * Eigen::Matrix4d::Identity();
    Eigen::Matrix<double, 4, 3> b;
    for (int i = 0; i < 12; ++i) {
      b(i) = u(rng);
    }
    Eigen::Matrix4d l;
    REQUIRE(auvlos::detail::choleskyFactor(a, l));
    const Eigen::Matrix<double, 4, 3> x = auvlos::detail::choleskySolve(l, b);
    const Eigen::Matrix<double, 4, 3> x_eigen = a.llt().solve(b);
    REQUIRE((x - x_eigen).cwiseAbs().maxCoeff() < 1e-9 * (1.0 + x_eigen.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("cholesky factor rejects matrices that are not positive definite", "[control][cholesky]") {
  Eigen::Matrix2d l;
  Eigen::Matrix2d indefinite;
  indefinite << 1, 2, 2, 1;  // eigenvalues 3 and -1
  CHECK_FALSE(auvlos::detail::choleskyFactor(indefinite, l));
  Eigen::Matrix2d singular;
  singular << 1, 1, 1, 1;
  CHECK_FALSE(auvlos::detail::choleskyFactor(singular, l));
  Eigen::Matrix2d nan_matrix = Eigen::Matrix2d::Identity();
  nan_matrix(1, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(auvlos::detail::choleskyFactor(nan_matrix, l));
}
