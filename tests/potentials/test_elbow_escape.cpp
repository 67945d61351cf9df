// elbow_escape: zero off the elbow lock or without a radial need, continuous across the band,
// and its Gamma0 on joint 3 moves the wrist centre radially in the requested sense (paper
// Section 7.1), checked by finite differences of rho = |p_04| after a small q3 step.
#include <cstdio>
#include <random>

#include "potential_fixture.hpp"

namespace opspace {
namespace {

using test::PotScene;

double q3Stretch() { return std::atan2(test::pumaModel().d4(), test::pumaModel().a3()); }

Vec6 elbowQ(double s) {  // s: bend from the stretch
  Vec6 q;
  q << 0.3, -0.5, q3Stretch() + s, 0.4, 0.8, -0.6;
  return q;
}

Vec3 pHat(const PotScene& s) { return s.data.T_0[4].translation().normalized(); }
double rho(const Vec6& q) { return computeWristCentre(test::pumaModel(), q).norm(); }
void needMotion(PotScene& s, const Vec3& v) { s.accel.head<3>() = v; }

TEST(ElbowEscape, ZeroOffTheLockOrWithoutAFeasibleRadialNeed) {
  auto p = test::loadPotential("elbow_escape");
  PotScene s;
  s.setState(elbowQ(0.3));  // |elbow_m| = R sin(0.3) = 0.128 m > measure_off 0.05 m
  needMotion(s, -1.0 * pHat(s));
  EXPECT_EQ(s.run(*p), Vec6::Zero());
  s.setState(elbowQ(0.0));
  ASSERT_LT(std::abs(s.data.measures.elbow_m), 1e-12);
  const Vec3 tangent = pHat(s).cross(Vec3::UnitZ()).normalized();
  // Nothing, tangential, tiny, and outward at the stretch (no configuration is longer).
  for (const Vec3& v : {Vec3::Zero().eval(), tangent, (0.01 * pHat(s)).eval(),
                        (1.0 * pHat(s)).eval()}) {
    needMotion(s, v);
    EXPECT_LT(s.run(*p).cwiseAbs().maxCoeff(), 1e-12) << v.transpose();  // elbow_m ~ 1e-16
  }
  needMotion(s, -1.0 * pHat(s));
  EXPECT_GT(s.run(*p)[2], 0.1);
}

TEST(ElbowEscape, ContinuousAcrossTheElbowBandAndTheNeed) {
  auto p = test::loadPotential("elbow_escape");
  PotScene s;
  s.setState(elbowQ(0.0));
  const Vec3 in_dir = pHat(s), tangent = pHat(s).cross(Vec3::UnitZ()).normalized();
  const Vec6 qd = (Vec6() << 0, 0, 0.1, 0, 0, 0).finished();
  for (double sense : {-1.0, 1.0}) {
    needMotion(s, sense * in_dir + 0.3 * tangent);
    const auto g = test::sweep(*p, s, -0.3, 0.3, 8000, [&](PotScene& sc, double b) {
      sc.setState(elbowQ(b), qd);
    });
    std::printf("  q3 sweep (%s): max |Gamma0| %.3f N m, max jump %.2e N m\n",
                sense < 0 ? "inward" : "outward", test::maxAbs(g), test::maxJump(g));
    EXPECT_GT(test::maxAbs(g), 1.0);
    EXPECT_LT(test::maxJump(g), 0.01 * test::maxAbs(g));
    EXPECT_EQ(g.front(), Vec6::Zero());
    EXPECT_EQ(g.back(), Vec6::Zero());
  }
  for (double bend : {0.0, 0.03}) {
    s.setState(elbowQ(bend));
    const auto gm = test::sweep(*p, s, -0.5, 0.5, 4000, [&](PotScene& sc, double k) {
      needMotion(sc, k * pHat(sc));
    });
    std::printf("  need sweep at bend %.2f: max |Gamma0| %.3f, max jump %.2e N m\n", bend,
                test::maxAbs(gm), test::maxJump(gm));
    EXPECT_LT(test::maxJump(gm), 0.01 * test::maxAbs(gm));
    EXPECT_EQ(gm[2000], Vec6::Zero());
  }
}

// sign(rho(q + h sign(Gamma0[2]) e3) - rho(q)) = sign(v . p_hat), except in the tie-break wedge
// (gradient and tie-break of opposite signs, |tan s| < beta).
TEST(ElbowEscape, MovesTheWristCentreRadiallyInTheRequestedSense) {
  auto p = test::loadPotential("elbow_escape");
  const Model& m = test::pumaModel();
  const double R = std::hypot(m.a3(), m.d4());
  PotScene s;
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> bend(-0.1, 0.1);
  int checked = 0, wedge = 0, zero = 0;
  for (int k = 0; k < 500; ++k) {
    Vec6 q = test::randomVec6(rng, M_PI);
    q[2] = q3Stretch() + bend(rng);
    s.setState(q);
    const Vec3 v = test::randomVec6(rng, 1.0).head<3>();
    needMotion(s, v);
    const double g = s.run(*p)[2];
    if (g == 0.0) { ++zero; continue; }
    const double nu = v.dot(pHat(s)), sin_s = -s.data.measures.elbow_m / R;
    if ((g > 0) != (-nu * sin_s > 0)) {
      ++wedge;
      EXPECT_LT(std::abs(sin_s), 0.18) << "sample " << k;
      continue;
    }
    Vec6 q2 = q;
    q2[2] += 1e-5 * (g > 0 ? 1.0 : -1.0);
    EXPECT_GT((rho(q2) - rho(q)) * nu, 0.0) << "sample " << k;
    ++checked;
  }
  std::printf("  %d checked, %d in the wedge, %d zero\n", checked, wedge, zero);
  EXPECT_GT(checked, 250);

  // Exactly stretched, inward: bend in the sign of bend_direction (auto: toward the farther
  // joint-3 limit, 315 deg, so +1); either bend shortens the arm (second order).
  for (const std::string cfg : {"", "bend_direction: -1", "bend_direction: 1"}) {
    auto pd = test::loadPotential("elbow_escape", cfg);
    s.setState(elbowQ(0.0));
    needMotion(s, -0.5 * pHat(s));
    const double g = s.run(*pd)[2];
    EXPECT_GT(g * (cfg == "bend_direction: -1" ? -1.0 : 1.0), 0.0) << cfg;
    const Vec6 q2 = elbowQ(0.0) + 1e-3 * (g > 0 ? 1.0 : -1.0) * Vec6::Unit(2);
    EXPECT_LT(rho(q2), rho(elbowQ(0.0))) << cfg;
  }
  // Folded (s = pi): the shortest arm; outward needs the tie-break, and lengthens it.
  s.setState(elbowQ(M_PI));
  needMotion(s, 0.5 * pHat(s));
  const double g = s.run(*p)[2];
  EXPECT_GT(g, 0.0);
  EXPECT_GT(rho(elbowQ(M_PI) + 1e-3 * Vec6::Unit(2)), rho(elbowQ(M_PI)));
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
  needMotion(s, Vec3(-0.5, 0.2, 0.1));
  test::expectNoAllocation(*p, s);
}

}  // namespace
}  // namespace opspace
