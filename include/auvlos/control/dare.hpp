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

#if defined(AUVLOS_COUNT_DARE_SOLVES)
// Test instrumentation only (tests/mission): counts the entries into solveDare so a test can
// show that a mission does no Riccati design unless the LQR heading law is chosen. Never
// defined in the library or firmware builds, which stay free of global mutable state.
namespace auvlos::detail {
inline int dare_solves = 0;  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)
}  // namespace auvlos::detail
#define AUVLOS_DARE_SOLVE_ENTERED() (++::auvlos::detail::dare_solves)
#else
#define AUVLOS_DARE_SOLVE_ENTERED() static_cast<void>(0)
#endif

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

/// Solve the DARE P = AᵀPA − AᵀPB (R + BᵀPB)⁻¹ BᵀPA + Q by structure-preserving doubling,
/// for x⁺ = A x + B u with weights Q (Nx×Nx, symmetric, positive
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
  AUVLOS_DARE_SOLVE_ENTERED();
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
  // Structure-preserving doubling (Chu, Fan & Lin 2005; Anderson 1978): H_k converges to P
  // quadratically, where the plain Riccati recursion converges only linearly with the square
  // of the slowest closed-loop pole (thousands of iterations for a heading loop with a weakly
  // weighted integral state; a dozen here).
  //   W = I + G H,  A+ = A W^-1 A,  G+ = G + A W^-1 G A^T,  H+ = H + A^T H W^-1 A,
  // starting from A_0 = A, G_0 = B R^-1 B^T, H_0 = Q.
  MatX ak = a;
  MatX gk = b * detail::choleskySolve(r_factor, Eigen::Matrix<T, Nu, Nx>(b.transpose()));
  MatX hk = q;
  res.status = Status::kNotConverged;
  for (int k = 1; k <= max_iterations; ++k) {
    const MatX w = MatX::Identity() + gk * hk;
    Eigen::Matrix<T, Nx, 3 * Nx> rhs;
    rhs << ak, gk, hk.transpose();  // one factorisation of W for W^-1 A, W^-1 G; H is symmetric
    Eigen::Matrix<T, Nx, 3 * Nx> sol;
    if (!detail::luSolve(w, rhs, sol)) {
      break;
    }
    const MatX w_inv_a = sol.template leftCols<Nx>();
    const MatX w_inv_g = sol.template middleCols<Nx>(Nx);
    MatX h_next = hk + ak.transpose() * hk * w_inv_a;
    MatX g_next = gk + ak * w_inv_g * ak.transpose();
    h_next = T(0.5) * (h_next + h_next.transpose()).eval();
    g_next = T(0.5) * (g_next + g_next.transpose()).eval();
    const MatX a_next = ak * w_inv_a;
    res.iterations = k;
    if (!isFinite(h_next) || !isFinite(g_next) || !isFinite(a_next)) {
      break;
    }
    const T change = (h_next - hk).cwiseAbs().maxCoeff();
    const T scale = h_next.cwiseAbs().maxCoeff();
    ak = a_next;
    gk = g_next;
    hk = h_next;
    const Eigen::Matrix<T, Nx, Nu> pb = hk * b;
    MatU s_factor;
    if (!detail::choleskyFactor(MatU(r + b.transpose() * pb), s_factor)) {
      break;
    }
    res.gain = detail::choleskySolve(s_factor, Eigen::Matrix<T, Nu, Nx>(pb.transpose() * a));
    if (change <= tolerance * scale) {
      res.status = Status::kOk;
      break;
    }
  }
  const MatX p = hk;
  res.cost = p;
  return res;
}

}  // namespace auvlos
