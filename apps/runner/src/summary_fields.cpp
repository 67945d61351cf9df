// The columns of summary.json and summary.csv: the one list (name, unit, description, value).
#include "opspace/runner/metrics.hpp"

namespace opspace {

namespace {

SummaryValue real(double v) {
  SummaryValue s;
  s.kind = SummaryValue::Kind::kReal;
  s.real = v;
  return s;
}
SummaryValue integer(long v) {
  SummaryValue s;
  s.kind = SummaryValue::Kind::kInteger;
  s.integer = v;
  return s;
}
SummaryValue text(const char* v) {  // "" is null; v must outlive the value
  SummaryValue s;
  if (*v == '\0') return s;
  s.kind = SummaryValue::Kind::kText;
  s.text = v;
  return s;
}
SummaryValue text(const std::string& v) {
  return text(v.c_str());
}
SummaryValue flags(unsigned v) {
  SummaryValue s;
  s.kind = SummaryValue::Kind::kFlags;
  s.flags = v;
  return s;
}
SummaryValue windowed(const RunMetrics& m, double v) {
  return m.has_window ? real(v) : SummaryValue{};
}

#define OPSPACE_REAL(field, unit, what)                                   \
  {                                                                       \
#field, unit, what, [](const RunMetrics& m) { return real(m.field); } \
  }
#define OPSPACE_WINDOWED(field, unit, what)                                      \
  {                                                                              \
#field, unit, what, [](const RunMetrics& m) { return windowed(m, m.field); } \
  }

}  // namespace

const std::vector<SummaryField>& summaryFields() {
  static const std::vector<SummaryField> fields = {
      {"status", "",
       "summary word: failed > diverged > goal_not_reached > saturated > singular > ok",
       [](const RunMetrics& m) { return text(statusText(m.status)); }},
      {"flags", "", "every flag of the run (JSON: a list; CSV: joined by '+'; none: empty)",
       [](const RunMetrics& m) { return flags(m.flags); }},
      {"failed_plugin", "", "plugin (or plant) at fault when diverged or failed",
       [](const RunMetrics& m) { return text(m.failed_plugin); }},
      OPSPACE_REAL(rms_pos_err_mm, "mm", "RMS position error against the original path"),
      OPSPACE_REAL(max_pos_err_mm, "mm", "max position error against the original path"),
      OPSPACE_REAL(final_pos_err_mm, "mm", "position error of the last cycle (original path)"),
      OPSPACE_REAL(rms_ori_err_deg, "deg", "RMS orientation error against the original path"),
      OPSPACE_REAL(max_ori_err_deg, "deg", "max orientation error against the original path"),
      OPSPACE_REAL(final_ori_err_deg, "deg", "orientation error of the last cycle (original path)"),
      OPSPACE_REAL(rms_pos_err_ref_mm, "mm", "RMS position error against the reference in use"),
      OPSPACE_REAL(max_pos_err_ref_mm, "mm", "max position error against the reference in use"),
      OPSPACE_REAL(rms_ori_err_ref_deg, "deg",
                   "RMS orientation error against the reference in use"),
      OPSPACE_REAL(max_ori_err_ref_deg, "deg",
                   "max orientation error against the reference in use"),
      OPSPACE_WINDOWED(win_start_s, "s", "start of the singular window (reference path, -0.2 s)"),
      OPSPACE_WINDOWED(win_end_s, "s", "end of the singular window (reference path, +0.2 s)"),
      OPSPACE_WINDOWED(win_rms_pos_err_mm, "mm",
                       "RMS position error in the window (original path)"),
      OPSPACE_WINDOWED(win_max_pos_err_mm, "mm",
                       "max position error in the window (original path)"),
      OPSPACE_WINDOWED(win_rms_ori_err_deg, "deg",
                       "RMS orientation error in the window (original path)"),
      OPSPACE_WINDOWED(win_max_ori_err_deg, "deg",
                       "max orientation error in the window (original path)"),
      OPSPACE_WINDOWED(win_rms_pos_err_ref_mm, "mm",
                       "RMS position error in the window (reference in use)"),
      OPSPACE_WINDOWED(win_max_pos_err_ref_mm, "mm",
                       "max position error in the window (reference in use)"),
      OPSPACE_WINDOWED(win_rms_ori_err_ref_deg, "deg",
                       "RMS orientation error in the window (reference in use)"),
      OPSPACE_WINDOWED(win_max_ori_err_ref_deg, "deg",
                       "max orientation error in the window (reference in use)"),
      {"time_to_goal_s", "s",
       "first time after which the errors against the goal stay under the floors",
       [](const RunMetrics& m) {
         return m.has_time_to_goal ? real(m.time_to_goal_s) : SummaryValue{};
       }},
      {"goal_reached", "", "1 when time_to_goal_s <= end of the reference in use + goal settle_s",
       [](const RunMetrics& m) { return integer(m.goal_reached ? 1 : 0); }},
      OPSPACE_REAL(reference_end_s, "s", "end of the reference in use (after every restart)"),
      OPSPACE_REAL(goal_deadline_s, "s", "reference_end_s + goal settle_s (goal_reached's limit)"),
      OPSPACE_REAL(peak_cmd_torque_ratio, "", "max_i,k |tau_cmd,i| / tau_max,i before saturation"),
      {"peak_exit_torque_ratio", "",
       "the same over each re-anchor cycle and 1/wn after it; null: no re-anchor",
       [](const RunMetrics& m) {
         return m.has_exit ? real(m.peak_exit_torque_ratio) : SummaryValue{};
       }},
      OPSPACE_REAL(saturated_fraction, "", "cycles with any joint saturated / all cycles"),
      OPSPACE_REAL(peak_torque_rate_Nm_s, "N m/s", "max_i,k |tau_cmd,i(k) - tau_cmd,i(k-1)| / dt"),
      OPSPACE_REAL(peak_joint_speed_rad_s, "rad/s", "max_i,k |q'_i| (true state)"),
      OPSPACE_REAL(time_singular_s, "s",
                   "time in the host detector's singular region (true state)"),
      OPSPACE_REAL(unreachable_mm, "mm",
                   "path motion asked along a lost direction in the sense the arm cannot take "
                   "at that lock (head: toward z0; elbow: out at the stretch, in at the fold)"),
      {"restarts", "", "trajectory restarts (re-anchors) of the reference",
       [](const RunMetrics& m) { return integer(m.restarts); }},
      {"cycles", "", "control cycles run", [](const RunMetrics& m) { return integer(m.cycles); }},
  };
  return fields;
}

#undef OPSPACE_REAL
#undef OPSPACE_WINDOWED

}  // namespace opspace
