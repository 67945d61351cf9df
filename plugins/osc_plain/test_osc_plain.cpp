// osc_plain against the OSF written out (Khatib 1987): Gamma = J^T Lambda (F* - J'q') + b + g +
// N^T Gamma0 with Lambda = (J A^-1 J^T)^-1 and N^T = I - J^T Jbar^T, Jbar = A^-1 J^T Lambda, from
// plain inverses; at the wrist lock the safe hold b + g - kd A q'.
#include <gtest/gtest.h>

#include <random>

#include "opspace/math/osc.hpp"
#include "strategy_fixture.hpp"

namespace opspace::test {
namespace {

TEST(OscPlain, TorqueIsTheOperationalSpaceFormula) {
  std::mt19937 rng(11);
  auto s = makeOscPlain();
  for (int trial = 0; trial < 20; ++trial) {
    Cycle c(regularQ(rng), randomVec6(rng, 0.5));
    c.target = randomTarget(rng, c.data);
    StrategyOutput out;
    EXPECT_FALSE(decideAndCompute(*s, c.input(), out));  // never re-anchors
    const Data& d = c.data;
    const Mat6 A_inv = d.A.inverse();
    const Mat6 Lambda = (d.J_0 * A_inv * d.J_0.transpose()).inverse();
    const Mat6 Jbar = A_inv * d.J_0.transpose() * Lambda;
    const Vec6 f_star = computeTaskAccel(c.gains, d, c.target);
    Vec6 gamma0;
    const SingularitySet none;
    c.potential.compute(PotentialInput{pumaModel(), d, c.target, f_star, none, 0.0}, gamma0);
    const Vec6 expected = d.J_0.transpose() * (Lambda * (f_star - d.Jdot_qdot_0)) + d.b + d.g +
                          (Mat6::Identity() - d.J_0.transpose() * Jbar.transpose()) * gamma0;
    EXPECT_LT((out.tau - expected).norm(), 1e-7 * (1.0 + expected.norm())) << trial;
    EXPECT_STREQ(out.mode, "osc");
    EXPECT_EQ(out.status, SolveStatus::kOk);
    EXPECT_EQ(out.rows_removed, 0);
  }
}

TEST(OscPlain, SafeHoldAtTheWristLock) {
  auto s = makeStrategy<strategies::OscPlain>({{"rcond_min", 1e-6}});
  std::mt19937 rng(5);
  Cycle c(singularPoses()[2].q, randomVec6(rng, 0.5));  // q5 = 0: J_0 loses rank
  StrategyInput in = c.input();
  in.safe_hold_kd = 15.0;  // the host's safety.fallback_kd_per_s
  StrategyOutput out;
  decideAndCompute(*s, in, out);
  EXPECT_EQ(out.status, SolveStatus::kSingular);
  EXPECT_STREQ(out.mode, "singular_hold");
  const Vec6 expected = c.data.b + c.data.g - 15.0 * (c.data.A * c.data.qd);
  EXPECT_LT((out.tau - expected).norm(), 1e-9 * (1.0 + expected.norm()));
}

TEST(OscPlain, SchemaIsTheFallbackParameters) {
  const ParamSchema s = strategies::OscPlain::schema();
  ASSERT_EQ(s.specs().size(), 1u);  // its safe-hold gain is the host's (StrategyInput)
  EXPECT_EQ(s.specs()[0].name, "rcond_min");
  EXPECT_EQ(std::get<double>(s.specs()[0].default_value), 1e-12);
}

}  // namespace
}  // namespace opspace::test
