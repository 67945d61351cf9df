// joint_limits: zero away from the ranges, C1 band, pushes away from each limit; the range
// compared wrap-aware: q and q + 2 pi k (the same physical pose of a joint without stops) give the
// same Gamma0 for a range of less than one turn; a multi-turn joint (range >= 360 deg) is never
// wrapped.
#include <cstdio>
#include <random>

#include "potential_fixture.hpp"

namespace opspace {
namespace {

using test::PotScene;

constexpr double kDeg = M_PI / 180.0;
constexpr double kTurn = 2.0 * M_PI;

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
  q[3] = test::puma().joints[3].q_min_rad;                // weight 0
  q[1] = test::puma().joints[1].q_max_rad - 5.0 * kDeg;   // half into the band, moving out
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

// Each joint half way into the band at each limit, and a turn (or two) away from there.
TEST(JointLimits, SamePhysicalPoseSameTorqueOnlyMultiTurnJointsCountTurns) {
  auto p = test::loadPotential("joint_limits", "kv: 0.0\nmax_torque: 1000.0");
  PotScene s;
  int wrapped = 0, multi = 0;
  for (int i = 0; i < 6; ++i) {
    const auto& j = test::puma().joints[static_cast<std::size_t>(i)];
    const bool multi_turn = j.q_max_rad - j.q_min_rad >= kTurn;
    for (double q : {j.q_min_rad + 5 * kDeg, j.q_max_rad - 5 * kDeg}) {
      Vec6 a = midRange(), b = midRange();
      a[i] = q;
      b[i] = q + (q > 0 ? -kTurn : kTurn);
      s.setState(a);
      const double ga = s.run(*p)[i];
      s.setState(b);
      const double gb = s.run(*p)[i];
      EXPECT_NE(ga, 0.0) << "joint " << i + 1;
      if (multi_turn) {
        ++multi;
        EXPECT_NE(ga, gb) << "joint " << i + 1 << ": a multi-turn joint must count turns";
      } else {
        ++wrapped;
        EXPECT_NEAR(ga, gb, 1e-9 * std::abs(ga)) << "joint " << i + 1 << " at " << q / kDeg;
      }
    }
  }
  std::printf("  %d limits compared wrapped, %d multi-turn\n", wrapped, multi);
  EXPECT_GT(wrapped, 0);
}

}  // namespace
}  // namespace opspace
