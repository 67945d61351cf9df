// SigmaMinTracker (opspace/math/sigma_min_tracker.hpp) against independent truth: Jacobians built
// from known singular values, rotated and crossing each other from cycle to cycle; the PUMA's
// Jacobian along a path through the wrist lock, against a one-sided Jacobi SVD and the
// eigensolver, and out of its wrist-and-elbow double singularity; states that jump; NaN; reset;
// no allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "alloc_check.hpp"
#include "opspace/math/sigma_min_tracker.hpp"
#include "puma_fixture.hpp"

namespace opspace {
namespace {

using test::puma;
using test::randomVec6;

// |sigma^2 - lambda_min| / trace(S): the tracker's certified 1e-14, the rounding of its
// certificate's Cholesky factor (about 7 eps) and of the reference's eigenvalues (a few eps).
constexpr double kBound = 2e-14;

// exp of the skew-symmetric matrix with entries w (upper triangle, row-major): a rotation of R^6.
Mat6 rotation6(const Eigen::Matrix<double, 15, 1>& w) {
  Mat6 K = Mat6::Zero();
  int n = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j) {
      K(i, j) = w[n];
      K(j, i) = -w[n];
      ++n;
    }
  Mat6 R = Mat6::Identity(), term = Mat6::Identity();
  for (int k = 1; k < 30; ++k) {  // the series converges fast for ||K|| <= 3 (w below)
    term = term * K / k;
    R += term;
  }
  return R;
}

// J = U diag(s) V^T with U, V turning at constant rates and s5, s6 crossing at t = 0.256 s: the
// tracker must follow the smaller one through the crossing, within kBound.
TEST(SigmaMinTracker, FollowsKnownSingularValuesThroughACrossing) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix<double, 15, 1> wu, wv;
  for (int i = 0; i < 15; ++i) {
    wu[i] = 0.3 * u(rng);
    wv[i] = 0.3 * u(rng);
  }
  const Model model(puma());
  Data data(model);
  SigmaMinTracker tracker;
  constexpr int kCycles = 2000;
  for (int k = 0; k < kCycles; ++k) {
    const double t = 1e-3 * k;
    Vec6 s;
    s << 3.0, 2.5, 2.0, 1.5, 0.3 + 0.2 * t, 0.4 - 0.19 * t;
    data.J_0 = rotation6(wu * t) * s.asDiagonal() * rotation6(wv * t).transpose();
    const double sigma = tracker.computeSigmaMin(data, 1.0);
    // trace(S) = sum s_i^2
    ASSERT_NEAR(sigma * sigma, s.minCoeff() * s.minCoeff(), kBound * s.squaredNorm())
        << "t = " << t;
  }
  std::printf("  %d cycles, %ld by the eigensolver\n", kCycles, tracker.getFallbackCount());
  EXPECT_LT(tracker.getFallbackCount(), kCycles / 20);
}

// The PUMA along a smooth 1 kHz path whose q5 crosses 0 (the wrist lock) twice: the tracker
// against a one-sided Jacobi SVD of J_h (another method) and against computeJacobianSigmaMin.
TEST(SigmaMinTracker, MatchesSvdOnThePumaThroughTheWristLock) {
  const Model model(puma());
  Data data(model);
  SigmaMinTracker tracker;
  const Vec6 q0 = (Vec6() << 0.3, -0.6, 2.4, 0.4, 0.0, 0.2).finished();
  const Vec6 amp = (Vec6() << 0.8, 0.5, 0.6, 1.0, 0.5, 1.2).finished();
  const Vec6 rate = (Vec6() << 0.7, 1.1, 0.9, 1.3, 1.0, 1.7).finished();
  constexpr int kCycles = 8000;
  constexpr double kL = 0.5;
  double smallest = 1e9;
  for (int k = 0; k < kCycles; ++k) {
    const double t = 1e-3 * k;
    const Vec6 q = q0 + amp.cwiseProduct((rate * t).array().sin().matrix());
    computeAll(model, data, q, Vec6::Zero());
    const double sigma = tracker.computeSigmaMin(data, kL);
    Mat6 Jh = data.J_0;
    Jh.topRows<3>() /= kL;
    const double svd = Eigen::JacobiSVD<Mat6>(Jh).singularValues()[5];
    const double eig = computeJacobianSigmaMin(data, kL);
    const double trace = (Jh * Jh.transpose()).trace();
    ASSERT_NEAR(sigma * sigma, eig * eig, kBound * trace) << "t = " << t;
    ASSERT_NEAR(sigma, svd, 1e-7) << "t = " << t;  // S = J J^T squares: 1e-8 sigma_max near 0
    smallest = std::min(smallest, svd);
  }
  std::printf("  %d cycles, %ld by the eigensolver, smallest sigma_min %.2e\n", kCycles,
              tracker.getFallbackCount(), smallest);
  EXPECT_LT(smallest, 1e-3);  // the path passes through the lock
  EXPECT_LT(tracker.getFallbackCount(), kCycles / 20);
}

// Out of the PUMA's double singularity (wrist and elbow locked at once, as configs/scenarios/
// wrist_elbow.yaml starts): the two smallest eigenvalues start at 0 together and separate, and
// the vector followed from the start may be the one that becomes lambda_2. The certificate must
// catch that: the tracker stays within kBound of the eigensolver all along.
TEST(SigmaMinTracker, LeavesADoubleSingularityOnTheSmallestEigenvalue) {
  const Model model(puma());
  Data data(model);
  SigmaMinTracker tracker;
  const Vec6 q0 =
      (Vec6() << M_PI / 2, -0.3490658503988659, 1.6176339826014163, 0.0, 0.0, 0.0).finished();
  const Vec6 accel = (Vec6() << -0.04, -0.002, -0.003, -0.02, 0.01, 0.05).finished();
  constexpr int kCycles = 1500;
  double worst = 0.0;
  for (int k = 0; k < kCycles; ++k) {
    const double t = 1e-3 * k;
    computeAll(model, data, q0 + 0.5 * t * t * accel, Vec6::Zero());
    const double sigma = tracker.computeSigmaMin(data, 0.5);
    Mat6 Jh = data.J_0;
    Jh.topRows<3>() /= 0.5;
    const Mat6 S = Jh * Jh.transpose();
    const double lambda = Eigen::SelfAdjointEigenSolver<Mat6>(S).eigenvalues()[0];
    worst = std::max(worst, std::abs(sigma * sigma - lambda) / S.trace());
    ASSERT_NEAR(sigma * sigma, lambda, kBound * S.trace()) << "t = " << t;
  }
  std::printf("  %d cycles, %ld by the eigensolver, worst |sigma^2 - lambda_min| %.2g trace\n",
              kCycles, tracker.getFallbackCount(), worst);
}

// Unrelated states from call to call (no continuity to follow) and NaN: the same value as the
// eigensolver's, and the tracker recovers after NaN.
TEST(SigmaMinTracker, JumpsAndNaNGiveTheEigensolversValue) {
  const Model model(puma());
  Data data(model);
  SigmaMinTracker tracker;
  std::mt19937 rng(3);
  for (int k = 0; k < 200; ++k) {
    computeAll(model, data, randomVec6(rng, 3.0), Vec6::Zero());
    const double eig = computeJacobianSigmaMin(data, 0.5);
    ASSERT_NEAR(tracker.computeSigmaMin(data, 0.5), eig, 1e-9) << "call " << k;
    if (k == 100) {
      data.J_0(2, 3) = std::nan("");
      EXPECT_EQ(tracker.computeSigmaMin(data, 0.5), computeJacobianSigmaMin(data, 0.5));
    }
  }
}

TEST(SigmaMinTracker, ResetUsesTheEigensolverAgain) {
  const Model model(puma());
  Data data(model);
  computeAll(model, data, (Vec6() << 0.1, -0.5, 2.0, 0.2, 0.6, -0.1).finished(), Vec6::Zero());
  SigmaMinTracker tracker;
  tracker.computeSigmaMin(data, 0.5);
  tracker.computeSigmaMin(data, 0.5);
  EXPECT_EQ(tracker.getFallbackCount(), 1);  // the first call only
  tracker.reset();
  tracker.computeSigmaMin(data, 0.5);
  EXPECT_EQ(tracker.getFallbackCount(), 2);
}

TEST(SigmaMinTracker, DoesNotAllocate) {
  if (!test::kCountsAllocations || !allocationCountingEnabled()) GTEST_SKIP() << "no counting";
  const Model model(puma());
  Data data(model);
  SigmaMinTracker tracker;
  const auto before = allocationCount();
  for (int k = 0; k < 10; ++k) {
    computeAll(model, data, Vec6::Constant(0.1 + 1e-3 * k), Vec6::Zero());
    tracker.computeSigmaMin(data, 0.5);
  }
  EXPECT_EQ(allocationCount(), before);
}

}  // namespace
}  // namespace opspace
