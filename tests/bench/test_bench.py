#!/usr/bin/python3
"""End-to-end tests of `opspace bench`, run by CTest (tests/bench/CMakeLists.txt).

Environment: OPSPACE_EXE (the opspace program), BENCHTEST_DIR (this folder),
BENCHTEST_CRASH_BENCH (the configured crash bench file), BENCHTEST_CRASH_PLUGIN (its .so),
BENCHTEST_COUNTS_ALLOCS (0 when opspace does not count heap allocations: the sanitizer build).
"""
import csv
import io
import os
import re
import shutil
import subprocess
import tempfile
import unittest

EXE = os.environ.get("OPSPACE_EXE", "")
HERE = os.environ.get("BENCHTEST_DIR", os.path.dirname(os.path.abspath(__file__)))
# heap_allocs_per_cycle: 0 when counted, -1 when not (the sanitizer build).
ALLOCS_PER_CYCLE = 0.0 if os.environ.get("BENCHTEST_COUNTS_ALLOCS", "1") == "1" else -1.0

# The columns of apps/runner/src/summary_fields.cpp after the bench's own six.
SUMMARY_HEADER = [
    "scenario", "controller", "strategy", "potentials", "repeat", "seed", "status", "flags",
    "failed_plugin", "rms_pos_err_mm", "max_pos_err_mm", "final_pos_err_mm", "rms_ori_err_deg",
    "max_ori_err_deg", "final_ori_err_deg", "rms_pos_err_ref_mm", "max_pos_err_ref_mm",
    "rms_ori_err_ref_deg", "max_ori_err_ref_deg", "win_start_s", "win_end_s",
    "win_rms_pos_err_mm", "win_max_pos_err_mm", "win_rms_ori_err_deg", "win_max_ori_err_deg",
    "win_rms_pos_err_ref_mm", "win_max_pos_err_ref_mm", "win_rms_ori_err_ref_deg",
    "win_max_ori_err_ref_deg", "time_to_goal_s", "goal_reached", "reference_end_s", "goal_deadline_s",
    "peak_cmd_torque_ratio",
    "peak_exit_torque_ratio", "saturated_fraction", "peak_torque_rate_Nm_s",
    "peak_joint_speed_rad_s", "time_singular_s", "unreachable_mm", "restarts", "cycles"]
TIMING_HEADER = ["scenario", "controller", "repeat", "cycle_us_median", "cycle_us_p99",
                 "heap_allocs_per_cycle", "wall_s"]
RUN_STATUSES = {"ok", "saturated", "singular", "goal_not_reached", "diverged", "failed"}


def bench(bench_file, out, jobs):
    """Runs `opspace bench` (no report); returns the CompletedProcess."""
    return subprocess.run([EXE, "bench", bench_file, "--out", out, "--jobs", str(jobs),
                           "--no-report"], capture_output=True, text=True, timeout=110)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


class BenchTest(unittest.TestCase):
    def setUp(self):
        self.assertTrue(EXE and os.access(EXE, os.X_OK), f"OPSPACE_EXE not executable: {EXE!r}")
        self.tmp = tempfile.mkdtemp(prefix="opspace_benchtest_")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def run_ok(self, bench_file, out, jobs):
        p = bench(bench_file, out, jobs)
        self.assertEqual(p.returncode, 0, f"bench failed:\n{p.stdout}\n{p.stderr}")
        return p


class JobsDeterminism(BenchTest):
    """The short bench gives the same summary.csv with 1 and 2 jobs, of the right shape."""

    def test_jobs_1_and_2(self):
        short = os.path.join(HERE, "short.yaml")
        d1, d2 = os.path.join(self.tmp, "j1"), os.path.join(self.tmp, "j2")
        self.run_ok(short, d1, 1)
        self.run_ok(short, d2, 2)
        with open(os.path.join(d1, "summary.csv"), "rb") as f1, \
                open(os.path.join(d2, "summary.csv"), "rb") as f2:
            self.assertEqual(f1.read(), f2.read(), "summary.csv differs between --jobs 1 and 2")

        for d in (d1, d2):
            header, rows = read_csv(os.path.join(d, "summary.csv"))
            self.assertEqual(header, SUMMARY_HEADER)
            self.assertEqual(len(rows), 2 * 2 * 2)
            cells = set()
            for row in rows:
                self.assertEqual(len(row), len(SUMMARY_HEADER), row)
                r = dict(zip(header, row))
                self.assertIn(r["status"], RUN_STATUSES, row)
                self.assertEqual(r["cycles"], "300", row)  # 0.3 s at 1 kHz
                cells.add((r["scenario"], r["controller"], r["repeat"]))
            self.assertEqual(cells, {(s, c, r) for s in ("nonsingular", "wrist_feasible")
                                     for c in ("osc_plain", "row_collapse") for r in ("0", "1")})

            header, rows = read_csv(os.path.join(d, "timing.csv"))
            self.assertEqual(header, TIMING_HEADER)
            self.assertEqual(len(rows), 8)
            for row in rows:
                self.assertEqual(len(row), len(TIMING_HEADER), row)
                r = dict(zip(header, row))
                self.assertNotEqual(r["heap_allocs_per_cycle"], "", row)
                self.assertEqual(float(r["heap_allocs_per_cycle"]), ALLOCS_PER_CYCLE, row)

            self.assertTrue(os.path.isfile(os.path.join(d, "bench.json")))
            for s in ("nonsingular", "wrist_feasible"):
                for c in ("osc_plain", "row_collapse"):
                    for rep in ("0", "1"):
                        run = os.path.join(d, "runs", s, c, rep)
                        for f in ("config.yaml", "log.txt", "summary.json", "timing.json",
                                  "trace.csv"):
                            self.assertTrue(os.path.isfile(os.path.join(run, f)),
                                            os.path.join(run, f))
            # No staging or backup folders left next to the output.
            left = [n for n in os.listdir(self.tmp) if ".partial-" in n or ".old-" in n]
            self.assertEqual(left, [])

    def test_traces_first(self):
        """--traces first: trace.csv in repeat 0's folders only, byte for byte the trace of a
        bench that writes them all, and the same tables."""
        short = os.path.join(HERE, "short.yaml")
        d_all, d_first = os.path.join(self.tmp, "all"), os.path.join(self.tmp, "first")
        self.run_ok(short, d_all, 2)
        p = subprocess.run([EXE, "bench", short, "--out", d_first, "--jobs", "2", "--no-report",
                            "--traces", "first"], capture_output=True, text=True, timeout=110)
        self.assertEqual(p.returncode, 0, p.stderr)
        for name in ("summary.csv",):
            with open(os.path.join(d_all, name), "rb") as a, \
                    open(os.path.join(d_first, name), "rb") as b:
                self.assertEqual(a.read(), b.read(), name)
        for s in ("nonsingular", "wrist_feasible"):
            for c in ("osc_plain", "row_collapse"):
                first = os.path.join(d_first, "runs", s, c)
                with open(os.path.join(first, "0", "trace.csv"), "rb") as a, \
                        open(os.path.join(d_all, "runs", s, c, "0", "trace.csv"), "rb") as b:
                    self.assertEqual(a.read(), b.read())
                self.assertFalse(os.path.exists(os.path.join(first, "1", "trace.csv")))
                self.assertTrue(os.path.isfile(os.path.join(first, "1", "summary.json")))
        with open(os.path.join(d_first, "bench.json"), encoding="utf-8") as f:
            self.assertIn('"traces": "first"', f.read())
        p = subprocess.run([EXE, "bench", short, "--out", os.path.join(self.tmp, "x"),
                            "--traces", "some"], capture_output=True, text=True, timeout=30)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("--traces", p.stderr)


class CrashingPlugin(BenchTest):
    """A strategy that aborts loses its own rows only, also when it dies in the middle of a
    worker's batch of runs; the bench completes and exits 0."""

    def test_crash(self):
        crash_bench = os.environ.get("BENCHTEST_CRASH_BENCH", "")
        plugin = os.environ.get("BENCHTEST_CRASH_PLUGIN", "")
        self.assertTrue(os.path.isfile(crash_bench), f"no crash bench file: {crash_bench!r}")
        self.assertTrue(os.path.isfile(plugin), f"crash plugin not built: {plugin!r}")
        out = os.path.join(self.tmp, "out")
        p = self.run_ok(crash_bench, out, 2)

        header, rows = read_csv(os.path.join(out, "summary.csv"))
        self.assertEqual(header, SUMMARY_HEADER)
        self.assertEqual(len(rows), 2 * 2 * 5)
        by_controller = {}
        for row in rows:
            self.assertEqual(len(row), len(SUMMARY_HEADER), row)
            r = dict(zip(header, row))
            by_controller.setdefault(r["controller"], []).append(r)
        self.assertEqual(sorted(by_controller), ["crash", "osc_plain"])
        for r in by_controller["osc_plain"]:
            self.assertIn(r["status"], RUN_STATUSES, r)
            self.assertEqual(r["cycles"], "300", r)
        for r in by_controller["crash"]:
            self.assertEqual(r["status"], "crashed",
                             f"a crashed run must have status 'crashed': {r}")
            self.assertEqual(r["strategy"], plugin, r)
            self.assertTrue(r["failed_plugin"].startswith("crashed ("), r)  # how it died
            self.assertEqual(r["cycles"], "", r)
            self.assertTrue(os.path.isfile(os.path.join(
                out, "runs", r["scenario"], "crash", r["repeat"], "log.txt")))

        header, rows = read_csv(os.path.join(out, "timing.csv"))
        self.assertEqual(header, TIMING_HEADER)
        self.assertEqual(len(rows), 20)
        # cmd_bench reports the crashed runs and carries on.
        self.assertIn("10 run(s) crashed", p.stdout)


class BadEntry(BenchTest):
    """An unknown strategy parameter fails at load, before any run and any output."""

    def test_unknown_param(self):
        bad = os.path.join(HERE, "bad_param.yaml")
        out = os.path.join(self.tmp, "out")
        p = bench(bad, out, 1)
        self.assertNotEqual(p.returncode, 0, p.stdout)
        lines = [l for l in p.stderr.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, p.stderr)
        self.assertIn("bad_param.yaml", lines[0])
        self.assertIn("nope", lines[0])
        self.assertIn("controllers[1].strategy.params", lines[0])
        self.assertNotIn("runs done", p.stderr)
        self.assertFalse(os.path.exists(out))
        self.assertEqual(os.listdir(self.tmp), [])  # no staging folder either


class Logging(BenchTest):
    """Diagnostics on stderr through spdlog at the level --verbose / --quiet set, results on
    stdout; a bench run's log (debug level, its summary line) in its folder's log.txt."""

    def opspace(self, *args):
        return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=110)

    def test_run_levels(self):
        config = os.path.join(HERE, "..", "..", "configs", "scenarios", "nonsingular.yaml")
        out = os.path.join(self.tmp, "run")
        p = self.opspace("run", config, "--out", out, "--no-trace")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("nonsingular: status", p.stdout)
        self.assertNotIn("opspace: run nonsingular:", p.stderr)  # debug: off by default
        for verbose in (["--verbose", "run"], ["run", "-v"]):  # before or after the subcommand
            args = verbose + [config, "--out", out, "--no-trace"]
            p = self.opspace(*args)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("nonsingular: status", p.stdout)
            lines = p.stderr.splitlines()  # each message one line of its own
            self.assertTrue(any(ln.startswith("opspace: run nonsingular: strategy ")
                                for ln in lines), p.stderr)
            self.assertTrue(any(re.fullmatch(r"opspace: run nonsingular: \w+ after \d+ cycles, "
                                             r".* plant steps \(\d+ rejected\)", ln)
                                for ln in lines), p.stderr)
            self.assertNotIn("opspace: run", p.stdout)  # stdout stays for results
        p = self.opspace("run", config, "--out", out, "--no-trace", "--quiet")
        self.assertEqual((p.returncode, p.stdout, p.stderr), (0, "", ""))

    def test_errors_keep_their_line_when_quiet(self):
        missing = os.path.join(self.tmp, "missing.yaml")
        for args in (["validate", missing], ["--quiet", "validate", missing],
                     ["validate", missing, "--verbose"]):
            p = self.opspace(*args)
            self.assertEqual(p.returncode, 2, args)
            self.assertEqual(p.stdout, "", args)
            lines = p.stderr.splitlines()
            self.assertEqual(len(lines), 1, p.stderr)
            self.assertTrue(lines[0].startswith("opspace: error: "), lines[0])
            self.assertIn("missing.yaml", lines[0])

    def test_run_log_in_run_folder(self):
        out = os.path.join(self.tmp, "out")
        p = subprocess.run([EXE, "bench", os.path.join(HERE, "short.yaml"), "--out", out,
                            "--jobs", "2", "--no-report", "--quiet"],
                           capture_output=True, text=True, timeout=110)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("wrote ", p.stdout)  # results still on stdout
        self.assertNotIn("runs done", p.stderr)  # --quiet: no progress line
        with open(os.path.join(out, "runs", "wrist_feasible", "row_collapse", "1",
                               "log.txt")) as f:
            log = f.read()
        lines = log.splitlines()
        self.assertTrue(lines[0].startswith("opspace: run wrist_feasible: strategy row_collapse "),
                        log)
        self.assertRegex(lines[1], r"^opspace: run wrist_feasible: \w+ after 300 cycles, ")
        self.assertTrue(lines[2].startswith("wrist_feasible: status "), log)  # its summary line


if __name__ == "__main__":
    unittest.main()
