// head_escape: outward only (head lock is an inner boundary), a full drive at alignment above the
// model's friction along the null-space motion, latched sense turning y1 away from the need,
// continuous in time (paper Section 7.2; issue 12, section 3).
#include <cstdio>
#include <random>

#include "opspace/puma/puma_geometry.hpp"
#include "potential_fixture.hpp"

namespace opspace {
namespace {

using test::PotScene;

// q2 of the head lock for q3: (a2 + a3 C3 + d4 S3) C2 + (d4 C3 - a3 S3) S2 = 0 (eq. 6).
double headLockQ2(double q3, bool other_branch = false) {
  const Model& m = test::pumaModel();
  const double A =
      pumaLengths(m).a2 + pumaLengths(m).a3 * std::cos(q3) + pumaLengths(m).d4 * std::sin(q3);
  const double B = pumaLengths(m).d4 * std::cos(q3) - pumaLengths(m).a3 * std::sin(q3);
  return other_branch ? std::atan2(A, -B) : std::atan2(-A, B);
}

Vec6 headQ(double dq2) {
  Vec6 q;
  q << 0.3, headLockQ2(1.2) + dq2, 1.2, 0.4, 0.8, -0.6;
  return q;
}

Vec3 y1(const PotScene& s) {
  return s.data.T_0[1].linear().col(1);
}
Vec3 x1(const PotScene& s) {
  return s.data.T_0[1].linear().col(0);
}

// The task's need (F*) and the path's part of it (desired linear acceleration), the same.
void needMotion(PotScene& s, const Vec3& v) {
  s.accel.head<3>() = v;
  s.desired.accel.head<3>() = v;
}

// Head lock is an inner boundary: the wrist centre is (0, d2 + d3, z) in {1}, so +y1 (d2 + d3 > 0)
// points away from the z0 axis. Only an outward need is served; toward the axis: nothing.
TEST(HeadEscape, OutwardOnlyAndZeroOffTheLock) {
  auto p = test::loadPotential("head_escape");
  PotScene s;
  s.setState(headQ(0.0));
  ASSERT_LT(std::abs(computeSingularityMeasures(s.model, s.data.q).head_m), 1e-12);
  const Vec3 p1 = s.data.T_0[1].linear().transpose() * s.data.T_0[4].translation();
  ASSERT_NEAR(p1[1], pumaLengths(s.model).d2 + pumaLengths(s.model).d3, 1e-12);
  ASSERT_GT(p1[1], 0.0);
  for (const Vec3& v :
       {Vec3::Zero().eval(), (2.0 * x1(s)).eval(), Vec3(0, 0, 2.0), (0.01 * y1(s)).eval(),
        (-1.0 * y1(s)).eval(), (-1.0 * y1(s) + 0.3 * x1(s)).eval()}) {
    needMotion(s, v);
    EXPECT_EQ(test::runCycles(*p, s, 5), Vec6::Zero()) << v.transpose();
  }
  needMotion(s, 1.0 * y1(s));
  EXPECT_GT(test::runCycles(*p, s, 5)[0], 0.0);  // turn_direction 1 in the tie band
  p->reset();
  s.setState(headQ(0.3));  // |head_m| = 0.25 m > measure_off 0.07 m
  needMotion(s, 2.0 * y1(s));
  EXPECT_EQ(s.run(*p), Vec6::Zero());
}

// At alignment the drive is full: M = min(max(kp, 2 F), limit), F the model's Coulomb friction
// along the null-space motion, at least joint 1's own level (u_1 = 1).
TEST(HeadEscape, FullDriveAtAlignmentAboveJointOneFriction) {
  const Model& m = test::pumaModel();
  PotScene s;
  s.setState(headQ(0.0));
  needMotion(s, 1.0 * y1(s));
  for (long dir : {1L, -1L}) {
    auto p = test::loadPotential("head_escape", "turn_direction: " + std::to_string(dir));
    const double g = test::runCycles(*p, s, 3)[0];
    const JointDescription& j1 = m.description.joints[0];
    const double c1 = dir > 0 ? j1.coulomb_pos_Nm : j1.coulomb_neg_Nm;
    Vec6 e;
    e << y1(s), Vec3::Zero();
    const double f = nullMotionFriction(m, s.data, e, 0, static_cast<double>(dir));
    std::printf("  turn %+ld: friction along the null motion %.2f N m (c1 %.2f), drive %.2f N m\n",
                dir, f, c1, g);
    EXPECT_GE(f, c1 - 1e-9);
    EXPECT_NEAR(g, static_cast<double>(dir) * std::min(2.0 * f, m.torque_limits[0]), 1e-9);
  }
}

// The latched sense turns y1 away from an outward need: |v . y1| falls after a small q1 step.
TEST(HeadEscape, TurnsY1AwayFromTheNeededMotion) {
  auto p = test::loadPotential("head_escape");
  PotScene s, probe;
  std::mt19937 rng(5);
  int checked = 0;
  for (int k = 0; k < 300; ++k) {
    Vec6 q = test::randomVec6(rng, M_PI);
    q[1] = headLockQ2(q[2], k % 2 == 1);
    s.setState(q);
    const Vec3 v = test::randomVec6(rng, 1.0).head<3>();
    needMotion(s, v);
    p->reset();
    const double g = s.run(*p)[0];
    if (v.dot(y1(s)) <= 0.0) {
      EXPECT_EQ(g, 0.0);
      continue;
    }
    const double phi = std::atan(-v.dot(x1(s)) / v.dot(y1(s)));
    if (g == 0.0 || std::abs(phi) < 10.0 * M_PI / 180.0) continue;  // tie band: configured sense
    Vec6 q2 = q;
    q2[0] += 1e-4 * (g > 0 ? 1.0 : -1.0);
    probe.setState(q2);
    EXPECT_LT(std::abs(v.dot(y1(probe))), std::abs(v.dot(y1(s)))) << "sample " << k;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

// A time sequence through the band with the need ramped: at most 1 % of the peak per cycle.
TEST(HeadEscape, ContinuousInTime) {
  auto p = test::loadPotential("head_escape");
  PotScene s;
  std::vector<Vec6> g;
  const Vec6 qd = (Vec6() << 0.1, 0, 0, 0, 0, 0).finished();
  for (int k = 0; k <= 4000; ++k) {
    const double t = k / 4000.0;
    s.setState(headQ(0.4 * (2.0 * t - 1.0)), qd);
    needMotion(s, std::sin(M_PI * t) * (std::cos(0.3) * y1(s) - std::sin(0.3) * x1(s)));
    g.push_back(s.run(*p));
  }
  std::printf("  max |Gamma0| %.3f N m, max jump %.2e N m\n", test::maxAbs(g), test::maxJump(g));
  EXPECT_GT(test::maxAbs(g), 1.0);
  EXPECT_LT(test::maxJump(g), 0.01 * test::maxAbs(g));
  EXPECT_EQ(g.front(), Vec6::Zero());
  EXPECT_EQ(g.back(), Vec6::Zero());
  for (const auto& t : g) EXPECT_TRUE(t.tail<5>().isZero(0.0));
}

TEST(HeadEscape, DampsJoint1WhileSingular) {
  auto p = test::loadPotential("head_escape");
  PotScene s;
  s.setState(headQ(0.0), (Vec6() << 0.2, 0, 0, 0, 0, 0).finished());
  EXPECT_NEAR(s.run(*p)[0], -10.0 * 0.2, 1e-12);  // kv = 10 N m s/rad
}

TEST(HeadEscape, SchemaRejectsBadParams) {
  test::expectEscapeSchemaRejects("head_escape", "turn_direction");
}

TEST(HeadEscape, ComputeDoesNotAllocate) {
  auto p = test::loadPotential("head_escape");
  PotScene s;
  s.setState(headQ(0.005), Vec6::Constant(0.3));
  needMotion(s, Vec3(0.3, 1.0, 0.2));
  test::expectNoAllocationLatching(*p, s);
}

}  // namespace
}  // namespace opspace
