// The paper's claims in closed loop (ideal conditions), asserted on the host's metrics.
#include <gtest/gtest.h>

#include "opspace/config/scenario_yaml.hpp"
#include "opspace/runner/closed_loop.hpp"

namespace opspace {
namespace {

RunMetrics run(const std::string& scenario, const std::string& strategy,
               const std::string& potentials) {
  const std::string yaml = "base: " OPSPACE_SOURCE_DIR "/configs/scenarios/ideal/" + scenario +
                           ".yaml\nstrategy: " + strategy + "\n" +
                           (potentials.empty() ? "" : "potentials: " + potentials + "\n");
  const Scenario s = parseScenario(YamlNode::loadString(yaml, scenario + " (test)"), ".");
  RunOptions o;
  o.write_trace = false;
  const RunResult r = runScenario(s, o);
  ::testing::Test::RecordProperty(scenario + "/" + strategy + "/peak_cmd_torque_ratio",
                                  std::to_string(r.metrics.peak_cmd_torque_ratio));
  return r.metrics;
}

// Section 7, A3/A4: through q5 = 0 on a feasible path (in the arm plane, turning about the
// joint-5 axis: nothing needed about x of {4}). The blended row collapse with the scenario's
// escape potentials keeps the commanded torque within the limits and the errors small. Plain
// OSC is measured, not asserted: on this truly feasible path it stays within the limits too
// (0.23 of them; the former path needed joint 1 at the crossing, which is what blew it up).
TEST(PaperPaths, FeasibleWristCrossingRowCollapseWithinLimits) {
  const RunMetrics rc = run("wrist_feasible", "{name: row_collapse, params: {blend: true}}", "");
  EXPECT_EQ(rc.status, RunStatus::kOk);
  EXPECT_LT(rc.peak_cmd_torque_ratio, 1.0);
  EXPECT_LT(rc.max_pos_err_mm, 2.0);
  EXPECT_LT(rc.max_ori_err_deg, 5.0);
  EXPECT_LT(rc.final_pos_err_mm, 0.1);
  run("wrist_feasible", "{name: osc_plain}", "[]");  // recorded as a test property
}

// Section 7.2, A5/A6 (type 2): from wrist lock along the degenerate rotation, the collapse with
// the wrist_escape potential reaches the goal; without the potential it does not.
TEST(PaperPaths, WristEscapeNeedsTheNullSpacePotential) {
  const RunMetrics with = run("wrist_escape", "{name: row_collapse}", "[{name: wrist_escape}]");
  EXPECT_LT(with.final_ori_err_deg, 0.1);
  EXPECT_LT(with.final_pos_err_mm, 1.0);
  // The paper's "large initial orientation error" (A6) is measured, not asserted: with the
  // latched full-magnitude escape drive and the re-anchored reference it is 4.1 deg (ideal).
  ::testing::Test::RecordProperty("wrist_escape/max_ori_err_deg",
                                  std::to_string(with.max_ori_err_deg));
  const RunMetrics without = run("wrist_escape", "{name: row_collapse}", "[]");
  EXPECT_GT(without.final_ori_err_deg, 20.0);  // measured 30 deg: never turns
}

}  // namespace
}  // namespace opspace
