// posture: Gamma0 = activation A(q) (w o (kp (q_t - q) - kv q')) drives toward the target.
#include <cstdio>
#include <random>

#include "potential_fixture.hpp"

namespace opspace {
namespace {

using test::PotScene;

constexpr double kDeg = M_PI / 180.0;

Vec6 postureTarget() {
  return (Vec6() << 0.0, -45.0, 135.0, 0.0, 45.0, 0.0).finished() * kDeg;
}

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
  auto plain = test::loadPotential("posture",
                                   "inertia_weighted: false\nkp: 2.0\nkv: 1.0\n"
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

}  // namespace
}  // namespace opspace
