#!/usr/bin/python3
"""Output safety of `opspace bench`, `run`, `snapshot` and `validate` (issue 11, "Data loss and
writes outside the output folder"), run by CTest (tests/bench/CMakeLists.txt).

A bench replaces only what a bench wrote (the marker OUT/.opspace-bench.json), refuses any other
folder before any run, swaps its output in whole; `--out` paths are normalised or refused up
front; names are safe path components; JSON stays valid UTF-8; a signal stops the children and
removes the staging folder; stale staging folders are removed by the next bench unless locked.

Environment: OPSPACE_EXE (the opspace program), BENCHTEST_DIR (this folder).
"""
import fcntl
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

EXE = os.environ.get("OPSPACE_EXE", "")
HERE = os.environ.get("BENCHTEST_DIR", os.path.dirname(os.path.abspath(__file__)))
SCENARIO = os.path.normpath(os.path.join(HERE, "..", "..", "configs", "scenarios",
                                         "nonsingular.yaml"))
MARKER = ".opspace-bench.json"


def tree(d):
    """{relative path: bytes, or None for a folder} of everything under d."""
    out = {}
    for root, dirs, files in os.walk(d):
        for n in dirs:
            out[os.path.relpath(os.path.join(root, n), d) + "/"] = None
        for n in files:
            with open(os.path.join(root, n), "rb") as f:
                out[os.path.relpath(os.path.join(root, n), d)] = f.read()
    return out


def run(args, cwd=None, timeout=110):
    return subprocess.run([EXE] + args, capture_output=True, text=True, timeout=timeout, cwd=cwd,
                          errors="replace")


def bench_procs(path):
    """PIDs of live processes whose command line mentions path (zombies have none)."""
    pids = []
    for p in os.listdir("/proc"):
        if not p.isdigit() or int(p) == os.getpid():
            continue
        try:
            with open("/proc/%s/cmdline" % p, "rb") as f:
                if path.encode() in f.read():
                    pids.append(int(p))
        except OSError:
            pass
    return pids


class OutputTest(unittest.TestCase):
    def setUp(self):
        self.assertTrue(EXE and os.access(EXE, os.X_OK), f"OPSPACE_EXE not executable: {EXE!r}")
        self.tmp = os.path.realpath(tempfile.mkdtemp(prefix="opspace_outtest_"))
        self.inputs = os.path.join(self.tmp, "in")
        os.mkdir(self.inputs)

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def write(self, name, text, mode="w"):
        path = os.path.join(self.inputs, name)
        with open(path, mode) as f:
            f.write(text)
        return path

    def bench_file(self, duration=0.3, repeats=1, label="osc_plain", scenario=SCENARIO,
                   name="tiny", fname=None):
        """A bench of one scenario and one controller (0.3 s: 300 cycles)."""
        return self.write((fname or name) + ".yaml",
                          "bench: %s\nrepeats: %d\nscenarios: [%s]\ncontrollers:\n"
                          "  - label: %s\n    strategy: {name: osc_plain}\n"
                          "overrides: {duration_s: %s}\n"
                          % (name, repeats, json.dumps(scenario), label, duration))

    def bench(self, bench_file, out, cwd=None, jobs=1):
        return run(["bench", bench_file, "--out", out, "--jobs", str(jobs), "--no-report"],
                   cwd=cwd)

    def assert_ok(self, p):
        self.assertEqual(p.returncode, 0, f"failed:\n{p.stdout}\n{p.stderr}")

    def assert_refused(self, p, *words):
        """A non-zero exit with one line on stderr holding each word, before any run."""
        self.assertNotEqual(p.returncode, 0, p.stdout + p.stderr)
        lines = [l for l in p.stderr.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, p.stderr)
        for w in words:
            self.assertIn(w, lines[0])
        self.assertNotIn("runs done", p.stderr)
        self.assertEqual(bench_procs(self.tmp), [])

    def assert_only(self, *names):
        """The temp folder holds exactly these entries (nothing written next to them)."""
        self.assertEqual(sorted(os.listdir(self.tmp)), sorted(("in",) + names))


class Marker(OutputTest):
    """A bench replaces only what a bench wrote, and refuses every other non-empty folder."""

    def test_refuses_foreign_files(self):
        out = os.path.join(self.tmp, "X")
        for rel in ("a.txt", "sub/b.txt", ".hidden/h.txt", "figures/mine.png"):
            os.makedirs(os.path.dirname(os.path.join(out, rel)), exist_ok=True)
            with open(os.path.join(out, rel), "w") as f:
                f.write(rel)
        before = tree(out)
        self.assert_refused(self.bench(self.bench_file(), out), out, "no bench marker",
                            "expected an empty folder or one a bench wrote")
        self.assertEqual(tree(out), before)
        self.assert_only("X")

    def test_replaces_only_its_own(self):
        out = os.path.join(self.tmp, "X")
        self.assert_ok(self.bench(self.bench_file(), out))
        with open(os.path.join(out, MARKER), "rb") as f:
            marker = json.loads(f.read())
        listed = set(marker["files"])
        self.assertEqual(listed, set(tree(out)) - {MARKER})
        self.assertIn("runs/nonsingular/osc_plain/0/summary.json", listed)
        self.assertIn("summary.csv", listed)
        # A second bench (another label) replaces the first one's output whole.
        self.assert_ok(self.bench(self.bench_file(label="plain2"), out))
        self.assertTrue(os.path.isdir(os.path.join(out, "runs/nonsingular/plain2/0")))
        self.assertFalse(os.path.exists(os.path.join(out, "runs/nonsingular/osc_plain")))
        self.assert_only("X")

    def test_refuses_additions_to_a_bench_folder(self):
        out = os.path.join(self.tmp, "X")
        self.assert_ok(self.bench(self.bench_file(), out))
        # The first entry not in the marker is named (a new folder before what it holds).
        for extra, shown in (("runs/mine.txt", "runs/mine.txt"), ("notes/", "notes/"),
                             ("figures/mine.png", "figures/")):
            path = os.path.join(out, extra)
            os.makedirs(os.path.dirname(path) if not extra.endswith("/") else path,
                        exist_ok=True)
            if not extra.endswith("/"):
                with open(path, "w") as f:
                    f.write("mine")
            before = tree(out)
            self.assert_refused(self.bench(self.bench_file(), out), "'" + shown + "'",
                                "not in its marker")
            self.assertEqual(tree(out), before)
            (os.remove if not extra.endswith("/") else os.rmdir)(path.rstrip("/"))
            if extra == "figures/mine.png":
                os.rmdir(os.path.join(out, "figures"))
        self.assert_ok(self.bench(self.bench_file(), out))  # back to a bench's folder
        self.assert_only("X")

    def test_report_in_marker(self):
        """The report's files are written before the swap, so the marker lists them."""
        if subprocess.run(["/usr/bin/python3", "-c", "import matplotlib"]).returncode != 0:
            self.skipTest("no matplotlib for /usr/bin/python3: the report cannot run")
        out = os.path.join(self.tmp, "X")
        p = run(["bench", self.bench_file(), "--out", out, "--jobs", "1", "--no-snapshots"])
        self.assert_ok(p)
        self.assertIn("report: %s/report.md" % out, p.stdout)
        self.assertNotIn(".partial-", p.stdout)  # the report ran in the staging folder as "."
        with open(os.path.join(out, MARKER), "rb") as f:
            listed = set(json.loads(f.read())["files"])
        self.assertEqual(listed, set(tree(out)) - {MARKER})
        self.assertIn("report.md", listed)
        self.assertIn("figures/", listed)
        self.assertTrue(any(f.startswith("figures/") and f.endswith(".png") for f in listed))
        self.assert_only("X")

    def test_refuses_a_file(self):
        out = self.write("notafolder", "x")
        self.assert_refused(self.bench(self.bench_file(), out), "expected a folder")
        with open(out) as f:
            self.assertEqual(f.read(), "x")


class OutPaths(OutputTest):
    """`.`, `..`, a trailing slash and "" work or fail up front."""

    def test_dot_and_dotdot(self):
        cwd = os.path.join(self.tmp, "a", "b")
        os.makedirs(cwd)
        for out in (".", "..", "./", cwd):
            self.assert_refused(self.bench(self.bench_file(), out, cwd=cwd),
                                "does not hold the working directory")
            self.assertEqual(os.listdir(cwd), [])
            self.assertEqual(os.listdir(os.path.join(self.tmp, "a")), ["b"])
            self.assert_only("a")

    def test_trailing_slash(self):
        cwd = os.path.join(self.tmp, "w")
        os.mkdir(cwd)
        for _ in range(2):  # a new folder, then the bench's own
            p = self.bench(self.bench_file(), "T2/", cwd=cwd)
            self.assert_ok(p)
            self.assertIn("wrote T2/summary.csv", p.stdout)
            self.assertTrue(os.path.isfile(os.path.join(cwd, "T2", "summary.csv")))
            self.assertEqual(os.listdir(cwd), ["T2"])  # no staging folder left

    def test_empty_out(self):
        scen = self.write("s.yaml", "base: %s\n" % json.dumps(SCENARIO))
        cwd = os.path.join(self.tmp, "w")
        os.mkdir(cwd)
        for args in (["bench", self.bench_file(), "--out", ""], ["run", scen, "--out", ""],
                     ["snapshot", scen, "--at", "0", "--out", ""]):
            self.assert_refused(run(args, cwd=cwd), "option --out: expected a folder, got an "
                                "empty string")
            self.assertEqual(os.listdir(cwd), [], args)


class Names(OutputTest):
    """A scenario name, controller label or bench name must be a safe path component."""

    def test_escaping_scenario_name(self):
        scen = self.write("esc.yaml", "base: %s\nscenario: ../../../escaped_run\n"
                          % json.dumps(SCENARIO))
        cwd = os.path.join(self.tmp, "a", "b", "c")
        os.makedirs(cwd)
        for args in (["run", scen], ["validate", scen], ["snapshot", scen, "--at", "0"],
                     ["bench", self.bench_file(scenario=scen), "--no-report"]):
            p = run(args, cwd=cwd)
            self.assert_refused(p, "esc.yaml:2", "key 'scenario'", "expected a name of",
                                "got '../../../escaped_run'")
            self.assertEqual(os.listdir(cwd), [], args)
            self.assert_only("a")

    def test_newline_in_name_is_one_line(self):
        scen = self.write("nl.yaml", 'base: %s\nscenario: "a\\nb"\n' % json.dumps(SCENARIO))
        for args in (["snapshot", scen, "--at", "0", "--out", os.path.join(self.tmp, "o")],
                     ["run", scen, "--out", os.path.join(self.tmp, "o")]):
            self.assert_refused(run(args), "nl.yaml:2", "expected a name of")
        self.assert_only()

    def test_labels_and_bench_names(self):
        for kw, word in (({"label": "../up"}, "key 'controllers[0].label'"),
                         ({"label": ".hidden"}, "key 'controllers[0].label'"),
                         ({"label": "x" * 65}, "key 'controllers[0].label'"),
                         ({"name": "a/b", "fname": "ab"}, "key 'bench'")):
            out = os.path.join(self.tmp, "o")
            self.assert_refused(self.bench(self.bench_file(**kw), out), word,
                                "expected a name of")
            self.assert_only()


class Utf8(OutputTest):
    """Free text that is not UTF-8 still gives valid JSON (U+FFFD for each bad byte)."""

    # Ill-formed: a lone lead, continuation bytes, overlong, surrogate, above U+10FFFF, a
    # truncated 3-byte sequence; well-formed: 2-, 3- and 4-byte characters.
    TEXT = (b"caf\xe9 \xff\xfe \x80 \xc0\xaf \xed\xa0\x80 \xf4\x90\x80\x80 \xe2\x82 "
            b"ok \xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80")

    def test_bench_json(self):
        scen = self.write("latin1.yaml", b"base: " + json.dumps(SCENARIO).encode() +
                          b"\ndescription: " + self.TEXT + b"\n", "wb")
        out = os.path.join(self.tmp, "X")
        self.assert_ok(self.bench(self.bench_file(scenario=scen), out))
        for path in ("bench.json", MARKER, "runs/nonsingular/osc_plain/0/summary.json"):
            with open(os.path.join(out, path), "rb") as f:
                doc = json.loads(f.read().decode("utf-8"))  # strict: raises on a bad byte
        with open(os.path.join(out, "bench.json"), "rb") as f:
            doc = json.loads(f.read().decode("utf-8"))
        # The independent truth: Python's decoder, one U+FFFD per maximal ill-formed subpart.
        self.assertEqual(doc["scenarios"][0]["description"],
                         self.TEXT.decode("utf-8", errors="replace"))
        self.assertIn("\ufffd", doc["scenarios"][0]["description"])


class Signals(OutputTest):
    """SIGINT/SIGTERM: children stopped, staging removed, old results intact, signal re-raised.
    The parent's death: children end (PR_SET_PDEATHSIG), the next bench removes the stale
    staging folder; a locked one (a live bench's) stays."""

    def start_long_bench(self, out):
        # 4 runs of 20 s simulated, 2 at a time: still running when the signal comes.
        long_bench = self.bench_file(duration=20.0, repeats=4, name="long")
        p = subprocess.Popen([EXE, "bench", long_bench, "--out", out, "--jobs", "2",
                              "--no-report"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        staging = out + ".partial-%d" % p.pid
        deadline = time.monotonic() + 60
        while len(bench_procs(staging)) < 2 and p.poll() is None:
            self.assertLess(time.monotonic(), deadline, "the bench started no runs")
            time.sleep(0.02)
        self.assertIsNone(p.poll(), "the bench ended before the signal")
        return p, staging

    def interrupt(self, sig):
        out = os.path.join(self.tmp, "X")
        self.assert_ok(self.bench(self.bench_file(), out))
        before = tree(out)
        p, staging = self.start_long_bench(out)
        p.send_signal(sig)
        _, err = p.communicate(timeout=60)
        self.assertEqual(p.returncode, -sig, err)
        self.assertEqual(bench_procs(self.tmp), [])  # every child reaped before the bench ended
        self.assertFalse(os.path.exists(staging))
        self.assertEqual(tree(out), before)
        self.assert_only("X")

    def test_sigint(self):
        self.interrupt(signal.SIGINT)

    def test_sigterm(self):
        self.interrupt(signal.SIGTERM)

    def test_parent_death_and_stale_staging(self):
        out = os.path.join(self.tmp, "X")
        p, staging = self.start_long_bench(out)
        p.kill()  # SIGKILL: no clean-up by the bench
        p.communicate(timeout=60)
        deadline = time.monotonic() + 60
        while bench_procs(self.tmp):  # the children get SIGTERM from the kernel
            self.assertLess(time.monotonic(), deadline, "orphaned runs kept running")
            time.sleep(0.02)
        self.assertTrue(os.path.isdir(staging))  # stale: its lock is free
        locked = out + ".partial-1"  # as a live bench holds it
        os.makedirs(locked)
        unmarked = out + ".partial-2"  # no lock file: not a bench's staging folder
        os.makedirs(unmarked)
        with open(os.path.join(locked, ".lock"), "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            self.assert_ok(self.bench(self.bench_file(), out))
            self.assertFalse(os.path.exists(staging))
            self.assertTrue(os.path.isdir(locked))
            self.assertTrue(os.path.isdir(unmarked))
        self.assert_only("X", "X.partial-1", "X.partial-2")
        self.assertTrue(os.path.isfile(os.path.join(out, "summary.csv")))


if __name__ == "__main__":
    unittest.main()
