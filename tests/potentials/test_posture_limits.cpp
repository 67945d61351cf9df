// posture: Gamma0 = activation A(q) (w o (kp (q_t - q) - kv q')) drives toward the target;
// joint_limits: zero away from the ranges, C1 band, pushes away from each limit.
#include <cstdio>
#include <random>

#include "potential_fixture.hpp"

namespace opspace {
namespace {

using test::PotScene;

constexpr double kDeg = M_PI / 180.0;

Vec6 postureTarget() { return (Vec6() << 0.0, -45.0, 135.0, 0.0, 45.0, 0.0).finished() * kDeg; }

TEST(Posture, DrivesTowardTheTarget) {
  auto p = test::loadPotential("posture");
  PotScene s;
  std::mt19937 rng(7);
  for (int k = 0; k < 50; ++k) {
    s.setState(postureTarget() + test::randomVec6(rng, 1.0));
    const Vec6 g = s.run(*p);
    const Vec6 e = postureTarget() - s.data.q;
    // Joint acceleration A^-1 Gamma0 = kp e (kp = 4 1/s^2), and e . Gamma0 = kp e^T A e > 0.
    EXPECT_LT((s.data.A_llt.solve(g) - 4.0 * e).norm(), 1e-9 * e.norm());
    EXPECT_GT(e.dot(g), 0.0);
  }
  auto plain = test::loadPotential("posture", "inertia_weighted: false\nkp: 2.0\nkv: 1.0\n"
                                              "weights: [1, 0, 1, 1, 1, 1]");
  const Vec6 qd = Vec6::Constant(0.5);
  s.setState(postureTarget() + Vec6::Constant(0.1), qd);
  Vec6 expect = 2.0 * Vec6::Constant(-0.1) - 1.0 * qd;
  expect[1] = 0.0;
  EXPECT_LT((s.run(*plain) - expect).norm(), 1e-12);
}

TEST(Posture, ZeroAtRestOnTheTargetOrWhenOff) {
  PotScene s;
  s.setState(postureTarget());
  auto p = test::loadPotential("posture");
  EXPECT_LT(s.run(*p).norm(), 1e-12);
  auto off = test::loadPotential("posture", "activation: 0.0");
  s.setState(postureTarget() + Vec6::Constant(0.3), Vec6::Constant(1.0));
  EXPECT_EQ(s.run(*off), Vec6::Zero());
  s.setState(Vec6::Zero(), Vec6::Constant(1.0));  // pure damping: power qd . Gamma0 < 0
  auto damp = test::loadPotential("posture", "kp: 0.0");
  EXPECT_LT(s.data.qd.dot(s.run(*damp)), 0.0);
}

TEST(Posture, SchemaRejectsBadParams) {
  EXPECT_NO_THROW(test::resolveFor("posture", "target_deg: [0, 10, 20, 30, 40, 50]"));
  for (const std::string bad : {"target_deg: [0, 1, 2]", "kp: -1", "activation: 1.5",
                                "weights: [1, 1, 1, 1, 1, -1]", "gain: 3", "inertia_weighted: 3"})
    EXPECT_THROW(test::resolveFor("posture", bad), ConfigError) << bad;
}

TEST(Posture, ComputeDoesNotAllocate) {
  auto p = test::loadPotential("posture");
  PotScene s;
  s.setState(Vec6::Constant(0.2), Vec6::Constant(0.3));
  test::expectNoAllocation(*p, s);
}

// Joint i swept from its lower limit - 1.5 band to + 1.5 band (and the same at the upper limit;
// not to 2 band: the middle of a 40 deg gap outside a range is as near the other limit);
// the other joints at the middle of their ranges.
Vec6 midRange() {
  Vec6 q;
  for (int i = 0; i < 6; ++i) {
    const auto& j = test::puma().joints[static_cast<std::size_t>(i)];
    q[i] = 0.5 * (j.q_min_rad + j.q_max_rad);
  }
  return q;
}

constexpr double kReach = 1.5;  // bands either side of each limit

TEST(JointLimits, ZeroInsideC1AtTheBandAndPushesAwayFromEachLimit) {
  auto p = test::loadPotential("joint_limits", "kv: 0.0\nmax_torque: 1000.0");
  PotScene s;
  s.setState(midRange(), Vec6::Constant(0.5));
  EXPECT_EQ(s.run(*p), Vec6::Zero());
  const double band = 10.0 * kDeg, gain = 10.0;
  double worst_jump = 0.0, worst_slope_jump = 0.0;
  for (int i = 0; i < 6; ++i) {
    const auto& j = test::puma().joints[static_cast<std::size_t>(i)];
    for (double limit : {j.q_min_rad, j.q_max_rad}) {
      const double away = limit == j.q_min_rad ? 1.0 : -1.0;  // direction into the range
      const int n = 4000;
      const double h = 2.0 * kReach * band / n;
      const auto g = test::sweep(*p, s, limit - kReach * band, limit + kReach * band, n,
                                 [&](PotScene& sc, double qi) {
                                   Vec6 q = midRange();
                                   q[i] = qi;
                                   sc.setState(q);
                                 });
      for (int k = 0; k <= n; ++k) {
        const double qi = limit - kReach * band + h * k;
        const double depth = away * (limit - qi) / band + 1.0;  // 1 at the limit, 0 at the edge
        EXPECT_TRUE(g[k].head(i).isZero(0.0) && g[k].tail(5 - i).isZero(0.0));
        if (depth <= 1e-9) {  // the band edge, up to rounding
          EXPECT_LT(std::abs(g[k][i]), 1e-12);
        } else {
          EXPECT_GT(g[k][i] * away, 0.0) << "joint " << i + 1 << " q " << qi;
        }
        if (std::abs(depth - 1.0) < 1e-9) {
          EXPECT_NEAR(g[k][i] * away, gain, 1e-6);
        }
        if (k >= 2) {  // slope change between neighbouring intervals: C1 means O(h)
          const double d1 = g[k][i] - g[k - 1][i], d0 = g[k - 1][i] - g[k - 2][i];
          worst_slope_jump = std::max(worst_slope_jump, std::abs(d1 - d0) / h);
        }
      }
      worst_jump = std::max(worst_jump, test::maxJump(g));
    }
  }
  // C1 profile: |slope change| <= |f''| h = 2 gain / band^2 h.
  std::printf("  max jump %.2e N m, max slope change %.3e N m/rad (bound %.3e)\n", worst_jump,
              worst_slope_jump, 2.0 * gain / (band * band) * (2.0 * kReach * band / 4000) * 1.01);
  EXPECT_LT(worst_jump, 0.01 * 3.0 * gain);
  EXPECT_LE(worst_slope_jump, 2.0 * gain / (band * band) * (2.0 * kReach * band / 4000) * 1.01);
}

TEST(JointLimits, ClampDampingAndWeights) {
  auto p = test::loadPotential("joint_limits", "weights: [1, 1, 1, 0, 1, 1]");
  PotScene s;
  Vec6 q = midRange();
  q[0] = test::puma().joints[0].q_min_rad - 15.0 * kDeg;  // f = 4: 40 N m, clamped at 30
  q[3] = test::puma().joints[3].q_min_rad;        // weight 0
  q[1] = test::puma().joints[1].q_max_rad - 5.0 * kDeg;  // half into the band, moving out
  Vec6 qd = Vec6::Zero();
  qd[1] = 1.0;
  s.setState(q, qd);
  const Vec6 g = s.run(*p);
  EXPECT_DOUBLE_EQ(g[0], 30.0);
  EXPECT_EQ(g[3], 0.0);
  EXPECT_NEAR(g[1], -10.0 * 0.25 - 2.0 * 0.25 * 1.0, 1e-9);  // f = 0.25; damping kv f q'
}

TEST(JointLimits, SchemaRejectsBadParams) {
  for (const std::string bad : {"band_deg: 0", "gain: -1", "weights: [1, 1]", "limit: 3"})
    EXPECT_THROW(test::resolveFor("joint_limits", bad), ConfigError) << bad;
}

TEST(JointLimits, ComputeDoesNotAllocate) {
  auto p = test::loadPotential("joint_limits");
  PotScene s;
  Vec6 q = midRange();
  q[2] = test::puma().joints[2].q_max_rad - 0.05;
  s.setState(q, Vec6::Constant(0.3));
  test::expectNoAllocation(*p, s);
}

}  // namespace
}  // namespace opspace
