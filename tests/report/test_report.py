#!/usr/bin/python3
"""Tests of scripts/report.py on a synthetic bench folder (unittest only)."""

import importlib.util
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.normpath(os.path.join(HERE, "..", "..", "scripts", "report.py"))
PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable

SUMMARY_HEADER = ("scenario,controller,strategy,potentials,repeat,seed,status,failed_plugin,"
                  "rms_pos_err_mm,max_pos_err_mm,final_pos_err_mm,rms_ori_err_deg,max_ori_err_deg,"
                  "final_ori_err_deg,peak_cmd_torque_ratio,saturated_fraction,peak_torque_rate_Nm_s,"
                  "peak_joint_speed_rad_s,time_singular_s,restarts,cycles")
TIMING_HEADER = "scenario,controller,repeat,cycle_us_median,cycle_us_p99,heap_allocs_per_cycle,wall_s"
TRACE_HEADER = ",".join(
    ["t"] + ["%s%d" % (v, i) for v in ("q", "qd", "tau_cmd", "tau_applied") for i in range(1, 7)]
    + ["x", "y", "z", "x_des", "y_des", "z_des", "rx", "ry", "rz", "rx_des", "ry_des", "rz_des",
       "pos_err_mm", "ori_err_deg", "head_m", "elbow_m", "wrist", "sigma_min", "host_singular",
       "mode", "active", "rows_removed", "restart"])
LIMITS = [97.6, 186.4, 89.4, 24.2, 20.1, 21.3]

# (scenario, controller) -> per repeat: (status, rms_pos, rms_ori, torque_ratio, time_singular)
# row_collapse: wrist_feasible / nonsingular = 1.3/1.1 (pos) and 0.7/0.6 (ori) <= 1.5 -> claim 1
# holds. osc_plain on wrist_feasible: ok, torque ratio 0.6, rms pos 2.0 < 5 x 1.3 -> claim 4
# does not hold (wrist_feasible is required). Claims 2, 3 and 5 lack runs.
RUNS = {
    ("nonsingular", "osc_plain"): [("ok", 1.0, 0.5, 0.4, 0.0), ("crashed",)],
    ("nonsingular", "row_collapse"): [("ok", 1.0, 0.5, 0.4, 0.0), ("ok", 1.2, 0.7, 0.5, 0.0)],
    ("wrist_feasible", "osc_plain"): [("ok", 1.9, 0.9, 0.6, 0.3), ("ok", 2.1, 1.1, 0.6, 0.3)],
    ("wrist_feasible", "row_collapse"): [("ok", 1.2, 0.6, 0.5, 0.3), ("ok", 1.4, 0.8, 0.5, 0.3)],
}
ROWS = 150


def g(v):
    return "%.7g" % v


def write_bench(d):
    os.makedirs(d)
    summary = [SUMMARY_HEADER]
    timing = [TIMING_HEADER]
    for (scen, ctrl), reps in sorted(RUNS.items()):
        for rep, spec in enumerate(reps):
            pot = "" if ctrl == "osc_plain" else "wrist_escape+elbow_escape"
            if spec[0] == "crashed":
                summary.append("%s,%s,%s,%s,%d,%d,crashed,%s" % (scen, ctrl, ctrl, pot, rep, rep + 1,
                                                                  "," * 13))
                continue
            status, rp, ro, tr, ts = spec
            summary.append(",".join([scen, ctrl, ctrl, pot, str(rep), str(rep + 1), status, "",
                                     g(rp), g(2 * rp), g(0.1 * rp), g(ro), g(2 * ro), g(0.1 * ro),
                                     g(tr), "0", g(100 + 10 * rp), "0.9", g(ts), "0", "4000"]))
            timing.append(",".join([scen, ctrl, str(rep), g(3.0 + rep), g(6.0 + rep), "0", "0.5"]))
            rd = os.path.join(d, "runs", scen, ctrl, str(rep))
            os.makedirs(rd)
            lines = [TRACE_HEADER]
            for k in range(ROWS):
                t = k * 0.001
                sing = 1 if scen == "wrist_feasible" and 50 <= k < 100 else 0
                e = 0.0 if k == 0 else rp * (1 + math.sin(0.1 * k)) * (3.0 if sing else 1.0)
                tau = [LIMITS[i] * tr * math.sin(0.05 * k + i) for i in range(6)]
                vals = ([t] + [0.1 * i for i in range(6)] + [0.0] * 6 + tau + tau + [0.5] * 12
                        + [e, 0.5 * e, 0.7, 0.3, 0.01 if sing else 0.7, 0.1])
                lines.append(",".join(["%.4f" % t] + [g(v) for v in vals[1:]])
                             + ",%d,%s,%s,%d,0" % (sing, "collapse" if sing else "osc",
                                                   "wrist" if sing else "none", sing))
            with open(os.path.join(rd, "trace.csv"), "w") as f:
                f.write("\n".join(lines) + "\n")
    with open(os.path.join(d, "summary.csv"), "w") as f:
        f.write("\n".join(summary) + "\n")
    with open(os.path.join(d, "timing.csv"), "w") as f:
        f.write("\n".join(timing) + "\n")
    bench = {"bench": "synthetic", "file": "configs/bench/synthetic.yaml", "repeats": 2,
             "conditions": "friction, 5 % model error, encoder quantisation",
             "torque_limits_Nm": LIMITS,
             "scenarios": [{"name": "nonsingular", "description": "far from singularities",
                            "reproduces": "A1/A2", "imperfections": {"plant_friction": True}},
                           {"name": "wrist_feasible", "description": "through the wrist lock",
                            "reproduces": "A3/A4", "imperfections": {"plant_friction": True}}],
             "controllers": [{"label": "osc_plain", "strategy": "osc_plain", "potentials": [],
                              "description": "plain OSC"},
                             {"label": "row_collapse", "strategy": "row_collapse",
                              "potentials": ["wrist_escape", "elbow_escape"],
                              "description": "the paper's method"}],
             "wall_s": 4.0}
    with open(os.path.join(d, "bench.json"), "w") as f:
        json.dump(bench, f, indent=2)


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def run(d):
    return subprocess.run([PYTHON, SCRIPT, d], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, timeout=120)


def load_module():
    spec = importlib.util.spec_from_file_location("opspace_report", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


class ReportOnSyntheticBench(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="opspace_report_")
        cls.dir = os.path.join(cls.tmp, "bench")
        write_bench(cls.dir)
        cls.first = run(cls.dir)
        with open(os.path.join(cls.dir, "report.md"), encoding="utf-8") as f:
            cls.report = f.read()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def claim_section(self, num):
        start = self.report.index("### Claim %d:" % num)
        end = self.report.find("\n### ", start + 1)
        return self.report[start:end if end >= 0 else len(self.report)]

    def test_runs_ok(self):
        self.assertEqual(self.first.returncode, 0, self.first.stderr)
        self.assertIn("claim 1 (", self.first.stdout)
        self.assertIn("wrist_feasible  row_collapse", self.first.stdout)

    def test_tables(self):
        r = self.report
        self.assertTrue(r.startswith("# Benchmark report: synthetic\n"))
        self.assertIn("## Conditions", r)
        self.assertIn("friction, 5 % model error, encoder quantisation", r)
        self.assertIn("### nonsingular", r)
        self.assertIn("### wrist_feasible", r)
        self.assertIn("| controller | n | status | rms pos (mm) |", r)
        # mean ± sample std over 2 repeats: 1.0, 1.2 -> 1.1 ± 0.1414
        self.assertIn("| row_collapse | 2/2 | 2 ok | 1.1 ± 0.1414 |", r)
        # the crashed repeat is counted in n and status, not in the metrics
        self.assertIn("| osc_plain | 1/2 | 1 crashed, 1 ok | 1 |", r)
        self.assertIn("## Timing", r)
        self.assertIn("| controller | runs | cycle median (us) |", r)
        self.assertIn("| row_collapse | 4 | 3.5 | 7 | 0 | 2 |", r)
        self.assertIn("(figures/overview.png)", r)
        self.assertIn("(figures/wrist_feasible_errors.png)", r)
        self.assertIn("(figures/nonsingular_torque.png)", r)

    def test_claims(self):
        self.assertIn("## Paper claims", self.report)
        c1 = self.claim_section(1)
        self.assertIn("Verdict: **holds**", c1)
        self.assertIn("FEASIBLE_MAX_RMS_RATIO = 1.5", c1)
        self.assertIn("wrist_feasible 1.3 vs nonsingular 1.1", c1)
        c4 = self.claim_section(4)
        self.assertIn("Verdict: **does not hold**", c4)
        self.assertIn("PLAIN_RMS_POS_FACTOR = 5", c4)
        self.assertIn("rms pos 2 mm > 5 x row_collapse 1.3 mm -> no", c4)
        for num in (2, 3, 5):
            self.assertIn("Verdict: **not evaluated (missing runs)**", self.claim_section(num))
        self.assertIn("claim 1 (Feasible singular path (Section 7, A3/A4 vs A1/A2)): holds",
                      self.first.stdout)
        self.assertIn("): does not hold", self.first.stdout)

    def test_figures(self):
        for name in ("overview", "nonsingular_errors", "nonsingular_torque", "wrist_feasible_errors",
                     "wrist_feasible_torque"):
            p = os.path.join(self.dir, "figures", name + ".png")
            self.assertTrue(os.path.isfile(p), p)
            with open(p, "rb") as f:
                head = f.read(8)
            self.assertEqual(head, b"\x89PNG\r\n\x1a\n")
            self.assertGreater(os.path.getsize(p), 5000)

    def test_deterministic(self):
        figs = os.path.join(self.dir, "figures")
        before = {n: read_bytes(os.path.join(figs, n)) for n in sorted(os.listdir(figs))}
        second = run(self.dir)
        self.assertEqual(second.returncode, 0, second.stderr)
        self.assertEqual(second.stdout, self.first.stdout)
        with open(os.path.join(self.dir, "report.md"), encoding="utf-8") as f:
            self.assertEqual(f.read(), self.report)
        after = {n: read_bytes(os.path.join(figs, n)) for n in sorted(os.listdir(figs))}
        self.assertEqual(sorted(after), sorted(before))
        for n in before:
            self.assertEqual(after[n], before[n], n)

    def test_missing_summary(self):
        d = os.path.join(self.tmp, "no_summary")
        shutil.copytree(self.dir, d)
        os.remove(os.path.join(d, "summary.csv"))
        r = run(d)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        self.assertIn("summary.csv", r.stderr)


class ClaimLogic(unittest.TestCase):
    """The claim functions on in-memory runs: the other verdict directions."""

    @classmethod
    def setUpClass(cls):
        cls.m = load_module()

    def claims(self, rows):
        m = self.m
        runs = []
        for scen, ctrl, vals in rows:
            r = {"scenario": scen, "controller": ctrl, "repeat": 0, "status": vals.pop("status", "ok"),
                 "failed_plugin": ""}
            for k in m.METRICS:
                r[k] = vals.get(k, 1.0)
            runs.append(r)
        groups = {}
        for r in runs:
            groups.setdefault((r["scenario"], r["controller"]), []).append(r)
        cells = {k: m.Cell(v) for k, v in groups.items()}
        scen = sorted(set(r["scenario"] for r in runs))
        return {c["num"]: c for c in m.Claims(cells, scen).all()}

    def test_wrist_escape_and_blend_hold(self):
        rows = [("nonsingular", "row_collapse", {"max_ori_err_deg": 1.0, "restarts": 0, "time_singular_s": 0}),
                ("wrist_escape", "row_collapse", {"max_ori_err_deg": 20.0, "final_ori_err_deg": 0.5,
                                                  "final_pos_err_mm": 1.0, "restarts": 1,
                                                  "peak_torque_rate_Nm_s": 1000.0}),
                ("wrist_escape", "row_collapse_blend", {"peak_torque_rate_Nm_s": 300.0})]
        c = self.claims(rows)
        self.assertEqual(c[3]["verdict"], "holds")
        self.assertEqual(c[5]["verdict"], "holds")
        self.assertIn("ratio 0.3 -> lower", "\n".join(c[5]["lines"]))

    def test_wrist_escape_not_converged_and_blend_worse(self):
        rows = [("nonsingular", "row_collapse", {"max_ori_err_deg": 1.0, "restarts": 0, "time_singular_s": 0}),
                ("wrist_escape", "row_collapse", {"max_ori_err_deg": 20.0, "final_ori_err_deg": 5.0,
                                                  "restarts": 1, "peak_torque_rate_Nm_s": 1000.0}),
                ("wrist_escape", "row_collapse_blend", {"peak_torque_rate_Nm_s": 2000.0})]
        c = self.claims(rows)
        self.assertEqual(c[3]["verdict"], "does not hold")
        self.assertEqual(c[5]["verdict"], "does not hold")

    def test_plain_fails_holds_with_status_and_torque(self):
        rows = []
        for s in ("wrist_feasible", "wrist_escape", "elbow_escape"):
            rows.append((s, "osc_plain", {"status": "diverged" if s == "wrist_feasible" else "ok",
                                          "peak_cmd_torque_ratio": 0.5 if s == "wrist_feasible" else 3.0}))
        c = self.claims(rows)
        # 3 of 5 singular scenarios hold (row_collapse absent does not matter here)
        self.assertEqual(c[4]["verdict"], "holds")

    def test_plain_fails_undecided(self):
        rows = [("wrist_feasible", "osc_plain", {"status": "saturated"})]
        c = self.claims(rows)
        self.assertEqual(c[4]["verdict"], "not evaluated (missing runs)")


if __name__ == "__main__":
    unittest.main(verbosity=2)
