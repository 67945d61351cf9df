// head_escape: zero off the head lock or without a need along y1, continuous across the band,
// turns q1 so that the needed linear motion's component along y1 shrinks (paper Section 7.2).
#include <cstdio>
#include <random>

#include "potential_fixture.hpp"

namespace opspace {
namespace {

using test::PotScene;

constexpr double kBeta = 0.17632698070846498;  // tan(10 deg), the default tie-break

// q2 of the head lock for q3: (a2 + a3 C3 + d4 S3) C2 + (d4 C3 - a3 S3) S2 = 0 (eq. 6).
double headLockQ2(double q3, bool other_branch = false) {
  const Model& m = test::pumaModel();
  const double A = m.a2() + m.a3() * std::cos(q3) + m.d4() * std::sin(q3);
  const double B = m.d4() * std::cos(q3) - m.a3() * std::sin(q3);
  return other_branch ? std::atan2(A, -B) : std::atan2(-A, B);
}

Vec6 headQ(double dq2) {
  Vec6 q;
  q << 0.3, headLockQ2(1.2) + dq2, 1.2, 0.4, 0.8, -0.6;
  return q;
}

Vec3 y1(const PotScene& s) { return s.data.T_0[1].linear().col(1); }
Vec3 x1(const PotScene& s) { return s.data.T_0[1].linear().col(0); }

void needMotion(PotScene& s, const Vec3& v) { s.accel.head<3>() = v; }

TEST(HeadEscape, ZeroOffTheLockOrWithoutANeedAlongY1) {
  auto p = test::loadPotential("head_escape");
  PotScene s;
  s.setState(headQ(0.0));
  ASSERT_LT(std::abs(s.data.measures.head_m), 1e-12);
  s.setState(headQ(0.3));  // |head_m| = 0.25 m > measure_off 0.07 m
  needMotion(s, 2.0 * y1(s));
  EXPECT_EQ(s.run(*p), Vec6::Zero());
  s.setState(headQ(0.0));
  for (const Vec3& v : {Vec3::Zero().eval(), (2.0 * x1(s)).eval(), Vec3(0, 0, 2.0),
                        (0.01 * y1(s)).eval()}) {
    needMotion(s, v);
    EXPECT_EQ(s.run(*p), Vec6::Zero()) << v.transpose();
  }
}

TEST(HeadEscape, ContinuousAcrossTheHeadBandAndTheNeed) {
  auto p = test::loadPotential("head_escape");
  PotScene s;
  s.setState(headQ(0.0));
  const Vec3 v = 1.0 * (std::cos(0.3) * y1(s) - std::sin(0.3) * x1(s));  // y1 depends on q1 only
  needMotion(s, v);
  const Vec6 qd = (Vec6() << 0.1, 0, 0, 0, 0, 0).finished();
  const auto g = test::sweep(*p, s, -0.4, 0.4, 8000, [&](PotScene& sc, double dq2) {
    sc.setState(headQ(dq2), qd);
  });
  std::printf("  q2 sweep: max |Gamma0| %.3f N m, max jump %.2e N m\n", test::maxAbs(g),
              test::maxJump(g));
  EXPECT_GT(test::maxAbs(g), 1.0);
  EXPECT_LT(test::maxJump(g), 0.01 * test::maxAbs(g));
  EXPECT_EQ(g.front(), Vec6::Zero());
  EXPECT_EQ(g.back(), Vec6::Zero());
  for (const auto& t : g) EXPECT_TRUE(t.tail<5>().isZero(0.0));

  s.setState(headQ(0.01));
  const Vec3 u = v.normalized();
  const auto gm = test::sweep(*p, s, -0.5, 0.5, 4000, [&](PotScene& sc, double k) {
    needMotion(sc, k * u);
  });
  const auto ga = test::sweep(*p, s, -M_PI, M_PI, 4000, [&](PotScene& sc, double phi) {
    needMotion(sc, 1.0 * (std::cos(phi) * y1(sc) - std::sin(phi) * x1(sc)));
  });
  std::printf("  need sweeps: max jump %.2e (magnitude), %.2e (angle) N m\n", test::maxJump(gm),
              test::maxJump(ga));
  EXPECT_LT(test::maxJump(gm), 0.01 * test::maxAbs(gm));
  EXPECT_LT(test::maxJump(ga), 0.01 * test::maxAbs(ga));
  EXPECT_EQ(gm[2000], Vec6::Zero());
}

// After a small q1 step in the sign of Gamma0[0], |v . y1| decreases; outside the tie-break
// wedge 0 < (v.(-x1))/(v.y1) < beta it does so at first order.
TEST(HeadEscape, TurnsY1AwayFromTheNeededMotion) {
  auto p = test::loadPotential("head_escape");
  PotScene s, probe;
  std::mt19937 rng(5);
  int checked = 0, wedge = 0, zero = 0;
  double worst = -1.0;
  for (int k = 0; k < 500; ++k) {
    Vec6 q = test::randomVec6(rng, M_PI);
    q[1] = headLockQ2(q[2], k % 2 == 1);
    s.setState(q);
    const Vec3 v = test::randomVec6(rng, 1.0).head<3>();
    needMotion(s, v);
    const double g = s.run(*p)[0];
    const double a = v.dot(y1(s)), b = -v.dot(x1(s));
    if (g == 0.0) { ++zero; continue; }
    if (b / a > 0.0 && b / a < kBeta) {
      ++wedge;
      EXPECT_GT(g, 0.0);
      continue;
    }
    Vec6 q2 = q;
    q2[0] += 1e-4 * (g > 0 ? 1.0 : -1.0);
    probe.setState(q2);
    const double ratio = std::abs(v.dot(y1(probe))) / std::abs(a);
    worst = std::max(worst, ratio);
    EXPECT_LT(ratio, 1.0) << "sample " << k;
    ++checked;
  }
  std::printf("  %d checked (worst |a'|/|a| %.8f), %d in the wedge, %d zero\n", checked, worst,
              wedge, zero);
  EXPECT_GT(checked, 400);

  // Exactly along y1: the tie-break turns q1 in the sign of turn_direction.
  for (long dir : {1L, -1L}) {
    auto pd = test::loadPotential("head_escape", "turn_direction: " + std::to_string(dir));
    s.setState(headQ(0.0));
    const Vec3 v = 0.5 * y1(s);
    needMotion(s, v);
    const double g = s.run(*pd)[0];
    EXPECT_GT(g * static_cast<double>(dir), 0.0);
    probe.setState(headQ(0.0) + 1e-3 * (g > 0 ? 1.0 : -1.0) * Vec6::Unit(0));
    EXPECT_LT(std::abs(v.dot(y1(probe))), v.norm());
  }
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
  needMotion(s, Vec3(0.3, -1.0, 0.2));
  test::expectNoAllocation(*p, s);
}

}  // namespace
}  // namespace opspace
