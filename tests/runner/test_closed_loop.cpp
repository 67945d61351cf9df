// The closed loop end to end: convergence, determinism, allocation, plugin failures.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "alloc_check.hpp"
#include "opspace/config/scenario_yaml.hpp"
#include "opspace/math/error.hpp"
#include "opspace/runner/closed_loop.hpp"

namespace opspace {
namespace {

const std::string kScenarios = OPSPACE_SOURCE_DIR "/configs/scenarios";

Scenario scenarioFrom(const std::string& yaml) {
  return parseScenario(YamlNode::loadString(yaml, "test.yaml"), kScenarios);
}

// The nonsingular scenario under ideal conditions, with the given strategy block.
Scenario nonsingular(const std::string& strategy_yaml, double duration = 4.0) {
  return scenarioFrom("base: ideal/nonsingular.yaml\nimperfections: {}\nduration_s: " +
                      std::to_string(duration) + "\nstrategy: " + strategy_yaml + "\n");
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string tempDir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/opspace_" + name;
  std::filesystem::remove_all(d);
  return d;
}

TEST(ClosedLoop, NonSingularOscPlainConvergesToGoal) {
  const Scenario s = nonsingular("{name: osc_plain}");
  RunOptions o;
  o.write_trace = false;
  const RunResult r = runScenario(s, o);
  EXPECT_EQ(r.metrics.status, RunStatus::kOk);
  EXPECT_LT(r.metrics.final_pos_err_mm, 1.0);
  EXPECT_LT(r.metrics.final_ori_err_deg, 0.1);
  EXPECT_EQ(r.metrics.cycles, 4000);
}

TEST(ClosedLoop, TwoRunsGiveByteIdenticalFiles) {
  // Realistic conditions (noise, model error, friction) so that the seed matters.
  const Scenario s = scenarioFrom(
      "base: nonsingular.yaml\nduration_s: 1.0\nseed: 7\nimperfections: {plant_friction: true, "
      "model_mass_error_pct: 5, q_noise_std_rad: 2.0e-5, qd_noise_std_rad_s: 2.0e-3}\n");
  const std::string a = tempDir("det_a"), b = tempDir("det_b");
  RunOptions o;
  o.out_dir = a;
  runScenario(s, o);
  o.out_dir = b;
  runScenario(s, o);
  EXPECT_EQ(slurp(a + "/trace.csv"), slurp(b + "/trace.csv"));
  EXPECT_EQ(slurp(a + "/summary.json"), slurp(b + "/summary.json"));
  EXPECT_GT(slurp(a + "/trace.csv").size(), 1000u);
}

// The log on a thread of its own (RunOptions::log_thread) gives the files of the inline log,
// byte for byte: a realistic run through the wrist singularity (its window followed on the
// thread), 1003 cycles (a last chunk part-filled).
TEST(ClosedLoop, ALogThreadGivesTheSameFiles) {
  const Scenario s = scenarioFrom(
      "base: wrist_escape.yaml\nduration_s: 1.003\nseed: 3\nimperfections: {plant_friction: "
      "true, q_noise_std_rad: 2.0e-5, qd_noise_std_rad_s: 2.0e-3}\n");
  const std::string a = tempDir("log_inline"), b = tempDir("log_thread");
  RunOptions o;
  o.out_dir = a;
  const RunResult ra = runScenario(s, o);
  o.out_dir = b;
  o.log_thread = true;
  const RunResult rb = runScenario(s, o);
  EXPECT_TRUE(ra.metrics.has_window);
  EXPECT_EQ(ra.metrics.cycles, 1003);
  EXPECT_EQ(slurp(a + "/trace.csv"), slurp(b + "/trace.csv"));
  EXPECT_EQ(slurp(a + "/summary.json"), slurp(b + "/summary.json"));
  // What the log thread allocates is not the loop's (allocation counts are per thread).
  EXPECT_EQ(rb.timing.heap_allocs_per_cycle, test::kCountsAllocations ? 0.0 : -1.0);
}

TEST(ClosedLoop, OscPlainCycleDoesNotAllocate) {
  const RunResult r = runScenario(nonsingular("{name: osc_plain}", 0.5), RunOptions{});
  EXPECT_EQ(r.timing.heap_allocs_per_cycle, test::kCountsAllocations ? 0.0 : -1.0);  // -1: off
}

TEST(ClosedLoop, MissingPluginFailsBeforeWritingAnything) {
  const std::string dir = tempDir("missing_plugin");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/summary.json") << "good";
  RunOptions o;
  o.out_dir = dir;
  EXPECT_THROW(runScenario(nonsingular("{name: no_such_strategy}"), o), PluginError);
  EXPECT_EQ(slurp(dir + "/summary.json"), "good");
}

#ifdef OPSPACE_TEST_PLUGIN_DIR
// A strategy that returns NaN, and one that throws: the host records the status with the
// plugin's name and holds the arm safely; the program does not crash.
TEST(ClosedLoop, NanStrategyGivesDivergedWithName) {
  const RunResult r = runScenario(
      nonsingular("{name: " OPSPACE_TEST_PLUGIN_DIR "/opspace_test_nan.so}", 0.5), RunOptions{});
  EXPECT_EQ(r.metrics.status, RunStatus::kDiverged);
  EXPECT_EQ(r.metrics.failed_plugin, "test_nan");
  EXPECT_LT(r.metrics.peak_joint_speed_rad_s, 5.0);
}

// A run whose strategy fails (diverged, then the safe hold to the end) gives the inline log's
// metrics on a log thread too.
TEST(ClosedLoop, ALogThreadEndsWithARunThatFailed) {
  const Scenario s = nonsingular("{name: " OPSPACE_TEST_PLUGIN_DIR "/opspace_test_nan.so}", 0.5);
  RunOptions o;
  o.write_trace = false;
  const RunResult inline_log = runScenario(s, o);
  o.log_thread = true;
  const RunResult threaded = runScenario(s, o);
  EXPECT_EQ(threaded.metrics.status, RunStatus::kDiverged);
  EXPECT_EQ(threaded.metrics.cycles, inline_log.metrics.cycles);
  EXPECT_EQ(threaded.metrics.peak_joint_speed_rad_s, inline_log.metrics.peak_joint_speed_rad_s);
  EXPECT_EQ(threaded.metrics.rms_pos_err_mm, inline_log.metrics.rms_pos_err_mm);
}

TEST(ClosedLoop, ThrowingStrategyGivesFailedWithName) {
  const RunResult r = runScenario(
      nonsingular("{name: " OPSPACE_TEST_PLUGIN_DIR "/opspace_test_throw.so}", 0.5), RunOptions{});
  EXPECT_EQ(r.metrics.status, RunStatus::kFailed);
  EXPECT_EQ(r.metrics.failed_plugin, "test_throw");
  EXPECT_NE(r.metrics.failure.find("compute threw"), std::string::npos);
}
#endif

}  // namespace
}  // namespace opspace
