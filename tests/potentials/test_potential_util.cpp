// potential_util: smooth ramps, the escape drives and the joint-limit profile.
#include <gtest/gtest.h>

#include <cmath>

#include "opspace/math/error.hpp"
#include "opspace/plugin/potential_util.hpp"
#include "opspace/puma/puma_geometry.hpp"
#include "opspace/puma/puma_ik.hpp"
#include "potential_fixture.hpp"

namespace opspace {
namespace {

TEST(PotentialUtil, SmoothStepIsC1AndClamped) {
  EXPECT_EQ(smoothStep(-1.0, 0.0, 1.0), 0.0);
  EXPECT_EQ(smoothStep(2.0, 0.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(smoothStep(0.5, 0.0, 1.0), 0.5);
  const double h = 1e-7;  // one-sided slopes vanish at both ends
  EXPECT_LT(smoothStep(h, 0.0, 1.0) / h, 1e-6);
  EXPECT_LT((1.0 - smoothStep(1.0 - h, 0.0, 1.0)) / h, 1e-6);
}

TEST(PotentialUtil, ActivationSources) {
  EXPECT_EQ(activationSourceFromString("max"), ActivationSource::kMax);
  EXPECT_THROW(activationSourceFromString("min"), ConfigError);
  EXPECT_EQ(singularActivation(ActivationSource::kMeasure, 0.7, 0.2), 0.2);
  EXPECT_EQ(singularActivation(ActivationSource::kWeight, 0.7, 0.2), 0.7);
  EXPECT_EQ(singularActivation(ActivationSource::kMax, 0.1, 0.2), 0.2);
}

// The latch: nothing without the path's need, the hold ramps and never falls while latched,
// released (and cleared) when the need along d or the singular activation is gone.
TEST(PotentialUtil, EscapeLatchHoldsAndReleases) {
  EscapeConfig c;
  c.need_min = 0.1;
  c.need_full = 1.0;
  c.kp = 5.0;
  c.kv = 2.0;
  EscapeLatch l;
  bool now = false;
  EXPECT_EQ(updateEscapeLatch(c, l, 1.0, 2.0, 0.0, true, now), 0.0);  // no path need
  EXPECT_FALSE(now);
  EXPECT_EQ(updateEscapeLatch(c, l, 1.0, 2.0, 2.0, false, now), 0.0);  // infeasible
  EXPECT_FALSE(now);
  const double w0 = updateEscapeLatch(c, l, 1.0, 2.0, 0.55, true, now);
  EXPECT_TRUE(now);
  EXPECT_DOUBLE_EQ(w0, 0.5);  // smoothStep(0.55; 0.1, 1) = 0.5
  l.sign = 1.0;
  l.magnitude = 10.0;
  l.kv = 4.0;
  EXPECT_DOUBLE_EQ(updateEscapeLatch(c, l, 1.0, 2.0, 0.0, true, now), 0.5);  // hold kept
  EXPECT_FALSE(now);
  // torque = sigma_s (w sign M - (kv + w (kv_M - kv)) qd) = 0.5 (0.5 * 10 - 3 * 0.1)
  EXPECT_DOUBLE_EQ(escapeTorque(c, l, 0.5, 0.5, 0.1), 0.5 * (5.0 - 0.3));
  EXPECT_EQ(updateEscapeLatch(c, l, 1.0, 0.05, 2.0, true, now), 0.0);  // need gone
  EXPECT_EQ(l.sign, 0.0);
  EXPECT_DOUBLE_EQ(escapeTorque(c, l, 0.5, 0.0, 0.1), -0.5 * 2.0 * 0.1);
}

TEST(PotentialUtil, JointLimitProfile) {
  EXPECT_EQ(jointLimitProfile(-0.5), 0.0);
  EXPECT_DOUBLE_EQ(jointLimitProfile(0.5), 0.25);
  EXPECT_DOUBLE_EQ(jointLimitProfile(1.0), 1.0);
  EXPECT_DOUBLE_EQ(jointLimitProfile(3.0), 5.0);
}

// Whether the wrist centre displaced by `step` (m, in {0}) from q's still has an IK solution
// (the same hand rotation): the independent truth of the reachable senses.
bool reachable(const Model& m, const Vec6& q, const Vec3& step) {
  Iso3 T = pumaControlPointPose(m, q);
  T.translation() += step;
  return solvePumaIk(m, T).count > 0;
}

// At the exact locks a 1 mm step along the lost direction: the sense the functions call
// reachable has an IK solution, the other none; unreachableSpeed counts only the latter.
TEST(PotentialUtil, ReachableSensesAtTheLocksMatchTheInverseKinematics) {
  const Model& m = test::pumaModel();
  Data d(m);
  const double R = std::hypot(pumaLengths(m).a3, pumaLengths(m).d4),
               psi = std::atan2(pumaLengths(m).a3, pumaLengths(m).d4);
  const double q2 = -0.3, q3_head = std::asin(-pumaLengths(m).a2 * std::cos(q2) / R) - psi - q2;
  const double q3_stretch = std::atan2(pumaLengths(m).d4, pumaLengths(m).a3);
  struct Case {
    const char* name;
    Vec6 q;
    unsigned lock;
  };
  const Case cases[] = {
      {"head", (Vec6() << 0.4, q2, q3_head, 0.5, 0.8, -0.3).finished(), kHeadLock},
      {"stretch", (Vec6() << 0.4, -0.6, q3_stretch, 0.5, 0.8, -0.3).finished(), kElbowLock},
      {"fold", (Vec6() << 0.4, -0.6, q3_stretch - M_PI, 0.5, 0.8, -0.3).finished(), kElbowLock}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    computeForwardKinematics(m, d, c.q);
    const bool head = c.lock == kHeadLock;
    const Vec3 p = d.T_0[4].translation();
    const Vec3 dir = head ? Vec3(d.T_0[1].linear().col(1)) : Vec3(p / p.norm());
    const double sense = head ? headReachableSense(m) : elbowReachableSense(m, d);
    ASSERT_NE(sense, 0.0);
    EXPECT_TRUE(reachable(m, c.q, 1e-3 * sense * dir));
    EXPECT_FALSE(reachable(m, c.q, -1e-3 * sense * dir));
    EXPECT_NEAR(unreachableSpeed(m, d, -0.02 * sense * dir, c.lock), 0.02, 1e-12);
    EXPECT_EQ(unreachableSpeed(m, d, 0.02 * sense * dir, c.lock), 0.0);
    EXPECT_EQ(unreachableSpeed(m, d, -0.02 * sense * dir, kWristLock), 0.0);  // both senses
  }
  EXPECT_EQ(headReachableSense(m), pumaLengths(m).d2 + pumaLengths(m).d3 > 0.0 ? 1.0 : -1.0);
}

}  // namespace
}  // namespace opspace
