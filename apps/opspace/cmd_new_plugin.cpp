// `opspace new-plugin [--kind strategy|potential] NAME [--out DIR] [--force]`: writes a buildable
// plugin folder DIR/NAME/ (CMakeLists.txt on find_package(opspace), NAME.cpp, README.md and a
// CTest smoke test) outside the opspace source tree (docs/writing-plugins.md). DIR is the parent,
// the working directory by default: --out . and no --out write the same ./NAME/.
#include <cctype>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include <unistd.h>

#include "commands.hpp"
#include "opspace/error.hpp"
#include "opspace/plugin/host.hpp"

namespace opspace::cli {

namespace {

namespace fs = std::filesystem;

struct NewPluginOptions {
  std::string kind = "strategy";
  std::string name;
  std::string out;
  bool force = false;
};

const char* const kCMakeLists = R"tpl(# @NAME@: an opspace @KIND@ plugin, built against the installed opspace package.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<opspace prefix>
#   cmake --build build
#   (cd build && ctest --output-on-failure)
cmake_minimum_required(VERSION 3.22)
project(@NAME@ LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)  # as the opspace host
endif()

find_package(opspace 0.1 REQUIRED)

# build/plugins/opspace_@NAME@.so: hidden visibility, the host's compiler checks and flags.
opspace_add_plugin(@NAME@ SOURCES @NAME@.cpp)

# Tests: the host loads the library and prints its schema; then 0.2 s of the installed
# nonsingular scenario with the plugin (test/smoke.yaml.in), found through OPSPACE_PLUGIN_PATH.
enable_testing()
configure_file(test/smoke.yaml.in ${CMAKE_CURRENT_BINARY_DIR}/smoke.yaml @ONLY)
add_test(NAME @NAME@_describe
         COMMAND opspace::opspace plugins --describe $<TARGET_FILE:opspace_@NAME@>)
set_tests_properties(@NAME@_describe PROPERTIES PASS_REGULAR_EXPRESSION "@KIND@ @NAME@ ")
add_test(NAME @NAME@_run
         COMMAND opspace::opspace run ${CMAKE_CURRENT_BINARY_DIR}/smoke.yaml
                 --out ${CMAKE_CURRENT_BINARY_DIR}/smoke --no-trace)
set_tests_properties(@NAME@_run PROPERTIES
  ENVIRONMENT "OPSPACE_PLUGIN_PATH=$<TARGET_FILE_DIR:opspace_@NAME@>"
  FAIL_REGULAR_EXPRESSION "status (failed|diverged)")
)tpl";

const char* const kStrategySource = R"tpl(// @NAME@: TODO say what this strategy does and write its equations here.
// Written by `opspace new-plugin --kind strategy @NAME@`. It starts as plain operational space
// control of the wrist centre, Gamma = J^T Lambda (F* - J'q') + b + g + N^T Gamma0; symbols and
// frames: docs/notation.md, lifecycle rules: docs/writing-plugins.md.
#include "opspace/osc.hpp"
#include "opspace/plugin/register.hpp"

namespace {

class @CLASS@ final : public opspace::Strategy {
 public:
  // What a scenario may set under `strategy: {name: @NAME@, params: {...}}`. The host checks
  // every key, type and range against it before the run; `opspace plugins --describe` prints it.
  static opspace::ParamSchema schema() {
    opspace::ParamSchema s;
    s.addDouble("rcond_min", 1e-12, "", 0.0, 1e-2,
                "Reciprocal condition of J A^-1 J^T below which the torque falls back to "
                "b + g - A kd q'");
    s.addDouble("fallback_kd", 20.0, "1/s", 0.0, 1e3,
                "Joint damping of the fallback torque when the solve is singular");
    return s;
  }

  // Once, before the run: read the parameters, size workspaces. The only place that may
  // allocate (or throw opspace::ConfigError for a bad combination of parameters).
  void configure(const opspace::Params& p, const opspace::Model& /*model*/) override {
    rcond_min_ = p.getDouble("rcond_min");
    fallback_kd_ = p.getDouble("fallback_kd");
    ws_.resize(6);
  }

  // Before the run starts: forget what earlier cycles left (filters, hysteresis, counters).
  void reset() override {}

  // Every control cycle, first, before the host evaluates the desired motion: update what this
  // strategy keeps from the measured state (a detector, the active set, blend weights) and set
  // decision.reanchor on the cycle a task row it had removed starts to regain weight; the host
  // then restarts the reference at the measured pose and twist before compute (the paper's
  // Section 8). No allocation, no exception. This one removes nothing, so it never re-anchors.
  void decide(const opspace::DecisionInput& /*in*/,
              opspace::StrategyDecision& /*decision*/) override {}

  // Every control cycle, after decide: no allocation, no exception, no I/O. Write out.tau (N m,
  // before the host's saturation) and the diagnostics the host records (mode, status, ...).
  void compute(const opspace::StrategyInput& in, opspace::StrategyOutput& out) override {
    const opspace::Vec6 f_star = opspace::computeTaskAccel(in.gains, in.data, in.desired);
    ws_.J = in.data.J_0;  // 6x6 Jacobian of the wrist centre in {0}, rows vx vy vz wx wy wz
    ws_.F_star = f_star;
    ws_.Jdot_qdot = in.data.Jdot_qdot_0;
    out.mode = "osc";
    out.status = opspace::computeTaskInertia(in.data, ws_, 0.0, rcond_min_);
    if (out.status != opspace::SolveStatus::kOk) {  // Lambda^-1 cannot be factored: hold
      out.mode = "singular_hold";
      out.tau = opspace::computeSafeHoldTorque(in.data, fallback_kd_);
      return;
    }
    const opspace::Vec6 gamma0 = opspace::computePotentialsTorque(in, f_star, out.singular);
    out.tau = opspace::computeOscTorque(in.data, ws_, gamma0, in.compensation);
  }

 private:
  opspace::OscWorkspace ws_;  // fixed maximum sizes: resized once, never allocates
  double rcond_min_ = 1e-12;
  double fallback_kd_ = 20.0;
};

}  // namespace

// The one registration line: class, name (= the file name opspace_@NAME@.so), version, description.
OPSPACE_REGISTER_STRATEGY(@CLASS@, "@NAME@", "0.1.0", "TODO: what @NAME@ does")
)tpl";

const char* const kPotentialSource = R"tpl(// @NAME@: TODO say what this potential does and write its equations here.
// Written by `opspace new-plugin --kind potential @NAME@`. It starts as joint damping,
// Gamma0 = -kv q'; the strategy projects Gamma0 through the null space of its task (N^T), so it
// only moves the arm where the strategy leaves freedom. Symbols and frames: docs/notation.md,
// lifecycle rules: docs/writing-plugins.md.
#include "opspace/plugin/register.hpp"

namespace {

class @CLASS@ final : public opspace::NullSpacePotential {
 public:
  // What a scenario may set under `potentials: [{name: @NAME@, params: {...}}]`. The host checks
  // every key, type and range against it before the run; `opspace plugins --describe` prints it.
  static opspace::ParamSchema schema() {
    opspace::ParamSchema s;
    s.addDouble("kv", 1.0, "N m s/rad", 0.0, 1e3, "Joint damping");
    return s;
  }

  // Once, before the run: read the parameters, size workspaces. The only place that may
  // allocate (or throw opspace::ConfigError for a bad combination of parameters).
  void configure(const opspace::Params& p, const opspace::Model& /*model*/) override {
    kv_ = p.getDouble("kv");
  }

  // Before the run starts: forget what earlier cycles left.
  void reset() override {}

  // Every control cycle: no allocation, no exception, no I/O. Gamma0 (N m) must be finite and
  // continuous in the state (blend any activation in and out).
  void compute(const opspace::PotentialInput& in, opspace::Vec6& gamma0) override {
    gamma0 = -kv_ * in.data.qd;
  }

 private:
  double kv_ = 1.0;
};

}  // namespace

// The one registration line: class, name (= the file name opspace_@NAME@.so), version, description.
OPSPACE_REGISTER_POTENTIAL(@CLASS@, "@NAME@", "0.1.0", "TODO: what @NAME@ does")
)tpl";

const char* const kStrategySmoke = R"tpl(# Configured by CMakeLists.txt: 0.2 s of the installed nonsingular scenario under @NAME@,
# found through OPSPACE_PLUGIN_PATH (the test sets it to this build's plugin folder).
base: @OPSPACE_DATA_DIR@/configs/scenarios/nonsingular.yaml
scenario: @NAME@_smoke
strategy: {name: @NAME@}
potentials: []
duration_s: 0.2
)tpl";

const char* const kPotentialSmoke = R"tpl(# Configured by CMakeLists.txt: 0.2 s of the installed nonsingular scenario with @NAME@ under
# plain OSC, found through OPSPACE_PLUGIN_PATH (the test sets it to this build's plugin folder).
# A full-rank 6-row task leaves no null space: try row_collapse on a singular scenario to see it.
base: @OPSPACE_DATA_DIR@/configs/scenarios/nonsingular.yaml
scenario: @NAME@_smoke
strategy: {name: osc_plain}
potentials: [{name: @NAME@}]
duration_s: 0.2
)tpl";

const char* const kReadme = R"tpl(# @NAME@

An opspace @KIND@ plugin, written by `opspace new-plugin --kind @KIND@ @NAME@`.
The walk-through of the interface, the lifecycle rules and the frame notation is
docs/writing-plugins.md (installed as share/doc/opspace/writing-plugins.md).

| file | holds |
|---|---|
| `@NAME@.cpp` | the class, its parameter schema and the registration line |
| `CMakeLists.txt` | `find_package(opspace)`, `opspace_add_plugin(@NAME@ ...)` and two tests |
| `test/smoke.yaml.in` | 0.2 s of the installed nonsingular scenario with the plugin |

## Build and test

```sh
cmake -S . -B build -DCMAKE_PREFIX_PATH=@PREFIX@
cmake --build build
(cd build && ctest --output-on-failure)
```

`build/plugins/opspace_@NAME@.so` is the plugin. `opspace plugins --describe
build/plugins/opspace_@NAME@.so` prints its schema.

## Use it

In a scenario, say `my_run.yaml` in this folder, by path or, with
`OPSPACE_PLUGIN_PATH=$PWD/build/plugins` (or `plugin_dirs: [build/plugins]`), by name. Every
path in a scenario, the plugin's in `name:` included, is relative to the scenario file, not to
the working directory:

```yaml
base: @DATA@/configs/scenarios/wrist_feasible.yaml
@USE@
```

In a bench file (the format of configs/bench/paper.yaml), a controller entry (paths in it are
relative to the bench file):

```yaml
@BENCH@
```

then `OPSPACE_PLUGIN_PATH=$PWD/build/plugins opspace bench my_bench.yaml --out results/mine`.
)tpl";

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
  return s;
}

/// my_strategy -> MyStrategy.
std::string className(const std::string& name) {
  std::string c;
  bool up = true;
  for (const char ch : name) {
    if (ch == '_') {
      up = true;
      continue;
    }
    c += up ? static_cast<char>(std::toupper(static_cast<unsigned char>(ch))) : ch;
    up = false;
  }
  return c;
}

/// The prefix of an installed opspace (the folder holding bin/ and lib/cmake/opspace), or "".
std::string installPrefix() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  buf[n] = '\0';
  const fs::path prefix = fs::path(buf).parent_path().parent_path();
  std::error_code ec;
  if (fs::exists(prefix / "lib" / "cmake" / "opspace" / "opspaceConfig.cmake", ec))
    return prefix.lexically_normal().string();
  return "";
}

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << text;
  f.close();
  if (!f) throw ConfigError("cannot write " + path.string());
}

void runNewPlugin(const NewPluginOptions& o) {
  if (!std::regex_match(o.name, std::regex("[a-z][a-z0-9_]*")))
    throw ConfigError("new-plugin: name '" + o.name +
                      "': expected lower-case letters, digits and '_', starting with a letter");
  const bool strategy = o.kind == "strategy";
  // The host finds plugins by file name, first folder first: the same name as one it already
  // finds would shadow it, or be shadowed.
  const PluginHost host;
  for (const auto& dir : host.searchPath()) {
    std::error_code ec;
    const fs::path f = fs::path(dir) / ("opspace_" + o.name + ".so");
    if (fs::exists(f, ec))
      throw ConfigError("new-plugin: a plugin named '" + o.name + "' exists already (" +
                        f.string() + "); choose another name");
  }
  const fs::path dir = o.out.empty() ? fs::path(o.name) : fs::path(o.out) / o.name;
  const std::vector<fs::path> files{dir / "CMakeLists.txt", dir / (o.name + ".cpp"),
                                    dir / "README.md", dir / "test" / "smoke.yaml.in"};
  std::error_code ec;
  if (!o.force)
    for (const auto& f : files)
      if (fs::exists(f, ec))
        throw ConfigError("new-plugin: " + f.string() + " exists (--force overwrites)");
  fs::create_directories(dir / "test", ec);
  if (ec) throw ConfigError("new-plugin: cannot create " + (dir / "test").string() + ": " + ec.message());

  const std::string prefix = installPrefix();
  const std::string prefix_text = prefix.empty() ? "<opspace prefix>" : prefix;
  const std::string data = prefix.empty() ? "<opspace prefix>/share/opspace" : prefix + "/share/opspace";
  const std::string use =
      strategy ? "strategy: {name: @NAME@}        # or {name: build/plugins/opspace_@NAME@.so}"
               : "strategy: {name: row_collapse}\npotentials: [{name: @NAME@}]";
  const std::string bench =
      strategy ? "  - label: @NAME@\n    description: TODO\n    strategy: {name: @NAME@}"
               : "  - label: row_collapse_@NAME@\n    description: TODO\n"
                 "    strategy: {name: row_collapse}\n    potentials: [{name: @NAME@}]";
  auto fill = [&](std::string text) {
    text = replaceAll(text, "@USE@", use);
    text = replaceAll(text, "@BENCH@", bench);
    text = replaceAll(text, "@PREFIX@", prefix_text);
    text = replaceAll(text, "@DATA@", data);
    text = replaceAll(text, "@KIND@", o.kind);
    text = replaceAll(text, "@CLASS@", className(o.name));
    return replaceAll(text, "@NAME@", o.name);
  };
  writeFile(files[0], fill(kCMakeLists));
  writeFile(files[1], fill(strategy ? kStrategySource : kPotentialSource));
  writeFile(files[2], fill(kReadme));
  writeFile(files[3], fill(strategy ? kStrategySmoke : kPotentialSmoke));

  const std::string d = dir.string();
  std::printf("wrote %s/: CMakeLists.txt, %s.cpp, README.md, test/smoke.yaml.in\n", d.c_str(),
              o.name.c_str());
  std::printf("build and test it:\n  cmake -S %s -B %s/build -DCMAKE_PREFIX_PATH=%s\n"
              "  cmake --build %s/build\n  (cd %s/build && ctest --output-on-failure)\n",
              d.c_str(), d.c_str(), prefix_text.c_str(), d.c_str(), d.c_str());
  if (prefix.empty())
    std::printf("(this opspace is not an installed one: install it first, "
                "cmake --install build --prefix <opspace prefix>)\n");
}

}  // namespace

void registerNewPluginCommand(CLI::App& app) {
  auto o = std::make_shared<NewPluginOptions>();
  CLI::App* cmd = app.add_subcommand(
      "new-plugin", "Write a buildable plugin folder (CMake project, source, README, test)");
  cmd->add_option("--kind", o->kind, "strategy or potential")
      ->check(CLI::IsMember({"strategy", "potential"}))
      ->capture_default_str();
  cmd->add_option("name", o->name, "Plugin name (lower case, digits, '_')")->required();
  cmd->add_option("--out", o->out,
                  "Parent folder: writes DIR/NAME/ (default: the working directory, ./NAME/)");
  cmd->add_flag("--force", o->force, "Overwrite the files if they exist");
  cmd->callback([o] { runNewPlugin(*o); });
}

}  // namespace opspace::cli
