// Inverse of a small symmetric positive definite matrix by its Cholesky factor, in fixed-size
// loops the compiler unrolls: S = L L^T, S^-1 = L^-T L^-1 (Golub and Van Loan, Matrix
// Computations, 4th ed., alg. 4.2.1 and 3.1.3). At N <= 6 this is several times faster than
// Eigen's LLT solve against the identity, whose triangular solves take the general blocked path.
#pragma once

#include <cmath>

#include <Eigen/Core>

// Full unrolling of the short triangular loops (GCC leaves them rolled at -O3): 2-3x fewer
// instructions at N = 6.
#if defined(__GNUC__) && !defined(__clang__)
#define OPSPACE_UNROLL _Pragma("GCC unroll 8")
#elif defined(__clang__)
#define OPSPACE_UNROLL _Pragma("unroll 8")
#else
#define OPSPACE_UNROLL
#endif

namespace opspace {

/// Lower Cholesky factor L of S (only S's lower triangle is read). Returns false, leaving L
/// partly written, when a pivot is not > 0 (S not numerically positive definite, or NaN).
template <int N>
bool computeCholeskyLower(const Eigen::Matrix<double, N, N>& S, Eigen::Matrix<double, N, N>& L) {
  L.setZero();
  OPSPACE_UNROLL
  for (int j = 0; j < N; ++j) {
    double d = S(j, j);
    OPSPACE_UNROLL
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    if (!(d > 0.0)) return false;
    L(j, j) = std::sqrt(d);
    const double inv_ljj = 1.0 / L(j, j);
    OPSPACE_UNROLL
    for (int i = j + 1; i < N; ++i) {
      double s = S(i, j);
      OPSPACE_UNROLL
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s * inv_ljj;
    }
  }
  return true;
}

/// S^-1 = L^-T L^-1 from the lower Cholesky factor L of S; exactly symmetric.
template <int N>
void computeInverseFromCholesky(const Eigen::Matrix<double, N, N>& L,
                                Eigen::Matrix<double, N, N>& S_inv) {
  double inv_diag[N];
  OPSPACE_UNROLL
  for (int i = 0; i < N; ++i) inv_diag[i] = 1.0 / L(i, i);
  Eigen::Matrix<double, N, N> M = Eigen::Matrix<double, N, N>::Zero();  // L^-1, lower
  OPSPACE_UNROLL
  for (int j = 0; j < N; ++j) {
    M(j, j) = inv_diag[j];
    OPSPACE_UNROLL
    for (int i = j + 1; i < N; ++i) {
      double s = 0.0;
      OPSPACE_UNROLL
      for (int k = j; k < i; ++k) s -= L(i, k) * M(k, j);
      M(i, j) = s * inv_diag[i];
    }
  }
  // (L^-T L^-1)_ij = sum_k M_ki M_kj over k >= max(i, j), M being lower triangular.
  OPSPACE_UNROLL
  for (int j = 0; j < N; ++j) {
    OPSPACE_UNROLL
    for (int i = j; i < N; ++i) {
      double s = 0.0;
      OPSPACE_UNROLL
      for (int k = i; k < N; ++k) s += M(k, i) * M(k, j);
      S_inv(i, j) = s;
      S_inv(j, i) = s;
    }
  }
}

/// S^-1 of a symmetric positive definite S; false (S_inv unspecified) when S is not.
template <int N>
bool computeSpdInverse(const Eigen::Matrix<double, N, N>& S, Eigen::Matrix<double, N, N>& S_inv) {
  Eigen::Matrix<double, N, N> L;
  if (!computeCholeskyLower<N>(S, L)) return false;
  computeInverseFromCholesky<N>(L, S_inv);
  return true;
}

}  // namespace opspace

#undef OPSPACE_UNROLL
