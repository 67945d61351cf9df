// Singularity detector (hysteresis, weights, restart flag) and the blend of core/collapse.hpp.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "opspace/math/error.hpp"
#include "opspace/puma/collapse_frame.hpp"
#include "strategy_fixture.hpp"

namespace opspace::test {
namespace {

TEST(Detector, WeightIsAC1RampBetweenTheThresholds) {
  const SingularityThresholds th{0.1, 0.2};
  EXPECT_EQ(singularityWeight(0.0, th), 1.0);
  EXPECT_EQ(singularityWeight(-0.1, th), 1.0);
  EXPECT_EQ(singularityWeight(0.2, th), 0.0);
  EXPECT_EQ(singularityWeight(-0.3, th), 0.0);
  EXPECT_NEAR(singularityWeight(0.15, th), 0.5, 1e-15);
  const double h = 1e-7;  // one-sided slopes vanish at both ends
  EXPECT_LT(std::abs(singularityWeight(0.1 + h, th) - 1.0) / h, 1e-3);  // mid-ramp slope: 15
  EXPECT_LT(singularityWeight(0.2 - h, th) / h, 1e-3);
  for (double m = 0.1; m < 0.2; m += 1e-3)
    EXPECT_GE(singularityWeight(m, th), singularityWeight(m + 1e-3, th));
}

TEST(Detector, HysteresisAndExitFlag) {
  const Model& m = pumaModel();
  Data d(m);
  SingularityDetector det{SingularityDetectorConfig{}};  // wrist: enter 0.10, exit 0.17
  SingularitySet set;
  Vec6 q = singularPoses()[2].q;
  auto at = [&](double s5) {
    q[4] = std::asin(s5);
    computeForwardKinematics(m, d, q);
    det.update(m, d, set);
    return set.active;
  };
  EXPECT_EQ(at(0.5), kNoSingularity);
  EXPECT_EQ(at(0.12), kNoSingularity);  // between the thresholds, coming from outside
  EXPECT_EQ(at(0.09), kWristLock);
  EXPECT_DOUBLE_EQ(set.wrist_weight, 1.0);
  EXPECT_EQ(at(0.15), kWristLock);  // between the thresholds, coming from inside
  EXPECT_GT(set.wrist_weight, 0.0);
  EXPECT_LT(set.wrist_weight, 1.0);
  EXPECT_FALSE(det.exited());
  EXPECT_EQ(at(0.18), kNoSingularity);
  EXPECT_TRUE(det.exited());  // once
  EXPECT_EQ(at(0.5), kNoSingularity);
  EXPECT_FALSE(det.exited());
  EXPECT_EQ(set.wrist_weight, 0.0);
  EXPECT_NEAR(set.wrist_dir.dot(d.T_0[4].linear().col(0)), 1.0, 1e-15);
}

// entered() and released() on every change of the active set; weightReleased() at most once per
// activation: S5 held at wrist_enter with noise of sigma 1e-3 (about 30 times the realistic
// encoder's 3.5e-5 rad, and 3 sigma still 23 times under the 0.07 gap of the hysteresis) makes
// the weight leave and regain 1 on many cycles, but the release fires once, re-armed only by a
// new entry after the lock was released.
TEST(Detector, EntriesExitsAndOneWeightReleasePerActivationUnderNoise) {
  const Model& m = pumaModel();
  Data d(m);
  SingularityDetector det{SingularityDetectorConfig{}};  // wrist: enter 0.10, exit 0.17
  SingularitySet set;
  Vec6 q = singularPoses()[2].q;
  auto at = [&](double s5) {
    q[4] = std::asin(s5);
    computeForwardKinematics(m, d, q);
    det.update(m, d, set);
  };
  std::mt19937 rng(12);
  std::normal_distribution<double> noise(0.0, 1e-3);
  for (int activation = 0; activation < 2; ++activation) {
    SCOPED_TRACE(activation);
    at(0.5);
    EXPECT_EQ(det.entered(), kNoSingularity);
    at(0.09);
    EXPECT_EQ(det.entered(), kWristLock);
    EXPECT_EQ(det.released(), kNoSingularity);
    int fired = 0, left_one = 0;
    bool was_full = true;
    for (int k = 0; k < 500; ++k) {
      at(0.10 + noise(rng));
      EXPECT_EQ(det.entered() | det.released(), kNoSingularity);  // inside the hysteresis
      fired += det.weightReleased() == kWristLock ? 1 : 0;
      left_one += was_full && set.wrist_weight < 1.0 ? 1 : 0;
      was_full = set.wrist_weight >= 1.0;
    }
    EXPECT_EQ(fired, 1);
    EXPECT_GT(left_one, 50);  // the noise does cross wrist_enter
    at(0.18);
    EXPECT_EQ(det.released(), kWristLock);
    EXPECT_EQ(det.entered(), kNoSingularity);
  }
}

TEST(Detector, SelectableSetTypesAndConfigErrors) {
  const Model& m = pumaModel();
  Data d(m);
  computeForwardKinematics(m, d, singularPoses()[3].q);  // wrist + elbow
  SingularityDetectorConfig c;
  c.enabled = kElbowLock;
  SingularityDetector det(c);
  SingularitySet set;
  det.update(m, d, set);
  EXPECT_EQ(set.active, kElbowLock);
  EXPECT_EQ(set.wrist_weight, 0.0);
  EXPECT_EQ(singularityType(kElbowLock), 1);
  EXPECT_EQ(singularityType(kElbowLock | kWristLock), 2);
  EXPECT_EQ(singularityType(kHeadLock), 2);
  EXPECT_EQ(singularityType(kNoSingularity), 0);
  c.wrist = {0.2, 0.1};
  EXPECT_NO_THROW(SingularityDetector{c});  // wrist not enabled
  c.enabled |= kWristLock;
  EXPECT_THROW(SingularityDetector{c}, ConfigError);
  Params p = defaultParams(strategies::RowCollapse::schema());
  p.set("elbow_exit_m", 0.01);
  EXPECT_THROW(strategies::RowCollapse().configure(p, m), ConfigError);
}

// Torque along a path of q5 through the wrist ramp, switched and blended.
std::vector<Vec6> torquePath(Strategy& s, double q5_from, double q5_to, int steps,
                             std::vector<std::string>* modes = nullptr) {
  std::mt19937 rng(3);
  Vec6 q = singularPoses()[2].q;
  std::vector<Vec6> taus;
  const Vec6 qd = randomVec6(rng, 0.5);
  for (int i = 0; i <= steps; ++i) {
    q[4] = q5_from + (q5_to - q5_from) * i / steps;
    Cycle c(q, qd);
    c.target.pose.translation() += Vec3(0.02, -0.01, 0.03);
    c.target.pose.linear() =
        Eigen::AngleAxisd(0.1, Vec3::UnitX()).toRotationMatrix() * c.target.pose.linear();
    StrategyOutput out;
    decideAndCompute(s, c.input(), out);
    taus.push_back(out.tau);
    if (modes) modes->push_back(out.mode);
  }
  return taus;
}

double largestStep(const std::vector<Vec6>& taus) {
  double m = 0.0;
  for (std::size_t i = 1; i < taus.size(); ++i) m = std::max(m, (taus[i] - taus[i - 1]).norm());
  return m;
}

TEST(Blend, ContinuousFromOscToCollapsedAndExactAtBothEnds) {
  auto blend = makeStrategy<strategies::RowCollapse>({{"blend", true}});
  auto switched = makeStrategy<strategies::RowCollapse>();
  std::vector<std::string> modes;
  // q5 from 0.2 (outside: S5 > 0.17) to 0.09 (inside: S5 < 0.10), 2000 steps.
  const auto tb = torquePath(*blend, 0.2, 0.09, 2000, &modes);
  const auto ts = torquePath(*switched, 0.2, 0.09, 2000);
  EXPECT_EQ(modes.front(), "osc");
  EXPECT_EQ(modes[1000], "blending");
  EXPECT_EQ(modes.back(), "collapsed");
  EXPECT_LT((tb.front() - ts.front()).norm(), 1e-9 * ts.front().norm());  // w = 0: OSC
  EXPECT_LT((tb.back() - ts.back()).norm(), 1e-9 * ts.back().norm());     // w = 1: collapsed
  const double step_b = largestStep(tb), step_s = largestStep(ts);
  std::printf(
      "[ blend ] largest torque step over 2000 steps: blended %.3g N m, switched %.3g N m\n",
      step_b, step_s);
  EXPECT_LT(step_b, 0.05 * step_s);
  const auto tb_fine = torquePath(*blend, 0.2, 0.09, 4000);  // halves with the step: no jump
  EXPECT_LT(largestStep(tb_fine), 0.6 * step_b);
}

TEST(Blend, HeadAndElbowTogetherMatchTheLimitCases) {
  // Both translational weights blended at once merge into their plane; the result tends to the
  // single-direction and removed cases as either weight goes to 0 or 1.
  const Model& m = pumaModel();
  std::mt19937 rng(5);
  Data d(m);
  computeAll(m, d, singularPoses()[5].q + 0.02 * randomVec6(rng, 1.0), randomVec6(rng, 1.0));
  SingularitySet set;
  computeDegenerateDirections(m, d, set);
  double mu_t = 0.0, mu_r = 0.0;
  blendDampingScale(d, 1.0, mu_t, mu_r);
  const Vec6 f = randomVec6(rng, 2.0), g0 = randomVec6(rng, 10.0);
  auto tau = [&](unsigned flags, double wh, double we) {
    CollapseSpec spec;
    pumaCollapseSpec(set, flags, wh, we, 0.0, mu_t, mu_r, spec);
    CollapseWorkspace ws;
    collapseTask(spec, d, f, ws);
    EXPECT_EQ(computeCollapsedTaskInertia(d, ws, 0.0), SolveStatus::kOk);
    return computeOscTorque(d, ws.osc, g0, NullSpaceCompensation::kFull);
  };
  const unsigned both = kHeadLock | kElbowLock;
  // Near the singularity the torque is steep in a small weight (rho_i against a tiny
  // d_i^T J A^-1 J^T d_i), so the w -> 0 limits are probed closer than the w -> 1 ones.
  const double e0 = 1e-13, e = 1e-9;
  auto close = [](const Vec6& a, const Vec6& b) { return (a - b).norm() / b.norm(); };
  EXPECT_LT(close(tau(both, 0.3, e0), tau(kHeadLock, 0.3, 0.0)), 1e-6);
  EXPECT_LT(close(tau(both, e0, 0.6), tau(kElbowLock, 0.0, 0.6)), 1e-6);
  EXPECT_LT(close(tau(both, 1.0 - e, 0.6), tau(both, 1.0, 0.6)), 1e-6);
  EXPECT_LT(close(tau(both, 0.3, 1.0 - e), tau(both, 0.3, 1.0)), 1e-6);
  EXPECT_LT(close(tau(both, 1.0 - e, 1.0 - e), tau(both, 1.0, 1.0)), 1e-6);
  // And it is the soft-constraint formula J^T (J A^-1 J^T + sum rho_i d_i d_i^T)^-1 f in {0}.
  const double wh = 0.4, we = 0.7;
  Mat6 D = Mat6::Zero();
  D.topLeftCorner<3, 3>() = mu_t * (wh / (1 - wh) * set.head_dir * set.head_dir.transpose() +
                                    we / (1 - we) * set.elbow_dir * set.elbow_dir.transpose());
  const Mat6 M = d.J_0 * d.A_llt.solve(d.J_0.transpose()) + D;
  const Mat6 JbarT = M.llt().solve(d.J_0 * d.A_llt.solve(Mat6::Identity()));
  const Vec6 direct = d.J_0.transpose() * M.llt().solve(f - d.Jdot_qdot_0) + d.b + d.g + g0 -
                      d.J_0.transpose() * (JbarT * g0);
  EXPECT_LT(close(tau(both, wh, we), direct), 1e-9);
}

}  // namespace
}  // namespace opspace::test
