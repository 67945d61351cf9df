#!/usr/bin/python3
"""The "metrics" entry of bench.json as `opspace bench` writes it (one object per summary.csv
column, in column order: {name, unit, type, label, description}), for the report's tests; and,
run as a script, adds it to a bench folder's bench.json written before the entry existed:
    bench_metrics.py DIR    (rewrites DIR/bench.json with "metrics" for DIR/summary.csv's columns)
The labels of the columns the report's tables show are their headers in report.md."""

import csv
import json
import os
import sys

# name, unit, type, label, description (the C++ table's, apps/runner/src/summary_fields.cpp)
METRICS = (
    ("scenario", "", "text", "scenario", "scenario name"),
    ("controller", "", "text", "controller", "controller label of the bench file"),
    ("strategy", "", "text", "strategy", "strategy plugin of the controller"),
    ("potentials", "", "text", "potentials", "null-space potentials of the controller, joined by '+'"),
    ("repeat", "", "int", "repeat", "repeat index, 0 first"),
    ("seed", "", "int", "seed", "seed of the run's imperfections"),
    ("status", "", "text", "status",
     "summary word: failed > diverged > goal_not_reached > saturated > singular > ok"),
    ("flags", "", "text", "flags", "every flag of the run (JSON: a list; CSV: joined by '+')"),
    ("failed_plugin", "", "text", "failed plugin", "plugin (or plant) at fault when diverged or failed"),
    ("rms_pos_err_mm", "mm", "real", "rms pos (mm)", "RMS position error against the original path"),
    ("max_pos_err_mm", "mm", "real", "max pos (mm)", "max position error against the original path"),
    ("final_pos_err_mm", "mm", "real", "final pos (mm)",
     "position error of the last cycle (original path)"),
    ("rms_ori_err_deg", "deg", "real", "rms ori (deg)",
     "RMS orientation error against the original path"),
    ("max_ori_err_deg", "deg", "real", "max ori (deg)",
     "max orientation error against the original path"),
    ("final_ori_err_deg", "deg", "real", "final ori (deg)",
     "orientation error of the last cycle (original path)"),
    ("rms_pos_err_ref_mm", "mm", "real", "rms pos vs ref (mm)",
     "RMS position error against the reference in use"),
    ("max_pos_err_ref_mm", "mm", "real", "max pos vs ref (mm)",
     "max position error against the reference in use"),
    ("rms_ori_err_ref_deg", "deg", "real", "rms ori vs ref (deg)",
     "RMS orientation error against the reference in use"),
    ("max_ori_err_ref_deg", "deg", "real", "max ori vs ref (deg)",
     "max orientation error against the reference in use"),
    ("win_start_s", "s", "real", "window start (s)",
     "start of the singular window (reference path, -0.2 s)"),
    ("win_end_s", "s", "real", "window end (s)", "end of the singular window (reference path, +0.2 s)"),
    ("win_rms_pos_err_mm", "mm", "real", "window rms pos (mm)",
     "RMS position error in the window (original path)"),
    ("win_max_pos_err_mm", "mm", "real", "window max pos (mm)",
     "max position error in the window (original path)"),
    ("win_rms_ori_err_deg", "deg", "real", "window rms ori (deg)",
     "RMS orientation error in the window (original path)"),
    ("win_max_ori_err_deg", "deg", "real", "window max ori (deg)",
     "max orientation error in the window (original path)"),
    ("win_rms_pos_err_ref_mm", "mm", "real", "window rms pos vs ref (mm)",
     "RMS position error in the window (reference in use)"),
    ("win_max_pos_err_ref_mm", "mm", "real", "window max pos vs ref (mm)",
     "max position error in the window (reference in use)"),
    ("win_rms_ori_err_ref_deg", "deg", "real", "window rms ori vs ref (deg)",
     "RMS orientation error in the window (reference in use)"),
    ("win_max_ori_err_ref_deg", "deg", "real", "window max ori vs ref (deg)",
     "max orientation error in the window (reference in use)"),
    ("time_to_goal_s", "s", "real", "time to goal (s)",
     "first time after which the errors against the goal stay under the floors"),
    ("goal_reached", "", "bool", "goal reached",
     "1 when time_to_goal_s <= end of the reference in use + goal settle_s"),
    ("reference_end_s", "s", "real", "reference end (s)",
     "end of the reference in use (after every restart)"),
    ("goal_deadline_s", "s", "real", "goal deadline (s)",
     "reference_end_s + goal settle_s (goal_reached's limit)"),
    ("peak_cmd_torque_ratio", "", "real", "peak torque ratio",
     "max_i,k |tau_cmd,i| / tau_max,i before saturation"),
    ("peak_exit_torque_ratio", "", "real", "peak exit torque ratio",
     "the same over each re-anchor cycle and 1/wn after it; null: no re-anchor"),
    ("saturated_fraction", "", "real", "saturated fraction",
     "cycles with any joint saturated / all cycles"),
    ("peak_torque_rate_Nm_s", "N m/s", "real", "peak torque rate (N m/s)",
     "max_i,k |tau_cmd,i(k) - tau_cmd,i(k-1)| / dt"),
    ("peak_joint_speed_rad_s", "rad/s", "real", "peak joint speed (rad/s)",
     "max_i,k |q'_i| (true state)"),
    ("time_singular_s", "s", "real", "time singular (s)",
     "time in the host detector's singular region (true state)"),
    ("unreachable_mm", "mm", "real", "unreachable need (mm)",
     "path motion asked along a lost direction in the sense the arm cannot take at that lock"),
    ("restarts", "", "int", "restarts", "trajectory restarts (re-anchors) of the reference"),
    ("cycles", "", "int", "cycles", "control cycles run"),
)


def metrics_entry(columns):
    """The "metrics" entry for a summary.csv of these columns (in their order)."""
    table = {m[0]: m for m in METRICS}
    return [dict(zip(("name", "unit", "type", "label", "description"), table[c])) for c in columns]


def add_to(d):
    with open(os.path.join(d, "summary.csv"), newline="", encoding="utf-8") as f:
        columns = [c.strip() for c in next(csv.reader(f))]
    path = os.path.join(d, "bench.json")
    with open(path, encoding="utf-8") as f:
        bench = json.load(f)
    bench["metrics"] = metrics_entry(columns)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(bench, f, indent=2)
        f.write("\n")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: bench_metrics.py DIR")
    add_to(sys.argv[1])
