// Paper Section 8 end to end through `opspace run`'s closed loop (the plugins loaded from the
// build tree): the re-anchor happens before the torque of the exit and entry cycles.
#include <gtest/gtest.h>

#include <string>

#include "opspace/runner/closed_loop.hpp"

namespace opspace {
namespace {

// End to end through the closed loop (ideal wrist_escape: exact model, no noise, so the true
// pose the observer sees is the controller's model pose): on the cycle row_collapse goes from
// "collapsed" back to "osc", and on the cycle it enters "collapsed" (the first, the run starts
// locked), the desired pose is the measured one.
TEST(Reanchor, ClosedLoopDesiredEqualsMeasuredOnTheExitAndEntryCycles) {
  const Scenario s = loadScenario(OPSPACE_SOURCE_DIR "/configs/scenarios/ideal/wrist_escape.yaml");
  ASSERT_EQ(s.strategy.name, "row_collapse");
  RunOptions o;
  o.write_trace = false;
  std::string prev = "osc";
  int exits = 0, entries = 0;
  o.on_cycle = [&](const CycleView& v) {
    const std::string mode = v.mode;
    const bool exit = prev == "collapsed" && mode == "osc";
    const bool entry = prev == "osc" && mode == "collapsed";
    if (exit || entry) {
      exits += exit ? 1 : 0;
      entries += entry ? 1 : 0;
      EXPECT_LT((v.actual.translation() - v.desired.translation()).norm(), 1e-12) << v.t;
      EXPECT_LT((v.actual.linear() - v.desired.linear()).norm(), 1e-12) << v.t;
    }
    prev = mode;
  };
  const RunResult r = runScenario(s, o);
  EXPECT_GE(exits, 1);
  EXPECT_GE(entries, 1);
  EXPECT_EQ(r.metrics.restarts, static_cast<long>(exits + entries));
}

}  // namespace
}  // namespace opspace
