// The columns of summary.json and summary.csv: the one list (name, unit, type, table label,
// description, value), and the writers every output of them goes through.
#include "opspace/config/json_writer.hpp"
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

constexpr ColumnType kText = ColumnType::kText;
constexpr ColumnType kInt = ColumnType::kInt;

// A real field of RunMetrics; a windowed one is null without a singular window.
#define OPSPACE_REAL(field, unit, label, what)            \
  {                                                       \
    {#field, unit, ColumnType::kReal, label, what},       \
        [](const RunMetrics& m) { return real(m.field); } \
  }
#define OPSPACE_WINDOWED(field, unit, label, what)               \
  {                                                              \
    {#field, unit, ColumnType::kReal, label, what},              \
        [](const RunMetrics& m) { return windowed(m, m.field); } \
  }

// What the run was, and its errors over the whole run.
std::vector<SummaryField> runFields() {
  return {
      {{"status", "", kText, "status",
        "summary word: failed > diverged > goal_not_reached > saturated > singular > ok"},
       [](const RunMetrics& m) { return text(statusText(m.status)); }},
      {{"flags", "", kText, "flags",
        "every flag of the run (JSON: a list; CSV: joined by '+'; none: empty)"},
       [](const RunMetrics& m) { return flags(m.flags); }},
      {{"failed_plugin", "", kText, "failed plugin",
        "plugin (or plant) at fault when diverged or failed"},
       [](const RunMetrics& m) { return text(m.failed_plugin); }},
      OPSPACE_REAL(rms_pos_err_mm, "mm", "rms pos (mm)",
                   "RMS position error against the original path"),
      OPSPACE_REAL(max_pos_err_mm, "mm", "max pos (mm)",
                   "max position error against the original path"),
      OPSPACE_REAL(final_pos_err_mm, "mm", "final pos (mm)",
                   "position error of the last cycle (original path)"),
      OPSPACE_REAL(rms_ori_err_deg, "deg", "rms ori (deg)",
                   "RMS orientation error against the original path"),
      OPSPACE_REAL(max_ori_err_deg, "deg", "max ori (deg)",
                   "max orientation error against the original path"),
      OPSPACE_REAL(final_ori_err_deg, "deg", "final ori (deg)",
                   "orientation error of the last cycle (original path)"),
      OPSPACE_REAL(rms_pos_err_ref_mm, "mm", "rms pos vs ref (mm)",
                   "RMS position error against the reference in use"),
      OPSPACE_REAL(max_pos_err_ref_mm, "mm", "max pos vs ref (mm)",
                   "max position error against the reference in use"),
      OPSPACE_REAL(rms_ori_err_ref_deg, "deg", "rms ori vs ref (deg)",
                   "RMS orientation error against the reference in use"),
      OPSPACE_REAL(max_ori_err_ref_deg, "deg", "max ori vs ref (deg)",
                   "max orientation error against the reference in use"),
  };
}

// The errors over the singular window; null without one.
std::vector<SummaryField> windowFields() {
  return {
      OPSPACE_WINDOWED(win_start_s, "s", "window start (s)",
                       "start of the singular window (reference path, -0.2 s)"),
      OPSPACE_WINDOWED(win_end_s, "s", "window end (s)",
                       "end of the singular window (reference path, +0.2 s)"),
      OPSPACE_WINDOWED(win_rms_pos_err_mm, "mm", "window rms pos (mm)",
                       "RMS position error in the window (original path)"),
      OPSPACE_WINDOWED(win_max_pos_err_mm, "mm", "window max pos (mm)",
                       "max position error in the window (original path)"),
      OPSPACE_WINDOWED(win_rms_ori_err_deg, "deg", "window rms ori (deg)",
                       "RMS orientation error in the window (original path)"),
      OPSPACE_WINDOWED(win_max_ori_err_deg, "deg", "window max ori (deg)",
                       "max orientation error in the window (original path)"),
      OPSPACE_WINDOWED(win_rms_pos_err_ref_mm, "mm", "window rms pos vs ref (mm)",
                       "RMS position error in the window (reference in use)"),
      OPSPACE_WINDOWED(win_max_pos_err_ref_mm, "mm", "window max pos vs ref (mm)",
                       "max position error in the window (reference in use)"),
      OPSPACE_WINDOWED(win_rms_ori_err_ref_deg, "deg", "window rms ori vs ref (deg)",
                       "RMS orientation error in the window (reference in use)"),
      OPSPACE_WINDOWED(win_max_ori_err_ref_deg, "deg", "window max ori vs ref (deg)",
                       "max orientation error in the window (reference in use)"),
  };
}

// The goal, the torques and speeds, the counts.
std::vector<SummaryField> goalAndEffortFields() {
  return {
      {{"time_to_goal_s", "s", ColumnType::kReal, "time to goal (s)",
        "first time after which the errors against the goal stay under the floors"},
       [](const RunMetrics& m) {
         return m.has_time_to_goal ? real(m.time_to_goal_s) : SummaryValue{};
       }},
      {{"goal_reached", "", ColumnType::kBool, "goal reached",
        "1 when time_to_goal_s <= end of the reference in use + goal settle_s"},
       [](const RunMetrics& m) { return integer(m.goal_reached ? 1 : 0); }},
      OPSPACE_REAL(reference_end_s, "s", "reference end (s)",
                   "end of the reference in use (after every restart)"),
      OPSPACE_REAL(goal_deadline_s, "s", "goal deadline (s)",
                   "reference_end_s + goal settle_s (goal_reached's limit)"),
      OPSPACE_REAL(peak_cmd_torque_ratio, "", "peak torque ratio",
                   "max_i,k |tau_cmd,i| / tau_max,i before saturation"),
      {{"peak_exit_torque_ratio", "", ColumnType::kReal, "peak exit torque ratio",
        "the same over each re-anchor cycle and 1/wn after it; null: no re-anchor"},
       [](const RunMetrics& m) {
         return m.has_exit ? real(m.peak_exit_torque_ratio) : SummaryValue{};
       }},
      OPSPACE_REAL(saturated_fraction, "", "saturated fraction",
                   "cycles with any joint saturated / all cycles"),
      OPSPACE_REAL(peak_torque_rate_Nm_s, "N m/s", "peak torque rate (N m/s)",
                   "max_i,k |tau_cmd,i(k) - tau_cmd,i(k-1)| / dt"),
      OPSPACE_REAL(peak_joint_speed_rad_s, "rad/s", "peak joint speed (rad/s)",
                   "max_i,k |q'_i| (true state)"),
      OPSPACE_REAL(time_singular_s, "s", "time singular (s)",
                   "time in the host detector's singular region (true state)"),
      OPSPACE_REAL(unreachable_mm, "mm", "unreachable need (mm)",
                   "path motion asked along a lost direction in the sense the arm cannot take "
                   "at that lock (head: toward z0; elbow: out at the stretch, in at the fold)"),
      {{"restarts", "", kInt, "restarts", "trajectory restarts (re-anchors) of the reference"},
       [](const RunMetrics& m) { return integer(m.restarts); }},
      {{"cycles", "", kInt, "cycles", "control cycles run"},
       [](const RunMetrics& m) { return integer(m.cycles); }},
  };
}

#undef OPSPACE_REAL
#undef OPSPACE_WINDOWED

std::vector<SummaryField> allFields() {
  std::vector<SummaryField> out;
  for (auto part : {runFields, windowFields, goalAndEffortFields})
    for (const SummaryField& f : part()) out.push_back(f);
  return out;
}

}  // namespace

const std::vector<SummaryField>& summaryFields() {
  static const std::vector<SummaryField> fields = allFields();
  return fields;
}

const std::vector<ColumnInfo>& benchRunColumns() {
  static const std::vector<ColumnInfo> columns = {
      {"scenario", "", kText, "scenario", "scenario name (its bench entry)"},
      {"controller", "", kText, "controller", "controller label (its bench entry)"},
      {"strategy", "", kText, "strategy", "the controller's strategy plugin"},
      {"potentials", "", kText, "potentials",
       "the controller's null-space potentials, joined by '+' (none: empty)"},
      {"repeat", "", kInt, "repeat", "repeat index, from 0"},
      {"seed", "", kInt, "seed", "seed of the run (noise and model error are drawn from it)"},
  };
  return columns;
}

const char* columnTypeName(ColumnType t) {
  switch (t) {
    case ColumnType::kText:
      return "text";
    case ColumnType::kInt:
      return "int";
    case ColumnType::kReal:
      return "real";
    case ColumnType::kBool:
      return "bool";
  }
  return "text";
}

const char* columnSqlType(ColumnType t) {
  return t == ColumnType::kReal ? "REAL" : t == ColumnType::kText ? "TEXT" : "INTEGER";
}

void writeSummaryValue(JsonWriter& w, const SummaryValue& v, FlagsFormat flags_as) {
  switch (v.kind) {
    case SummaryValue::Kind::kNull:
      w.nullValue();
      break;
    case SummaryValue::Kind::kReal:
      w.value(v.real);
      break;
    case SummaryValue::Kind::kInteger:
      w.value(v.integer);
      break;
    case SummaryValue::Kind::kText:
      w.value(v.text);
      break;
    case SummaryValue::Kind::kFlags:
      if (flags_as == FlagsFormat::kJoined) {
        w.value(flagsText(v.flags));
        break;
      }
      w.beginArray();
      for (int i = 0; i < kRunFlagCount; ++i)
        if (v.flags & (1u << i)) w.value(runFlagName(static_cast<RunFlag>(1u << i)));
      w.endArray();
      break;
  }
}

void writeSummaryFields(JsonWriter& w, const RunMetrics& m, FlagsFormat flags_as) {
  for (const SummaryField& f : summaryFields())
    writeSummaryValue(w.key(f.name), f.get(m), flags_as);
}

void writeColumnsJson(JsonWriter& w) {
  const auto column = [&](const ColumnInfo& c) {
    w.beginObject();
    w.key("name").value(c.name);
    w.key("unit").value(c.unit);
    w.key("type").value(columnTypeName(c.type));
    w.key("label").value(c.label);
    w.key("description").value(c.description);
    w.endObject();
  };
  w.beginArray();
  for (const ColumnInfo& c : benchRunColumns()) column(c);
  for (const SummaryField& f : summaryFields()) column(f);
  w.endArray();
}

}  // namespace opspace
