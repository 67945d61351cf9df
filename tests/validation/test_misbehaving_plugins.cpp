// Plugins that misbehave short of crashing, caught and named by the host: a compute over the
// budget (safety.compute_budget_us), by the strategy or by a potential it calls, and a potential
// whose Gamma0 is NaN. (A torque of the wrong size cannot be returned: StrategyOutput::tau is a
// fixed-size Vec6.)
#include <gtest/gtest.h>

#include <string>

#include "opspace/config/scenario_yaml.hpp"
#include "opspace/runner/closed_loop.hpp"

namespace opspace {
namespace {

const std::string kPlugins = OPSPACE_VALIDATION_PLUGIN_DIR;

// The nonsingular scenario, ideal conditions, with these keys added.
Scenario nonsingular(const std::string& keys) {
  return parseScenario(
      YamlNode::loadString("base: ideal/nonsingular.yaml\nimperfections: {}\nplugin_dirs: [" +
                               kPlugins + "]\n" + keys,
                           "test.yaml"),
      OPSPACE_SOURCE_DIR "/configs/scenarios");
}

RunResult run(const Scenario& s) {
  RunOptions o;
  o.write_trace = false;
  return runScenario(s, o);
}

TEST(ComputeBudget, SlowStrategyFailsTheRunNamingIt) {
  const RunResult r =
      run(nonsingular("duration_s: 0.05\nstrategy: {name: test_slow, params: {sleep_us: 20000}}\n"
                      "safety: {compute_budget_us: 5000}\n"));
  EXPECT_EQ(r.metrics.status, RunStatus::kFailed);
  EXPECT_EQ(r.metrics.failed_plugin, "test_slow");
  EXPECT_NE(r.metrics.failure.find("over the budget of 5000 us (safety.compute_budget_us)"),
            std::string::npos)
      << r.metrics.failure;
  EXPECT_EQ(r.metrics.cycles, 50);  // the run goes on to its end, in the safe hold
  EXPECT_LT(r.metrics.peak_joint_speed_rad_s, 1.0);
}

TEST(ComputeBudget, SlowPotentialIsNamedNotTheStrategy) {
  const RunResult r =
      run(nonsingular("duration_s: 0.05\nstrategy: {name: osc_plain}\n"
                      "potentials: [{name: test_slow_potential, params: {sleep_us: 20000}}]\n"
                      "safety: {compute_budget_us: 5000}\n"));
  EXPECT_EQ(r.metrics.status, RunStatus::kFailed);
  EXPECT_EQ(r.metrics.failed_plugin, "test_slow_potential") << r.metrics.failure;
}

TEST(ComputeBudget, NoBudgetOrAGenerousOneLetsTheRunFinish) {
  const RunResult none =
      run(nonsingular("duration_s: 0.02\nstrategy: {name: test_slow, params: {sleep_us: 2000}}\n"));
  EXPECT_NE(none.metrics.status, RunStatus::kFailed) << none.metrics.failure;
  const RunResult generous = run(nonsingular(
      "duration_s: 0.5\nstrategy: {name: osc_plain}\nsafety: {compute_budget_us: 1000000}\n"));
  // 0.5 s of a 3.5 s path: goal_not_reached is the truth; the budget must not fail the run.
  EXPECT_FALSE(generous.metrics.flags & kRunFailed) << generous.metrics.failure;
  EXPECT_EQ(generous.metrics.failed_plugin, "") << generous.metrics.failure;
}

TEST(NanPotential, RunDivergesNamingThePotentialAndTheArmIsHeld) {
  const RunResult r =
      run(nonsingular("duration_s: 0.5\nstrategy: {name: osc_plain}\n"
                      "potentials: [{name: test_nan_potential, params: {after_s: 0.1}}]\n"));
  EXPECT_EQ(r.metrics.status, RunStatus::kDiverged);
  EXPECT_EQ(r.metrics.failed_plugin, "test_nan_potential");
  EXPECT_EQ(r.metrics.failure, "compute returned a non-finite Gamma0");
  EXPECT_EQ(r.metrics.cycles, 500);
  EXPECT_LT(r.metrics.peak_joint_speed_rad_s, 1.0);
}

}  // namespace
}  // namespace opspace
