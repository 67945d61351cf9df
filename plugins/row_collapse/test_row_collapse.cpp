// row_collapse: a re-anchor on the entry and on the exit of the singular region (Section 8), the
// removed rows reported at each singular pose.
#include <gtest/gtest.h>

#include <string>

#include "strategy_fixture.hpp"

namespace opspace::test {
namespace {

TEST(RowCollapse, RestartOnEnteringAndOnLeavingTheSingularRegion) {
  auto s = makeStrategy<strategies::RowCollapse>();
  Vec6 q = singularPoses()[2].q;
  int restarts = 0;
  std::string modes;
  for (double s5 : {0.5, 0.05, 0.0, 0.12, 0.2, 0.3}) {
    q[4] = std::asin(s5);
    Cycle c(q, Vec6::Zero());
    StrategyOutput out;
    const bool reanchor = decideAndCompute(*s, c.input(), out);
    restarts += reanchor ? 1 : 0;
    if (reanchor) {
      EXPECT_TRUE(s5 == 0.05 || s5 == 0.2) << s5;  // the entry and the exit, once each
    }
    modes += std::string(out.mode) + " ";
  }
  EXPECT_EQ(restarts, 2);
  EXPECT_EQ(modes, "osc collapsed collapsed collapsed osc osc ");
  auto no_restart = makeStrategy<strategies::RowCollapse>(
      {{"restart_on_exit", false}, {"restart_on_entry", false}});
  for (double s5 : {0.0, 0.3}) {
    q[4] = std::asin(s5);
    Cycle c(q, Vec6::Zero());
    StrategyOutput out;
    EXPECT_FALSE(decideAndCompute(*no_restart, c.input(), out));
  }
}

TEST(SingularRows, RowCollapseReportsTheRemovedRows) {
  for (const Pose& pose : singularPoses()) {
    SCOPED_TRACE(pose.name);
    Cycle c(pose.q, Vec6::Zero());
    auto s = makeStrategy<strategies::RowCollapse>({{"report_sigma_min", true}});
    StrategyOutput out;
    decideAndCompute(*s, c.input(), out);
    EXPECT_EQ(out.rows_removed, singularityCount(pose.expected));
    EXPECT_STREQ(out.mode, "collapsed");
    EXPECT_EQ(out.singularity_type, (pose.expected & (kHeadLock | kWristLock)) ? 2 : 1);
    EXPECT_EQ(out.status, SolveStatus::kOk);
    EXPECT_GT(out.sigma_min, 0.05);
    EXPECT_TRUE(out.tau.allFinite());
  }
}

}  // namespace
}  // namespace opspace::test
