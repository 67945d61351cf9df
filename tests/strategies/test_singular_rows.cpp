// (a) Zero rows of the Jacobian in the paper's frames at each singularity (eq. 7, 9, 10) and full
// row rank of the collapsed Jacobian; (d) the dynamically consistent null space of the collapsed
// Jacobian: J_c A^-1 N^T Gamma0 = 0.
#include <gtest/gtest.h>

#include <iostream>

#include <Eigen/SVD>

#include "strategy_fixture.hpp"

#include "opspace/puma/collapse_frame.hpp"
#include "opspace/puma/puma_geometry.hpp"

namespace opspace::test {
namespace {

constexpr double kL = 0.5;  // m, characteristic length of the homogeneous Jacobian

// Collapsed Jacobian of the switched strategy at data (detector defaults, all rows of the set).
CollapseWorkspace collapsed(const Data& d, SingularitySet& set) {
  SingularityDetector det{SingularityDetectorConfig{}};
  det.update(pumaModel(), d, set);
  CollapseSpec spec;
  pumaCollapseSpec(set, set.active, 1.0, 1.0, 1.0, 0.0, 0.0, spec);
  CollapseWorkspace ws;
  collapseTask(spec, d, Vec6::Zero(), ws);
  return ws;
}

double sigmaMinHomogeneous(const CollapseWorkspace& ws) {
  Eigen::MatrixXd Jh = ws.osc.J;
  for (int r = 0; r < Jh.rows(); ++r)
    if (ws.kept[r] < 3) Jh.row(r) /= kL;  // rows 0-2 of T are translations
  return Eigen::JacobiSVD<Eigen::MatrixXd>(Jh).singularValues().minCoeff();
}

TEST(SingularRows, ZeroRowInThePapersFrameAndFullRankCollapse) {
  const Model& m = pumaModel();
  for (const Pose& pose : singularPoses()) {
    SCOPED_TRACE(pose.name);
    Data d(m);
    computeAll(m, d, pose.q, Vec6::Zero());
    const SingularityMeasures s = computeSingularityMeasures(m, pose.q);
    EXPECT_EQ(std::abs(s.head_m) < 1e-12, (pose.expected & kHeadLock) != 0) << s.head_m;
    EXPECT_EQ(std::abs(s.elbow_m) < 1e-12, (pose.expected & kElbowLock) != 0) << s.elbow_m;
    EXPECT_EQ(std::abs(s.wrist) < 1e-12, (pose.expected & kWristLock) != 0) << s.wrist;

    // Wrist centre as control point: J12 = 0 (eq. 5).
    EXPECT_LT((d.J_0.topRightCorner<3, 3>().norm()), 1e-12);
    if (pose.expected & kHeadLock) {  // eq. 7: second row of ^1J (translation along y_1) is zero
      const Mat6 J1 = blockRotation(d.T_0[1].linear()) * d.J_0;
      EXPECT_LT(J1.row(1).norm(), 1e-12) << J1;
    }
    if (pose.expected & kElbowLock) {  // eq. 10: first row of ^BJ (along x_B) is zero
      SingularitySet set;
      computeDegenerateDirections(m, d, set);
      EXPECT_LT((set.elbow_dir.transpose() * d.J_0.topRows<3>()).norm(), 1e-12);
      // x_B points from the base origin to the wrist centre (docs/notation.md).
      EXPECT_GT(std::abs(set.elbow_dir.dot(d.T_0c.translation().normalized())), 1.0 - 1e-12);
    }
    if (pose.expected & kWristLock) {  // eq. 9: ^4J22 = [0 0 0; 0 1 0; 1 0 1]
      const Mat6 J4 = blockRotation(d.T_0[4].linear()) * d.J_0;
      Mat3 eq9;
      eq9 << 0, 0, 0, 0, 1, 0, 1, 0, 1;
      EXPECT_LT((J4.bottomRightCorner<3, 3>() - eq9).norm(), 1e-12) << J4;
    }
    const double sigma_full = Eigen::JacobiSVD<Mat6>(d.J_0).singularValues()[5];
    EXPECT_LT(sigma_full, 1e-12);

    SingularitySet set;
    const CollapseWorkspace ws = collapsed(d, set);
    EXPECT_EQ(set.active, pose.expected);
    EXPECT_EQ(ws.osc.rows(), 6 - singularityCount(pose.expected));
    const double sigma = sigmaMinHomogeneous(ws);
    std::cout << "[ collapse ] " << pose.name << ": k = " << ws.osc.rows()
              << ", sigma_min(collapsed, L = 0.5 m) = " << sigma << "\n";
    // Full row rank with margin: every other measure is at least 3x its exit threshold here.
    EXPECT_GT(sigma, 0.05);
    EXPECT_NEAR(collapsedSigmaMin(ws, 0x7u, kL), sigma, 1e-7);
  }
}

// N^T Gamma0 adds no acceleration along the rows J_c that are kept (hard rows in the blend).
void expectNullSpace(const CollapseWorkspace& ws, const Data& d, std::mt19937& rng) {
  for (int trial = 0; trial < 10; ++trial) {
    const Vec6 g0 = randomVec6(rng, 50.0);
    const Vec6 ns = computeNullSpaceTorque(ws.osc, g0);
    for (int r = 0; r < ws.osc.rows(); ++r) {
      if (ws.damping[r] != 0.0) continue;  // blended row: soft, not in the hard task
      const Eigen::RowVectorXd JAinv = d.A_llt.solve(ws.osc.J.row(r).transpose()).transpose();
      EXPECT_LT(std::abs(JAinv.dot(ns)), 1e-10 * JAinv.norm() * g0.norm()) << "row " << r;
    }
  }
}

TEST(SingularRows, DynamicallyConsistentNullSpaceOfTheCollapsedJacobian) {
  const Model& m = pumaModel();
  std::mt19937 rng(7);
  for (const Pose& pose : singularPoses()) {
    SCOPED_TRACE(pose.name);
    for (double dq5 : {0.0, 0.05}) {  // on and near the singularity
      Vec6 q = pose.q;
      q[4] += dq5;
      Data d(m);
      computeAll(m, d, q, randomVec6(rng, 1.0));
      SingularitySet set;
      CollapseWorkspace ws = collapsed(d, set);
      ASSERT_EQ(computeCollapsedTaskInertia(d, ws, 1e-12), SolveStatus::kOk);
      expectNullSpace(ws, d, rng);
    }
  }
}

TEST(SingularRows, BlendKeepsTheHardRowsExact) {
  // Blended rows: the kept (weight 0) rows still get exactly their command and N^T leaves them.
  const Model& m = pumaModel();
  std::mt19937 rng(8);
  Vec6 q = singularPoses()[3].q;  // wrist + elbow
  q[4] = 0.12;                    // S5 inside the ramp (0.10, 0.17)
  q[2] += 0.09;                   // elbow_m = 0.039 m, inside its ramp (0.03, 0.05)
  Data d(m);
  computeAll(m, d, q, randomVec6(rng, 1.0));
  SingularitySet set;
  SingularityDetector{SingularityDetectorConfig{}}.update(m, d, set);
  ASSERT_GT(set.wrist_weight, 0.0);
  ASSERT_LT(set.wrist_weight, 1.0);
  ASSERT_GT(set.elbow_weight, 0.0);
  ASSERT_LT(set.elbow_weight, 1.0);
  double mu_t = 0.0, mu_r = 0.0;
  blendDampingScale(d, 1.0, mu_t, mu_r);
  CollapseSpec spec;
  pumaCollapseSpec(set, kWristLock | kElbowLock, 0.0, set.elbow_weight, set.wrist_weight, mu_t,
                   mu_r, spec);
  CollapseWorkspace ws;
  const Vec6 f = randomVec6(rng, 2.0);
  collapseTask(spec, d, f, ws);
  ASSERT_EQ(ws.blended, 2);
  ASSERT_EQ(computeCollapsedTaskInertia(d, ws, 1e-12), SolveStatus::kOk);
  expectNullSpace(ws, d, rng);
  // J_r A^-1 J^T Lambda = [I 0] on the hard rows r.
  const Eigen::MatrixXd P = ws.osc.J * ws.osc.Jbar;
  for (int r = 0; r < ws.osc.rows(); ++r) {
    if (ws.damping[r] != 0.0) continue;
    for (int c = 0; c < ws.osc.rows(); ++c) EXPECT_NEAR(P(r, c), r == c ? 1.0 : 0.0, 1e-10);
  }
}

}  // namespace
}  // namespace opspace::test
