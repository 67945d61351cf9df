#!/usr/bin/python3
"""End-to-end tests of `opspace sweep` (tests/sweep/CMakeLists.txt): plan determinism, bad sweep
files, shards and resume, failed runs, merge into SQLite independent of shards and order.

Environment: OPSPACE_EXE (the opspace program), SWEEPTEST_DIR (this folder),
SWEEPTEST_CRASH_PLUGIN (tests/bench's strategy that aborts its process after 10 cycles),
SWEEPTEST_CALL_TIMEOUT (seconds one `opspace sweep` call may take).
"""
import csv
import json
import os
import re
import shutil
import signal
import sqlite3
import subprocess
import tempfile
import unittest

EXE = os.environ.get("OPSPACE_EXE", "")
HERE = os.environ.get("SWEEPTEST_DIR", os.path.dirname(os.path.abspath(__file__)))
CRASH = os.environ.get("SWEEPTEST_CRASH_PLUGIN", "")
BENCH = os.path.join(HERE, "bench_ideal.yaml")
CALL_TIMEOUT = float(os.environ.get("SWEEPTEST_CALL_TIMEOUT", "240"))


def sweep(*args, ok=True, timeout=CALL_TIMEOUT):
    # Its own session, so that on a timeout its workers go too and what it printed is shown
    # (subprocess.run would wait for the pipes its workers still hold).
    with subprocess.Popen([EXE, "sweep", *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          text=True, start_new_session=True) as child:
        try:
            out, err = child.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(child.pid, signal.SIGKILL)
            out, err = child.communicate()
            raise AssertionError(f"opspace sweep {' '.join(args)}: no end after {timeout} s:\n"
                                 f"{out}\n{err}")
    p = subprocess.CompletedProcess(child.args, child.returncode, out, err)
    if ok and p.returncode != 0:
        raise AssertionError(f"opspace sweep {' '.join(args)} failed:\n{p.stdout}\n{p.stderr}")
    return p


def manifest(d):
    with open(os.path.join(d, "manifest.jsonl")) as f:
        return [json.loads(line) for line in f]


def summary(d):
    with open(os.path.join(d, "summary.csv"), newline="") as f:
        return list(csv.reader(f))


class SweepTest(unittest.TestCase):
    def setUp(self):
        self.assertTrue(EXE and os.access(EXE, os.X_OK), f"OPSPACE_EXE not executable: {EXE!r}")
        self.tmp = tempfile.mkdtemp(prefix="opspace_sweeptest_")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def write(self, name, text):
        path = os.path.join(self.tmp, name)
        with open(path, "w") as f:
            f.write(text.replace("@BENCH@", BENCH))
        return path


SMALL = """sweep: t
bench: @BENCH@
repeats: 2
seed: 3
axes:
  imperfections.model_mass_error_pct: [0, 5, 10]
  control.gains.kp_pos: {from: 300, to: 400, steps: 2}
"""


class Plan(SweepTest):
    def test_same_file_same_manifest_and_ids(self):
        f = self.write("s.yaml", SMALL)
        sweep("plan", f, "--out", os.path.join(self.tmp, "a"))
        sweep("plan", f, "--out", os.path.join(self.tmp, "b"))
        with open(os.path.join(self.tmp, "a", "manifest.jsonl"), "rb") as a, \
                open(os.path.join(self.tmp, "b", "manifest.jsonl"), "rb") as b:
            self.assertEqual(a.read(), b.read())
        runs = manifest(os.path.join(self.tmp, "a"))
        # 3 x 2 points x 2 scenarios x 2 controllers x 2 repeats, ids unique
        self.assertEqual(len(runs), 48)
        self.assertEqual(len({r["run_id"] for r in runs}), 48)
        # common random numbers: the same seeds at every point
        seeds = {(r["point"], r["scenario"], r["repeat"]): r["seed"] for r in runs}
        for (p, s, rep), seed in seeds.items():
            self.assertEqual(seed, seeds[(0, s, rep)])

    def test_changed_value_changes_only_its_runs(self):
        sweep("plan", self.write("s.yaml", SMALL), "--out", os.path.join(self.tmp, "a"))
        sweep("plan", self.write("t.yaml", SMALL.replace("[0, 5, 10]", "[0, 7, 10]")),
              "--out", os.path.join(self.tmp, "b"))
        a, b = manifest(os.path.join(self.tmp, "a")), manifest(os.path.join(self.tmp, "b"))
        for ra, rb in zip(a, b):
            changed = ra["axes"]["model_mass_error_pct"] == 5
            self.assertEqual(rb["axes"]["model_mass_error_pct"], 7 if changed else
                             ra["axes"]["model_mass_error_pct"])
            self.assertEqual(ra["run_id"] != rb["run_id"], changed, ra)

    def test_run_id_has_no_paths(self):
        # The same bench from another folder: the same run ids (content, never paths).
        other = os.path.join(self.tmp, "copy")
        shutil.copytree(os.path.join(HERE, "..", "..", "configs"), os.path.join(other, "configs"))
        shutil.copytree(os.path.join(HERE, "..", "..", "robots"), os.path.join(other, "robots"))
        os.makedirs(os.path.join(other, "tests", "sweep"))
        shutil.copy(BENCH, os.path.join(other, "tests", "sweep"))
        copy_bench = os.path.join(other, "tests", "sweep", "bench_ideal.yaml")
        sweep("plan", self.write("s.yaml", SMALL), "--out", os.path.join(self.tmp, "a"))
        with open(os.path.join(self.tmp, "c.yaml"), "w") as f:
            f.write(SMALL.replace("@BENCH@", copy_bench))
        sweep("plan", os.path.join(self.tmp, "c.yaml"), "--out", os.path.join(self.tmp, "b"))
        self.assertEqual([r["run_id"] for r in manifest(os.path.join(self.tmp, "a"))],
                         [r["run_id"] for r in manifest(os.path.join(self.tmp, "b"))])

    def test_random_design_latin_hypercube(self):
        f = self.write("r.yaml", """sweep: r
bench: @BENCH@
design: random
samples: 8
axes:
  imperfections.model_mass_error_pct: {from: 0, to: 20}
""")
        sweep("plan", f, "--out", os.path.join(self.tmp, "a"))
        runs = manifest(os.path.join(self.tmp, "a"))
        values = sorted({r["axes"]["model_mass_error_pct"] for r in runs})
        self.assertEqual(len(values), 8)
        # one sample in each eighth of [0, 20]
        self.assertEqual(sorted(int(v // 2.5) for v in values), list(range(8)))


class BadFiles(SweepTest):
    CASES = [
        ("unknown key path", "  imperfections.model_mas_error_pct: [0, 5]\n", 7,
         "imperfections.model_mas_error_pct", "unknown key"),
        ("empty axis", "  imperfections.model_mass_error_pct: []\n", 7,
         "imperfections.model_mass_error_pct", "expected a non-empty list"),
        ("wrong type", "  imperfections.model_mass_error_pct: [0, abc]\n", 7,
         "imperfections.model_mass_error_pct", "expected a number"),
        ("seed as an axis", "  seed: [1, 2]\n", 7, "seed", "expected a scenario key path"),
    ]

    def check(self, text, line, key, what):
        f = self.write("bad.yaml", text)
        p = sweep("plan", f, "--out", os.path.join(self.tmp, "out"), ok=False)
        self.assertEqual(p.returncode, 2, p.stderr)
        lines = p.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, p.stderr)
        self.assertRegex(lines[0], re.escape(f"{f}:{line}:") + ".*" + re.escape(key))
        self.assertIn(what, lines[0])
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "out", "manifest.jsonl")))

    def test_cases(self):
        head = "sweep: bad\nbench: @BENCH@\nrepeats: 1\nseed: 1\ndesign: grid\naxes:\n"
        for name, axis, line, key, what in self.CASES:
            with self.subTest(name):
                self.check(head + axis, line, key, what)

    def test_random_without_samples(self):
        self.check("sweep: bad\nbench: @BENCH@\ndesign: random\n"
                   "axes:\n  imperfections.model_mass_error_pct: {from: 0, to: 5}\n",
                   3, "design", "samples")

    def test_folder_of_other_files_refused(self):
        out = os.path.join(self.tmp, "mine")
        os.makedirs(out)
        with open(os.path.join(out, "keep.txt"), "w") as f:
            f.write("x")
        p = sweep("plan", self.write("s.yaml", SMALL), "--out", out, ok=False)
        self.assertEqual(p.returncode, 2)
        self.assertEqual(os.listdir(out), ["keep.txt"])


class RunAndMerge(SweepTest):
    def test_shards_order_and_resume_give_the_same_merge(self):
        f = os.path.join(HERE, "shards.yaml")
        a, b = os.path.join(self.tmp, "a"), os.path.join(self.tmp, "b")
        sweep("local", f, "--out", a, "--jobs", "2", "--no-report")
        sweep("plan", f, "--out", b)
        # shards in reverse order, one of them twice (nothing is run again), a torn record
        for i in (2, 1):
            sweep("run", b, "--shard", str(i), "--of", "3")
        st = sweep("status", b, "--of", "3").stdout
        self.assertIn("missing", st)
        self.assertEqual(sweep("missing", b, "--of", "3").stdout.strip(), "0")
        with open(os.path.join(b, "results", "shard-2-of-3.jsonl"), "a") as out:
            out.write('{"run_id": "00')  # a worker killed while writing
        shard1 = os.path.join(b, "results", "shard-1-of-3.jsonl")
        with open(shard1) as f:
            before = f.read()
        sweep("run", b, "--shard", "1", "--of", "3")  # done: nothing is run again
        with open(shard1) as f:
            self.assertEqual(before, f.read())
        sweep("run", b, "--shard", "0", "--of", "3")
        self.assertEqual(sweep("missing", b, "--of", "3").stdout.strip(), "")
        self.assertIn("24 done, 0 failed, 0 missing", sweep("status", b).stdout)
        sweep("merge", b)
        self.check_report(b, points=3)
        sa, sb = summary(a), summary(b)
        self.assertEqual(sa, sb)
        self.assertEqual(len(sa), 25)
        self.assertEqual([int(r[1]) for r in sa[1:]], list(range(24)))  # manifest order
        # the database: the same rows apart from wall time
        rows = []
        for d in (a, b):
            db = sqlite3.connect(os.path.join(d, "results.sqlite"))
            cols = [c[1] for c in db.execute("PRAGMA table_info(runs)")]
            self.assertIn("model_mass_error_pct", cols)
            sel = ",".join(f'"{c}"' for c in cols if c != "wall_s")
            rows.append(db.execute(f"SELECT {sel} FROM runs ORDER BY idx").fetchall())
            self.assertEqual(db.execute("SELECT complete, done FROM sweeps").fetchone(), (1, 24))
            types = dict(db.execute("SELECT name, type FROM pragma_table_info('runs')"))
            self.assertEqual(types["model_mass_error_pct"], "INTEGER")
            self.assertEqual(types["rms_pos_err_mm"], "REAL")
        self.assertEqual(rows[0], rows[1])

    def check_report(self, d, points):
        with open(os.path.join(d, "report.md")) as f:
            md = f.read()
        # the bench's claims (claims_from paper.yaml), judged at every point
        for claim in ("feasible_wrist", "plain_osc_fails"):
            self.assertIn(f"## {claim}", md)
            self.assertTrue(os.path.exists(os.path.join(d, "figures", f"{claim}_metrics.png")))
        rows = re.findall(r"^\| (osc_plain|row_collapse) \| (\d+) \| (\d+) \| (\d+) \| (\d+) \|$",
                          md, re.M)
        self.assertEqual(len(rows), 3)  # feasible_wrist: 2 controllers, plain_osc_fails: 1
        for r in rows:
            self.assertEqual(sum(int(x) for x in r[1:]), points, r)
            self.assertEqual(r[4], "0", r)  # a complete sweep has no incomplete point

    def test_incomplete_merge_says_so(self):
        d = os.path.join(self.tmp, "d")
        sweep("plan", os.path.join(HERE, "shards.yaml"), "--out", d)
        sweep("run", d, "--shard", "0", "--of", "4")
        sweep("merge", d, "--no-report")
        db = sqlite3.connect(os.path.join(d, "results.sqlite"))
        complete, missing = db.execute("SELECT complete, missing FROM sweeps").fetchone()
        self.assertEqual(complete, 0)
        self.assertGreater(missing, 0)
        self.assertEqual(db.execute("SELECT count(*) FROM runs WHERE status='missing'").fetchone()[0],
                         missing)

    def test_changed_manifest_refused(self):
        d = os.path.join(self.tmp, "d")
        sweep("plan", os.path.join(HERE, "shards.yaml"), "--out", d)
        with open(os.path.join(d, "manifest.jsonl"), "a") as f:
            f.write("\n")
        for cmd in (["run", d], ["missing", d], ["slurm", d, "--shards", "2"]):
            p = sweep(*cmd, ok=False)
            self.assertEqual(p.returncode, 2, cmd)
            self.assertIn("changed", p.stderr)
        self.assertFalse(os.path.exists(os.path.join(d, "results")))

    def test_crashing_run_is_failed_after_two_crashes(self):
        self.assertTrue(CRASH and os.path.exists(CRASH), CRASH)
        bench = self.write("crash_bench.yaml", f"""bench: crash
scenarios: [{os.path.join(HERE, '../../configs/scenarios/ideal/nonsingular.yaml')}]
controllers:
  - label: osc_plain
    strategy: {{name: osc_plain}}
  - label: crash
    strategy: {{name: "{CRASH}"}}
overrides: {{duration_s: 0.2}}
""")
        f = self.write("c.yaml", f"sweep: c\nbench: {bench}\nrepeats: 2\n"
                                 "axes:\n  imperfections.q_noise_std_rad: [0, 1.0e-5]\n")
        d = os.path.join(self.tmp, "d")
        p = sweep("local", f, "--out", d, "--no-report")
        self.assertIn("restart", p.stdout + p.stderr)
        self.assertIn("8 runs: 4 done, 4 failed, 0 missing", sweep("status", d).stdout)
        rows = summary(d)
        h = rows[0]
        for r in rows[1:]:
            crashed = r[h.index("controller")] == "crash"
            self.assertEqual(r[h.index("status")] == "failed", crashed)
            self.assertEqual(r[h.index("failure")], "crashed its shard twice" if crashed else "")
        attempts = ""
        for n in sorted(os.listdir(os.path.join(d, "results"))):
            if n.endswith(".attempts"):
                with open(os.path.join(d, "results", n)) as f:
                    attempts += f.read()
        for r in rows[1:]:
            if r[h.index("controller")] == "crash":
                self.assertEqual(attempts.count(r[0]), 2)


if __name__ == "__main__":
    unittest.main()
