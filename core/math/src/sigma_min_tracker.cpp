#include "opspace/math/sigma_min_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "opspace/math/singular_values.hpp"
#include "opspace/math/spd_inverse.hpp"

namespace opspace {
namespace {

constexpr int kMaxSteps = 8;
constexpr double kEps = std::numeric_limits<double>::epsilon();
// The result's certified accuracy, in units of trace(S): S - (mu - kCertified trace) I must have
// a Cholesky factor, i.e. no eigenvalue below mu - kCertified trace. 6x the factor's own
// rounding (about (n + 1) eps trace), so a converged mu always passes.
constexpr double kCertified = 1e-14;
// The shift's margin below Weyl's bound (units of trace(S)): the last mu's certified error and
// the rounding of S.
constexpr double kShiftMargin = 1e-12;
// A step that moves the Rayleigh quotient by less than this (units of trace(S)) ends the
// iteration: a few roundings of v^T S v.
constexpr double kConverged = 8 * kEps;

/// y = (L L^T)^-1 x for a lower triangular L: forward, then back substitution.
Vec6 solveCholesky(const Mat6& L, const Vec6& x) {
  Vec6 y;
  for (int i = 0; i < 6; ++i) {
    double s = x[i];
    for (int k = 0; k < i; ++k) s -= L(i, k) * y[k];
    y[i] = s / L(i, i);
  }
  for (int i = 5; i >= 0; --i) {
    double s = y[i];
    for (int k = i + 1; k < 6; ++k) s -= L(k, i) * y[k];
    y[i] = s / L(i, i);
  }
  return y;
}

}  // namespace

double SigmaMinTracker::computeSigmaMin(const Data& data, double length_m) {
  const Mat6 S = computeHomogeneousGram(data, length_m);
  return std::sqrt(std::max(0.0, valid_ ? computeByIteration(S) : computeByEigensolver(S)));
}

double SigmaMinTracker::computeByIteration(const Mat6& S) {
  const double scale = S.trace();  // >= ||S||_2 (S is positive semidefinite)
  const double shift = lambda_ - (S - S_prev_).norm() - kShiftMargin * scale;
  Mat6 L;
  if (!computeCholeskyLower<6>(S - shift * Mat6::Identity(), L)) return computeByEigensolver(S);

  Vec6 v = v_;
  double mu = v.dot(S * v);
  for (int step = 0; step < kMaxSteps; ++step) {
    const Vec6 y = solveCholesky(L, v);
    v = y / y.norm();
    const double mu_next = v.dot(S * v);
    if (!std::isfinite(mu_next)) break;
    const double change = std::abs(mu - mu_next);
    mu = mu_next;
    if (change <= kConverged * scale) {
      // Inverse iteration from a start nearly orthogonal to the lowest eigenvector settles on
      // the next one; the certificate catches that (and a near-double lambda_min, where it
      // converges too slowly to tell them apart).
      if (!computeCholeskyLower<6>(S - (mu - kCertified * scale) * Mat6::Identity(), L)) break;
      S_prev_ = S;
      v_ = v;
      lambda_ = mu;
      return mu;
    }
  }
  return computeByEigensolver(S);
}

double SigmaMinTracker::computeByEigensolver(const Mat6& S) {
  ++fallbacks_;
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(S);
  lambda_ = eig.eigenvalues()[0];
  v_ = eig.eigenvectors().col(0);
  S_prev_ = S;
  valid_ = eig.info() == Eigen::Success && std::isfinite(lambda_) && v_.allFinite();
  return lambda_;
}

}  // namespace opspace
