// elbow_escape: inward only at the stretch (outward at the fold), a full drive there above the
// model's friction along the null-space motion, and its Gamma0 on joint 3 moves the wrist centre
// radially in the requested sense (paper Section 7.1), checked by finite differences of
// rho = |p_04| after a small q3 step; continuous in time.
#include <cstdio>
#include <random>

#include "opspace/puma/puma_geometry.hpp"
#include "potential_fixture.hpp"

namespace opspace {
namespace {

using test::PotScene;

double q3Stretch() {
  return std::atan2(pumaLengths(test::pumaModel()).d4, pumaLengths(test::pumaModel()).a3);
}

Vec6 elbowQ(double s) {  // s: bend from the stretch
  Vec6 q;
  q << 0.3, -0.5, q3Stretch() + s, 0.4, 0.8, -0.6;
  return q;
}

Vec3 pHat(const PotScene& s) {
  return s.data.T_0[4].translation().normalized();
}
double rho(const Vec6& q) {
  return computeWristCentre(test::pumaModel(), q).norm();
}
// The task's need (F*) and the path's part of it (desired linear acceleration), the same.
void needMotion(PotScene& s, const Vec3& v) {
  s.accel.head<3>() = v;
  s.desired.accel.head<3>() = v;
}

// At the stretch only inward is feasible: outward, tangential, tiny or no need gives nothing.
TEST(ElbowEscape, InwardOnlyAtTheStretchAndZeroOffTheLock) {
  auto p = test::loadPotential("elbow_escape");
  PotScene s;
  s.setState(elbowQ(0.3));  // |elbow_m| = R sin(0.3) = 0.128 m > measure_off 0.05 m
  needMotion(s, -1.0 * pHat(s));
  EXPECT_EQ(s.run(*p), Vec6::Zero());
  s.setState(elbowQ(0.0));
  ASSERT_LT(std::abs(computeSingularityMeasures(s.model, s.data.q).elbow_m), 1e-12);
  const Vec3 tangent = pHat(s).cross(Vec3::UnitZ()).normalized();
  for (const Vec3& v : {Vec3::Zero().eval(), tangent, (0.01 * pHat(s)).eval(),
                        (1.0 * pHat(s)).eval(), (1.0 * pHat(s) + 0.5 * tangent).eval()}) {
    needMotion(s, v);
    EXPECT_EQ(test::runCycles(*p, s, 5), Vec6::Zero()) << v.transpose();
  }
  // Folded (s = pi): only outward.
  s.setState(elbowQ(M_PI));
  needMotion(s, -0.5 * pHat(s));
  EXPECT_EQ(test::runCycles(*p, s, 5), Vec6::Zero());
}

// Exactly stretched, inward: the full drive M = min(max(kp, 2 F), limit) in the sense of
// bend_direction (auto: toward the farther joint-3 limit), and either bend shortens the arm.
TEST(ElbowEscape, FullDriveAtTheStretchAboveFriction) {
  const Model& m = test::pumaModel();
  PotScene s;
  s.setState(elbowQ(0.0));
  needMotion(s, -0.5 * pHat(s));
  for (const std::string cfg : {"", "bend_direction: -1", "bend_direction: 1"}) {
    auto p = test::loadPotential("elbow_escape", cfg);
    const double g = test::runCycles(*p, s, 3)[2];
    // Auto: toward the farther limit of joint 3 from the stretch (the plugin's documented rule).
    const JointDescription& r3 = m.description.joints[2];
    const double q3s = std::atan2(pumaLengths(m).d4, pumaLengths(m).a3);
    const double auto_sense = r3.q_max_rad - q3s >= q3s - r3.q_min_rad ? 1.0 : -1.0;
    const double sense = cfg.empty() ? auto_sense : cfg == "bend_direction: -1" ? -1.0 : 1.0;
    Vec6 e;
    e << pHat(s), Vec3::Zero();
    const double f = nullMotionFriction(m, s.data, e, 2, sense);
    const JointDescription& j3 = m.description.joints[2];
    std::printf("  %s: friction along the null motion %.2f N m, drive %.2f N m\n",
                cfg.empty() ? "auto" : cfg.c_str(), f, g);
    EXPECT_GE(f, (sense > 0 ? j3.coulomb_pos_Nm : j3.coulomb_neg_Nm) - 1e-9);
    EXPECT_NEAR(g, sense * std::min(std::max(20.0, 2.0 * f), m.torque_limits[2]), 1e-9) << cfg;
    const Vec6 q2 = elbowQ(0.0) + 1e-3 * sense * Vec6::Unit(2);
    EXPECT_LT(rho(q2), rho(elbowQ(0.0))) << cfg;
  }
  // Folded, outward: lengthens the arm.
  auto p = test::loadPotential("elbow_escape");
  s.setState(elbowQ(M_PI));
  needMotion(s, 0.5 * pHat(s));
  const double g = test::runCycles(*p, s, 3)[2];
  EXPECT_NE(g, 0.0);
  EXPECT_GT(rho(elbowQ(M_PI) + 1e-3 * (g > 0 ? 1.0 : -1.0) * Vec6::Unit(2)), rho(elbowQ(M_PI)));
}

// Off the tie band, the latched bend moves the wrist centre radially in the needed sense.
TEST(ElbowEscape, MovesTheWristCentreRadiallyInTheRequestedSense) {
  auto p = test::loadPotential("elbow_escape");
  PotScene s;
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> bend(-0.1, 0.1);
  int checked = 0;
  for (int k = 0; k < 300; ++k) {
    Vec6 q = test::randomVec6(rng, M_PI);
    q[2] = q3Stretch() + bend(rng);
    s.setState(q);
    const Vec3 v = test::randomVec6(rng, 1.0).head<3>();
    needMotion(s, v);
    p->reset();
    const double g = s.run(*p)[2];
    const double nu = v.dot(pHat(s));
    if (nu >= 0.0) {
      EXPECT_EQ(g, 0.0) << "sample " << k;  // outward near the stretch
    }
    if (g == 0.0 || std::abs(q[2] - q3Stretch()) < 1.0 * M_PI / 180.0) continue;
    Vec6 q2 = q;
    q2[2] += 1e-5 * (g > 0 ? 1.0 : -1.0);
    EXPECT_GT((rho(q2) - rho(q)) * nu, 0.0) << "sample " << k;
    ++checked;
  }
  std::printf("  %d checked\n", checked);
  EXPECT_GT(checked, 30);
}

// A time sequence through the band with the inward need ramped: at most 1 % of the peak per cycle.
TEST(ElbowEscape, ContinuousInTime) {
  auto p = test::loadPotential("elbow_escape");
  PotScene s;
  std::vector<Vec6> g;
  const Vec6 qd = (Vec6() << 0, 0, 0.1, 0, 0, 0).finished();
  for (int k = 0; k <= 4000; ++k) {
    const double t = k / 4000.0;
    s.setState(elbowQ(0.3 * (2.0 * t - 1.0)), qd);
    const Vec3 tangent = pHat(s).cross(Vec3::UnitZ()).normalized();
    needMotion(s, std::sin(M_PI * t) * (-1.0 * pHat(s) + 0.3 * tangent));
    g.push_back(s.run(*p));
  }
  std::printf("  max |Gamma0| %.3f N m, max jump %.2e N m\n", test::maxAbs(g), test::maxJump(g));
  EXPECT_GT(test::maxAbs(g), 1.0);
  EXPECT_LT(test::maxJump(g), 0.01 * test::maxAbs(g));
  EXPECT_EQ(g.front(), Vec6::Zero());
  EXPECT_EQ(g.back(), Vec6::Zero());
}

TEST(ElbowEscape, DampsJoint3WhileSingular) {
  auto p = test::loadPotential("elbow_escape");
  PotScene s;
  s.setState(elbowQ(0.0), (Vec6() << 0, 0, 0.4, 0, 0, 0).finished());
  EXPECT_NEAR(s.run(*p)[2], -5.0 * 0.4, 1e-12);  // kv = 5 N m s/rad
}

TEST(ElbowEscape, SchemaRejectsBadParams) {
  test::expectEscapeSchemaRejects("elbow_escape", "bend_direction");
}

TEST(ElbowEscape, ComputeDoesNotAllocate) {
  auto p = test::loadPotential("elbow_escape");
  PotScene s;
  s.setState(elbowQ(0.01), Vec6::Constant(0.3));
  needMotion(s, -0.5 * pHat(s));
  test::expectNoAllocationLatching(*p, s);
}

}  // namespace
}  // namespace opspace
