// sigma_min of the homogeneous Jacobian, followed from cycle to cycle: the per-cycle form of
// computeJacobianSigmaMin (robot_model.hpp) in a quarter of its instructions (opspace_perf
// BM_SigmaMin: 2.5 k against 10.1 k), its result certified (below).
//
// S = J_h J_h^T, J_h = diag(I/L, I) J_0 (6 x 6), sigma_min = sqrt(lambda_min(S)). Weyl's
// inequality bounds how far lambda_min can have moved since the last cycle's S':
//   |lambda_min(S) - lambda_min(S')| <= ||S - S'||_2 <= ||S - S'||_F,
// so s = lambda_min(S') - ||S - S'||_F (less a margin) lies below lambda_min(S); the Cholesky
// factor of S - s I confirms it (it exists only if S - s I is positive definite). Inverse
// iteration with that shift (Golub and Van Loan, Matrix Computations, 4th ed., sec. 8.2.2) from
// the last cycle's singular vector then converges to lambda_min, at the rate (lambda_min - s) /
// (lambda_2 - s) per step, if that vector is not orthogonal to lambda_min's (a vector that
// followed lambda_2 out of a double singularity nearly is). The Rayleigh quotient mu >= lambda_min
// it ends on is therefore certified: S - (mu - 1e-14 trace(S)) I must have a Cholesky factor,
// so that no eigenvalue lies below mu - 1e-14 trace(S). On the first cycle, when a factor fails,
// or when 8 steps do not converge (a near-double lambda_min), the eigensolver decides
// (computeJacobianSingularValues' own method) and gives the next cycle its vector.
#pragma once

#include "opspace/math/robot_model.hpp"

namespace opspace {

class SigmaMinTracker {
 public:
  /// sigma_min of diag(I/L, I) J_0 (needs computeJacobian); L = length_m (m). sigma^2 is within
  /// 1e-14 trace(S) of lambda_min(S), plus the certificate's rounding (about 7 eps trace(S));
  /// in practice a few roundings, as computeJacobianSigmaMin's.
  /// Fixed size, no allocation.
  double computeSigmaMin(const Data& data, double length_m);
  /// Forget the last cycle: the next call uses the eigensolver.
  void reset() { valid_ = false; }
  /// Calls that fell back to the eigensolver since construction (tests, diagnostics).
  long getFallbackCount() const { return fallbacks_; }

 private:
  /// lambda_min(S) from the last cycle's (valid_), or by the eigensolver when not certified.
  double computeByIteration(const Mat6& S);
  /// lambda_min(S) by the eigensolver; keeps its vector for the next cycle.
  double computeByEigensolver(const Mat6& S);

  Mat6 S_prev_ = Mat6::Zero();  ///< Last cycle's J_h J_h^T.
  Vec6 v_ = Vec6::Zero();       ///< Its unit eigenvector of lambda_min.
  double lambda_ = 0.0;         ///< Its lambda_min.
  bool valid_ = false;
  long fallbacks_ = 0;
};

}  // namespace opspace
