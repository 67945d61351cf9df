#!/usr/bin/python3
"""Tests of scripts/report.py (python/opspace_report) on a synthetic bench folder, and of the
claims' criteria on in-memory runs (unittest only).

The synthetic numbers are chosen so that each verdict follows by hand from the criteria (the
claims block below is what `opspace bench` writes to bench.json)."""

import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
SCRIPT = os.path.join(ROOT, "scripts", "report.py")
sys.path.insert(0, os.path.join(ROOT, "python"))
sys.path.insert(0, HERE)
from bench_metrics import metrics_entry  # noqa: E402  (beside this file)
from opspace_report import claims, stats as report_stats  # noqa: E402
PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable

BASE_COLUMNS = ["scenario", "controller", "strategy", "potentials", "repeat", "seed", "status",
                "failed_plugin", "rms_pos_err_mm", "max_pos_err_mm", "final_pos_err_mm",
                "rms_ori_err_deg", "max_ori_err_deg", "final_ori_err_deg", "peak_cmd_torque_ratio",
                "saturated_fraction", "peak_torque_rate_Nm_s", "peak_joint_speed_rad_s",
                "time_singular_s", "restarts", "cycles"]
NEW_COLUMNS = ["win_rms_pos_err_ref_mm", "win_rms_ori_err_ref_deg", "time_to_goal_s",
               "goal_reached", "reference_end_s", "goal_deadline_s", "peak_exit_torque_ratio",
               "unreachable_mm", "flags"]
TIMING_HEADER = "scenario,controller,repeat,cycle_us_median,cycle_us_p99,heap_allocs_per_cycle,wall_s"
TRACE_HEADER = ",".join(
    ["t"] + ["%s%d" % (v, i) for v in ("q", "qd", "tau_cmd", "tau_applied") for i in range(1, 7)]
    + ["x", "y", "z", "x_des", "y_des", "z_des", "rx", "ry", "rz", "rx_des", "ry_des", "rz_des",
       "pos_err_mm", "ori_err_deg", "head_m", "elbow_m", "wrist", "sigma_min", "host_singular",
       "mode", "active", "rows_removed", "restart"])
LIMITS = [97.6, 186.4, 89.4, 24.2, 20.1, 21.3]
REPEATS = 4

CLAIMS = [
    {"id": "feasible", "label": "Feasible path (Section 7)", "kind": "twin",
     "scenario": "wrist_feasible", "twin": "wrist_feasible_twin",
     "metrics": [{"name": "win_rms_pos_err_ref_mm", "floor": 1.0},
                 {"name": "win_rms_ori_err_ref_deg", "floor": 0.5}],
     "factor": 1.5, "controllers": ["row_collapse", "osc_plain", "dls", "missing_ctrl"]},
    {"id": "escape", "label": "Wrist escape (Section 7.2)", "kind": "goal",
     "scenario": "wrist_escape", "twin": "wrist_feasible_twin",
     "metrics": [{"name": "final_pos_err_mm", "floor": 1.0}, {"name": "final_ori_err_deg", "floor": 0.5}],
     "factor": 1.5, "controllers": ["row_collapse", "osc_plain"]},
    {"id": "plain_fails", "label": "Plain OSC fails", "kind": "exceeds_twin",
     "scenario": "wrist_feasible", "twin": "wrist_feasible_twin",
     "metrics": [{"name": "win_rms_pos_err_ref_mm", "floor": 1.0}],
     "factor": 1.5, "controllers": ["osc_plain"]},
    {"id": "exits", "label": "Exit torque within the limits (Section 8)", "kind": "bound",
     "scenarios": ["wrist_feasible", "wrist_escape"],
     "metrics": [{"name": "peak_exit_torque_ratio", "max": 1.0}],
     "controllers": ["row_collapse", "dls", "osc_plain"]},
]


def win_values(scen, ctrl, rep):
    """(win pos mm, win ori deg, status) per run.
    twin: 2.0 mm, 0.4 deg (floors: max(1.5 x 2, 1) = 3 mm, max(0.6, 0.5) = 0.6 deg).
    row_collapse: 2.0..2.3 mm, 0.3 deg -> d < 0 clearly: holds.
    osc_plain: 6.0..6.3 mm -> d > 0 clearly: does not hold (and plain_fails holds).
    dls: 2.0, 4.0, 2.0, 4.0 mm -> mean d 0, interval across 0: inconclusive."""
    if scen == "wrist_feasible_twin":
        return 2.0, 0.4, "ok"
    if ctrl == "row_collapse":
        return 2.0 + 0.1 * rep, 0.3, "ok"
    if ctrl == "osc_plain":
        return 6.0 + 0.1 * rep, 0.3, "saturated"
    return (2.0 if rep % 2 == 0 else 4.0), 0.3, "ok"


def goal_values(ctrl, rep):
    """(goal_reached, final pos mm, final ori deg): row_collapse reaches it every time;
    osc_plain only in repeat 0 (3 of 4 fail: a majority, does not hold)."""
    if ctrl == "row_collapse" or rep == 0:
        return 1, 0.2, 0.1
    return 0, 5.0, 12.0


def exit_ratio(scen, ctrl):
    """peak_exit_torque_ratio: row_collapse 0.3 (holds), dls 2.0 on wrist_escape (does not hold),
    osc_plain none (null: no re-anchor, nothing counted: inconclusive)."""
    if ctrl == "osc_plain" or scen == "wrist_feasible_twin":
        return ""
    return "2" if ctrl == "dls" and scen == "wrist_escape" else "0.3"


def g(v):
    return "%.7g" % v


def run_row(scen, ctrl, rep, columns):
    seed = 100 + rep   # the same for a scenario and its twin: paired
    vals = {c: "" for c in columns}
    vals.update({"scenario": scen, "controller": ctrl, "strategy": ctrl, "potentials": "",
                 "repeat": str(rep), "seed": str(seed), "failed_plugin": ""})
    wp, wo, status = win_values(scen, ctrl, rep)
    reached, fp, fo = goal_values(ctrl, rep) if scen == "wrist_escape" else (1, 0.1, 0.05)
    vals.update({"status": status, "rms_pos_err_mm": g(wp), "max_pos_err_mm": g(2 * wp),
                 "final_pos_err_mm": g(fp), "rms_ori_err_deg": g(wo), "max_ori_err_deg": g(2 * wo),
                 "final_ori_err_deg": g(fo), "peak_cmd_torque_ratio": "0.5", "saturated_fraction": "0",
                 "peak_torque_rate_Nm_s": "100", "peak_joint_speed_rad_s": "0.9",
                 "time_singular_s": "0.3", "restarts": "0", "cycles": "4000",
                 "win_rms_pos_err_ref_mm": g(wp), "win_rms_ori_err_ref_deg": g(wo),
                 "time_to_goal_s": g(3.0) if reached else "", "goal_reached": str(reached),
                 "reference_end_s": "2.8", "goal_deadline_s": "3.0917",
                 "peak_exit_torque_ratio": exit_ratio(scen, ctrl),
                 "unreachable_mm": "4.5" if scen == "wrist_escape" and ctrl == "dls" else "0",
                 "flags": status + ("+unreachable" if scen == "wrist_escape" and ctrl == "dls"
                                    else "")})
    return ",".join(vals[c] for c in columns)


def write_trace(path, sing_rows):
    lines = [TRACE_HEADER]
    for k in range(120):
        sing = 1 if k in sing_rows else 0
        e = 0.0 if k == 0 else 1.0 + math.sin(0.1 * k) + (2.0 if sing else 0.0)
        tau = [LIMITS[i] * 0.5 * math.sin(0.05 * k + i) for i in range(6)]
        vals = [0.1 * i for i in range(6)] + [0.0] * 6 + tau + tau + [0.5] * 12 + \
            [e, 0.5 * e, 0.7, 0.3, 0.01 if sing else 0.7, 0.1]
        lines.append(",".join(["%.4f" % (k * 0.001)] + [g(v) for v in vals])
                     + ",%d,%s,%s,%d,0" % (sing, "collapse" if sing else "osc",
                                           "wrist" if sing else "none", sing))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


SCENARIOS = ["wrist_feasible", "wrist_feasible_twin", "wrist_escape"]
CTRLS = ["row_collapse", "osc_plain", "dls"]


def write_bench(d, columns, scenarios_dir):
    os.makedirs(d)
    summary, timing = [",".join(columns)], [TIMING_HEADER]
    for scen in SCENARIOS:
        for ctrl in CTRLS:
            for rep in range(REPEATS):
                summary.append(run_row(scen, ctrl, rep, columns))
                timing.append(",".join([scen, ctrl, str(rep), "3", "6", "0", "0.5"]))
                rd = os.path.join(d, "runs", scen, ctrl, str(rep))
                os.makedirs(rd)
                write_trace(os.path.join(rd, "trace.csv"),
                            range(40, 80) if scen != "wrist_feasible_twin" else ())
                with open(os.path.join(rd, "config.yaml"), "w") as f:
                    f.write("base: %s\nstrategy: {name: %s}\nseed: %d\n"
                            % (json.dumps(os.path.join(scenarios_dir, scen + ".yaml")), ctrl, 100 + rep))
    with open(os.path.join(d, "summary.csv"), "w") as f:
        f.write("\n".join(summary) + "\n")
    with open(os.path.join(d, "timing.csv"), "w") as f:
        f.write("\n".join(timing) + "\n")
    bench = {"bench": "synthetic", "file": "configs/bench/synthetic.yaml", "repeats": REPEATS,
             "conditions": "friction compensated, 5 % model error", "torque_limits_Nm": LIMITS,
             "scenarios": [{"name": s, "description": "synthetic " + s, "reproduces": "A3/A4"}
                           for s in SCENARIOS],
             "controllers": [{"label": c, "strategy": c, "potentials": [], "description": c}
                             for c in CTRLS],
             "claims": CLAIMS, "wall_s": 4.0, "metrics": metrics_entry(columns)}
    with open(os.path.join(d, "bench.json"), "w") as f:
        json.dump(bench, f, indent=2)


def write_scenarios(d):
    """Scenario files with the realistic conditions in a base file, as configs/scenarios/ does."""
    os.makedirs(d)
    with open(os.path.join(d, "common.yaml"), "w") as f:
        f.write("control: {rate_hz: 1000, friction_compensation: model}\n"
                "imperfections: {plant_friction: true, plant_stiction: true,"
                " model_friction_error_pct: 20, model_mass_error_pct: 5,"
                " model_inertia_error_pct: 5, qd_estimator: encoder_difference}\n")
    for s in SCENARIOS:
        with open(os.path.join(d, s + ".yaml"), "w") as f:
            f.write("base: common.yaml\nscenario: %s\n" % s)


def run(d):
    return subprocess.run([PYTHON, SCRIPT, d], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, timeout=600)


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


class ReportOnSyntheticBench(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="opspace_report_")
        write_scenarios(os.path.join(cls.tmp, "scenarios"))
        cls.dir = os.path.join(cls.tmp, "bench")
        write_bench(cls.dir, BASE_COLUMNS + NEW_COLUMNS, os.path.join(cls.tmp, "scenarios"))
        cls.first = run(cls.dir)
        with open(os.path.join(cls.dir, "report.md"), encoding="utf-8") as f:
            cls.report = f.read()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def row(self, claim, ctrl):
        for ln in self.report.splitlines():
            if ln.startswith("| %s | %s | " % (claim, ctrl)):
                return ln
        self.fail("no claims row %s/%s" % (claim, ctrl))

    def test_runs_ok_and_claims_first(self):
        self.assertEqual(self.first.returncode, 0, self.first.stderr)
        r = self.report
        self.assertLess(r.index("## Claims"), r.index("## Conditions"))
        self.assertLess(r.index("## Conditions"), r.index("## Results per scenario"))
        self.assertIn("claim feasible, row_collapse: holds", self.first.stdout)

    def test_twin_verdicts(self):
        self.assertIn("| **holds** |", self.row("feasible", "row_collapse"))
        self.assertIn("| **does not hold** |", self.row("feasible", "osc_plain"))
        self.assertIn("| **inconclusive** |", self.row("feasible", "dls"))
        # d for row_collapse pos: e - 3 = -1.0 .. -0.7, mean -0.85; twin 2 exactly
        self.assertIn("win_rms_pos_err_ref_mm: run 2.15 [", self.row("feasible", "row_collapse"))
        self.assertIn("twin 2 [2, 2], d -0.85 [", self.row("feasible", "row_collapse"))

    def test_missing_label_named(self):
        self.assertIn("| **not evaluated** | missing: controller 'missing_ctrl'",
                      self.row("feasible", "missing_ctrl"))

    def test_goal_and_exceeds(self):
        row = self.row("escape", "row_collapse")
        self.assertIn("| **holds** |", row)
        self.assertIn("4 of 4 repeats reach the goal", row)
        self.assertIn("time to goal 3 [3, 3] s", row)
        self.assertIn("| **does not hold** |", self.row("escape", "osc_plain"))
        self.assertIn("| **holds** |", self.row("plain_fails", "osc_plain"))

    def test_bound(self):
        row = self.row("exits", "row_collapse")
        self.assertIn("| **holds** |", row)
        self.assertIn("wrist_escape: 4 of 4 counted repeats within (4 runs; worst "
                      "peak_exit_torque_ratio 0.3 (max 1)) -> holds", row)
        self.assertIn("| **does not hold** |", self.row("exits", "dls"))
        self.assertIn("wrist_escape: 0 of 4 counted", self.row("exits", "dls"))
        self.assertIn("| **inconclusive** |", self.row("exits", "osc_plain"))
        self.assertIn("Scenarios `wrist_feasible`, `wrist_escape`, kind `bound`", self.report)

    def test_unreachable_listed(self):
        r = self.report
        self.assertIn("### Unreachable senses", r)
        self.assertIn("| wrist_escape | dls | 4 of 4 | 4.5 |", r)
        self.assertNotIn("| wrist_escape | row_collapse | 4 of 4 |", r)

    def test_paired_ranking(self):
        self.assertIn("controller minus row_collapse", self.report)
        self.assertIn("| win_rms_pos_err_ref_mm | osc_plain | 4 [4, 4] | higher than row_collapse |",
                      self.report)

    def test_conditions(self):
        r = self.report
        self.assertIn("### What is compensated and what is not", r)
        self.assertIn("friction COMPENSATED from the controller's model (viscous + Coulomb, 20 % "
                      "seeded coefficient error)", r)
        self.assertIn("stiction (breakaway) on, never compensated", r)
        self.assertIn("the paper does not say how its platform treated friction", r)

    def test_figures_twin_beside(self):
        figs = os.path.join(self.dir, "figures")
        self.assertTrue(os.path.isfile(os.path.join(figs, "wrist_feasible_errors.png")))
        self.assertFalse(os.path.isfile(os.path.join(figs, "wrist_feasible_twin_errors.png")))
        self.assertIn("right column of the error figure: the twin `wrist_feasible_twin`", self.report)
        self.assertIn("Drawn beside wrist_feasible, wrist_escape in its figures.", self.report)
        with open(os.path.join(figs, "wrist_feasible_errors.png"), "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_table_has_ci(self):
        # row_collapse on wrist_feasible: 2.0, 2.1, 2.2, 2.3 -> mean 2.15, half-width
        # t(0.975, 3) x s / 2 = 3.182 x 0.1291 / 2 = 0.2054
        self.assertIn("| row_collapse | 4/4 | 4 ok | 2.15 ± 0.2054 |", self.report)

    def test_deterministic(self):
        figs = os.path.join(self.dir, "figures")
        before = {n: read_bytes(os.path.join(figs, n)) for n in sorted(os.listdir(figs))}
        second = run(self.dir)
        self.assertEqual(second.returncode, 0, second.stderr)
        self.assertEqual(second.stdout, self.first.stdout)
        with open(os.path.join(self.dir, "report.md"), encoding="utf-8") as f:
            self.assertEqual(f.read(), self.report)
        after = {n: read_bytes(os.path.join(figs, n)) for n in sorted(os.listdir(figs))}
        self.assertEqual(after, before)

    def test_start_on_input(self):
        """--start-on-input (the bench's way): "go" on stdin gives the same report; end of input
        without it writes nothing and exits 0."""
        d = os.path.join(self.tmp, "start_on_input")
        shutil.copytree(self.dir, d)
        os.remove(os.path.join(d, "report.md"))
        shutil.rmtree(os.path.join(d, "figures"))
        quiet = subprocess.run([PYTHON, SCRIPT, d, "--start-on-input"], input="",
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               universal_newlines=True, timeout=600)
        self.assertEqual((quiet.returncode, quiet.stdout, quiet.stderr), (0, "", ""))
        self.assertFalse(os.path.exists(os.path.join(d, "report.md")))
        self.assertFalse(os.path.exists(os.path.join(d, "figures")))
        go = subprocess.run([PYTHON, SCRIPT, d, "--start-on-input"], input="go\n",
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            universal_newlines=True, timeout=600)
        self.assertEqual(go.returncode, 0, go.stderr)
        self.assertEqual(go.stdout, self.first.stdout.replace(self.dir, d))
        with open(os.path.join(d, "report.md"), encoding="utf-8") as f:
            self.assertEqual(f.read(), self.report)

    def test_missing_summary(self):
        d = os.path.join(self.tmp, "no_summary")
        shutil.copytree(self.dir, d)
        os.remove(os.path.join(d, "summary.csv"))
        r = run(d)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        self.assertIn("summary.csv", r.stderr)

    def edited_copy(self, name, edit):
        """A copy of the bench folder without report.md, its bench.json changed by edit(bench)."""
        d = os.path.join(self.tmp, name)
        shutil.copytree(self.dir, d)
        os.remove(os.path.join(d, "report.md"))
        path = os.path.join(d, "bench.json")
        with open(path) as f:
            bench = json.load(f)
        edit(bench)
        with open(path, "w") as f:
            json.dump(bench, f)
        return d

    def bad_bench(self, name, edit):
        """The report on an edited copy: (exit code, its one line on stderr); writes nothing."""
        d = self.edited_copy(name, edit)
        r = run(d)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        self.assertFalse(os.path.exists(os.path.join(d, "report.md")))
        return r.returncode, r.stderr

    def test_columns_from_bench_json(self):
        code, err = self.bad_bench("no_metrics", lambda b: b.pop("metrics"))
        self.assertEqual(code, 2)
        self.assertIn("bench.json: no \"metrics\" entry", err)
        code, err = self.bad_bench("bad_type", lambda b: b["metrics"][9].update(type="float"))
        self.assertEqual(code, 2)
        self.assertIn("bench.json: \"metrics\"[9]: expected {name, unit, type (text|int|real|bool)",
                      err)
        code, err = self.bad_bench("extra_column", lambda b: b["metrics"].append(
            {"name": "new_metric_mm", "unit": "mm", "type": "real", "label": "new (mm)",
             "description": "a column summary.csv lacks"}))
        self.assertEqual(code, 2)
        self.assertIn("summary.csv lacks column(s) new_metric_mm named in bench.json's \"metrics\"",
                      err)
        code, err = self.bad_bench("no_status", lambda b: b["metrics"].pop(6))
        self.assertEqual(code, 2)
        self.assertIn("got none for status", err)

    def test_labels_from_bench_json(self):
        def relabel(b):
            next(m for m in b["metrics"] if m["name"] == "rms_pos_err_mm")["label"] = "RMS e (mm)"
        d = self.edited_copy("relabelled", relabel)
        self.assertEqual(run(d).returncode, 0)
        with open(os.path.join(d, "report.md"), encoding="utf-8") as f:
            text = f.read()
        self.assertIn("| controller | n | status | RMS e (mm) | max pos (mm) |", text)
        self.assertIn("| controller | n | status | rms pos (mm) | max pos (mm) |", self.report)

    def test_installed_layout(self):
        """As cmake --install lays it out: share/opspace/{scripts/report.py, python/opspace_report}."""
        share = os.path.join(self.tmp, "prefix", "share", "opspace")
        os.makedirs(os.path.join(share, "scripts"))
        shutil.copy(SCRIPT, os.path.join(share, "scripts"))
        shutil.copytree(os.path.join(ROOT, "python", "opspace_report"),
                        os.path.join(share, "python", "opspace_report"),
                        ignore=shutil.ignore_patterns("__pycache__"))
        d = os.path.join(self.tmp, "installed_run")
        shutil.copytree(self.dir, d)
        r = subprocess.run([PYTHON, os.path.join(share, "scripts", "report.py"), d],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=600)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(d, "report.md"), encoding="utf-8") as f:
            self.assertEqual(f.read(), self.report)


class OlderSummary(unittest.TestCase):
    """A summary.csv without the newer columns: a warning, the claims name the missing ones."""

    def test_tolerates_missing_optional_columns(self):
        tmp = tempfile.mkdtemp(prefix="opspace_report_old_")
        try:
            write_scenarios(os.path.join(tmp, "scenarios"))
            d = os.path.join(tmp, "bench")
            write_bench(d, BASE_COLUMNS, os.path.join(tmp, "scenarios"))
            r = run(d)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("warning: summary.csv has no column(s) win_rms_pos_err_ref_mm", r.stdout)
            with open(os.path.join(d, "report.md"), encoding="utf-8") as f:
                rep = f.read()
            self.assertIn("missing: summary.csv column 'win_rms_pos_err_ref_mm', summary.csv column "
                          "'win_rms_ori_err_ref_deg'", rep)
            self.assertIn("missing: summary.csv column 'goal_reached'", rep)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)


class Criteria(unittest.TestCase):
    """The claims' criteria on in-memory runs: the directions the synthetic bench does not cover."""

    @classmethod
    def setUpClass(cls):
        cls.m = claims

    def runs(self, scen, ctrl, values, status="ok"):
        return {r: {"scenario": scen, "controller": ctrl, "repeat": r, "seed": str(r),
                    "status": status if not isinstance(status, list) else status[r], "m": v}
                for r, v in enumerate(values)}

    def verdict(self, kind, run_vals, twin_vals, status="ok"):
        spec = {"id": "x", "label": "x", "kind": kind, "scenario": "s", "twin": "t",
                "metrics": [{"name": "m", "floor": 1.0}], "factor": 1.5, "controllers": ["c"]}
        by = {("s", "c"): self.runs("s", "c", run_vals, status),
              ("t", "c"): self.runs("t", "c", twin_vals)}
        res = self.m.evaluate([spec], by, {"s", "t"}, {"c"}, {"m"})
        return res[0]["rows"][0]

    def test_failed_repeat_counts_against(self):
        row = self.verdict("twin", [0.1, 0.1, 0.1], [1.0, 1.0, 1.0], ["ok", "diverged", "ok"])
        self.assertEqual(row["verdict"], "does not hold")
        self.assertEqual(row["metrics"][0]["bad_run"], [1])

    def test_failed_run_counts_for_exceeds(self):
        row = self.verdict("exceeds_twin", [0.1, 0.1, 0.1], [1.0, 1.0, 1.0], ["ok", "diverged", "ok"])
        self.assertEqual(row["verdict"], "holds")

    def test_floor_applies(self):
        # twin 0.1 -> 1.5 x 0.1 = 0.15 < floor 1: d = e - 1
        self.assertEqual(self.verdict("twin", [0.9, 0.95, 0.92], [0.1] * 3)["verdict"], "holds")
        self.assertEqual(self.verdict("twin", [1.1, 1.2, 1.15], [0.1] * 3)["verdict"], "does not hold")

    def test_one_repeat_is_inconclusive(self):
        self.assertEqual(self.verdict("twin", [0.1], [1.0])["verdict"], "inconclusive")

    # Goal claims: runs with time_to_goal_s (None: never under the floors to the end),
    # reference_end_s 2.5, settle_s 0.3 (goal_deadline_s 2.8), final error m (floor 1).
    def goal_runs(self, scen, times, finals=None, status=None):
        out = {}
        for r, t in enumerate(times):
            st = status[r] if status else "ok"
            out[r] = {"scenario": scen, "controller": "c", "repeat": r, "seed": str(r),
                      "status": st, "time_to_goal_s": t, "reference_end_s": 2.5,
                      "goal_deadline_s": 2.8, "goal_reached": 1 if t is not None and t <= 2.8 else 0,
                      "m": (finals[r] if finals else 0.5 if t is not None else 3.0)}
        return out

    def goal(self, run_times, twin_times, run_finals=None, run_status=None, twin_status=None):
        spec = {"id": "x", "label": "x", "kind": "goal", "scenario": "s", "twin": "t",
                "metrics": [{"name": "m", "floor": 1.0}], "factor": 1.5, "controllers": ["c"]}
        by = {("s", "c"): self.goal_runs("s", run_times, run_finals, run_status),
              ("t", "c"): self.goal_runs("t", twin_times, None, twin_status)}
        cols = {"m", "goal_reached", "time_to_goal_s", "reference_end_s", "goal_deadline_s"}
        return self.m.evaluate([spec], by, {"s", "t"}, {"c"}, cols)[0]["rows"][0]

    def test_goal_own_deadline_whatever_the_twin(self):
        # 2.7 <= 2.5 + 0.3: passes even with a crashed twin (the twin only extends the deadline)
        row = self.goal([2.7, 2.7], [None, None], twin_status=["crashed", "crashed"])
        self.assertEqual(row["verdict"], "holds")
        self.assertEqual(row["goal"]["n_own"], 2)

    def test_goal_paired_deadline_from_the_twin(self):
        # twin 1.0 s late -> allowance max(0.3, 1.5 x 1.0) = 1.5 s: run 1.4 s late passes,
        # 1.6 s late fails; each repeat against its own twin.
        self.assertEqual(self.goal([3.9, 3.9, 3.9], [3.5, 3.5, 3.5])["verdict"], "holds")
        row = self.goal([4.1, 4.1, 3.9], [3.5, 3.5, 3.5])
        self.assertEqual(row["verdict"], "does not hold")
        self.assertEqual(row["goal"]["fails"], [(0, "later than the twin's deadline"),
                                                (1, "later than the twin's deadline")])
        self.assertAlmostEqual(row["goal"]["allowance"][0], 1.5, places=12)
        # a twin that settles fast leaves the run status's allowance: 2.9 > 2.5 + 0.3 fails
        self.assertEqual(self.goal([2.9, 2.9], [2.6, 2.6])["verdict"], "does not hold")
        # one of three late: inconclusive (not every repeat, not a majority)
        self.assertEqual(self.goal([3.9, 3.9, 4.5], [3.5, 3.5, 3.5])["verdict"], "inconclusive")

    def test_goal_twin_never_reaches(self):
        # the twin's lateness exceeds the time it had left: the deadline is the run's end
        row = self.goal([3.95, 3.99], [None, None])
        self.assertEqual(row["verdict"], "holds")
        self.assertEqual(row["goal"]["n_twin_never"], 2)
        self.assertEqual(self.goal([None, None], [None, None])["verdict"], "does not hold")

    def test_goal_finals_and_failures(self):
        # reached in time but a final error over its floor: fails
        self.assertEqual(self.goal([2.7, 2.7], [2.7, 2.7], run_finals=[1.2, 1.2])["verdict"],
                         "does not hold")
        # a late run with a diverged twin: the pair counts against
        row = self.goal([3.9, 3.9], [3.5, 3.5], twin_status=["diverged", "ok"])
        self.assertEqual(row["verdict"], "inconclusive")
        self.assertEqual(row["goal"]["fails"], [(0, "twin failed")])
        # a diverged run fails its repeat
        row = self.goal([2.7, 2.7, 2.7], [2.7] * 3, run_status=["diverged", "failed", "ok"])
        self.assertEqual(row["verdict"], "does not hold")

    def bound(self, per_scenario):
        spec = {"id": "b", "label": "b", "kind": "bound", "scenarios": sorted(per_scenario),
                "metrics": [{"name": "m", "max": 1.0}], "controllers": ["c"]}
        by = {(s, "c"): {r: {"scenario": s, "controller": "c", "repeat": r, "seed": str(r),
                             "status": "diverged" if v == "diverged" else "ok",
                             "m": None if v == "diverged" else v}
                         for r, v in enumerate(vals)} for s, vals in per_scenario.items()}
        return self.m.evaluate([spec], by, set(per_scenario), {"c"}, {"m"})[0]["rows"][0]

    def test_bound(self):
        self.assertEqual(self.bound({"a": [0.2, 1.0], "b": [0.9, None]})["verdict"], "holds")
        # one scenario with a majority over the maximum: does not hold
        self.assertEqual(self.bound({"a": [0.2, 0.2], "b": [1.1, 1.2, 0.5]})["verdict"],
                         "does not hold")
        # one of three over: that scenario is inconclusive, so the claim
        self.assertEqual(self.bound({"a": [0.2, 0.2], "b": [1.1, 0.2, 0.5]})["verdict"],
                         "inconclusive")
        # nothing counted (no re-anchor anywhere): inconclusive; a failed repeat counts against
        self.assertEqual(self.bound({"a": [None, None]})["verdict"], "inconclusive")
        row = self.bound({"a": ["diverged", "diverged", 0.2]})
        self.assertEqual(row["verdict"], "does not hold")
        self.assertEqual((row["bound"][0]["n"], row["bound"][0]["n_pass"]), (3, 1))

    def test_t_quantiles(self):
        try:
            from scipy import stats
        except ImportError:
            self.skipTest("no scipy: the table is checked against its source only")
        for df in (1, 2, 5, 9, 19, 30, 35, 50, 80, 200, 1000):
            self.assertAlmostEqual(report_stats.t975(df), float(stats.t.ppf(0.975, df)), delta=1.5e-3)

    def test_mean_ci_closed_form(self):
        mu, lo, hi = report_stats.mean_ci([1.0, 2.0, 3.0])
        # s = 1, t(0.975, 2) = 4.303: half-width 4.303 / sqrt(3) = 2.4843
        self.assertAlmostEqual(mu, 2.0)
        self.assertAlmostEqual(hi - mu, 4.303 / math.sqrt(3.0), places=9)
        self.assertAlmostEqual(mu - lo, hi - mu, places=12)


if __name__ == "__main__":
    unittest.main(verbosity=2)
