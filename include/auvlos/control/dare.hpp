/// @file
/// Discrete algebraic Riccati equation by fixed-point (value) iteration, fixed-size Eigen,
/// no heap:
///   P_{k+1} = Q + Aᵀ P_k A − Aᵀ P_k B (R + Bᵀ P_k B)⁻¹ Bᵀ P_k A,   P_0 = Q,
///   K = (R + Bᵀ P B)⁻¹ Bᵀ P A,   u = −K x minimises Σ xᵀQx + uᵀRu for x⁺ = A x + B u.
/// (Bertsekas, Dynamic Programming and Optimal Control, vol. 1, §4.1; Lewis, Vrabie &
/// Syrmos, Optimal Control, 3rd ed., §2.4.) Converges when (A, B) is stabilisable and
/// (A, Q^½) detectable; it stops when the largest change of P falls below
/// tolerance · max|P|, and reports kNotConverged if that does not happen within the
/// iteration budget or the iterate stops being finite.
#pragma once

#include <limits>

#include <Eigen/Core>

#include "auvlos/control/detail/cholesky.hpp"

#include "auvlos/math/finite.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// Result of `solveDare`.
template <class T, int Nx, int Nu>
struct DareResult {
  Eigen::Matrix<T, Nu, Nx> gain{Eigen::Matrix<T, Nu, Nx>::Zero()};  ///< K, for u = −K x
  Eigen::Matrix<T, Nx, Nx> cost{Eigen::Matrix<T, Nx, Nx>::Zero()};  ///< P, the Riccati solution
  int iterations{0};                       ///< iterations performed
  Status status{Status::kNotInitialized};  ///< kOk, kNotConverged, kInvalidParameter, kNonFiniteInput
};

/// Default stopping tolerance for `solveDare` (relative change of P per iteration):
/// 10 ε for float (≈ 1.2e-6), 1e-12 for double; both well above the rounding noise of P.
template <class T>
constexpr T kDareDefaultTolerance = sizeof(T) <= sizeof(float) ? T(10) * std::numeric_limits<T>::epsilon() : T(1e-12);

namespace detail {
/// True when m is symmetric to within a relative 100 ε.
template <class T, int N>
bool isSymmetric(const Eigen::Matrix<T, N, N>& m) noexcept {
  const T scale = m.cwiseAbs().maxCoeff();
  return (m - m.transpose()).cwiseAbs().maxCoeff() <= T(100) * std::numeric_limits<T>::epsilon() * scale;
}
}  // namespace detail

/// Solve the DARE for x⁺ = A x + B u with weights Q (Nx×Nx, symmetric, positive
/// semidefinite) and R (Nu×Nu, symmetric, positive definite).
/// @param max_iterations budget, >= 1
/// @param tolerance relative stopping tolerance, > 0
/// @return gain K, solution P, iteration count; status kOk, kNotConverged (K, P from the last
///   iterate), kNonFiniteInput or kInvalidParameter (K, P zero)
template <class T, int Nx, int Nu>
[[nodiscard]] DareResult<T, Nx, Nu> solveDare(const Eigen::Matrix<T, Nx, Nx>& a, const Eigen::Matrix<T, Nx, Nu>& b,
                                              const Eigen::Matrix<T, Nx, Nx>& q, const Eigen::Matrix<T, Nu, Nu>& r,
                                              int max_iterations = 100000,
                                              T tolerance = kDareDefaultTolerance<T>) noexcept {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");
  static_assert(Nx > 0 && Nu > 0, "auvlos: fixed, positive sizes");
  using MatX = Eigen::Matrix<T, Nx, Nx>;
  using MatU = Eigen::Matrix<T, Nu, Nu>;
  DareResult<T, Nx, Nu> res;
  if (!isFinite(a) || !isFinite(b) || !isFinite(q) || !isFinite(r) || !isFinite(tolerance)) {
    res.status = Status::kNonFiniteInput;
    return res;
  }
  // R must be positive definite; Q positive semidefinite, checked as Q + delta I > 0 with a
  // rounding-level delta (a semidefinite Q with an exactly zero eigenvalue is accepted).
  MatU r_factor;
  MatX q_factor;
  const T q_delta = T(100) * std::numeric_limits<T>::epsilon() * (q.cwiseAbs().maxCoeff() + T(1));
  const bool weights_ok = detail::isSymmetric(q) && detail::isSymmetric(r) && detail::choleskyFactor(r, r_factor) &&
                          detail::choleskyFactor(MatX(q + q_delta * MatX::Identity()), q_factor);
  if (!weights_ok || max_iterations < 1 || !(tolerance > T(0))) {
    res.status = Status::kInvalidParameter;
    return res;
  }
  MatX p = q;
  res.status = Status::kNotConverged;
  for (int k = 1; k <= max_iterations; ++k) {
    const Eigen::Matrix<T, Nx, Nu> pb = p * b;
    const MatU s = r + b.transpose() * pb;
    MatU s_factor;
    if (!detail::choleskyFactor(s, s_factor)) {
      break;
    }
    const Eigen::Matrix<T, Nu, Nx> gain = detail::choleskySolve(s_factor, Eigen::Matrix<T, Nu, Nx>(pb.transpose() * a));
    MatX p_next = q + a.transpose() * p * (a - b * gain);
    p_next = T(0.5) * (p_next + p_next.transpose()).eval();
    res.iterations = k;
    if (!isFinite(p_next)) {
      break;
    }
    const T change = (p_next - p).cwiseAbs().maxCoeff();
    const T scale = p_next.cwiseAbs().maxCoeff();
    p = p_next;
    res.gain = gain;
    if (change <= tolerance * scale) {
      // Gain consistent with the final P.
      const Eigen::Matrix<T, Nx, Nu> pb_final = p * b;
      MatU final_factor;
      if (detail::choleskyFactor(MatU(r + b.transpose() * pb_final), final_factor)) {
        res.gain = detail::choleskySolve(final_factor, Eigen::Matrix<T, Nu, Nx>(pb_final.transpose() * a));
      }
      res.status = Status::kOk;
      break;
    }
  }
  res.cost = p;
  return res;
}

}  // namespace auvlos
