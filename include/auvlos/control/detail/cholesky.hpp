/// @file
/// Cholesky factorisation and solve for small fixed-size symmetric positive-definite
/// matrices, written as plain loops.
///
/// Why not Eigen::LLT: its solve with a matrix right-hand side goes through Eigen's blocked
/// triangular solver, whose workspace comes from alloca where the platform has it and from
/// malloc where it does not (bare-metal newlib). That links malloc into firmware images.
/// These loops touch only the fixed-size matrices they are given.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace auvlos::detail {

/// Factor a = L Lᵀ (lower-triangular L). Reads the lower triangle of a only.
/// @return false when a is not positive definite (a pivot <= 0 or not finite); l is then unusable
template <class T, int N>
bool choleskyFactor(const Eigen::Matrix<T, N, N>& a, Eigen::Matrix<T, N, N>& l) noexcept {
  using std::sqrt;
  l.setZero();
  for (int j = 0; j < N; ++j) {
    T pivot = a(j, j);
    for (int k = 0; k < j; ++k) {
      pivot -= l(j, k) * l(j, k);
    }
    if (!(pivot > T(0))) {  // also rejects NaN
      return false;
    }
    const T l_jj = sqrt(pivot);
    l(j, j) = l_jj;
    for (int i = j + 1; i < N; ++i) {
      T s = a(i, j);
      for (int k = 0; k < j; ++k) {
        s -= l(i, k) * l(j, k);
      }
      l(i, j) = s / l_jj;
    }
  }
  return true;
}

/// Solve (L Lᵀ) x = b for every column of b, given the factor of `choleskyFactor`.
template <class T, int N, int M>
Eigen::Matrix<T, N, M> choleskySolve(const Eigen::Matrix<T, N, N>& l, const Eigen::Matrix<T, N, M>& b) noexcept {
  Eigen::Matrix<T, N, M> x = b;
  for (int c = 0; c < M; ++c) {
    for (int i = 0; i < N; ++i) {  // forward: L y = b
      T s = x(i, c);
      for (int k = 0; k < i; ++k) {
        s -= l(i, k) * x(k, c);
      }
      x(i, c) = s / l(i, i);
    }
    for (int i = N - 1; i >= 0; --i) {  // backward: Lᵀ x = y
      T s = x(i, c);
      for (int k = i + 1; k < N; ++k) {
        s -= l(k, i) * x(k, c);
      }
      x(i, c) = s / l(i, i);
    }
  }
  return x;
}

}  // namespace auvlos::detail

namespace auvlos::detail {

/// Solve w x = b (general square w, every column of b) by Gaussian elimination with partial
/// pivoting, as plain loops for the same reason as the Cholesky above.
/// @return false when w is singular to working precision (a pivot of zero or not finite)
template <class T, int N, int M>
bool luSolve(Eigen::Matrix<T, N, N> w, Eigen::Matrix<T, N, M> b, Eigen::Matrix<T, N, M>& x) noexcept {
  using std::fabs;
  for (int col = 0; col < N; ++col) {
    int pivot_row = col;
    for (int i = col + 1; i < N; ++i) {
      pivot_row = fabs(w(i, col)) > fabs(w(pivot_row, col)) ? i : pivot_row;
    }
    const T pivot = w(pivot_row, col);
    if (!(fabs(pivot) > T(0))) {  // also rejects NaN
      return false;
    }
    if (pivot_row != col) {
      w.row(pivot_row).swap(w.row(col));
      b.row(pivot_row).swap(b.row(col));
    }
    for (int i = col + 1; i < N; ++i) {
      const T f = w(i, col) / pivot;
      for (int j = col; j < N; ++j) {
        w(i, j) -= f * w(col, j);
      }
      for (int j = 0; j < M; ++j) {
        b(i, j) -= f * b(col, j);
      }
    }
  }
  for (int c = 0; c < M; ++c) {
    for (int i = N - 1; i >= 0; --i) {
      T s = b(i, c);
      for (int k = i + 1; k < N; ++k) {
        s -= w(i, k) * b(k, c);
      }
      b(i, c) = s / w(i, i);
    }
  }
  x = b;
  return true;
}

}  // namespace auvlos::detail
