// The fixed-size Cholesky inverse (opspace/math/spd_inverse.hpp) against Eigen's full-pivoting LU,
// an independent factorization, and the task solve's reciprocal condition against its definition.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/LU>

#include "opspace/math/osc.hpp"
#include "opspace/math/spd_inverse.hpp"
#include "puma_fixture.hpp"

namespace opspace {
namespace {

// Q diag(lambda) Q^T with eigenvalues spread over `decades` decades.
template <int N>
Eigen::Matrix<double, N, N> randomSpd(std::mt19937& rng, double decades) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix<double, N, N> X;
  for (int i = 0; i < N * N; ++i) X.data()[i] = u(rng);
  const Eigen::Matrix<double, N, N> Q =
      Eigen::HouseholderQR<Eigen::Matrix<double, N, N>>(X).householderQ();
  Eigen::Matrix<double, N, 1> lambda;
  for (int i = 0; i < N; ++i) lambda[i] = std::pow(10.0, -decades * (u(rng) + 1.0) / 2.0);
  return Q * lambda.asDiagonal() * Q.transpose();
}

template <int N>
void checkInverse(std::mt19937& rng, double decades) {
  for (int k = 0; k < 50; ++k) {
    const Eigen::Matrix<double, N, N> S = randomSpd<N>(rng, decades);
    Eigen::Matrix<double, N, N> S_inv;
    ASSERT_TRUE(computeSpdInverse<N>(S, S_inv));
    const Eigen::Matrix<double, N, N> lu = S.fullPivLu().inverse();
    const double cond = S.norm() * lu.norm();
    EXPECT_LE((S_inv - lu).norm(), 1e-14 * cond * lu.norm()) << "N = " << N;
    EXPECT_EQ(S_inv, S_inv.transpose());  // exactly symmetric by construction
  }
}

TEST(SpdInverse, MatchesFullPivotingLuAtEverySize) {
  std::mt19937 rng(41);
  for (const double decades : {0.0, 4.0, 10.0}) {
    checkInverse<1>(rng, decades);
    checkInverse<2>(rng, decades);
    checkInverse<3>(rng, decades);
    checkInverse<4>(rng, decades);
    checkInverse<5>(rng, decades);
    checkInverse<6>(rng, decades);
  }
}

TEST(SpdInverse, RefusesWhatIsNotPositiveDefinite) {
  Mat6 S_inv;
  EXPECT_FALSE(computeSpdInverse<6>(Mat6::Zero(), S_inv));
  Mat6 indefinite = Mat6::Identity();
  indefinite(3, 3) = -1e-3;
  EXPECT_FALSE(computeSpdInverse<6>(indefinite, S_inv));
  Mat6 nan = Mat6::Identity();
  nan(2, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(computeSpdInverse<6>(nan, S_inv));
}

TEST(SpdInverse, ModelInverseInertiaTimesInertiaIsIdentity) {
  const Model model(test::puma());
  Data data(model);
  std::mt19937 rng(42);
  for (int k = 0; k < 30; ++k) {
    computeAll(model, data, test::randomVec6(rng, M_PI), Vec6::Zero());
    EXPECT_LT((data.A * data.A_inv - Mat6::Identity()).norm(), 1e-12);
    EXPECT_LT((data.A_inv - data.A.fullPivLu().inverse()).norm(), 1e-12 * data.A_inv.norm());
  }
}

// ws.rcond is 1 / (|Lambda^-1|_1 |Lambda|_1) with Lambda^-1 = J A^-1 J^T, for any row count.
TEST(SpdInverse, TaskSolveReportsTheOneNormReciprocalCondition) {
  const Model model(test::puma());
  Data data(model);
  std::mt19937 rng(43);
  for (int k = 1; k <= 6; ++k) {
    computeAll(model, data, test::randomVec6(rng, M_PI), Vec6::Zero());
    OscWorkspace ws;
    ws.resize(k);
    ws.J = data.J_0.topRows(k);
    ASSERT_EQ(computeTaskInertia(data, ws), SolveStatus::kOk);
    const TaskMatrix Li = ws.J * data.A.fullPivLu().inverse() * ws.J.transpose();
    const TaskMatrix L = TaskMatrix(Li.fullPivLu().inverse());
    const double rcond =
        1.0 / (Li.cwiseAbs().colwise().sum().maxCoeff() * L.cwiseAbs().colwise().sum().maxCoeff());
    EXPECT_NEAR(ws.rcond, rcond, 1e-9 * rcond) << "k = " << k;
    EXPECT_LT((ws.Lambda - L).norm(), 1e-9 * L.norm()) << "k = " << k;
    EXPECT_LT((ws.Jbar - data.A.fullPivLu().inverse() * ws.J.transpose() * L).norm(),
              1e-9 * ws.Jbar.norm());
  }
}

}  // namespace
}  // namespace opspace
