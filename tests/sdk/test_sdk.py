#!/usr/bin/python3
"""The plugin SDK end to end, run by CTest (tests/sdk/CMakeLists.txt), one class per test.

Install      `cmake --install` of this build into SDKTEST_ROOT/prefix; the layout, and that the
             installed opspace uses its own plugins and data, not the build or source tree nor
             the configured install prefix, also once the prefix is copied elsewhere.
Examples     examples/plugins built against the prefix as a separate CMake project; the
             INSTALLED opspace runs the example strategy by path, then both example plugins by
             OPSPACE_PLUGIN_PATH (summary.json names them), describes them, and benches them.
NewPlugin    `opspace new-plugin` strategy and potential skeletons, built and ctest-ed the same way.
DocWalkthrough  docs/writing-plugins.md's code blocks, as written: a strategy and a potential
             built, run, refused a bad parameter, and benched next to the bundled controllers.
DocReference writing-plugins.md's helper declarations against the installed headers;
             docs/robot-description.md against every key of the robot loader and the shipped file.
Fingerprint  a plugin built against edited SDK headers is refused at load, naming both
             fingerprints.
Mismatch     the package's checks: another compiler major version or Eigen version (a copy of
             the package with another record) stops find_package with both values named;
             another minor version warns; -mavx2 gives another ABI tag, refused at configure.

Environment: SDKTEST_CMAKE, SDKTEST_CTEST, SDKTEST_CXX (the build's compiler), SDKTEST_BUILD_DIR,
SDKTEST_SOURCE_DIR, SDKTEST_ROOT (a scratch folder of this test suite).
"""
import csv
import json
import os
import platform
import re
import shutil
import subprocess
import unittest

CMAKE = os.environ.get("SDKTEST_CMAKE", "cmake")
CTEST = os.environ.get("SDKTEST_CTEST", "ctest")
CXX = os.environ.get("SDKTEST_CXX", "c++")
BUILD = os.environ.get("SDKTEST_BUILD_DIR", "")
SOURCE = os.environ.get("SDKTEST_SOURCE_DIR", "")
ROOT = os.environ.get("SDKTEST_ROOT", "")
PREFIX = os.path.join(ROOT, "prefix")
OPSPACE = os.path.join(PREFIX, "bin", "opspace")
DATA = os.path.join(PREFIX, "share", "opspace")
INSTALLED_PLUGINS = os.path.join(PREFIX, "lib", "opspace", "plugins")


def env(**extra):
    """The environment without an OPSPACE_PLUGIN_PATH of the caller's, plus `extra`."""
    e = {k: v for k, v in os.environ.items() if k != "OPSPACE_PLUGIN_PATH"}
    e.update(extra)
    return e


def run(cmd, timeout=240, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout,
                          env=kw.pop("env", env()), **kw)


def search_path(plugins_stdout):
    """The folders of `opspace plugins`' "search path:" block."""
    block = plugins_stdout.split("search path:\n", 1)[1].split("plugins:\n", 1)[0]
    return [line.strip() for line in block.splitlines() if line.strip()]


def fresh(name):
    d = os.path.join(ROOT, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    return d


class SdkTest(unittest.TestCase):
    def ok(self, p, what):
        self.assertEqual(p.returncode, 0, f"{what} failed:\n{p.stdout}\n{p.stderr}")
        return p

    def configure(self, src, build, *args):
        return run([CMAKE, "-S", src, "-B", build, f"-DCMAKE_PREFIX_PATH={PREFIX}",
                    f"-DCMAKE_CXX_COMPILER={CXX}", *args])

    def build_project(self, src, build, *args):
        self.ok(self.configure(src, build, "-DOPSPACE_PLUGIN_WERROR=ON", *args),
                f"configure {src}")
        self.ok(run([CMAKE, "--build", build, "-j", "2"]), f"build {src}")

    def opspace_run(self, config, out, plugin_path=None):
        e = env(OPSPACE_PLUGIN_PATH=plugin_path) if plugin_path else env()
        self.ok(run([OPSPACE, "run", config, "--out", out, "--no-trace"], env=e),
                f"opspace run {config}")
        with open(os.path.join(out, "summary.json")) as f:
            return json.load(f)

    def assertPlugins(self, summary, expected):
        got = [(p["kind"], p["name"]) for p in summary["provenance"]["plugins"]]
        self.assertEqual(got, expected)


class Install(SdkTest):
    def test_install_layout_and_own_paths(self):
        self.assertTrue(os.path.isfile(os.path.join(BUILD, "CMakeCache.txt")), BUILD)
        shutil.rmtree(PREFIX, ignore_errors=True)
        self.ok(run([CMAKE, "--install", BUILD, "--prefix", PREFIX]),
                "cmake --install (needs the whole build: cmake --build build first)")
        for rel in ["bin/opspace", "lib/libopspace_math.so", "lib/libopspace_puma.so",
                    "lib/libopspace_plugin.so", "lib/libopspace_config.so",
                    "lib/opspace/plugins/opspace_osc_plain.so",
                    "lib/opspace/plugins/opspace_row_collapse.so",
                    "lib/opspace/modules/opspace_simbody_engine.so",
                    "lib/opspace/modules/opspace_mujoco_engine.so",
                    "lib/opspace/modules/opspace_simbody_viewer.so",
                    "lib/opspace/modules/opspace_sweep_merge.so",
                    "include/opspace/plugin/register.hpp", "include/opspace/math/osc.hpp",
                    "share/opspace/robots/puma560/puma560.yaml",
                    "share/opspace/configs/scenarios/nonsingular.yaml",
                    "share/opspace/configs/bench/paper.yaml",
                    "share/opspace/scripts/report.py", "share/doc/opspace/writing-plugins.md",
                    "lib/cmake/opspace/opspaceConfig.cmake",
                    "lib/cmake/opspace/opspaceConfigVersion.cmake",
                    "lib/cmake/opspace/opspaceTargets.cmake",
                    "lib/cmake/opspace/OpspacePlugin.cmake",
                    "lib/cmake/opspace/opspaceBuildInfo.cmake",
                    "lib/cmake/opspace/opspaceAbi.cmake"]:
            self.assertTrue(os.path.exists(os.path.join(PREFIX, rel)), rel)
        # The SDK is math, puma and plugin: nothing of the config layer is installed as headers.
        self.assertFalse(os.path.exists(os.path.join(PREFIX, "include/opspace/config")))
        with open(os.path.join(PREFIX, "lib/cmake/opspace/opspaceAbi.cmake")) as f:
            self.assertRegex(f.read(), r'OPSPACE_HOST_ABI_TAG "[^"]+/eigen-[0-9.]+/')

        # The installed program: its own plugin folder only, never the build's nor one fixed at
        # configure time (CMAKE_INSTALL_PREFIX, /usr/local by default).
        p = self.ok(run([OPSPACE, "plugins"]), "opspace plugins")
        self.assertEqual(search_path(p.stdout), [INSTALLED_PLUGINS], p.stdout)
        self.assertIn(os.path.join(INSTALLED_PLUGINS, "opspace_row_collapse.so"), p.stdout)
        self.assertNotIn("refused:", p.stdout)
        # Moved elsewhere as a whole, it searches relative to itself: the new place, not the old.
        moved = os.path.join(ROOT, "moved_prefix")
        shutil.rmtree(moved, ignore_errors=True)
        shutil.copytree(PREFIX, moved, symlinks=True)
        moved_plugins = os.path.join(moved, "lib", "opspace", "plugins")
        p = self.ok(run([os.path.join(moved, "bin", "opspace"), "plugins"]), "moved opspace plugins")
        self.assertEqual(search_path(p.stdout), [moved_plugins], p.stdout)
        self.assertIn(os.path.join(moved_plugins, "opspace_osc_plain.so"), p.stdout)
        p = self.ok(run([os.path.join(moved, "bin", "opspace"), "plugins", "--describe",
                         "osc_plain"]), "moved describe")
        self.assertIn("file: " + os.path.join(moved_plugins, "opspace_osc_plain.so"), p.stdout)
        # Its engine modules too (lib/opspace/modules beside the moved program): one cycle each.
        for engine in ["simbody", "mujoco"]:
            one = os.path.join(ROOT, f"one_{engine}.yaml")
            with open(one, "w") as f:
                f.write(f"base: {os.path.join(moved, 'share/opspace/configs/scenarios/nonsingular.yaml')}"
                        f"\nduration_s: 0.001\nplant: {{engine: {engine}}}\n")
            self.ok(run([os.path.join(moved, "bin", "opspace"), "run", one, "--out",
                         os.path.join(ROOT, f"one_{engine}"), "-q"]), f"moved run {engine}")
        shutil.rmtree(moved)
        # Its data: share/opspace, not the source tree.
        p = self.ok(run([OPSPACE, "bench", "--help"]), "opspace bench --help")
        self.assertIn(os.path.join(DATA, "configs/bench/paper.yaml"), p.stdout)
        p = self.ok(run([OPSPACE, "model", "--q", "0 -1.5708 1.5708 0 0.3 0", "--json"]),
                    "opspace model")
        self.assertEqual(json.loads(p.stdout)["robot"], "puma560")


class Examples(SdkTest):
    def test_examples_by_path_by_plugin_path_and_bench(self):
        work = fresh("examples")
        build = os.path.join(work, "build")
        self.build_project(os.path.join(SOURCE, "examples", "plugins"), build)
        plugins = os.path.join(build, "plugins")
        strategy_so = os.path.join(plugins, "opspace_task_priority.so")
        for so in [strategy_so, os.path.join(plugins, "opspace_manipulability.so")]:
            self.assertTrue(os.path.isfile(so), so)
        base = os.path.join(DATA, "configs", "scenarios", "nonsingular.yaml")

        # By path.
        by_path = os.path.join(work, "by_path.yaml")
        with open(by_path, "w") as f:
            f.write(f"base: {base}\nscenario: sdk_by_path\n"
                    f"strategy: {{name: {strategy_so}, params: {{ratio_on: 0.03}}}}\n"
                    "potentials: []\nduration_s: 0.2\n")
        s = self.opspace_run(by_path, os.path.join(work, "run_path"))
        self.assertEqual(s["flags"], ["goal_not_reached"], s)  # a 0.2 s cut of the path
        self.assertEqual(s["cycles"], 200)
        self.assertPlugins(s, [("strategy", "task_priority")])

        # By name, through OPSPACE_PLUGIN_PATH: the strategy and the potential.
        by_name = os.path.join(work, "by_name.yaml")
        with open(by_name, "w") as f:
            f.write(f"base: {base}\nscenario: sdk_by_name\nstrategy: {{name: task_priority}}\n"
                    "potentials: [{name: manipulability, params: {gain: 3.0}}]\n"
                    "duration_s: 0.2\n")
        s = self.opspace_run(by_name, os.path.join(work, "run_name"), plugin_path=plugins)
        self.assertEqual(s["flags"], ["goal_not_reached"], s)  # a 0.2 s cut of the path
        self.assertPlugins(s, [("strategy", "task_priority"), ("potential", "manipulability")])
        # Without the variable the name is not found, and the error says where it looked.
        p = run([OPSPACE, "run", by_name, "--out", os.path.join(work, "run_none")])
        self.assertNotEqual(p.returncode, 0)
        self.assertRegex(p.stderr, "plugin 'task_priority' not found in: " +
                         re.escape(INSTALLED_PLUGINS) + "$")

        p = self.ok(run([OPSPACE, "plugins", "--describe", "manipulability"],
                        env=env(OPSPACE_PLUGIN_PATH=plugins)), "describe")
        self.assertIn("potential manipulability 1.0.0", p.stdout)
        self.assertRegex(p.stdout, r"epsilon +double +0\.05")

        # A benchmark row: the example next to a bundled controller.
        bench = os.path.join(work, "bench.yaml")
        with open(bench, "w") as f:
            f.write(f"bench: sdk\nrepeats: 1\nseed: 1\nscenarios: [{base}]\ncontrollers:\n"
                    "  - {label: osc_plain, strategy: {name: osc_plain}}\n"
                    "  - label: task_priority_manip\n    strategy: {name: task_priority}\n"
                    "    potentials: [{name: manipulability}]\n"
                    "overrides: {duration_s: 0.2}\n")
        out = os.path.join(work, "bench")
        self.ok(run([OPSPACE, "bench", bench, "--out", out, "--jobs", "1", "--no-report"],
                    env=env(OPSPACE_PLUGIN_PATH=plugins)), "opspace bench")
        with open(os.path.join(out, "summary.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([(r["controller"], r["strategy"], r["status"]) for r in rows],
                         [("osc_plain", "osc_plain", "goal_not_reached"),
                          ("task_priority_manip", "task_priority", "goal_not_reached")])
        self.assertIn("manipulability", rows[1]["potentials"])


class NewPlugin(SdkTest):
    def check_skeleton(self, kind, name):
        work = fresh("new_plugin_" + kind)
        src = os.path.join(work, name)  # --out names the parent folder
        p = self.ok(run([OPSPACE, "new-plugin", "--kind", kind, name, "--out", work]),
                    "new-plugin")
        self.assertIn(f"-DCMAKE_PREFIX_PATH={PREFIX}", p.stdout)
        # The layout of every plugin: NAME.hpp, NAME.cpp, register.cpp, test_NAME.cpp.
        for rel in ["CMakeLists.txt", name + ".hpp", name + ".cpp", "register.cpp",
                    f"test_{name}.cpp", "README.md", "test/smoke.yaml.in"]:
            self.assertTrue(os.path.isfile(os.path.join(src, rel)), rel)
        with open(os.path.join(src, "register.cpp")) as f:
            self.assertIn(f'OPSPACE_REGISTER_{kind.upper()}(', f.read())
        with open(os.path.join(src, "CMakeLists.txt")) as f:
            self.assertIn(f"TESTS test_{name}.cpp", f.read())
        # Not over an existing folder, unless --force.
        p = run([OPSPACE, "new-plugin", "--kind", kind, name, "--out", work])
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("exists (--force overwrites)", p.stderr)
        build = os.path.join(src, "build")
        self.build_project(src, build)
        self.assertTrue(os.path.isfile(os.path.join(build, "plugins", f"opspace_{name}.so")))
        p = self.ok(run([CTEST, "--output-on-failure"], cwd=build), "the skeleton's ctest")
        self.assertTrue(os.path.isfile(os.path.join(build, f"test_{name}")))
        self.assertIn("SchemaAndDefaultsAreTheTable", p.stdout)  # the plugin's own test ran
        self.assertIn("100% tests passed, 0 tests failed out of 3", p.stdout)

    def test_strategy(self):
        self.check_skeleton("strategy", "my_strategy")

    def test_potential(self):
        self.check_skeleton("potential", "my_potential")

    def test_refuses_a_taken_or_bad_name(self):
        p = run([OPSPACE, "new-plugin", "osc_plain", "--out", os.path.join(ROOT, "taken")])
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("a plugin named 'osc_plain' exists already (" +
                      os.path.join(INSTALLED_PLUGINS, "opspace_osc_plain.so"), p.stderr)
        p = run([OPSPACE, "new-plugin", "My-Plugin"])
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("name 'My-Plugin'", p.stderr)


class DocWalkthrough(SdkTest):
    """docs/writing-plugins.md as a new user follows it: its code blocks, as written (paths of the
    example user replaced by this test's), build and reach a benchmark row."""

    def blocks(self):
        with open(os.path.join(SOURCE, "docs", "writing-plugins.md")) as f:
            return re.findall(r"```(\w+)\n(.*?)```", f.read(), re.S)

    def block(self, lang, marker):
        found = [text for l, text in self.blocks() if l == lang and marker in text]
        self.assertEqual(len(found), 1, f"one {lang} block with {marker!r} in the doc")
        return found[0]

    def test_strategy_and_potential_to_a_bench_row(self):
        work = fresh("doc")

        def paths(text):
            return (text.replace("/home/me/opspace", PREFIX)
                    .replace("/home/me/my_strategy", os.path.join(work, "my_strategy")))

        cmake = self.block("cmake", "opspace_add_plugin(my_strategy")
        for name, marker in [("my_strategy", "OPSPACE_REGISTER_STRATEGY(MyStrategy"),
                             ("my_potential", "OPSPACE_REGISTER_POTENTIAL(MyPotential")]:
            src = os.path.join(work, name)
            os.makedirs(src)
            with open(os.path.join(src, "CMakeLists.txt"), "w") as f:
                f.write(cmake.replace("my_strategy", name))
            with open(os.path.join(src, name + ".cpp"), "w") as f:
                f.write(self.block("cpp", marker))
            self.build_project(src, os.path.join(src, "build"))

        so = os.path.join(work, "my_strategy", "build", "plugins", "opspace_my_strategy.so")
        p = self.ok(run([OPSPACE, "plugins", "--describe", so]), "describe")
        self.assertRegex(p.stdout, r"damping_sq +double +0\.0001 +- +\[0, 1\]")

        run_yaml = os.path.join(work, "my_run.yaml")
        with open(run_yaml, "w") as f:
            f.write(paths(self.block("yaml", "# my_run.yaml")) + "duration_s: 0.2\n")
        s = self.opspace_run(run_yaml, os.path.join(work, "run"))
        self.assertEqual(s["flags"], ["goal_not_reached"], s)  # a 0.2 s cut of the path
        self.assertPlugins(s, [("strategy", "my_strategy")])
        with open(run_yaml) as f:
            bad = f.read().replace("damping_sq: 1.0e-3", "damping_sq: 2")
        with open(run_yaml, "w") as f:
            f.write(bad)
        p = run([OPSPACE, "run", run_yaml, "--out", os.path.join(work, "bad")])
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("my_run.yaml:6: key 'strategy.params.damping_sq': expected a number in "
                      "[0, 1], got '2'", p.stderr)

        bench = os.path.join(work, "my_bench.yaml")
        text = paths(self.block("yaml", "# my_bench.yaml"))
        text = text.replace("overrides:", "overrides:\n  duration_s: 0.2", 1)
        with open(bench, "w") as f:
            f.write(text)
        out = os.path.join(work, "results")
        self.ok(run([OPSPACE, "bench", bench, "--out", out, "--jobs", "2", "--no-report"],
                    cwd="/"), "opspace bench")
        with open(os.path.join(out, "summary.csv"), newline="") as f:
            rows = [(r["scenario"], r["controller"], r["status"]) for r in csv.DictReader(f)]
        self.assertEqual([r[:2] for r in rows],
                         [(sc, c) for sc in ["nonsingular", "wrist_feasible"]
                          for c in ["osc_plain", "my_strategy", "row_collapse_mine"]])
        for r in rows:
            self.assertIn(r[2], {"ok", "saturated", "singular", "goal_not_reached"}, r)


class DocReference(SdkTest):
    """The reference parts of the docs against what they describe: the helper declarations of
    writing-plugins.md against the INSTALLED headers (what a plugin author compiles against), and
    docs/robot-description.md against every key the robot loader reads and the shipped file has."""

    @staticmethod
    def flat(text):
        text = re.sub(r"//[^\n]*", "", text)
        return re.sub(r"\s+", " ", text).replace("( ", "(").replace(" )", ")")

    def test_helper_declarations_are_the_installed_headers(self):
        with open(os.path.join(SOURCE, "docs", "writing-plugins.md")) as f:
            blocks = [b for b in re.findall(r"```cpp\n(.*?)```", f.read(), re.S)
                      if "double smoothStep(" in b]
        self.assertEqual(len(blocks), 1, "one cpp block of helper declarations")
        headers = ""
        for d, _, files in os.walk(os.path.join(PREFIX, "include", "opspace")):
            for name in files:
                with open(os.path.join(d, name)) as f:
                    headers += f.read() + "\n"
        headers = self.flat(headers)
        decls = [d.strip() for d in self.flat(blocks[0]).split(";")]
        decls = [d for d in decls if d]
        self.assertGreaterEqual(len(decls), 20)
        for d in decls:
            self.assertIn(d + ";", headers, "not in the installed headers")
        for name in ["computeJacobianSigmaMin", "finishOscCycle", "addOscFallbackParams",
                     "oscFallbackFromParams", "smoothStep", "computeTaskInertia"]:
            self.assertTrue(any(name + "(" in d for d in decls), name)

    def test_robot_description_doc_has_every_key(self):
        with open(os.path.join(SOURCE, "docs", "robot-description.md")) as f:
            doc = f.read()
        with open(os.path.join(SOURCE, "core", "config", "src", "robot_file.cpp")) as f:
            src = f.read()
        keys = set()
        for group in re.findall(r"requireOnlyKeys\(\{(.*?)\}\)", src, re.S):
            keys.update(re.findall(r'"(\w+)"', group))
        with open(os.path.join(SOURCE, "robots", "puma560", "puma560.yaml")) as f:
            keys.update(re.findall(r"^\s*-?\s*(\w+):", f.read(), re.M))
            f.seek(0)
            keys.update(re.findall(r"[{,]\s*(\w+):", f.read()))
        keys -= {"qz", "qr", "qstretch"}  # pose names (values of poses_deg)
        self.assertGreaterEqual(len(keys), 20, keys)
        for k in sorted(keys):  # in a code span of the doc: `k`, `motor.k`, `{k: ...}`
            self.assertRegex(doc, r"`[^`\n]*\b" + k + r"\b", k)
        for cited in ["modified", "Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(q_i) Tz(d_i)", "erratum"]:
            self.assertIn(cited, doc.lower() if cited == "erratum" else doc)


class Fingerprint(SdkTest):
    """A plugin built against other SDK headers (the installed ones with one header edited, as a
    member added or reordered would be, same sizes and ABI tag) is refused at load by the
    installed opspace with one line naming the plugin, the fingerprint found and the expected."""

    def test_other_headers_are_refused_naming_both_fingerprints(self):
        fake = fresh("fingerprint_prefix")
        for d in ["bin", "lib", "share"]:
            os.symlink(os.path.join(PREFIX, d), os.path.join(fake, d))
        shutil.copytree(os.path.join(PREFIX, "include"), os.path.join(fake, "include"))
        with open(os.path.join(fake, "include", "opspace", "plugin", "strategy.hpp"), "a") as f:
            f.write("// edited after the host was built\n")
        src = fresh("fingerprint_src")
        shutil.copy(os.path.join(SOURCE, "examples", "plugins", "task_priority.cpp"), src)
        with open(os.path.join(src, "CMakeLists.txt"), "w") as f:
            f.write("cmake_minimum_required(VERSION 3.22)\nproject(f LANGUAGES CXX)\n"
                    "find_package(opspace REQUIRED)\n"
                    "opspace_add_plugin(task_priority SOURCES task_priority.cpp)\n")
        build = os.path.join(ROOT, "fingerprint_build")
        shutil.rmtree(build, ignore_errors=True)
        self.ok(run([CMAKE, "-S", src, "-B", build, f"-DCMAKE_PREFIX_PATH={fake}",
                     f"-DCMAKE_CXX_COMPILER={CXX}"]), "configure against the edited headers")
        self.ok(run([CMAKE, "--build", build, "-j", "2"]), "build against the edited headers")
        so = os.path.join(build, "plugins", "opspace_task_priority.so")
        p = run([OPSPACE, "plugins", "--describe", so])
        self.assertNotEqual(p.returncode, 0)
        lines = p.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, p.stderr)
        m = re.search(r"plugin 'task_priority' \(" + re.escape(so) + r"\): SDK fingerprint "
                      r"'(sdk-[0-9a-f]{16}/[^']+)', host expects '(sdk-[0-9a-f]{16}/[^']+)'",
                      lines[0])
        self.assertIsNotNone(m, lines[0])
        found, expected = m.groups()
        self.assertNotEqual(found.split("/")[0], expected.split("/")[0])  # the headers' hash
        self.assertEqual(found.split("/", 1)[1], expected.split("/", 1)[1])  # the rest agrees


class Mismatch(SdkTest):
    """Configure-time checks (nothing is built)."""

    def project(self):
        """A one-plugin project: the strategy skeleton source of examples/plugins."""
        src = fresh("mismatch_src")
        shutil.copy(os.path.join(SOURCE, "examples", "plugins", "task_priority.cpp"), src)
        with open(os.path.join(src, "CMakeLists.txt"), "w") as f:
            f.write("cmake_minimum_required(VERSION 3.22)\nproject(m LANGUAGES CXX)\n"
                    "find_package(opspace REQUIRED)\n"
                    "opspace_add_plugin(task_priority SOURCES task_priority.cpp)\n")
        return src

    def fake_prefix(self, name, key, value):
        """A prefix that is the installed one but for one recorded value of the package."""
        fake = fresh(name)
        for d in ["bin", "include", "share"]:
            os.symlink(os.path.join(PREFIX, d), os.path.join(fake, d))
        os.makedirs(os.path.join(fake, "lib", "cmake"))
        for f in os.listdir(os.path.join(PREFIX, "lib")):
            if f != "cmake":
                os.symlink(os.path.join(PREFIX, "lib", f), os.path.join(fake, "lib", f))
        pkg = os.path.join(fake, "lib", "cmake", "opspace")
        shutil.copytree(os.path.join(PREFIX, "lib", "cmake", "opspace"), pkg)
        info = os.path.join(pkg, "opspaceBuildInfo.cmake")
        with open(info) as f:
            text = f.read()
        m = re.search(rf'set\({key} "([^"]*)"\)', text)
        self.assertIsNotNone(m, key)
        with open(info, "w") as f:
            f.write(text.replace(m.group(0), f'set({key} "{value}")'))
        return fake, m.group(1)

    def configure_with(self, prefix, build, *args):
        shutil.rmtree(build, ignore_errors=True)  # no cached probe result from an older build
        return run([CMAKE, "-S", self.project(), "-B", build, f"-DCMAKE_PREFIX_PATH={prefix}",
                    f"-DCMAKE_CXX_COMPILER={CXX}", *args])

    @staticmethod
    def flat(p):
        return re.sub(r"\s+", " ", p.stdout + p.stderr)

    def test_other_compiler_major_version_is_not_found_naming_both(self):
        fake, real = self.fake_prefix("fake_major", "OPSPACE_HOST_CXX_COMPILER_VERSION", "1.0.0")
        p = self.configure_with(fake, os.path.join(ROOT, "mismatch_major"))
        self.assertNotEqual(p.returncode, 0)
        text = self.flat(p)
        self.assertIn("compiler mismatch: opspace was built with", text)
        self.assertIn(" 1.0.0 ", text)
        self.assertIn("this project uses ", text)
        self.assertIn(f" {real} ", text)

    def test_other_compiler_patch_version_warns_naming_both(self):
        with open(os.path.join(PREFIX, "lib/cmake/opspace/opspaceBuildInfo.cmake")) as f:
            real = re.search(r'OPSPACE_HOST_CXX_COMPILER_VERSION "([^"]+)"', f.read()).group(1)
        other = real.split(".")[0] + ".999.1"
        fake, _ = self.fake_prefix("fake_patch", "OPSPACE_HOST_CXX_COMPILER_VERSION", other)
        p = self.configure_with(fake, os.path.join(ROOT, "mismatch_patch"))
        self.ok(p, "configure with another patch version")
        text = self.flat(p)
        self.assertIn("compiler version differs: opspace was built with", text)
        self.assertIn(f" {other} ", text)
        self.assertIn(f" {real} ", text)

    def test_other_eigen_version_is_not_found_naming_both(self):
        fake, real = self.fake_prefix("fake_eigen", "OPSPACE_HOST_EIGEN_VERSION", "3.2.1")
        p = self.configure_with(fake, os.path.join(ROOT, "mismatch_eigen"))
        self.assertNotEqual(p.returncode, 0)
        text = self.flat(p)
        self.assertIn("Eigen mismatch: opspace was built with Eigen 3.2.1, this project finds "
                      f"Eigen {real}", text)

    @unittest.skipUnless(platform.machine() == "x86_64", "-mavx2 is an x86-64 flag")
    def test_flags_giving_another_abi_tag_stop_at_configure_naming_both(self):
        build = os.path.join(ROOT, "mismatch_avx2")
        shutil.rmtree(build, ignore_errors=True)
        p = self.configure_with(PREFIX, build, "-DCMAKE_CXX_FLAGS=-mavx2",
                                "-DCMAKE_BUILD_TYPE=Release")
        self.assertNotEqual(p.returncode, 0)
        text = self.flat(p)
        with open(os.path.join(PREFIX, "lib/cmake/opspace/opspaceAbi.cmake")) as f:
            host_tag = re.search(r'OPSPACE_HOST_ABI_TAG "([^"]+)"', f.read()).group(1)
        self.assertIn("would have ABI tag '", text)
        self.assertRegex(text, r"ABI tag '[^']*x86_64-avx2/align-32'")
        self.assertIn(f"the installed opspace host has '{host_tag}'", text)


if __name__ == "__main__":
    unittest.main()
