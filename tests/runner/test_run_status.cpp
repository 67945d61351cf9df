// Statuses and metrics of whole runs: flags that tell the truth, the goal, the singular window
// taken from the reference path, the two errors, the exit torque peak, and the files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "opspace/config/scenario_yaml.hpp"
#include "opspace/math/error.hpp"
#include "opspace/puma/puma_geometry.hpp"
#include "opspace/runner/closed_loop.hpp"
#include "opspace/runner/singular_window.hpp"

namespace opspace {
namespace {

const std::string kRobot = OPSPACE_SOURCE_DIR "/robots/puma560/puma560.yaml";

// A scenario of its own (not a shipped one, which may be re-timed), ideal conditions.
Scenario scenario(const std::string& q0_deg, const std::string& waypoint, double duration,
                  const std::string& strategy, const std::string& extra = "") {
  const std::string yaml = "scenario: test\nrobot: " + kRobot + "\ninitial: {q_deg: " + q0_deg +
                           "}\ntrajectory: {waypoints: [" + waypoint + "]}\nstrategy: " + strategy +
                           "\npotentials: []\nduration_s: " + std::to_string(duration) + "\n" +
                           extra;
  return parseScenario(YamlNode::loadString(yaml, "test.yaml"),
                       OPSPACE_SOURCE_DIR "/configs/scenarios");
}

// The hand turns 50 deg about y of {4} = the joint-5 axis, wrist centre fixed: q5(t) = -25 deg
// + 50 deg s(t / 3 s), s the quintic 10 x^3 - 15 x^4 + 6 x^5, q1..q4 and q6 constant.
const char* const kWristQ0 = "[20, -30, 150, 0, -25, 0]";
const char* const kWristTurn = "{duration_s: 3.0, frame: \"4\", delta_rotation_deg: [0, 50, 0]}";

double quinticInverse(double s) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 100; ++i) {
    const double x = 0.5 * (lo + hi);
    (x * x * x * (10 - 15 * x + 6 * x * x) < s ? lo : hi) = x;
  }
  return 0.5 * (lo + hi);
}

TEST(SingularWindow, FromThePathMatchesTheClosedFormOfTheWristTurn) {
  const Scenario s = scenario(kWristQ0, kWristTurn, 3.5, "{name: osc_plain}");
  const std::optional<TimeWindow> w = pathSingularWindow(s);
  ASSERT_TRUE(w.has_value());
  // Host detector: |S5| < 0.1, i.e. |q5| < asin(0.1); q5 = -25 + 50 s deg.
  const double q5_lim = std::asin(HostDetector::kWrist) * 180.0 / M_PI;
  const double t1 = 3.0 * quinticInverse((25.0 - q5_lim) / 50.0);
  const double t2 = 3.0 * quinticInverse((25.0 + q5_lim) / 50.0);
  std::printf("  wrist inside the detector from %.4f to %.4f s; window %.4f .. %.4f s\n", t1, t2,
              w->start_s, w->end_s);
  EXPECT_NEAR(w->start_s, t1 - kSingularWindowMargin_s, 1e-3 + 1e-9);  // one sample: 1 ms
  EXPECT_NEAR(w->end_s, t2 + kSingularWindowMargin_s, 1e-3 + 1e-9);
}

TEST(SingularWindow, NoneOffTheSingularitiesATwinTakesItsSiblingsClipped) {
  // q5 = -60 deg throughout (the twin of the wrist turn): no window of its own.
  const Scenario twin = scenario("[20, -30, 150, 0, -60, 0]", kWristTurn, 3.5, "{name: osc_plain}");
  EXPECT_FALSE(pathSingularWindow(twin).has_value());
  EXPECT_FALSE(runSingularWindow(twin).has_value());
  // Its sibling written to a file, named by window_from relative to the twin's folder.
  const std::string dir = ::testing::TempDir() + "/opspace_window_twin";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/sibling.yaml")
      << "scenario: sibling\nrobot: " << kRobot << "\ninitial: {q_deg: " << kWristQ0
      << "}\ntrajectory: {waypoints: [" << kWristTurn
      << "]}\nstrategy: {name: osc_plain}\nduration_s: 3.5\n";
  std::ofstream(dir + "/twin.yaml")
      << "scenario: twin\nrobot: " << kRobot << "\ninitial: {q_deg: [20, -30, 150, 0, -60, 0]}\n"
      << "trajectory: {waypoints: [" << kWristTurn << "]}\nstrategy: {name: osc_plain}\n"
      << "duration_s: 1.4\nmetrics: {window_from: sibling.yaml}\n";
  const std::optional<TimeWindow> sib = pathSingularWindow(loadScenario(dir + "/sibling.yaml"));
  const std::optional<TimeWindow> w = runSingularWindow(loadScenario(dir + "/twin.yaml"));
  ASSERT_TRUE(sib && w);
  EXPECT_EQ(w->start_s, sib->start_s);
  EXPECT_NEAR(w->end_s, 1.399, 1e-12);  // clipped to the twin's last cycle
  EXPECT_GT(sib->end_s, 1.4);
  // A missing sibling: one line naming the file, line and key.
  std::ofstream(dir + "/bad.yaml") << "base: twin.yaml\nmetrics: {window_from: nowhere.yaml}\n";
  try {
    loadScenario(dir + "/bad.yaml");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.yaml:2: key 'metrics.window_from': expected a scenario file"),
              std::string::npos)
        << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

// Row collapse without an escape potential at wrist lock, on a path that needs the lost
// rotation (about x of {4}): the arm never turns. The status must say the goal was not reached.
TEST(RunStatus, ArmThatNeverReachesTheGoalReportsGoalNotReached) {
  const Scenario s = scenario("[20, -30, 150, 0, 0, 0]",
                              "{duration_s: 2.5, frame: \"4\", delta_rotation_deg: [30, 0, 0]}",
                              4.0, "{name: row_collapse}");
  RunOptions o;
  o.write_trace = false;
  const RunMetrics m = runScenario(s, o).metrics;
  std::printf("  status %s flags %s final %.3f mm %.3f deg\n", statusText(m.status),
              flagsText(m.flags).c_str(), m.final_pos_err_mm, m.final_ori_err_deg);
  EXPECT_GT(m.final_ori_err_deg, 0.5);  // the truth the status must tell
  EXPECT_NE(m.flags & kRunGoalNotReached, 0u);
  EXPECT_EQ(m.status, RunStatus::kGoalNotReached);
  EXPECT_FALSE(m.goal_reached);
  EXPECT_FALSE(m.has_time_to_goal);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Trace {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double at(std::size_t row, const std::string& name) const {
    return std::stod(rows[row][col(name)]);
  }
};

Trace readTrace(const std::string& path) {
  Trace t;
  std::istringstream in(slurp(path));
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    if (first)
      t.header = cells;
    else
      t.rows.push_back(cells);
    first = false;
  }
  return t;
}

// Row collapse through the wrist turn: restarts, so the reference in use departs from the
// original path. From trace.csv alone (tau_cmd, restart and the robot file's limits) the test
// recomputes the exit torque peak, the windowed errors and the two errors' agreement.
TEST(RunStatus, TraceAndSummaryAgreeOnTheExitPeakWindowAndTwoErrors) {
  const Scenario s = scenario(kWristQ0, kWristTurn, 3.5, "{name: row_collapse}");
  const std::string dir = ::testing::TempDir() + "/opspace_run_status";
  std::filesystem::remove_all(dir);
  RunOptions o;
  o.out_dir = dir;
  const RunMetrics m = runScenario(s, o).metrics;
  std::printf("  status %s flags %s restarts %ld peak %.3f exit peak %.3f win %.3f..%.3f\n",
              statusText(m.status), flagsText(m.flags).c_str(), m.restarts, m.peak_cmd_torque_ratio,
              m.peak_exit_torque_ratio, m.win_start_s, m.win_end_s);
  const Trace t = readTrace(dir + "/trace.csv");
  ASSERT_EQ(t.rows.size(), 3500u);
  const Vec6 limits = s.robot.torqueLimits();
  const long exit_cycles = 50;  // 1 / sqrt(kp = 400) at 1 kHz
  double exit_peak = 0.0, win_max_pos = 0.0, max_diff = 0.0;
  long left = 0, restarts = 0;
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    double ratio = 0.0;
    for (int i = 0; i < 6; ++i)
      ratio = std::max(ratio, std::abs(t.at(k, "tau_cmd" + std::to_string(i + 1))) / limits[i]);
    if (t.at(k, "restart") == 1.0) {
      left = exit_cycles + 1;
      ++restarts;
    }
    if (left > 0) {
      exit_peak = std::max(exit_peak, ratio);
      --left;
    }
    const double time = t.at(k, "t");
    if (time >= m.win_start_s - 1e-9 && time <= m.win_end_s + 1e-9)
      win_max_pos = std::max(win_max_pos, t.at(k, "pos_err_mm"));
    if (restarts == 0)  // before any restart the reference in use is the original path
      max_diff = std::max(max_diff, std::abs(t.at(k, "pos_err_mm") - t.at(k, "pos_err_ref_mm")));
  }
  EXPECT_EQ(restarts, m.restarts);
  ASSERT_GT(m.restarts, 0);
  EXPECT_NEAR(m.peak_exit_torque_ratio, exit_peak, 1e-6 * (1.0 + exit_peak));
  EXPECT_LE(m.peak_exit_torque_ratio, m.peak_cmd_torque_ratio);
  ASSERT_TRUE(m.has_window);
  EXPECT_NEAR(m.win_max_pos_err_mm, win_max_pos, 1e-6 * (1.0 + win_max_pos));
  EXPECT_LT(max_diff, 1e-5);
  const std::string js = slurp(dir + "/summary.json");
  EXPECT_NE(js.find("\"status\": \"" + std::string(statusText(m.status)) + "\""), std::string::npos)
      << js;
  EXPECT_NE(js.find("\"flags\": ["), std::string::npos) << js;
  EXPECT_NE(js.find("\"settle_s\": 0.2916960851"), std::string::npos) << js;
  EXPECT_NE(js.find("\"exit_s\": 0.05"), std::string::npos) << js;
}

// Plain OSC through the wrist crossing of wrist_feasible's path (the hand turns and the wrist
// centre moves), told to call a solve singular below rcond 1e-5: Lambda grows on the way in and
// the commanded torque goes over the limits (measured 5.5x) before rcond falls under 1e-5, after
// which its solves are singular. Both must show, not only the first in precedence.
TEST(RunStatus, SingularAndSaturatedBothShow) {
  const Scenario s = scenario(kWristQ0,
                              "{duration_s: 3.0, frame: \"4\", delta_position_m: [0.04, 0.05, "
                              "0.05], delta_rotation_deg: [0, 50, 0]}",
                              3.5, "{name: osc_plain, params: {rcond_min: 1.0e-5}}");
  RunOptions o;
  o.write_trace = false;
  const RunMetrics m = runScenario(s, o).metrics;
  std::printf("  status %s flags %s peak %.3f\n", statusText(m.status), flagsText(m.flags).c_str(),
              m.peak_cmd_torque_ratio);
  EXPECT_GT(m.peak_cmd_torque_ratio, 1.0);
  EXPECT_NE(m.flags & kRunSaturated, 0u);
  EXPECT_NE(m.flags & kRunSingular, 0u);
  EXPECT_NE(flagsText(m.flags).find("singular+saturated"), std::string::npos);
}

// Head lock (the shipped head_escape start): the wrist centre is never nearer than d2 + d3 to
// z0, so a path of 20 mm along y1 toward the axis cannot be followed and an escape gives it no
// drive; the host writes the asked motion to unreachable_mm and flags the run. The same path
// outward is reachable: nothing written. The arm stays at the lock (no potentials), so the
// inward run's value is the whole path, 20 mm.
TEST(RunStatus, UnreachableSenseAtHeadLockIsWrittenToTheSummary) {
  const char* const q0 = "[90, -60, 32.8189376, 0, -45, 0]";
  const Scenario probe = scenario(q0, kWristTurn, 0.1, "{name: osc_plain}");
  const Model robot(probe.robot);
  const double outward =
      pumaLengths(robot).d2 + pumaLengths(robot).d3 > 0.0 ? 1.0 : -1.0;  // puma560-parameters.md
  for (const double sense : {-1.0, 1.0}) {
    const double dy = 0.02 * sense * outward;
    const std::string wp =
        "{duration_s: 0.5, frame: \"1\", delta_position_m: [0, " + std::to_string(dy) + ", 0]}";
    const Scenario s = scenario(q0, wp, 0.6, "{name: row_collapse}");
    const std::string dir = ::testing::TempDir() + "/opspace_unreachable";
    std::filesystem::remove_all(dir);
    RunOptions o;
    o.out_dir = dir;
    o.write_trace = false;
    const RunMetrics m = runScenario(s, o).metrics;
    std::printf("  sense %+.0f: unreachable_mm %.4f flags %s\n", sense, m.unreachable_mm,
                flagsText(m.flags).c_str());
    const std::string js = slurp(dir + "/summary.json");
    if (sense < 0.0) {
      EXPECT_NEAR(m.unreachable_mm, 20.0, 0.5);
      EXPECT_TRUE(m.flags & kRunUnreachable);
      EXPECT_NE(js.find("\"unreachable\""), std::string::npos) << js;
    } else {
      EXPECT_EQ(m.unreachable_mm, 0.0);
      EXPECT_FALSE(m.flags & kRunUnreachable);
    }
    EXPECT_NE(js.find("\"unreachable_mm\": "), std::string::npos) << js;
  }
}

TEST(GoalKeys, DefaultsGivenValuesAndOneLineErrors) {
  const Scenario d = scenario(kWristQ0, kWristTurn, 3.5, "{name: osc_plain}");
  EXPECT_EQ(d.goal.pos_floor_mm, 1.0);
  EXPECT_EQ(d.goal.ori_floor_deg, 0.5);
  EXPECT_FALSE(d.goal.settle_s.has_value());
  const Scenario g = scenario(kWristQ0, kWristTurn, 3.5, "{name: osc_plain}",
                              "goal: {pos_floor_mm: 2, ori_floor_deg: 1, settle_s: 0.5}\n");
  EXPECT_EQ(g.goal.pos_floor_mm, 2.0);
  EXPECT_EQ(goalSettleTime(g.goal, g.gains), 0.5);
  EXPECT_NE(canonicalText(d), canonicalText(g));
  for (const auto& [bad, expected] :
       {std::pair<std::string, std::string>{"goal: {pos_floor_mm: 0}",
                                            "key 'goal.pos_floor_mm': expected a number in (0, "},
        {"goal: {settle_s: -1}", "key 'goal.settle_s': expected a number in [0, "},
        {"goal: {floor: 1}", "goal.floor"},
        {"metrics: {window_from: 3}", "key 'metrics.window_from': expected a scenario file"}}) {
    try {
      scenario(kWristQ0, kWristTurn, 3.5, "{name: osc_plain}", bad + "\n");
      ADD_FAILURE() << bad;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("test.yaml:"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace opspace
