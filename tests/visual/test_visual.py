#!/usr/bin/python3
"""Tests of the viewer, run by CTest (tests/visual/CMakeLists.txt), one unittest class each:

  test_visual.py CLASS

Environment: OPSPACE_EXE (the opspace program), VISUALTEST_DIR (this folder). A class whose
tests need Xvfb exits 77 (CTest: skipped) when Xvfb is not installed, saying so.
"""
import csv
import json
import os
import re
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
import unittest

EXE = os.environ.get("OPSPACE_EXE", "")
HERE = os.environ.get("VISUALTEST_DIR", os.path.dirname(os.path.abspath(__file__)))
QZ = os.path.join(HERE, "qz.yaml")
ROBOT = os.path.join(HERE, "..", "..", "robots", "puma560", "puma560.yaml")
NO_XVFB = "Xvfb not found (./scripts/deps --visual installs it): test skipped"
# A rendered scene (sky, floor, arm) has a pixel standard deviation about 0.2; blank is 0.
MIN_STD = 0.05


def env_without_display(**extra):
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    env.update(extra)
    return env


def run(args, env=None, timeout=200):
    return subprocess.run([EXE] + args, capture_output=True, text=True, timeout=timeout,
                          env=env if env is not None else env_without_display())


def png_size(path):
    """(width, height) from the PNG's IHDR chunk; fails on anything that is not a PNG."""
    with open(path, "rb") as f:
        head = f.read(24)
    if len(head) < 24 or head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        raise AssertionError("%s is not a PNG file" % path)
    return struct.unpack(">II", head[16:24])


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def pixel_std(path):
    """Standard deviation of the pixel values, 0..1 (ImageMagick's identify)."""
    out = subprocess.run(["identify", "-format", "%[fx:standard_deviation]", path],
                         capture_output=True, text=True, timeout=60)
    if out.returncode != 0:
        raise AssertionError("identify failed on %s: %s" % (path, out.stderr))
    return float(out.stdout.strip())


class Xvfb:
    """An Xvfb of the test's own on a free display number (-displayfd)."""

    def __init__(self):
        r, w = os.pipe()
        self.proc = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", "1280x1024x24",
                                      "-nolisten", "tcp"], pass_fds=(w,),
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(w)
        num = b""
        deadline = time.time() + 20
        while not num.endswith(b"\n") and time.time() < deadline:
            chunk = os.read(r, 16)
            if not chunk:
                break
            num += chunk
        os.close(r)
        if not num.strip().isdigit():
            self.close()
            raise AssertionError("Xvfb did not start")
        self.display = ":" + num.strip().decode()

    def close(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.proc.kill()


class VisualTest(unittest.TestCase):
    needs_xvfb = False

    def setUp(self):
        self.assertTrue(EXE and os.access(EXE, os.X_OK), "OPSPACE_EXE not executable: %r" % EXE)
        if self.needs_xvfb and shutil.which("Xvfb") is None:
            self.skipTest(NO_XVFB)
        self.tmp = tempfile.mkdtemp(prefix="opspace_visualtest_")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def assertRendered(self, path, size):
        self.assertTrue(os.path.isfile(path), "no picture %s" % path)
        self.assertEqual(png_size(path), size)
        std = pixel_std(path)
        self.assertGreater(std, MIN_STD, "%s looks blank (pixel std %g)" % (path, std))


class SnapshotQz(VisualTest):
    """`opspace snapshot` renders the qz pose to a PNG of the requested size that is not blank,
    on an Xvfb of its own (DISPLAY unset, or --xvfb)."""
    needs_xvfb = True

    def test_qz_without_display(self):
        p = run(["snapshot", QZ, "--at", "0", "--out", self.tmp, "--size", "320x240"])
        self.assertEqual(p.returncode, 0, "snapshot failed:\n%s\n%s" % (p.stdout, p.stderr))
        path = os.path.join(self.tmp, "qz_t0.000.png")
        self.assertIn("wrote " + path, p.stdout)
        self.assertRendered(path, (320, 240))

    def test_xvfb_flag_ignores_display(self):
        # DISPLAY names no server: only an Xvfb of its own can work.
        p = run(["snapshot", QZ, "--at", "0.02,0", "--out", self.tmp, "--size", "400x300",
                 "--xvfb"], env=env_without_display(DISPLAY=":4242"))
        self.assertEqual(p.returncode, 0, "snapshot failed:\n%s\n%s" % (p.stdout, p.stderr))
        paths = [os.path.join(self.tmp, "qz_t%s.png" % t) for t in ("0.000", "0.020")]
        for path in paths:
            self.assertRendered(path, (400, 300))
        # Each picture is its own frame (its time is on it), not the window's previous content.
        self.assertNotEqual(read_bytes(paths[0]), read_bytes(paths[1]))


class SnapshotFrames(VisualTest):
    """`opspace run --snapshot-frames` records the start and (qz starts wrist-singular) the
    middle of the run, deterministically; `opspace snapshot --frames` draws them, from a file or
    from file names on stdin; a broken frames file is one line naming file, line and key."""
    needs_xvfb = True

    def record(self, name):
        out = os.path.join(self.tmp, name)
        p = run(["run", QZ, "--out", out, "--snapshot-frames", "--quiet"])
        self.assertEqual(p.returncode, 0, p.stderr)
        return os.path.join(out, "snapshot_frames.json")

    def test_recorded_and_drawn(self):
        a, b = self.record("a"), self.record("b")
        self.assertEqual(read_bytes(a), read_bytes(b))
        with open(a) as f:
            frames = json.load(f)
        self.assertEqual(frames["scenario"], "qz")
        self.assertEqual([fr["at"] for fr in frames["frames"]], [0, 0.025])
        pics = os.path.join(self.tmp, "pics")
        p = run(["snapshot", "--frames", a, "--out", pics, "--size", "320x240"])
        self.assertEqual(p.returncode, 0, "snapshot failed:\n%s\n%s" % (p.stdout, p.stderr))
        for t in ("0.000", "0.025"):
            self.assertRendered(os.path.join(pics, "qz_t%s.png" % t), (320, 240))

    def test_stdin_and_bad_file(self):
        good = self.record("a")
        bad = os.path.join(self.tmp, "bad.json")
        with open(good) as f:
            text = f.read()
        with open(bad, "w") as f:
            f.write(text.replace('"q":[', '"q":[9,', 1))
        pics = os.path.join(self.tmp, "pics")
        p = subprocess.run([EXE, "snapshot", "--frames", "-", "--out", pics, "--size", "320x240"],
                           input=bad + "\n" + good + "\n", capture_output=True, text=True,
                           timeout=200, env=env_without_display())
        self.assertNotEqual(p.returncode, 0, p.stdout + p.stderr)
        errors = [ln for ln in p.stderr.splitlines() if bad in ln]
        self.assertEqual(len(errors), 1, p.stderr)
        self.assertIn("key 'frames[0].q'", errors[0])
        self.assertIn("expected", errors[0])
        for t in ("0.000", "0.025"):  # the good file after the bad one is drawn all the same
            self.assertRendered(os.path.join(pics, "qz_t%s.png" % t), (320, 240))


class VisualizeNoDisplay(VisualTest):
    """`opspace run --visualize` without a display says why in one line, runs, and exits 0."""

    def check(self, env, why):
        out = os.path.join(self.tmp, "run")
        p = run(["run", QZ, "--out", out, "--visualize"], env=env)
        self.assertEqual(p.returncode, 0, "run failed:\n%s\n%s" % (p.stdout, p.stderr))
        lines = [ln for ln in p.stderr.splitlines() if "--visualize" in ln]
        self.assertEqual(len(lines), 1, p.stderr)
        self.assertIn(why, lines[0])
        self.assertIn("running without the visualizer", lines[0])
        self.assertTrue(os.path.isfile(os.path.join(out, "summary.json")))
        self.assertIn("qz: status", p.stdout)

    def test_display_unset(self):
        self.check(env_without_display(), "no display (DISPLAY is not set)")

    def test_display_without_server(self):
        self.check(env_without_display(DISPLAY=":4242"), "no X server answers on DISPLAY=:4242")


class VisualizeXvfb(VisualTest):
    """With a display, --visualize draws the run (no 'running without' line), exits 0, and
    the run's summary is the same as without the visualizer."""
    needs_xvfb = True

    def test_live(self):
        x = Xvfb()
        try:
            env = env_without_display(DISPLAY=x.display)
            d1, d2 = os.path.join(self.tmp, "viz"), os.path.join(self.tmp, "plain")
            p = run(["run", QZ, "--out", d1, "--visualize", "--rate", "4"], env=env)
            self.assertEqual(p.returncode, 0, "run failed:\n%s\n%s" % (p.stdout, p.stderr))
            self.assertNotIn("running without", p.stderr)
            self.assertNotIn("stopped drawing", p.stderr)
            p2 = run(["run", QZ, "--out", d2], env=env)
            self.assertEqual(p2.returncode, 0, p2.stderr)
            with open(os.path.join(d1, "summary.json")) as a, open(os.path.join(d2, "summary.json")) as b:
                self.assertEqual(a.read(), b.read())
        finally:
            x.close()


class VisualKeys(VisualTest):
    """The optional `visual:` block of a robot description is checked with file, line and key."""

    def model(self, text):
        path = os.path.join(self.tmp, "robot.yaml")
        with open(path, "w") as f:
            f.write(text)
        p = run(["model", "--robot", path, "--q", "0 0 0 0 0 0"])
        return path, p

    def robot_with(self, visual_line):
        with open(ROBOT) as f:
            text = f.read()
        self.assertIn("\nvisual: ", text)
        text = re.sub(r"\nvisual: [^\n]*", "\n" + visual_line, text)
        line = text[:text.index(visual_line)].count("\n") + 1
        return text, line

    def test_shipped_description_has_a_pedestal(self):
        path, p = self.model(open(ROBOT).read())
        self.assertEqual(p.returncode, 0, p.stderr)

    def test_negative_height(self):
        text, line = self.robot_with("visual: {pedestal_height_m: -1}")
        path, p = self.model(text)
        self.assertEqual(p.returncode, 2, p.stdout + p.stderr)
        self.assertIn("%s:%d: key 'visual.pedestal_height_m': expected a number in [0, 100]"
                      % (path, line), p.stderr)

    def test_unknown_key(self):
        text, line = self.robot_with("visual: {colour: red}")
        path, p = self.model(text)
        self.assertEqual(p.returncode, 2, p.stdout + p.stderr)
        self.assertIn("%s:%d: key 'visual.colour': unknown key, expected one of: pedestal_height_m"
                      % (path, line), p.stderr)

    def test_optional(self):
        text, _ = self.robot_with("")
        _, p = self.model(text)
        self.assertEqual(p.returncode, 0, p.stderr)


class SnapshotToolsMissing(VisualTest):
    """Without the tools (an empty PATH), snapshot fails saying what is missing, and an explicit
    bench --snapshots refuses before running anything."""

    def test_snapshot(self):
        p = run(["snapshot", QZ, "--at", "0", "--out", self.tmp],
                env=env_without_display(PATH="/nonexistent"))
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("not installed", p.stderr)
        self.assertFalse(os.listdir(self.tmp))

    def test_bench_explicit(self):
        out = os.path.join(self.tmp, "b")
        p = run(["bench", os.path.join(HERE, "bench.yaml"), "--out", out, "--snapshots"],
                env=env_without_display(PATH="/nonexistent"))
        self.assertEqual(p.returncode, 2, p.stdout + p.stderr)
        self.assertIn("--snapshots: ", p.stderr)
        self.assertFalse(os.path.exists(out))


class BenchSnapshots(VisualTest):
    """`opspace bench` renders each scenario's start and first host-singular moment into
    OUT/figures, and report.md shows them."""
    needs_xvfb = True

    def test_bench(self):
        out = os.path.join(self.tmp, "b")
        p = run(["bench", os.path.join(HERE, "bench.yaml"), "--out", out, "--jobs", "2"])
        self.assertEqual(p.returncode, 0, "bench failed:\n%s\n%s" % (p.stdout, p.stderr))
        # One line with the count and what the pictures cost beside the runs and after them.
        self.assertRegex(p.stdout, r"snapshots: 2 picture\(s\) in .*; drawn beside the runs "
                                   r"\([0-9.]+ s\), [0-9.]+ s after them, [0-9.]+ s CPU")
        # Only the picture run recorded frames, and the marker lists its file.
        runs = os.path.join(out, "runs", "wrist_feasible")
        self.assertTrue(os.path.isfile(os.path.join(runs, "row_collapse", "0", "snapshot_frames.json")))
        self.assertFalse(os.path.exists(os.path.join(runs, "osc_plain", "0", "snapshot_frames.json")))
        with open(os.path.join(out, ".opspace-bench.json")) as f:
            self.assertIn("runs/wrist_feasible/row_collapse/0/snapshot_frames.json", f.read())
        # The singular moment: the first host_singular row of the scenario's own controller.
        with open(os.path.join(out, "runs", "wrist_feasible", "row_collapse", "0", "trace.csv")) as f:
            rows = list(csv.DictReader(f))
        t_sing = next(float(r["t"]) for r in rows if r["host_singular"] == "1")
        self.assertGreater(t_sing, 0.0)
        figs = os.path.join(out, "figures")
        names = ["wrist_feasible_t0.000.png", "wrist_feasible_t%.3f.png" % t_sing]
        with open(os.path.join(out, "report.md")) as f:
            report = f.read()
        for n in names:
            self.assertRendered(os.path.join(figs, n), (640, 480))
            self.assertIn("![%s](figures/%s)" % (n[:-4], n), report)
        self.assertNotEqual(read_bytes(os.path.join(figs, names[0])),
                            read_bytes(os.path.join(figs, names[1])))


def children_of(pid):
    """The pids whose parent is pid (from /proc)."""
    out = []
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % d) as f:
                stat = f.read()
        except OSError:
            continue
        if int(stat[stat.rindex(")") + 2:].split()[1]) == pid:
            out.append(int(d))
    return out


def comm(pid):
    """The program name of pid (15 characters, as the kernel keeps it), or "" once it is gone."""
    try:
        with open("/proc/%d/comm" % pid) as f:
            return f.read().strip()
    except OSError:
        return ""


def alive(pid):
    """True while pid runs (a zombie, reaped by nobody yet, counts as gone)."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            stat = f.read()
    except OSError:
        return False
    return stat[stat.rindex(")") + 2] != "Z"


class BenchPicturesSignal(VisualTest):
    """SIGTERM while the bench's drawing process lives: the bench ends by the signal, and the
    drawing process, its Xvfb and its visualizer are gone with the staging folder. The signal
    comes once the visualizer runs: Simbody starts it without a parent-death signal, so only
    bin/simbody-visualizer_d (sim/viewer/src/visualizer_launcher.cpp) makes it end."""
    needs_xvfb = True

    def test_sigterm(self):
        bench = os.path.join(self.tmp, "long.yaml")
        with open(os.path.join(HERE, "bench.yaml")) as f:
            text = f.read()
        scen = os.path.abspath(os.path.join(HERE, "..", "..", "configs", "scenarios"))
        with open(bench, "w") as f:
            f.write(text.replace("../../configs/scenarios", scen)
                    .replace("duration_s: 2.0", "duration_s: 8.0"))
        out = os.path.join(self.tmp, "X")
        p = subprocess.Popen([EXE, "bench", bench, "--out", out, "--jobs", "1", "--snapshots"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             env=env_without_display())
        staging = out + ".partial-%d" % p.pid
        drawer, helpers = None, []
        deadline = time.monotonic() + 120
        while p.poll() is None and time.monotonic() < deadline:
            drawer = next((c for c in children_of(p.pid)
                           if b"--frames" in open("/proc/%d/cmdline" % c, "rb").read()), None)
            helpers = children_of(drawer) if drawer else []
            if any(comm(h).startswith("simbody-visuali") for h in helpers):  # and its Xvfb
                break
            time.sleep(0.05)
        self.assertTrue(helpers, "no drawing process with a visualizer came up")
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=60)
        self.assertEqual(p.returncode, -signal.SIGTERM, err)
        self.assertFalse(os.path.exists(staging))
        self.assertFalse(os.path.exists(out))
        deadline = time.monotonic() + 20
        while any(alive(x) for x in [drawer] + helpers):
            self.assertLess(time.monotonic(), deadline, "the drawing process or its Xvfb lives on")
            time.sleep(0.05)


class VisualizerLauncher(unittest.TestCase):
    """bin/simbody-visualizer_d ends the program it becomes when its parent ends, SIGKILL
    included (PR_SET_PDEATHSIG outlives exec). It becomes `sleep 60` here
    (OPSPACE_VISUALIZER_PROGRAM), which nothing else would end; no display needed."""

    def test_parent_death_ends_the_program(self):
        launcher = os.path.join(os.path.dirname(EXE), "simbody-visualizer_d")
        self.assertTrue(os.access(launcher, os.X_OK), launcher)
        self.assertFalse(os.path.islink(launcher), "a link to the real program, not the launcher")
        env = dict(os.environ, OPSPACE_VISUALIZER_PROGRAM=shutil.which("sleep"))
        parent = subprocess.Popen(["/bin/sh", "-c", '"$0" 60 & echo $!; wait', launcher],
                                  stdout=subprocess.PIPE, text=True, env=env)
        pid = int(parent.stdout.readline())
        deadline = time.monotonic() + 20
        while comm(pid) != "sleep":  # the launcher has become the program
            self.assertLess(time.monotonic(), deadline, "the launcher did not exec its program")
            time.sleep(0.02)
        parent.kill()
        parent.wait()
        parent.stdout.close()
        deadline = time.monotonic() + 20
        while alive(pid):
            self.assertLess(time.monotonic(), deadline, "the program outlived its parent")
            time.sleep(0.02)


def main():
    if len(sys.argv) != 2:
        sys.stderr.write("usage: test_visual.py CLASS\n")
        return 2
    suite = unittest.defaultTestLoader.loadTestsFromName(sys.argv[1], sys.modules[__name__])
    result = unittest.TextTestRunner(verbosity=2).run(suite)
    if not result.wasSuccessful():
        return 1
    if result.skipped and len(result.skipped) == result.testsRun:
        print("skipped: %s" % result.skipped[0][1])
        return 77
    return 0


if __name__ == "__main__":
    sys.exit(main())
