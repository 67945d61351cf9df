// The metrics accumulator, the run flags, the goal's settling allowance and the summary columns,
// against hand-computed values, a numerical integration of the PD error dynamics and the docs.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <yaml-cpp/yaml.h>

#include "alloc_check.hpp"
#include "opspace/config/goal.hpp"
#include "opspace/config/json_writer.hpp"
#include "opspace/runner/metrics.hpp"

namespace opspace {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(RunFlags, SummaryWordFollowsThePrecedenceAndFlagsKeepEveryOne) {
  EXPECT_STREQ(statusText(RunStatus::kGoalNotReached), "goal_not_reached");
  EXPECT_EQ(runStatus(0), RunStatus::kOk);
  EXPECT_EQ(flagsText(0), "");
  EXPECT_EQ(runStatus(kRunSingular), RunStatus::kSingular);
  EXPECT_EQ(runStatus(kRunSingular | kRunSaturated), RunStatus::kSaturated);
  EXPECT_EQ(flagsText(kRunSingular | kRunSaturated), "singular+saturated");
  EXPECT_EQ(runStatus(kRunSaturated | kRunGoalNotReached), RunStatus::kGoalNotReached);
  EXPECT_EQ(runStatus(kRunGoalNotReached | kRunDiverged), RunStatus::kDiverged);
  const unsigned all =
      kRunSingular | kRunSaturated | kRunGoalNotReached | kRunDiverged | kRunFailed;
  EXPECT_EQ(runStatus(all), RunStatus::kFailed);
  EXPECT_EQ(flagsText(all), "singular+saturated+goal_not_reached+diverged+failed");
  // unreachable is a flag only: the summary word does not change
  EXPECT_EQ(runStatus(kRunUnreachable), RunStatus::kOk);
  EXPECT_EQ(runStatus(kRunUnreachable | kRunSaturated), RunStatus::kSaturated);
  EXPECT_EQ(flagsText(all | kRunUnreachable),
            "singular+saturated+goal_not_reached+diverged+failed+unreachable");
}

TEST(MetricsAccumulator, UnreachableIntegratesTheSpeedAndFlagsAboveTheFloor) {
  for (const double speed : {0.004, 0.006}) {  // m/s over 0.25 s: 1.0 mm and 1.5 mm
    MetricSettings s;
    s.dt = 1e-3;
    s.expected_cycles = 400;
    MetricsAccumulator acc(s);
    for (int k = 0; k < 400; ++k) {
      CycleSample c;
      c.t = k * s.dt;
      c.unreachable_m_s = (k >= 100 && k < 350) ? speed : 0.0;
      acc.addCycle(c);
    }
    RunMetrics m;
    acc.finish(m, 0.3);
    EXPECT_NEAR(m.unreachable_mm, speed * 0.25 * 1e3, 1e-9);
    EXPECT_EQ((m.flags & kRunUnreachable) != 0, speed > 0.005) << m.unreachable_mm;  // floor 1 mm
  }
}

// e'' + kv e' + kp e = 0, e(0) = 1, e'(0) = 0 by RK4 (step h): the last time |e| >= band.
double settlingByIntegration(double kp, double kv, double band, double t_end, double h = 1e-5) {
  double e = 1.0, v = 0.0, last = 0.0;
  auto acc = [&](double x, double xd) { return -kp * x - kv * xd; };
  for (double t = 0.0; t < t_end; t += h) {
    if (std::abs(e) >= band) last = t;
    const double k1x = v, k1v = acc(e, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(e + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(e + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(e + h * k3x, v + h * k3v);
    e += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return last;
}

TEST(GoalSettle, CriticallyDampedDefaultGainsSolveTheClosedForm) {
  // (1 + x) exp(-x) = 0.02 by Newton: x = wn t, wn = 20 rad/s at kp = 400.
  double x = 5.0;
  for (int i = 0; i < 50; ++i) x -= ((1 + x) * std::exp(-x) - 0.02) / (-x * std::exp(-x));
  EXPECT_NEAR(x, 5.834, 1e-3);
  EXPECT_NEAR(pdSettlingTime(400.0, 40.0), x / 20.0, 1e-9);
  EXPECT_NEAR(goalSettleTime(GoalConfig{}, TaskGains{}), x / 20.0, 1e-9);
  std::printf("  default settle_s = %.4f s\n", goalSettleTime(GoalConfig{}, TaskGains{}));
}

TEST(GoalSettle, UnderAndOverDampedMatchANumericalIntegration) {
  for (const auto& [kp, kv] : {std::pair{400.0, 10.0}, std::pair{400.0, 24.0},
                               std::pair{100.0, 60.0}, std::pair{2500.0, 100.0}}) {
    const double t = pdSettlingTime(kp, kv);
    EXPECT_NEAR(t, settlingByIntegration(kp, kv, 0.02, 3.0 * t + 1.0), 2e-5) << kp << " " << kv;
  }
  EXPECT_TRUE(std::isinf(pdSettlingTime(0.0, 40.0)));
  EXPECT_TRUE(std::isinf(pdSettlingTime(400.0, 0.0)));
}

TEST(GoalSettle, SlowerLoopOrTheConfiguredValue) {
  TaskGains g;
  g.kp_ori = 100.0;
  g.kv_ori = 20.0;  // critically damped, wn = 10: twice the position loop's time
  EXPECT_NEAR(goalSettleTime(GoalConfig{}, g), 2.0 * pdSettlingTime(400.0, 40.0), 1e-9);
  GoalConfig c;
  c.settle_s = 1.25;
  EXPECT_EQ(goalSettleTime(c, g), 1.25);
}

TEST(ExitWindow, OneOverWnOfTheSlowerLoop) {
  EXPECT_EQ(exitWindowCycles(TaskGains{}, 1e-3), 50);  // 1 / sqrt(400) = 50 ms
  TaskGains g;
  g.kp_ori = 100.0;
  EXPECT_EQ(exitWindowCycles(g, 1e-3), 100);
  EXPECT_EQ(exitWindowCycles(g, 1e-2), 10);
}

MetricSettings settings(long n) {
  MetricSettings s;
  s.tau_limit = Vec6::Constant(10.0);
  s.dt = 0.01;
  s.expected_cycles = n;
  s.settle_s = 0.3;
  s.exit_cycles = 5;
  return s;
}

CycleSample sample(double t, double pos_m, double ori_rad) {
  CycleSample c;
  c.t = t;
  c.pos_err_m = c.goal_pos_err_m = pos_m;
  c.ori_err_rad = c.goal_ori_err_rad = ori_rad;
  c.pos_err_ref_m = 0.5 * pos_m;
  c.ori_err_ref_rad = 0.5 * ori_rad;
  return c;
}

TEST(MetricsAccumulator, WholeRunAndWindowedErrorsAgainstHandSums) {
  MetricSettings s = settings(4);
  s.has_window = true;
  s.window = {0.01, 0.02};  // the cycles at t = 0.01 and 0.02
  MetricsAccumulator acc(s);
  const double pos[] = {0.001, 0.004, 0.002, 0.0};
  const double ori[] = {1 * kDeg, 3 * kDeg, 2 * kDeg, 0.0};
  for (int k = 0; k < 4; ++k) acc.addCycle(sample(0.01 * k, pos[k], ori[k]));
  RunMetrics m;
  acc.finish(m, 0.03);
  EXPECT_NEAR(m.rms_pos_err_mm, std::sqrt((1 + 16 + 4) / 4.0), 1e-12);
  EXPECT_NEAR(m.max_pos_err_mm, 4.0, 1e-12);
  EXPECT_NEAR(m.final_pos_err_mm, 0.0, 1e-12);
  EXPECT_NEAR(m.rms_ori_err_deg, std::sqrt((1 + 9 + 4) / 4.0), 1e-12);
  EXPECT_NEAR(m.rms_pos_err_ref_mm, 0.5 * std::sqrt((1 + 16 + 4) / 4.0), 1e-12);
  EXPECT_NEAR(m.max_ori_err_ref_deg, 1.5, 1e-12);
  ASSERT_TRUE(m.has_window);
  EXPECT_NEAR(m.win_rms_pos_err_mm, std::sqrt((16 + 4) / 2.0), 1e-12);
  EXPECT_NEAR(m.win_max_pos_err_mm, 4.0, 1e-12);
  EXPECT_NEAR(m.win_max_ori_err_deg, 3.0, 1e-12);
  EXPECT_NEAR(m.win_rms_ori_err_ref_deg, 0.5 * std::sqrt((9 + 4) / 2.0), 1e-12);
  EXPECT_EQ(m.cycles, 4);
}

TEST(MetricsAccumulator, NoWindowGivesNullWindowedFields) {
  MetricsAccumulator acc(settings(2));
  acc.addCycle(sample(0.0, 0.01, 0.0));
  acc.addCycle(sample(0.01, 0.01, 0.0));
  RunMetrics m;
  acc.finish(m, 0.0);
  EXPECT_FALSE(m.has_window);
  for (const SummaryField& f : summaryFields()) {
    if (std::string(f.name).rfind("win_", 0) == 0) {
      EXPECT_EQ(f.get(m).kind, SummaryValue::Kind::kNull) << f.name;
    }
  }
}

// Goal floors 1 mm / 0.5 deg: the errors fall under both at t = 0.5 and stay there.
TEST(MetricsAccumulator, TimeToGoalIsTheStartOfTheLastStretchUnderTheFloors) {
  const auto run = [](double reference_end, bool rise_at_end, long expected) {
    MetricsAccumulator acc(settings(expected));
    for (int k = 0; k < 100; ++k) {
      const double t = 0.01 * k;
      double pos = k < 30 ? 0.005 : 0.0005, ori = k < 50 ? 1.0 * kDeg : 0.2 * kDeg;
      if (k == 20) pos = ori = 0.0;  // a dip under the floors before the goal is held: not counted
      if (rise_at_end && k == 99) pos = 0.0011;
      acc.addCycle(sample(t, pos, ori));
    }
    RunMetrics m;
    acc.finish(m, reference_end);
    return m;
  };
  RunMetrics m = run(0.2, false, 100);  // deadline 0.2 + 0.3 = 0.5
  ASSERT_TRUE(m.has_time_to_goal);
  EXPECT_NEAR(m.time_to_goal_s, 0.5, 1e-12);
  EXPECT_TRUE(m.goal_reached);
  EXPECT_EQ(m.flags & kRunGoalNotReached, 0u);
  EXPECT_NEAR(m.goal_deadline_s, 0.5, 1e-12);
  m = run(0.19, false, 100);  // deadline 0.49: reached too late
  EXPECT_TRUE(m.has_time_to_goal);
  EXPECT_FALSE(m.goal_reached);
  EXPECT_NE(m.flags & kRunGoalNotReached, 0u);
  m = run(0.2, true, 100);  // over the floor on the last cycle: never reached
  EXPECT_FALSE(m.has_time_to_goal);
  EXPECT_FALSE(m.goal_reached);
  m = run(0.2, false, 200);  // stopped before its end (diverged): not reached
  EXPECT_FALSE(m.goal_reached);
  const auto v = [&](const char* name) {
    for (const SummaryField& f : summaryFields())
      if (std::string(f.name) == name) return f.get(m);
    return SummaryValue{};
  };
  EXPECT_EQ(v("time_to_goal_s").kind, SummaryValue::Kind::kNull);
  EXPECT_EQ(v("goal_reached").integer, 0);
}

TEST(MetricsAccumulator, ExitPeakCoversTheReanchorCycleAndTheWindowAfterIt) {
  MetricsAccumulator acc(settings(40));
  for (int k = 0; k < 40; ++k) {
    CycleSample c = sample(0.01 * k, 0.0, 0.0);
    c.reanchored = k == 10;
    // Torque ratios: 3.0 at k = 2 (before), 0.1 k' over the exit window k = 10..15, 2.5 at
    // k = 16 (just after it), 0.2 elsewhere.
    double ratio = 0.2;
    if (k == 2) ratio = 3.0;
    if (k >= 10 && k <= 15) ratio = 0.1 * (k - 5);
    if (k == 16) ratio = 2.5;
    c.tau_cmd = Vec6::Zero();
    c.tau_cmd[3] = -10.0 * ratio;
    c.saturated = ratio > 1.0;
    c.singular_solve = k == 30;
    acc.addCycle(c);
  }
  RunMetrics m;
  acc.finish(m, 0.0);
  EXPECT_NEAR(m.peak_exit_torque_ratio, 1.0, 1e-12);  // k = 15: 5 cycles after k = 10
  EXPECT_TRUE(m.has_exit);
  EXPECT_NEAR(m.peak_cmd_torque_ratio, 3.0, 1e-12);
  EXPECT_NEAR(m.saturated_fraction, 2.0 / 40.0, 1e-12);
  EXPECT_EQ(flagsText(m.flags & (kRunSingular | kRunSaturated)), "singular+saturated");

  MetricsAccumulator none(settings(3));
  for (int k = 0; k < 3; ++k) none.addCycle(sample(0.01 * k, 0.0, 0.0));
  RunMetrics quiet;
  none.finish(quiet, 0.0);
  EXPECT_EQ(quiet.peak_exit_torque_ratio, 0.0);
  EXPECT_FALSE(quiet.has_exit);  // the summary column is then null, not 0 (no exit to judge)
  for (const SummaryField& f : summaryFields())
    if (std::string(f.name) == "peak_exit_torque_ratio") {
      EXPECT_EQ(f.get(quiet).kind, SummaryValue::Kind::kNull);
      EXPECT_EQ(f.get(m).kind, SummaryValue::Kind::kReal);
    }
}

TEST(MetricsAccumulator, AddCycleDoesNotAllocate) {
  MetricSettings s = settings(1000);
  s.has_window = true;
  s.window = {1.0, 2.0};
  MetricsAccumulator acc(s);
  const std::uint64_t a0 = allocationCount();
  for (int k = 0; k < 1000; ++k) {
    CycleSample c = sample(0.01 * k, 0.001 * (k % 7), 0.01 * (k % 5));
    c.reanchored = k % 100 == 0;
    acc.addCycle(c);
  }
  EXPECT_EQ(allocationCountingEnabled(), test::kCountsAllocations);
  EXPECT_EQ(allocationCount() - a0, 0u);
}

// The fixed names (OWNERS.md), once each, and every column in the docs.
TEST(SummaryFields, FixedNamesOnceEachAndDocumented) {
  std::set<std::string> names;
  for (const SummaryField& f : summaryFields()) EXPECT_TRUE(names.insert(f.name).second) << f.name;
  for (const char* n : {"status",
                        "flags",
                        "failed_plugin",
                        "rms_pos_err_mm",
                        "max_pos_err_mm",
                        "final_pos_err_mm",
                        "rms_ori_err_deg",
                        "max_ori_err_deg",
                        "final_ori_err_deg",
                        "peak_cmd_torque_ratio",
                        "saturated_fraction",
                        "peak_torque_rate_Nm_s",
                        "peak_joint_speed_rad_s",
                        "time_singular_s",
                        "restarts",
                        "rms_pos_err_ref_mm",
                        "max_pos_err_ref_mm",
                        "rms_ori_err_ref_deg",
                        "max_ori_err_ref_deg",
                        "win_start_s",
                        "win_end_s",
                        "win_rms_pos_err_mm",
                        "win_max_pos_err_mm",
                        "win_rms_ori_err_deg",
                        "win_max_ori_err_deg",
                        "win_rms_pos_err_ref_mm",
                        "win_max_pos_err_ref_mm",
                        "win_rms_ori_err_ref_deg",
                        "win_max_ori_err_ref_deg",
                        "time_to_goal_s",
                        "goal_reached",
                        "reference_end_s",
                        "goal_deadline_s",
                        "unreachable_mm",
                        "peak_exit_torque_ratio"})
    EXPECT_EQ(names.count(n), 1u) << n;
  std::ifstream in(OPSPACE_SOURCE_DIR "/docs/scenario-config.md");
  std::stringstream doc;
  doc << in.rdbuf();
  for (const std::string& n : names)
    EXPECT_NE(doc.str().find("`" + n + "`"), std::string::npos) << n << " not in the docs";
}

// Each column's declared type is the kind of value it takes (a run with every optional value).
TEST(SummaryFields, DeclaredTypesMatchTheValues) {
  RunMetrics m;
  m.has_window = m.has_time_to_goal = m.has_exit = true;
  m.failed_plugin = "x";
  for (const SummaryField& f : summaryFields()) {
    const SummaryValue::Kind k = f.get(m).kind;
    switch (f.type) {
      case ColumnType::kReal:
        EXPECT_EQ(k, SummaryValue::Kind::kReal) << f.name;
        break;
      case ColumnType::kInt:
      case ColumnType::kBool:
        EXPECT_EQ(k, SummaryValue::Kind::kInteger) << f.name;
        break;
      case ColumnType::kText:
        EXPECT_TRUE(k == SummaryValue::Kind::kText || k == SummaryValue::Kind::kFlags) << f.name;
        break;
    }
  }
}

TEST(SummaryFields, FlagsAreAListInJsonAndJoinedForTheSweep) {
  SummaryValue v;
  v.kind = SummaryValue::Kind::kFlags;
  v.flags = kRunSingular | kRunSaturated;
  JsonWriter list(10, false), joined(10, false);
  writeSummaryValue(list, v, FlagsFormat::kList);
  writeSummaryValue(joined, v, FlagsFormat::kJoined);
  EXPECT_EQ(list.str(), "[\"singular\",\"saturated\"]");
  EXPECT_EQ(joined.str(), "\"singular+saturated\"");
}

// bench.json's "metrics": one entry per summary.csv column, in order, each with the agreed keys.
TEST(SummaryFields, BenchColumnsListEveryCsvColumnInOrder) {
  JsonWriter w(10);
  writeColumnsJson(w);
  const YAML::Node n = YAML::Load(w.str());
  ASSERT_TRUE(n.IsSequence());
  std::vector<std::string> want;
  for (const ColumnInfo& c : benchRunColumns()) want.push_back(c.name);
  for (const SummaryField& f : summaryFields()) want.push_back(f.name);
  ASSERT_EQ(n.size(), want.size());
  EXPECT_EQ(want.front(), "scenario");
  const std::set<std::string> types = {"text", "int", "real", "bool"};
  for (std::size_t i = 0; i < want.size(); ++i) {
    const YAML::Node c = n[i];
    EXPECT_EQ(c.size(), 5u) << want[i];
    EXPECT_EQ(c["name"].as<std::string>(), want[i]);
    EXPECT_TRUE(c["unit"].IsScalar()) << want[i];
    EXPECT_EQ(types.count(c["type"].as<std::string>()), 1u) << want[i];
    EXPECT_FALSE(c["label"].as<std::string>().empty()) << want[i];
    EXPECT_FALSE(c["description"].as<std::string>().empty()) << want[i];
    // A unit is shown in the label, as the report's tables show it.
    const std::string unit = c["unit"].as<std::string>();
    if (!unit.empty()) {
      EXPECT_NE(c["label"].as<std::string>().find("(" + unit + ")"), std::string::npos) << want[i];
    }
  }
}

}  // namespace
}  // namespace opspace
