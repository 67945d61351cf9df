// `opspace new-plugin [--kind strategy|potential] NAME [--out DIR] [--force]`: writes a buildable
// plugin folder DIR/NAME/ in the layout of every plugin (NAME.hpp, NAME.cpp, register.cpp,
// test_NAME.cpp; new_plugin_sources.cpp), with CMakeLists.txt on find_package(opspace), README.md
// and CTest smoke tests, outside the opspace source tree (docs/writing-plugins.md). DIR is the
// parent, the working directory by default: --out . and no --out write the same ./NAME/.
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
#include "new_plugin_sources.hpp"
#include "opspace/math/error.hpp"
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

const char* const kCMakeLists =
    R"tpl(# @NAME@: an opspace @KIND@ plugin, built against the installed opspace package.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<opspace prefix>
#   cmake --build build
#   (cd build && ctest --output-on-failure)
cmake_minimum_required(VERSION 3.22)
project(@NAME@ LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)  # as the opspace host
endif()

find_package(opspace 0.1 REQUIRED)

enable_testing()
# build/plugins/opspace_@NAME@.so: hidden visibility, the host's compiler checks and flags; and
# test_@NAME@, the plugin's own GoogleTest test (test_@NAME@.cpp with @NAME@.cpp).
opspace_add_plugin(@NAME@ SOURCES @NAME@.cpp register.cpp TESTS test_@NAME@.cpp)

# Smoke tests: the host loads the library and prints its schema; then 0.2 s of the installed
# nonsingular scenario with the plugin (test/smoke.yaml.in), found through OPSPACE_PLUGIN_PATH.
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

const char* const kStrategySmoke =
    R"tpl(# Configured by CMakeLists.txt: 0.2 s of the installed nonsingular scenario under @NAME@,
# found through OPSPACE_PLUGIN_PATH (the test sets it to this build's plugin folder).
base: @OPSPACE_DATA_DIR@/configs/scenarios/nonsingular.yaml
scenario: @NAME@_smoke
strategy: {name: @NAME@}
potentials: []
duration_s: 0.2
)tpl";

const char* const kPotentialSmoke =
    R"tpl(# Configured by CMakeLists.txt: 0.2 s of the installed nonsingular scenario with @NAME@ under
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
| `@NAME@.hpp` | the class, its Config and its parameter table (declared once: schema and fields) |
| `@NAME@.cpp` | the table, configure and compute |
| `register.cpp` | the registration line |
| `test_@NAME@.cpp` | its own GoogleTest test |
| `CMakeLists.txt` | `find_package(opspace)`, `opspace_add_plugin(@NAME@ ... TESTS ...)`, two smoke tests |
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
  const std::vector<fs::path> files{
      dir / "CMakeLists.txt",        dir / (o.name + ".hpp"),           dir / (o.name + ".cpp"),
      dir / "register.cpp",          dir / ("test_" + o.name + ".cpp"), dir / "README.md",
      dir / "test" / "smoke.yaml.in"};
  std::error_code ec;
  if (!o.force)
    for (const auto& f : files)
      if (fs::exists(f, ec))
        throw ConfigError("new-plugin: " + f.string() + " exists (--force overwrites)");
  fs::create_directories(dir / "test", ec);
  if (ec)
    throw ConfigError("new-plugin: cannot create " + (dir / "test").string() + ": " + ec.message());

  const std::string prefix = installPrefix();
  const std::string prefix_text = prefix.empty() ? "<opspace prefix>" : prefix;
  const std::string data =
      prefix.empty() ? "<opspace prefix>/share/opspace" : prefix + "/share/opspace";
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
  const PluginSources& src = strategy ? strategySources() : potentialSources();
  writeFile(files[0], fill(kCMakeLists));
  writeFile(files[1], fill(src.header));
  writeFile(files[2], fill(src.source));
  writeFile(files[3], fill(src.registration));
  writeFile(files[4], fill(src.test));
  writeFile(files[5], fill(kReadme));
  writeFile(files[6], fill(strategy ? kStrategySmoke : kPotentialSmoke));

  const std::string d = dir.string();
  const char* n = o.name.c_str();
  std::printf(
      "wrote %s/: CMakeLists.txt, %s.hpp, %s.cpp, register.cpp, test_%s.cpp, README.md, "
      "test/smoke.yaml.in\n",
      d.c_str(), n, n, n);
  std::printf(
      "build and test it:\n  cmake -S %s -B %s/build -DCMAKE_PREFIX_PATH=%s\n"
      "  cmake --build %s/build\n  (cd %s/build && ctest --output-on-failure)\n",
      d.c_str(), d.c_str(), prefix_text.c_str(), d.c_str(), d.c_str());
  if (prefix.empty())
    std::printf(
        "(this opspace is not an installed one: install it first, "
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
