// dls plugin: identical to osc_plain away from singularities, the documented damped inverse
// Lambda = (J A^-1 J^T + lambda^2 H^-2)^-1 near them, bounded torque at the wrist lock.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include <Eigen/SVD>

#include "alloc_check.hpp"
#include "baseline_fixture.hpp"
#include "opspace/math/osc.hpp"
#include "opspace/math/so3.hpp"

namespace opspace {
namespace {

using test::puma;
using test::Scene;

const Model& model() {
  static const Model m(puma());
  return m;
}

constexpr double kL = 0.5;  // dls default length_m

// H = diag(I/L, I) of the homogeneous task axes.
Mat6 homogeneous(double L) {
  Vec6 h;
  h << 1 / L, 1 / L, 1 / L, 1, 1, 1;
  return h.asDiagonal();
}

// A state near the wrist lock (q5 given), the rest of the arm regular.
Vec6 wristQ(double q5) {
  Vec6 q;
  q << 0.3, -0.5, 1.2, 0.4, q5, -0.6;
  return q;
}

// Desired pose: 1 cm and 0.05 rad about x of {4} (the wrist's degenerate direction) away.
void offsetTarget(Scene& s) {
  s.desired = TaskTarget{};
  s.desired.pose = s.data.T_0c;
  s.desired.pose.translation() += Vec3(0.01, -0.005, 0.0);
  const Vec3 x4 = s.data.T_0[4].linear().col(0);
  s.desired.pose.linear() = rotationExp(0.05 * x4) * s.data.T_0c.linear();
}

TEST(Dls, EqualsOscPlainAwayFromSingularities) {
  auto dls = test::loadStrategy(model(), "dls");
  auto plain = test::loadStrategy(model(), "osc_plain");
  Scene s(model());
  std::mt19937 rng(21);
  double worst = 0.0;
  int n = 0;
  while (n < 200) {
    s.setState(test::randomRegularQ(rng, model(), 0.05, 0.05, 0.2), test::randomVec6(rng, 1.0));
    if (computeJacobianSigmaMin(s.data, kL) < 0.05) continue;  // epsilon = 0.04
    test::randomTask(rng, s);
    for (auto c : {NullSpaceCompensation::kFull, NullSpaceCompensation::kTaskOnly}) {
      s.compensation = c;
      const StrategyOutput a = s.run(*dls), b = s.run(*plain);
      ASSERT_STREQ(a.mode, "osc");
      EXPECT_EQ(a.damping, 0.0);
      EXPECT_LT(test::relDiff(a.tau, b.tau), 1e-9);
      worst = std::max(worst, test::relDiff(a.tau, b.tau));
    }
    ++n;
  }
  std::printf("  dls vs osc_plain, 200 regular states x 2 compensations: max rel diff %.1e\n",
              worst);
}

TEST(Dls, DampedTorqueIsTheHomogeneousDampedInverse) {
  auto dls = test::loadStrategy(model(), "dls");
  Scene s(model());
  std::mt19937 rng(22);
  for (double q5 : {0.02, 1e-3, 1e-4, 0.0}) {
    s.setState(wristQ(q5), test::randomVec6(rng, 0.5));
    test::randomTask(rng, s);
    const StrategyOutput out = s.run(*dls);
    ASSERT_STREQ(out.mode, "damped");
    ASSERT_GT(out.damping, 0.0);
    // Lambda = (J A^-1 J^T + lambda^2 H^-2)^-1, Gamma = J^T Lambda (F* - J'q') + b + g.
    const Mat6& J = s.data.J_0;
    const Mat6 H = homogeneous(kL);
    const Mat6 Li = J * s.data.A.inverse() * J.transpose() + out.damping * (H * H).inverse();
    const Vec6 F = computeTaskAccel(s.gains, s.data, s.desired) - s.data.Jdot_qdot_0;
    const Vec6 tau = J.transpose() * Li.ldlt().solve(F) + s.data.b + s.data.g;
    EXPECT_LT(test::relDiff(out.tau, tau), 1e-9) << "q5 = " << q5;
  }
}

TEST(Dls, VariableDampingFollowsSigmaMin) {
  auto dls = test::loadStrategy(model(), "dls", "{epsilon: 0.1, lambda_max: 0.3}");
  Scene s(model());
  for (double q5 : {0.05, 0.01, 0.0}) {
    s.setState(wristQ(q5), Vec6::Zero());
    s.desired.pose = s.data.T_0c;
    const StrategyOutput out = s.run(*dls);
    const Mat6 Jh = homogeneous(kL) * s.data.J_0;
    const double sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(Eigen::MatrixXd(Jh)).singularValues()(5);
    EXPECT_NEAR(out.sigma_min, sigma, 1e-7) << "q5 = " << q5;
    ASSERT_LT(sigma, 0.1);
    const double expect = (1.0 - (sigma / 0.1) * (sigma / 0.1)) * 0.09;
    EXPECT_NEAR(out.damping, expect, 1e-7 * 0.09) << "q5 = " << q5;
    std::printf("  q5 = %.2f: sigma_min %.6f (SVD %.6f), lambda^2 %.6f (formula %.6f)\n", q5,
                out.sigma_min, sigma, out.damping, expect);
  }
  // Constant mode: lambda^2 everywhere.
  auto constant = test::loadStrategy(model(), "dls", "{mode: constant, lambda: 0.2}");
  s.setState(wristQ(0.8), Vec6::Zero());
  const StrategyOutput out = s.run(*constant);
  EXPECT_STREQ(out.mode, "damped");
  EXPECT_DOUBLE_EQ(out.damping, 0.2 * 0.2);
}

TEST(Dls, TorqueStaysBoundedNearWristLockWhilePlainLambdaBlowsUp) {
  auto dls = test::loadStrategy(model(), "dls");
  auto plain = test::loadStrategy(model(), "osc_plain");
  Scene s(model());
  OscWorkspace ws;
  ws.resize(6);
  double lambda_norm[2], tau_dls[2], tau_plain[2];
  const double q5s[2] = {0.5, 1e-4};
  for (int i = 0; i < 2; ++i) {
    s.setState(wristQ(q5s[i]), Vec6::Zero());
    offsetTarget(s);
    ws.J = s.data.J_0;
    ASSERT_EQ(computeTaskInertia(s.data, ws, 0.0, 0.0), SolveStatus::kOk);
    lambda_norm[i] = ws.Lambda.norm();
    const Vec6 bg = s.data.b + s.data.g;
    tau_dls[i] = (s.run(*dls).tau - bg).norm();
    tau_plain[i] = (s.run(*plain).tau - bg).norm();
  }
  std::printf("  |Lambda| q5 = 0.5: %.3g, q5 = 1e-4: %.3g (ratio %.3g)\n", lambda_norm[0],
              lambda_norm[1], lambda_norm[1] / lambda_norm[0]);
  std::printf("  |tau - b - g| osc_plain %.3g -> %.3g N m, dls %.3g -> %.3g N m\n", tau_plain[0],
              tau_plain[1], tau_dls[0], tau_dls[1]);
  EXPECT_GT(lambda_norm[1] / lambda_norm[0], 1e5);
  EXPECT_GT(tau_plain[1] / tau_plain[0], 1e2);
  EXPECT_LT(tau_dls[1] / tau_dls[0], 3.0);
}

TEST(Dls, ComputeDoesNotAllocate) {
  auto dls = test::loadStrategy(model(), "dls");
  ASSERT_EQ(allocationCountingEnabled(), test::kCountsAllocations);
  Scene s(model());
  for (double q5 : {0.8, 1e-4}) {
    s.setState(wristQ(q5), Vec6::Constant(0.3));
    offsetTarget(s);
    const StrategyInput in = s.input();
    StrategyOutput out;
    decideAndCompute(*dls, in, out);  // warm up
    const auto before = allocationCount();
    for (int k = 0; k < 100; ++k) decideAndCompute(*dls, in, out);
    EXPECT_EQ(allocationCount(), before) << "q5 = " << q5;
  }
}

}  // namespace
}  // namespace opspace
