// wrist_escape: the sense latched when the path needs rotation about x4 and held to release,
// a full drive at alignment sized above the model's friction along the null-space motion,
// continuous in time, and still when the path needs nothing about x4 (issue 12, section 3).
#include <cstdio>
#include <random>

#include "opspace/puma/puma_geometry.hpp"
#include "potential_fixture.hpp"

namespace opspace {
namespace {

using test::PotScene;

Vec6 wristQ(double q5) {
  Vec6 q;
  q << 0.3, -0.5, 1.2, 0.4, q5, -0.6;
  return q;
}

Vec3 x4(const PotScene& s) {
  return s.data.T_0[4].linear().col(0);
}
Vec3 y4(const PotScene& s) {
  return s.data.T_0[4].linear().col(1);
}

// The task's need (F*) and the path's part of it (desired angular acceleration).
void need(PotScene& s, const Vec3& w, const Vec3& path) {
  s.accel.tail<3>() = w;
  s.desired.accel.tail<3>() = path;
}
void needRotation(PotScene& s, const Vec3& w) {
  need(s, w, w);
}

const JointDescription& joint(int i) {
  return test::pumaModel().description.joints[static_cast<std::size_t>(i)];
}

// At the lock z6 = z4, so the null-space motion is q4' = -q6': the friction along it is
// c4(sense) + c6(-sense), whatever the arm's pose.
TEST(WristEscape, FrictionAlongTheNullMotionIsC4PlusC6) {
  PotScene s;
  std::mt19937 rng(11);
  for (int k = 0; k < 20; ++k) {
    Vec6 q = test::randomVec6(rng, M_PI);
    q[4] = 0.0;
    q[2] = 0.5 + 0.5 * (q[2] / M_PI);  // off the elbow lock (q3 = 1.62)
    s.setState(q);
    if (std::abs(computeSingularityMeasures(s.model, s.data.q).head_m) < 0.05)
      continue;  // and off the head lock
    Vec6 e;
    e << Vec3::Zero(), x4(s);
    EXPECT_NEAR(nullMotionFriction(s.model, s.data, e, 3, 1.0),
                joint(3).coulomb_pos_Nm + joint(5).coulomb_neg_Nm, 1e-6);
    EXPECT_NEAR(nullMotionFriction(s.model, s.data, e, 3, -1.0),
                joint(3).coulomb_neg_Nm + joint(5).coulomb_pos_Nm, 1e-6);
  }
}

TEST(WristEscape, ZeroOffTheLockOrWithoutAPathNeedAboutX4) {
  auto p = test::loadPotential("wrist_escape");
  PotScene s;
  s.setState(wristQ(0.5));  // |S5| = 0.48 > measure_off 0.17
  needRotation(s, 3.0 * x4(s));
  EXPECT_EQ(s.run(*p), Vec6::Zero());
  s.setState(wristQ(0.0));
  for (const Vec3& w : {Vec3::Zero().eval(), (2.0 * y4(s)).eval(),
                        (2.0 * s.data.T_0[4].linear().col(2)).eval(), (0.04 * x4(s)).eval()}) {
    needRotation(s, w);
    EXPECT_EQ(test::runCycles(*p, s, 5), Vec6::Zero()) << w.transpose();
  }
  // An error about x4 with a path that needs nothing there: no null-space motion (an arm at
  // rest in the region stays still).
  need(s, 2.0 * x4(s), 2.0 * y4(s));
  EXPECT_EQ(test::runCycles(*p, s, 5), Vec6::Zero());
}

// Need exactly along x4 (phi = 0, where the old gradient drive was only tan(tie_break) of its
// size): the full magnitude in the configured sense, M = max(kp, 2 (c4 + c6)) = kp = 5 N m for the
// robot file, 2 (c4 + c6) once kp is below it.
TEST(WristEscape, FullDriveAtAlignmentSizedAboveFriction) {
  PotScene s;
  s.setState(wristQ(0.0));
  needRotation(s, 2.0 * x4(s));
  for (long dir : {1L, -1L}) {
    auto p = test::loadPotential("wrist_escape", "turn_direction: " + std::to_string(dir));
    EXPECT_NEAR(test::runCycles(*p, s, 3)[3], 5.0 * static_cast<double>(dir), 1e-12);
    auto weak =
        test::loadPotential("wrist_escape", "kp: 1.0\nturn_direction: " + std::to_string(dir));
    const double f = dir > 0 ? joint(3).coulomb_pos_Nm + joint(5).coulomb_neg_Nm
                             : joint(3).coulomb_neg_Nm + joint(5).coulomb_pos_Nm;
    EXPECT_NEAR(test::runCycles(*weak, s, 3)[3], 2.0 * f * static_cast<double>(dir), 1e-6);
  }
  auto none = test::loadPotential("wrist_escape", "turn_direction: 0");
  EXPECT_EQ(test::runCycles(*none, s, 3), Vec6::Zero());  // no sense to take in the tie band
}

// Outside the tie band the latched sense turns x4 away: |w . x4| falls after a small q4 step.
TEST(WristEscape, LatchesTheSenseThatTurnsX4Away) {
  auto p = test::loadPotential("wrist_escape");
  PotScene s, probe;
  std::mt19937 rng(4);
  int checked = 0;
  for (int k = 0; k < 300; ++k) {
    Vec6 q = test::randomVec6(rng, M_PI);
    q[4] = 0.0;
    s.setState(q);
    const Vec3 w = test::randomVec6(rng, 3.0).head<3>();
    needRotation(s, w);
    p->reset();
    const double g = s.run(*p)[3];
    const double a = w.dot(x4(s)), b = w.dot(y4(s));
    if (g == 0.0 || std::abs(std::atan(b / a)) < 10.0 * M_PI / 180.0) continue;
    Vec6 q2 = q;
    q2[3] += 1e-4 * (g > 0 ? 1.0 : -1.0);
    probe.setState(q2);
    EXPECT_LT(std::abs(w.dot(x4(probe))), std::abs(a)) << "sample " << k;
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

// Once latched, the sense holds while the need turns to the other side; released when the need
// about x4 is gone, the next latch takes the sense anew. reset() clears the latch.
TEST(WristEscape, HoldsTheSenseUntilReleased) {
  auto p = test::loadPotential("wrist_escape");
  PotScene s;
  s.setState(wristQ(0.0));
  const Vec3 plus = 2.0 * (std::cos(0.5) * x4(s) + std::sin(0.5) * y4(s));
  const Vec3 minus = 2.0 * (std::cos(0.5) * x4(s) - std::sin(0.5) * y4(s));
  needRotation(s, plus);
  const double g_plus = test::runCycles(*p, s, 3)[3];
  EXPECT_LT(g_plus, 0.0);  // a b > 0: turn negative
  needRotation(s, minus);
  EXPECT_EQ(s.run(*p)[3], g_plus);
  needRotation(s, Vec3::Zero());
  EXPECT_EQ(s.run(*p), Vec6::Zero());
  needRotation(s, minus);
  EXPECT_GT(s.run(*p)[3], 0.0);
  needRotation(s, plus);
  EXPECT_GT(s.run(*p)[3], 0.0);
  p->reset();
  EXPECT_LT(s.run(*p)[3], 0.0);
}

// Time sequences: the path's need ramps up and down (as a quintic path's acceleration does) and
// q5 crosses the band; the torque changes by at most 1 % of its peak per cycle.
TEST(WristEscape, ContinuousInTime) {
  auto p = test::loadPotential("wrist_escape");
  PotScene s;
  std::vector<Vec6> g;
  const Vec6 qd = (Vec6() << 0, 0, 0, 0.2, 0, -0.2).finished();
  for (int k = 0; k <= 4000; ++k) {
    const double t = k / 4000.0;
    s.setState(wristQ(0.3 * (2.0 * t - 1.0)), qd);  // |S5| from 0.3 through 0 to 0.3
    needRotation(s, 2.0 * std::sin(M_PI * t) * (std::cos(0.3) * x4(s) + std::sin(0.3) * y4(s)));
    g.push_back(s.run(*p));
  }
  std::printf("  max |Gamma0| %.3f N m, max jump %.2e N m\n", test::maxAbs(g), test::maxJump(g));
  EXPECT_GT(test::maxAbs(g), 1.0);
  EXPECT_LT(test::maxJump(g), 0.01 * test::maxAbs(g));
  EXPECT_EQ(g.front(), Vec6::Zero());
  EXPECT_EQ(g.back(), Vec6::Zero());
  for (const auto& v : g) EXPECT_TRUE(v.head<3>().isZero(0.0) && v.tail<2>().isZero(0.0));
}

TEST(WristEscape, StrategyWeightAsActivation) {
  auto by_weight = test::loadPotential("wrist_escape", "activation: weight");
  PotScene s;
  s.setState(wristQ(0.0));
  needRotation(s, 2.0 * x4(s));
  s.singular.wrist_weight = 0.0;
  EXPECT_EQ(s.run(*by_weight), Vec6::Zero());
  s.singular.wrist_weight = 1.0;
  const double full = test::runCycles(*by_weight, s, 3)[3];
  EXPECT_NEAR(full, 5.0, 1e-12);
  s.singular.wrist_weight = 0.5;
  EXPECT_NEAR(s.run(*by_weight)[3], 0.5 * full, 1e-12);
}

// Joint 4 alone, inertia 0.4 kg m^2 (q4 and q6 rotors), need fixed in {0} along x4 at t = 0:
// the drive turns x4 until the need along it falls below need_min, and the latch is released.
TEST(WristEscape, EscapesInAJoint4OnlySimulation) {
  auto p = test::loadPotential("wrist_escape");
  PotScene s;
  Vec6 q = wristQ(0.0), qd = Vec6::Zero();
  s.setState(q);
  const Vec3 w = 2.0 * x4(s);
  needRotation(s, w);
  const double dt = 1e-3, inertia = 0.4;
  for (int k = 0; k < 4000; ++k) {
    s.setState(q, qd);
    qd[3] += dt * s.run(*p)[3] / inertia;
    q[3] += dt * qd[3];
  }
  s.setState(q, qd);
  const double cos_final = std::abs(w.dot(x4(s))) / w.norm();
  std::printf("  |cos(w, x4)| 1 -> %.4f after 4 s (q4 turned %.1f deg, q4' %.2e rad/s)\n",
              cos_final, (q[3] - 0.4) * 180.0 / M_PI, qd[3]);
  EXPECT_LT(cos_final, 0.1);
  EXPECT_LT(std::abs(qd[3]), 1e-2);
}

TEST(WristEscape, DampsJoint4WhileSingular) {
  auto p = test::loadPotential("wrist_escape");
  PotScene s;
  s.setState(wristQ(0.0), (Vec6() << 0, 0, 0, 0.5, 0, 0).finished());
  EXPECT_NEAR(s.run(*p)[3], -2.0 * 0.5, 1e-12);  // kv = 2 N m s/rad
}

TEST(WristEscape, SchemaRejectsBadParams) {
  test::expectEscapeSchemaRejects("wrist_escape", "turn_direction");
}

TEST(WristEscape, ComputeDoesNotAllocate) {
  auto p = test::loadPotential("wrist_escape");
  PotScene s;
  s.setState(wristQ(0.01), Vec6::Constant(0.3));
  needRotation(s, Vec3(1.0, 2.0, -0.5));
  test::expectNoAllocationLatching(*p, s);
}

}  // namespace
}  // namespace opspace
