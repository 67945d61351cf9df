// Run metrics, measured by the host from the plant's true state with a fixed singularity detector
// for every strategy: errors against the ORIGINAL trajectory (a restart cannot flatter a
// strategy) and against the reference in use (what the controller tracks, what the paper plots),
// over the whole run and over the singular window of the reference path; the goal, the torques.
// The columns of summary.json and summary.csv are listed once, in summaryFields()
// (summary_fields.cpp), with their unit, type, table label and description.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "opspace/config/goal.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/math/types.hpp"
#include "opspace/plugin/task.hpp"
#include "opspace/puma/puma_geometry.hpp"
#include "opspace/runner/run_status.hpp"

namespace opspace {

class JsonWriter;

/// The host's own singular-region detector (fixed, the same for every strategy): |head| and
/// |elbow| below 0.03 m, or |S5| below 0.1 (about 5.7 deg).
struct HostDetector {
  static constexpr double kHeadM = 0.03;
  static constexpr double kElbowM = 0.03;
  static constexpr double kWrist = 0.1;
  /// SingularityFlag bits (task.hpp) of the locks these thresholds detect in `m`; 0: regular.
  static unsigned activeFlags(const SingularityMeasures& m) {
    return (std::abs(m.head_m) < kHeadM ? kHeadLock : 0u) |
           (std::abs(m.elbow_m) < kElbowM ? kElbowLock : 0u) |
           (std::abs(m.wrist) < kWrist ? kWristLock : 0u);
  }
};

/// What a run was; a run can be several at once. The bit order is the order of the names in
/// flagsText; the summary word is the highest in the precedence of runStatus (run_status.hpp).
enum RunFlag : unsigned {
  kRunSingular = 1u << 0,        ///< The strategy reported a singular solve (SolveStatus).
  kRunSaturated = 1u << 1,       ///< A commanded torque went over its limit (the host clips).
  kRunGoalNotReached = 1u << 2,  ///< Not under the goal floors by the deadline (goal.hpp).
  kRunDiverged = 1u << 3,        ///< Non-finite output, or the plant failed.
  kRunFailed = 1u << 4,          ///< A plugin threw or went over the compute budget.
  /// The path asked for more than the goal floor along a lost direction in a sense the arm
  /// cannot take there (unreachable_mm); not in the summary word's precedence.
  kRunUnreachable = 1u << 5,
};
inline constexpr int kRunFlagCount = 6;

/// Name of one flag ("singular", "saturated", "goal_not_reached", "diverged", "failed",
/// "unreachable").
const char* runFlagName(RunFlag f);
/// The flags' names joined by '+' in bit order ("singular+saturated"), "" for none.
std::string flagsText(unsigned flags);

/// A time interval of the run (s).
struct TimeWindow {
  double start_s = 0, end_s = 0;
};

struct RunMetrics {
  unsigned flags = 0;                 ///< RunFlag bits.
  RunStatus status = RunStatus::kOk;  ///< runStatus(flags), set when the run ends.
  std::string failed_plugin;          ///< Plugin (or "plant") at fault when diverged or failed.
  std::string failure;                ///< What happened, one line.
  // Against the original path: whole run.
  double rms_pos_err_mm = 0, max_pos_err_mm = 0, final_pos_err_mm = 0;
  double rms_ori_err_deg = 0, max_ori_err_deg = 0, final_ori_err_deg = 0;
  // Against the reference in use: whole run.
  double rms_pos_err_ref_mm = 0, max_pos_err_ref_mm = 0;
  double rms_ori_err_ref_deg = 0, max_ori_err_ref_deg = 0;
  // Over the singular window (has_window false: none; the win_* fields are then null).
  bool has_window = false;
  double win_start_s = 0, win_end_s = 0;
  double win_rms_pos_err_mm = 0, win_max_pos_err_mm = 0;
  double win_rms_ori_err_deg = 0, win_max_ori_err_deg = 0;
  double win_rms_pos_err_ref_mm = 0, win_max_pos_err_ref_mm = 0;
  double win_rms_ori_err_ref_deg = 0, win_max_ori_err_ref_deg = 0;
  // The goal (goal.hpp).
  bool goal_reached = false;
  bool has_time_to_goal = false;
  double time_to_goal_s = 0;   ///< Valid when has_time_to_goal.
  double goal_deadline_s = 0;  ///< End of the reference in use + settle_s.
  double reference_end_s = 0;  ///< End of the reference in use (after restarts).
  // Torques and speeds.
  double peak_cmd_torque_ratio = 0;   ///< max_i,k |tau_cmd,i| / tau_max,i before saturation
  double peak_exit_torque_ratio = 0;  ///< The same over re-anchor cycles + exit window; 0: none
  bool has_exit = false;              ///< The reference was re-anchored at least once.
  double saturated_fraction = 0;      ///< Cycles with any joint saturated / all cycles.
  double peak_torque_rate_Nm_s = 0;   ///< max_i,k |tau_cmd,i(k) - tau_cmd,i(k-1)| / dt
  double peak_joint_speed_rad_s = 0;
  double time_singular_s = 0;  ///< Host detector.
  double unreachable_mm = 0;   ///< Path motion asked in an unreachable sense (unreachableSpeed).
  long restarts = 0;
  long cycles = 0;
};

/// What the accumulator is told before the run.
struct MetricSettings {
  Vec6 tau_limit = Vec6::Ones();  ///< tau_max,i (N m).
  double dt = 1e-3;               ///< Control period (s).
  long expected_cycles = 0;       ///< A run that stops earlier never reaches its goal.
  GoalConfig goal;
  double settle_s = 0;      ///< goalSettleTime of the scenario.
  bool has_window = false;  ///< The singular window (singular_window.hpp), if any.
  TimeWindow window;
  long exit_cycles = 50;  ///< Cycles after a re-anchor in peak_exit_torque_ratio.
};

/// Cycles after a re-anchor that peak_exit_torque_ratio covers: 1 / wn of the slower PD loop
/// (wn = sqrt(kp); 50 ms at kp = 400 1/s^2), at least one cycle. A pose error e0 left at the
/// exit gives the critically damped PD force kp e + kv e' = kp e0 (1 - wn t) exp(-wn t): it falls
/// from its exit value to zero at t = 1 / wn and stays below exp(-2) = 14 % of it afterwards, so
/// the exit's own torque peak lies in [exit, exit + 1 / wn]; later peaks belong to the path.
long exitWindowCycles(const TaskGains& gains, double dt);

/// One cycle as the accumulator sees it. Errors: position (m) and rotation angle (rad).
struct CycleSample {
  double t = 0;
  double pos_err_m = 0, ori_err_rad = 0;            ///< Against the original path.
  double pos_err_ref_m = 0, ori_err_ref_rad = 0;    ///< Against the reference in use.
  double goal_pos_err_m = 0, goal_ori_err_rad = 0;  ///< Against the original goal pose.
  Vec6 tau_cmd = Vec6::Zero();
  Vec6 qd = Vec6::Zero();       ///< True joint speeds.
  bool saturated = false;       ///< Any |tau_cmd,i| > tau_max,i.
  bool singular_solve = false;  ///< The strategy's SolveStatus::kSingular.
  bool host_singular = false;   ///< HostDetector on the true state.
  bool reanchored = false;      ///< The reference was restarted (re-anchored) this cycle.
  /// unreachableSpeed (potential_util.hpp) of the reference's linear velocity at the locks the
  /// host detector sees on the true state (m/s).
  double unreachable_m_s = 0;
};

/// Accumulates the metrics cycle by cycle (no allocation).
class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(const MetricSettings& settings);
  void addCycle(const CycleSample& c);
  /// Fills the error, goal, torque and speed fields and the singular / saturated /
  /// goal_not_reached flags of m (the other flags are the host's). reference_end_s: the end of
  /// the reference in use when the run ended.
  void finish(RunMetrics& m, double reference_end_s) const;

 private:
  struct Errors {  // sums and maxima of one pair of errors
    double sum_pos2 = 0, sum_ori2 = 0, max_pos = 0, max_ori = 0;
    long n = 0;
    void add(double pos, double ori);
  };
  MetricSettings set_;
  Errors path_, ref_, win_path_, win_ref_;
  double last_pos_ = 0, last_ori_ = 0;
  double peak_ratio_ = 0, peak_exit_ratio_ = 0, peak_rate_ = 0, peak_speed_ = 0;
  double singular_s_ = 0, unreachable_m_ = 0;
  double goal_since_ = -1;  ///< Start of the current run of cycles under the floors; -1: none.
  long cycles_ = 0, saturated_ = 0, exit_left_ = 0;
  bool any_singular_solve_ = false, any_reanchor_ = false;
  Vec6 prev_tau_ = Vec6::Zero();
};

/// One value of the summary: null, a number, an integer, a text or a set of RunFlag bits.
struct SummaryValue {
  enum class Kind { kNull, kReal, kInteger, kText, kFlags } kind = Kind::kNull;
  double real = 0;
  long integer = 0;
  const char* text = "";
  unsigned flags = 0;
};

/// The type of a column's values: text (flags included), integer, real or 0/1.
enum class ColumnType { kText, kInt, kReal, kBool };
/// "text", "int", "real" or "bool" (bench.json's "metrics").
const char* columnTypeName(ColumnType t);
/// The SQLite column type: TEXT, INTEGER (int and bool) or REAL.
const char* columnSqlType(ColumnType t);

/// What a column of summary.csv is: bench.json's "metrics" entry lists one per column.
struct ColumnInfo {
  const char* name;
  const char* unit;  ///< "" for none.
  ColumnType type;
  const char* label;  ///< Short table header, e.g. "rms pos (mm)".
  const char* description;
};

/// A column of summary.json and summary.csv, with the value it takes from the run's metrics.
struct SummaryField : ColumnInfo {
  SummaryValue (*get)(const RunMetrics&);
};

/// Every column of the summary, in order (status, flags, failed_plugin, then the metrics). The
/// only list: summary.json, summary.csv, bench.json's "metrics", the sweep's records and its
/// SQLite columns, and the docs test read it.
const std::vector<SummaryField>& summaryFields();
/// The columns of the bench's summary.csv before summaryFields(): which run it was (scenario,
/// controller, strategy, potentials, repeat, seed).
const std::vector<ColumnInfo>& benchRunColumns();

/// How a set of flags is written: a list of names (summary.json) or one text joined by '+'
/// (the sweep's records, whose SQLite column is text).
enum class FlagsFormat { kList, kJoined };
/// Writes one value (null as null).
void writeSummaryValue(JsonWriter& w, const SummaryValue& v, FlagsFormat flags);
/// Writes each summary field of `m` as a key and its value, in order, into an open object.
void writeSummaryFields(JsonWriter& w, const RunMetrics& m, FlagsFormat flags);
/// Writes bench.json's "metrics" value: one object {name, unit, type, label, description} per
/// summary.csv column in column order (benchRunColumns(), then summaryFields()).
void writeColumnsJson(JsonWriter& w);

}  // namespace opspace
