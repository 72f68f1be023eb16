// Shared helpers for the controller tests: random inputs, closed-loop runs on the nominal plants.
#pragma once

#include <cmath>
#include <random>

#include <Eigen/Core>
#include <Eigen/LU>

#include "plants.hpp"

namespace auvlos_test {

struct StepResponse {
  double final_error{0};   // y(t_end) − set point
  double overshoot{0};     // max over set point in the step direction (>= 0 means past it)
  double max_abs_cmd{0};   // largest |command| seen
  bool all_finite{true};
};

/// Heading controller C (HeadingSmc or LqrHeading) on a Nomoto plant, step to psi_d.
template <class C>
StepResponse runHeadingStep(C& ctrl, NomotoPlant plant, double psi_d, double t_end_s, double dt_s = 0.02) {
  using T = decltype(ctrl.params().rudder_limit_rad);
  StepResponse res;
  double peak = plant.psi_rad;
  const double dir = psi_d >= plant.psi_rad ? 1.0 : -1.0;
  const int n = static_cast<int>(t_end_s / dt_s);
  for (int i = 0; i < n; ++i) {
    const auto o = ctrl.update(T(psi_d), T(plant.psi_rad), T(plant.r_radps), T(dt_s));
    res.all_finite = res.all_finite && std::isfinite(double(o.rudder_rad));
    res.max_abs_cmd = std::fmax(res.max_abs_cmd, std::fabs(double(o.rudder_rad)));
    plant.step(double(o.rudder_rad), dt_s);
    peak = dir > 0 ? std::fmax(peak, plant.psi_rad) : std::fmin(peak, plant.psi_rad);
  }
  res.final_error = plant.psi_rad - psi_d;
  res.overshoot = dir * (peak - psi_d);
  return res;
}

/// True when every eigenvalue of `a` lies inside the unit circle. Proof by powers: rho(A)^k =
/// rho(A^k) <= ||A^k||_F, so one power with Frobenius norm below 1 shows rho(A) < 1, and for a
/// stable matrix the powers A, A^2, A^4, ... (repeated squaring, up to A^(2^20)) get there.
template <int N>
bool isSchurStable(const Eigen::Matrix<double, N, N>& a) {
  Eigen::Matrix<double, N, N> power = a;
  for (int i = 0; i <= 20; ++i) {
    const double norm = power.norm();
    if (norm < 1.0) {
      return true;
    }
    if (!std::isfinite(norm) || norm > 1e150) {
      return false;
    }
    power = (power * power).eval();
  }
  return false;
}

/// Reference DARE solution by the plain Riccati recursion from P = Q, iterated to a fixed point
/// (independent of the doubling algorithm in auvlos::solveDare): P <- Q + A'PA - A'PB (R + B'PB)^-1 B'PA.
template <int N, int M>
Eigen::Matrix<double, N, N> riccatiRecursion(const Eigen::Matrix<double, N, N>& a,
                                             const Eigen::Matrix<double, N, M>& b,
                                             const Eigen::Matrix<double, N, N>& q,
                                             const Eigen::Matrix<double, M, M>& r, int max_iterations = 1000000) {
  Eigen::Matrix<double, N, N> p = q;
  for (int i = 0; i < max_iterations; ++i) {
    const Eigen::Matrix<double, M, N> bpa = b.transpose() * p * a;
    const Eigen::Matrix<double, M, M> s = r + b.transpose() * p * b;
    Eigen::Matrix<double, N, N> next = q + a.transpose() * p * a - bpa.transpose() * s.inverse() * bpa;
    next = (0.5 * (next + next.transpose())).eval();
    const double change = (next - p).cwiseAbs().maxCoeff();
    p = next;
    if (change <= 1e-15 * p.cwiseAbs().maxCoeff()) {
      break;
    }
  }
  return p;
}

inline std::mt19937& rng() {
  static std::mt19937 gen(20240613);
  return gen;
}
inline double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng()); }

}  // namespace auvlos_test
