// wrist_escape: zero off the wrist lock or without a need about x4, continuous across the band,
// turns q4 so that the needed rotation's component along x4 shrinks (paper Section 7.2, Fig. 4).
#include <cstdio>
#include <random>

#include "potential_fixture.hpp"

namespace opspace {
namespace {

using test::PotScene;

constexpr double kBeta = 0.17632698070846498;  // tan(10 deg), the default tie-break

Vec6 wristQ(double q5) {
  Vec6 q;
  q << 0.3, -0.5, 1.2, 0.4, q5, -0.6;
  return q;
}

Vec3 x4(const PotScene& s) { return s.data.T_0[4].linear().col(0); }
Vec3 y4(const PotScene& s) { return s.data.T_0[4].linear().col(1); }

void needRotation(PotScene& s, const Vec3& w) { s.accel.tail<3>() = w; }

TEST(WristEscape, ZeroOffTheLockOrWithoutANeedAboutX4) {
  auto p = test::loadPotential("wrist_escape");
  PotScene s;
  s.setState(wristQ(0.5));  // |S5| = 0.48 > measure_off 0.17
  needRotation(s, 3.0 * x4(s));
  EXPECT_EQ(s.run(*p), Vec6::Zero());
  s.setState(wristQ(0.0));
  for (const Vec3& w : {Vec3::Zero().eval(), (2.0 * y4(s)).eval(),
                        (2.0 * s.data.T_0[4].linear().col(2)).eval(), (0.04 * x4(s)).eval()}) {
    needRotation(s, w);
    EXPECT_EQ(s.run(*p), Vec6::Zero()) << w.transpose();
  }
}

TEST(WristEscape, ContinuousAcrossTheWristBandAndTheNeed) {
  auto p = test::loadPotential("wrist_escape");
  PotScene s;
  s.setState(wristQ(0.0));
  const Vec3 w = 2.0 * (std::cos(0.3) * x4(s) + std::sin(0.3) * y4(s));  // x4 does not depend on q5
  needRotation(s, w);
  const Vec6 qd = (Vec6() << 0, 0, 0, 0.2, 0, 0).finished();
  const auto g = test::sweep(*p, s, -0.4, 0.4, 8000, [&](PotScene& sc, double q5) {
    sc.setState(wristQ(q5), qd);
  });
  std::printf("  q5 sweep: max |Gamma0| %.3f N m, max jump %.2e N m\n", test::maxAbs(g),
              test::maxJump(g));
  EXPECT_GT(test::maxAbs(g), 1.0);
  EXPECT_LT(test::maxJump(g), 0.01 * test::maxAbs(g));
  EXPECT_EQ(g.front(), Vec6::Zero());  // |S5| = 0.39
  EXPECT_EQ(g.back(), Vec6::Zero());
  for (const auto& v : g) EXPECT_TRUE(v.head<3>().isZero(0.0) && v.tail<2>().isZero(0.0));

  // Need magnitude through zero, and its angle through phi = 0 and atan(beta).
  s.setState(wristQ(0.02));
  const Vec3 u = w.normalized();
  const auto gm = test::sweep(*p, s, -1.0, 1.0, 4000, [&](PotScene& sc, double k) {
    needRotation(sc, k * u);
  });
  const auto ga = test::sweep(*p, s, -M_PI, M_PI, 4000, [&](PotScene& sc, double phi) {
    needRotation(sc, 2.0 * (std::cos(phi) * x4(sc) + std::sin(phi) * y4(sc)));
  });
  std::printf("  need sweeps: max jump %.2e (magnitude), %.2e (angle) N m\n", test::maxJump(gm),
              test::maxJump(ga));
  EXPECT_LT(test::maxJump(gm), 0.01 * test::maxAbs(gm));
  EXPECT_LT(test::maxJump(ga), 0.01 * test::maxAbs(ga));
  EXPECT_EQ(gm[2000], Vec6::Zero());
}

TEST(WristEscape, StrategyWeightAsActivation) {
  auto by_weight = test::loadPotential("wrist_escape", "activation: weight");
  auto by_max = test::loadPotential("wrist_escape");
  PotScene s;
  s.setState(wristQ(0.0));
  needRotation(s, 2.0 * x4(s));
  s.singular.wrist_weight = 0.0;
  EXPECT_EQ(s.run(*by_weight), Vec6::Zero());
  s.singular.wrist_weight = 1.0;
  const double full = s.run(*by_weight)[3];
  EXPECT_GT(full, 0.1);
  s.singular.wrist_weight = 0.5;
  EXPECT_NEAR(s.run(*by_weight)[3], 0.5 * full, 1e-12);
  s.setState(wristQ(0.5));  // own measure 0: max = the strategy's weight
  needRotation(s, 2.0 * x4(s));
  EXPECT_NEAR(s.run(*by_max)[3], 0.5 * full, 1e-12);
}

// After a small q4 step in the sign of Gamma0[3], |w . x4| decreases; outside the tie-break
// wedge 0 < (w.y4)/(w.x4) < beta it does so at first order.
TEST(WristEscape, TurnsX4AwayFromTheNeededRotation) {
  auto p = test::loadPotential("wrist_escape");
  PotScene s, probe;
  std::mt19937 rng(4);
  int checked = 0, wedge = 0, zero = 0;
  double worst = -1.0;  // largest relative decrease ratio |a'| / |a| seen (must stay < 1)
  for (int k = 0; k < 500; ++k) {
    Vec6 q = test::randomVec6(rng, M_PI);
    q[4] = 0.0;
    s.setState(q);
    const Vec3 w = test::randomVec6(rng, 3.0).head<3>();
    needRotation(s, w);
    const double g = s.run(*p)[3];
    const double a = w.dot(x4(s)), b = w.dot(y4(s));
    if (g == 0.0) { ++zero; continue; }
    if (b / a > 0.0 && b / a < kBeta) {
      ++wedge;
      EXPECT_GT(g, 0.0);
      continue;
    }
    Vec6 q2 = q;
    q2[3] += 1e-4 * (g > 0 ? 1.0 : -1.0);
    probe.setState(q2);
    const double ratio = std::abs(w.dot(x4(probe))) / std::abs(a);
    worst = std::max(worst, ratio);
    EXPECT_LT(ratio, 1.0) << "sample " << k;
    ++checked;
  }
  std::printf("  %d checked (worst |a'|/|a| %.8f), %d in the wedge, %d zero\n", checked, worst,
              wedge, zero);
  EXPECT_GT(checked, 400);

  // Exactly along x4: the gradient is zero; the tie-break turns in the sign of turn_direction
  // and either turn shrinks |w . x4| (second order).
  for (long dir : {1L, -1L, 0L}) {
    auto pd = test::loadPotential("wrist_escape", "turn_direction: " + std::to_string(dir));
    s.setState(wristQ(0.0));
    const Vec3 w = 2.0 * x4(s);
    needRotation(s, w);
    const double g = s.run(*pd)[3];
    if (dir == 0) { EXPECT_NEAR(g, 0.0, 1e-12); continue; }
    EXPECT_GT(g * static_cast<double>(dir), 0.0);
    probe.setState(wristQ(0.0) + 1e-3 * (g > 0 ? 1.0 : -1.0) * Vec6::Unit(3));
    EXPECT_LT(std::abs(w.dot(x4(probe))), w.norm());
  }

  // The desired angular velocity counts as a need too (velocity_gain 10 1/s).
  s.setState(wristQ(0.0));
  s.accel.setZero();
  s.desired.twist.tail<3>() = 0.2 * (x4(s) + 0.5 * y4(s));
  EXPECT_LT(s.run(*p)[3], 0.0);  // -grad: a b > 0
}

// Joint 4 alone, inertia 0.4 kg m^2 (q4 and q6 rotors), need fixed in {0} along x4 at t = 0:
// the drive turns x4 until the need is nearly orthogonal to it and comes to rest.
TEST(WristEscape, EscapesInAJoint4OnlySimulation) {
  auto p = test::loadPotential("wrist_escape");
  PotScene s;
  Vec6 q = wristQ(0.0), qd = Vec6::Zero();
  s.setState(q);
  const Vec3 w = 2.0 * x4(s);
  needRotation(s, w);
  const double dt = 1e-3, inertia = 0.4;
  double t_half = -1.0;
  for (int k = 0; k < 4000; ++k) {
    s.setState(q, qd);
    qd[3] += dt * s.run(*p)[3] / inertia;
    q[3] += dt * qd[3];
    if (t_half < 0 && std::abs(w.dot(x4(s))) < 0.5 * w.norm()) t_half = k * dt;
  }
  s.setState(q, qd);
  const double cos_final = std::abs(w.dot(x4(s))) / w.norm();
  std::printf("  |cos(w, x4)| 1 -> %.4f after 4 s (q4 turned %.1f deg, q4' %.2e rad/s); "
              "below 0.5 at t = %.3f s\n",
              cos_final, (q[3] - 0.4) * 180.0 / M_PI, qd[3], t_half);
  EXPECT_LT(cos_final, 0.1);  // the drive ends at |w.x4| = need_min = 0.05 (cos 0.025)
  EXPECT_LT(std::abs(qd[3]), 1e-2);
  EXPECT_GT(t_half, 0.0);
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
  test::expectNoAllocation(*p, s);
}

}  // namespace
}  // namespace opspace
