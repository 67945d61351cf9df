// joint_fallback plugin: osc_plain away from singularities; computed torque toward the IK of the
// desired pose inside the singular region (hysteresis, held target, re-anchor on entry and exit).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "alloc_check.hpp"
#include "baseline_fixture.hpp"
#include "opspace/math/error.hpp"
#include "opspace/puma/puma_geometry.hpp"
#include "opspace/puma/puma_ik.hpp"

namespace opspace {
namespace {

using test::puma;
using test::Scene;

const Model& model() {
  static const Model m(puma());
  return m;
}

constexpr double kKp = 400.0, kKv = 40.0;  // joint_fallback defaults

Vec6 wristQ(double q5) {
  Vec6 q;
  q << 0.3, -0.5, 1.2, 0.4, q5, -0.6;
  return q;
}

Iso3 poseOf(const Vec6& q) {
  return pumaControlPointPose(model(), q);
}

// tau = A (-kv (q' - qd_d) - kp (q - q_t)) + b + g.
Vec6 computedTorque(const Data& d, const Vec6& q_t, const Vec6& qd_d) {
  return d.A * (-kKv * (d.qd - qd_d) - kKp * (d.q - q_t)) + d.b + d.g;
}

TEST(JointFallback, EqualsOscPlainAwayFromSingularities) {
  auto jf = test::loadStrategy(model(), "joint_fallback");
  auto plain = test::loadStrategy(model(), "osc_plain");
  Scene s(model());
  std::mt19937 rng(31);
  double worst = 0.0;
  for (int n = 0; n < 200; ++n) {  // beyond the exit thresholds 0.07 m, 0.05 m, |S5| 0.17
    s.setState(test::randomRegularQ(rng, model(), 0.08, 0.06, 0.2), test::randomVec6(rng, 1.0));
    test::randomTask(rng, s);
    s.compensation = n % 2 ? NullSpaceCompensation::kFull : NullSpaceCompensation::kTaskOnly;
    const StrategyOutput a = s.run(*jf);
    EXPECT_FALSE(s.reanchored);
    const StrategyOutput b = s.run(*plain);
    ASSERT_STREQ(a.mode, "osc");
    EXPECT_EQ(a.singular.active, kNoSingularity);
    worst = std::max(worst, test::relDiff(a.tau, b.tau));
  }
  EXPECT_LT(worst, 1e-9);
  std::printf("  joint_fallback vs osc_plain, 200 regular states: max rel diff %.1e\n", worst);
}

TEST(JointFallback, JointModeInsideWristLockAndReanchorOnEntryAndExit) {
  auto jf = test::loadStrategy(model(), "joint_fallback");
  auto plain = test::loadStrategy(model(), "osc_plain");
  Scene s(model());
  Vec6 qd;
  qd << 0.1, -0.2, 0.05, 0.3, -0.1, 0.2;
  const Vec6 q = wristQ(0.01);
  s.setState(q, qd);
  // Entry: target = IK nearest to the measured q, qd_d = 0.
  Vec6 q_star = q + Vec6::Constant(0.02);
  s.desired.pose = poseOf(q_star);
  StrategyOutput out = s.run(*jf);
  ASSERT_STREQ(out.mode, "joint");
  EXPECT_TRUE(out.singular.active & kWristLock);
  EXPECT_EQ(out.singularity_type, 2);
  EXPECT_TRUE(s.reanchored);  // a change of mode: the host re-anchors the reference first
  EXPECT_LT(test::relDiff(out.tau, computedTorque(s.data, q_star, Vec6::Zero())), 1e-9);
  // Next cycle: the target moves by delta, qd_d = delta / dt.
  const Vec6 delta = Vec6::Constant(1e-4);
  s.desired.pose = poseOf(q_star + delta);
  out = s.run(*jf);
  ASSERT_STREQ(out.mode, "joint");
  EXPECT_FALSE(s.reanchored);
  EXPECT_LT(test::relDiff(out.tau, computedTorque(s.data, q_star + delta, delta / s.dt)), 1e-7);
  q_star += delta;
  // Unreachable pose: the last target is held, qd_d = 0.
  s.desired.pose.translation() = Vec3(2.0, 0.0, 0.0);
  out = s.run(*jf);
  ASSERT_STREQ(out.mode, "joint");
  EXPECT_LT(test::relDiff(out.tau, computedTorque(s.data, q_star, Vec6::Zero())), 1e-9);
  // Hysteresis: |S5| = 0.13 (between wrist_enter 0.10 and wrist_exit 0.17) stays in joint mode.
  s.setState(wristQ(std::asin(0.13)), qd);
  s.desired.pose = s.data.T_0c;
  EXPECT_STREQ(s.run(*jf).mode, "joint");
  // Exit: back to osc_plain's torque, restart requested once.
  s.setState(wristQ(0.5), qd);
  out = s.run(*jf);
  ASSERT_STREQ(out.mode, "osc");
  EXPECT_TRUE(s.reanchored);
  EXPECT_LT(test::relDiff(out.tau, s.run(*plain).tau), 1e-9);
  s.run(*jf);
  EXPECT_FALSE(s.reanchored);
  // From OSC, |S5| = 0.13 does not enter.
  s.setState(wristQ(std::asin(0.13)), qd);
  EXPECT_STREQ(s.run(*jf).mode, "osc");
}

TEST(JointFallback, SigmaMinDetector) {
  auto jf = test::loadStrategy(model(), "joint_fallback",
                               "{detector: sigma_min, sigma_enter: 0.04, sigma_exit: 0.06}");
  Scene s(model());
  s.setState(wristQ(1e-3), Vec6::Zero());
  s.desired.pose = s.data.T_0c;
  const StrategyOutput in_joint = s.run(*jf);
  EXPECT_STREQ(in_joint.mode, "joint");
  EXPECT_LT(in_joint.sigma_min, 0.04);
  // At rest on the target: only gravity is commanded.
  EXPECT_LT(test::relDiff(in_joint.tau, s.data.g), 1e-9);
  s.setState(wristQ(0.8), Vec6::Zero());
  const StrategyOutput out = s.run(*jf);
  EXPECT_STREQ(out.mode, "osc");
  EXPECT_TRUE(s.reanchored);
}

TEST(JointFallback, ComputeDoesNotAllocate) {
  auto jf = test::loadStrategy(model(), "joint_fallback");
  ASSERT_EQ(allocationCountingEnabled(), test::kCountsAllocations);
  Scene regular(model()), singular(model());
  regular.setState(wristQ(0.8), Vec6::Constant(0.3));
  regular.desired.pose = poseOf(wristQ(0.75));
  singular.setState(wristQ(1e-4), Vec6::Constant(0.3));
  singular.desired.pose = poseOf(wristQ(2e-4));
  const StrategyInput a = regular.input(), b = singular.input();
  StrategyOutput out;
  decideAndCompute(*jf, a, out);  // warm up both paths
  decideAndCompute(*jf, b, out);
  const auto before = allocationCount();
  for (int k = 0; k < 100; ++k) decideAndCompute(*jf, a, out);
  for (int k = 0; k < 100; ++k) decideAndCompute(*jf, b, out);
  for (int k = 0; k < 100; ++k) decideAndCompute(*jf, k % 2 ? a : b, out);  // switching both ways
  EXPECT_EQ(allocationCount(), before);
  EXPECT_STREQ(out.mode, "osc");
}

// On an arm without the PUMA's spherical wrist (a_4 = 5 cm): the eq. 6 detector is refused by
// name; with detector sigma_min the joint mode's target comes from damped Newton. At the elbow
// stretch (still singular: the control point, the origin of {4}, moves with q1..q3 only) the
// target recovered from the torque, q_t = q + (A^-1 (tau - b - g) + kv q') / kp, has the
// desired pose.
TEST(JointFallback, OnAnArmWithoutThePumaGeometryUsesDampedNewton) {
  RobotDescription d = puma();
  d.joints[4].a_m = 0.05;
  const Model other(d);
  std::string e;
  try {
    test::loadStrategy(other, "joint_fallback");
  } catch (const ConfigError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("joint_fallback: detector 'measures' (the PUMA's eq. 6 measures) needs "
                   "puma_geometry, which robot 'puma560' does not meet (joints[4].a_m: expected "
                   "0, got 0.05); expected detector: sigma_min"),
            std::string::npos)
      << e;
  auto jf = test::loadStrategy(other, "joint_fallback", "{detector: sigma_min}");
  Scene s(other);
  const PumaLengths l = pumaLengths(other);
  const Vec6 q = (Vec6() << 0.3, -0.5, std::atan2(l.d4, l.a3) + 0.01, 0.4, 0.6, -0.6).finished();
  const Vec6 qd = (Vec6() << 0.1, -0.2, 0.05, 0.3, -0.1, 0.2).finished();
  s.setState(q, qd);
  ASSERT_LT(computeJacobianSigmaMin(s.data, 0.5), 0.04);
  Data probe(other);
  computeForwardKinematics(other, probe,
                           q + (Vec6() << 0.02, -0.03, -0.05, 0.04, 0.03, -0.02).finished());
  s.desired.pose = probe.T_0c;
  const StrategyOutput out = s.run(*jf);
  ASSERT_STREQ(out.mode, "joint");
  EXPECT_EQ(out.singular.active, kNoSingularity);  // the PUMA's measures are not used here
  const Vec6 q_t = q + (s.data.A_llt.solve(out.tau - s.data.b - s.data.g) + kKv * qd) / kKp;
  computeForwardKinematics(other, probe, q_t);
  const Vec6 err = computeTaskError(probe.T_0c, s.desired.pose);
  EXPECT_LT(err.head<3>().norm(), 1e-8) << "q_t " << q_t.transpose();
  EXPECT_LT(err.tail<3>().norm(), 1e-8) << "q_t " << q_t.transpose();
}

}  // namespace
}  // namespace opspace
