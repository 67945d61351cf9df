// svd_collapse: hysteresis on sigma_min (removed between the thresholds once removed) and a
// re-anchor on every change of the count of removed directions.
#include <gtest/gtest.h>

#include <string>

#include "strategy_fixture.hpp"

namespace opspace::test {
namespace {

TEST(SvdCollapse, HysteresisOnSigmaAndRestartOnExit) {
  auto s = makeStrategy<strategies::SvdCollapse>();  // sigma_enter 0.04, sigma_exit 0.06
  auto& svd = static_cast<strategies::SvdCollapse&>(*s);
  Vec6 q = singularPoses()[2].q;
  std::string seq;
  for (double q5 : {0.5, 0.0, 0.12, 0.5, 0.0}) {
    q[4] = q5;
    Cycle c(q, Vec6::Zero());
    StrategyOutput out;
    const bool reanchor = decideAndCompute(*s, c.input(), out);
    seq += std::to_string(out.rows_removed) + (reanchor ? "r " : " ");
    if (q5 == 0.12) {  // sigma_min between the thresholds after removal: still removed
      EXPECT_GT(svd.sigma()[5], 0.04);
      EXPECT_LT(svd.sigma()[5], 0.06);
    }
  }
  EXPECT_EQ(seq, "0 1r 1 0r 1r ");  // re-anchored on every change of the count
}

}  // namespace
}  // namespace opspace::test
