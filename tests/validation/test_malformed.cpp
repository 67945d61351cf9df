// Malformed configs through the real program: each gives its own one-line message, the same from
// `opspace validate` and from `opspace run` (scenarios) or `opspace bench` (bench files), a
// non-zero exit that is not a signal, and no output folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

#include "process.hpp"

namespace opspace::test {
namespace {

namespace fs = std::filesystem;

const std::string kExe = OPSPACE_EXE;
const std::string kSource = OPSPACE_SOURCE_DIR;
const std::string kRobot = kSource + "/robots/puma560/puma560.yaml";

enum class Kind { kScenario, kBench };

struct Case {
  std::string name;
  std::string text;      ///< The config file; @ROBOT@, @DIR@ (the case's folder), @SRC@ replaced.
  std::string fragment;  ///< Must appear in the message.
  Kind kind = Kind::kScenario;
  bool has_line = true;  ///< The message names "<file>.yaml:<line>: ".
  std::vector<std::pair<std::string, std::string>> files = {};  ///< More files of the case.
  std::vector<std::string> dirs = {};                           ///< Folders to create.
  std::pair<std::string, std::string> robot_edit = {};  ///< @DIR@/robot.yaml: puma560 with this.
  std::string config_path = "";  ///< Given to the program instead of @DIR@/config.yaml.
  void (*setup)(const std::string& dir) = nullptr;  ///< Makes the case's special files.
};

/// A case whose config is not a plain file written from its text (a device, a FIFO, a big file
/// that `setup` writes).
Case special(std::string name, std::string config_path, std::string fragment, bool has_line,
             void (*setup)(const std::string& dir), std::string text = "") {
  Case c{std::move(name), std::move(text), std::move(fragment), Kind::kScenario, has_line};
  c.config_path = std::move(config_path);
  c.setup = setup;
  return c;
}

// The case's name in test listings (not its bytes).
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

using Keys = std::vector<std::pair<std::string, std::string>>;

/// A valid scenario with top-level keys replaced (value "-": removed) or added.
std::string scenario(const Keys& changes = {}) {
  Keys kv = {{"scenario", "t"},
             {"robot", "@ROBOT@"},
             {"initial", "{q_deg: [0, -30, 120, 0, 20, 0]}"},
             {"trajectory", "{waypoints: [{duration_s: 0.5, q_deg: [0, -30, 120, 0, -20, 0]}]}"},
             {"strategy", "{name: osc_plain}"},
             {"duration_s", "0.5"}};
  for (const auto& [key, value] : changes) {
    auto it = std::find_if(kv.begin(), kv.end(), [&](const auto& p) { return p.first == key; });
    if (it == kv.end())
      kv.emplace_back(key, value);
    else if (value == "-")
      kv.erase(it);
    else
      it->second = value;
  }
  std::string s = "# a test scenario\n";
  for (const auto& [key, value] : kv) s += key + ": " + value + "\n";
  return s;
}

/// A valid bench file with top-level keys replaced or added.
std::string bench(const Keys& changes = {}) {
  Keys kv = {{"bench", "t"},
             {"scenarios", "[@SRC@/configs/scenarios/nonsingular.yaml]"},
             {"controllers", "[{label: a, strategy: {name: osc_plain}}]"},
             {"overrides", "{duration_s: 0.1}"}};
  for (const auto& [key, value] : changes) {
    auto it = std::find_if(kv.begin(), kv.end(), [&](const auto& p) { return p.first == key; });
    if (it == kv.end())
      kv.emplace_back(key, value);
    else
      it->second = value;
  }
  std::string s = "# a test bench\n";
  for (const auto& [key, value] : kv) s += key + ": " + value + "\n";
  return s;
}

/// Writes @DIR@/big.yaml: a valid scenario's first keys, then `tail`.
void writeBig(const std::string& dir, const std::string& tail) {
  std::ofstream(dir + "/big.yaml", std::ios::binary)
      << "scenario: t\nrobot: " << kRobot << "\ninitial: {q_deg: [0, -30, 120, 0, 20, 0]}\n"
      << "strategy: {name: osc_plain}\nduration_s: 0.5\n"
      << tail;
}

std::string repeated(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

// Inputs past the limits of the bounded reader (input_file.hpp) and of the YAML checks
// (core/config/src/yaml_guard.hpp): each stops early with a message naming the limit.
void addBoundedInputCases(std::vector<Case>& c) {
  c.push_back(special("ConfigIsDevZero", "/dev/zero",
                      "/dev/zero: expected an input of at most 16 MiB (16777216 bytes), got more",
                      false, nullptr));
  c.push_back(special("ConfigIsSparse3GiB", "@DIR@/sparse.yaml",
                      "@DIR@/sparse.yaml: expected an input of at most 16 MiB (16777216 bytes), "
                      "got 3221225472 bytes",
                      false, [](const std::string& dir) {
                        std::ofstream(dir + "/sparse.yaml") << "scenario: t\n";
                        ASSERT_EQ(::truncate((dir + "/sparse.yaml").c_str(), 3ll << 30), 0);
                      }));
  // Nobody writes the FIFO: opened without blocking, refused after kInputTimeout_s (5 s).
  c.push_back(special(
      "ConfigIsAFifoNobodyWrites", "@DIR@/fifo.yaml",
      "@DIR@/fifo.yaml: expected the whole input within 5 s, got no end of input", false,
      [](const std::string& dir) { ASSERT_EQ(::mkfifo((dir + "/fifo.yaml").c_str(), 0600), 0); }));
  c.push_back(special(
      "BaseIsAFifoNobodyWrites", "",
      "key 'base': in base scenario: @DIR@/fifo.yaml: expected the whole input "
      "within 5 s",
      true,
      [](const std::string& dir) { ASSERT_EQ(::mkfifo((dir + "/fifo.yaml").c_str(), 0600), 0); },
      "base: fifo.yaml\nduration_s: 1\n"));
  c.push_back(special("ThreeHundredThousandWaypoints", "@DIR@/big.yaml",
                      "big.yaml:8: key 'trajectory.waypoints': expected a sequence of at most "
                      "10000 elements, got more",
                      true, [](const std::string& dir) {
                        writeBig(dir, "trajectory:\n  waypoints:\n" +
                                          repeated("    - {duration_s: 0.5, q_deg: [0, 0, 0, 0, "
                                                   "0, 0]}\n",
                                                   300000));
                      }));
  c.push_back(special(
      "TenMegabyteKey", "@DIR@/big.yaml",
      "big.yaml:6: expected a key of at most 1024 characters, got one of 10485760", true,
      [](const std::string& dir) { writeBig(dir, std::string(10u << 20, 'k') + ": 1\n"); }));
  c.push_back(special("MoreThanAMillionNodes", "@DIR@/big.yaml",
                      "expected at most 1000000 nodes, got more", true, [](const std::string& dir) {
                        std::string tail;
                        for (int i = 0; i < 101; ++i)
                          tail += "k" + std::to_string(i) + ": [" + repeated("1, ", 9999) + "1]\n";
                        writeBig(dir, tail);
                      }));
  c.push_back(special("FlowHeldByTheScanner", "@DIR@/big.yaml",
                      "big.yaml:6: expected at most 200000 YAML tokens (words and indicators) in "
                      "one flow collection or line, got more",
                      true, [](const std::string& dir) {
                        writeBig(dir, "description: [[" + repeated("1, ", 300000) + "1]]\n");
                      }));
}

std::vector<Case> cases() {
  std::vector<Case> c = {
      // The file itself.
      {"EmptyFile", "", "empty document, expected a YAML map", Kind::kScenario, false},
      {"OnlyComments", "# nothing here\n\n", "empty document, expected a YAML map", Kind::kScenario,
       false},
      {"YamlSyntaxError", "scenario: t\ninitial: {q_deg: [0, 0\n", "YAML syntax error"},
      {"BadIndentation", "scenario: t\n  robot: x\n robot: y\n", "YAML syntax error"},
      {"BinaryGarbage",
       std::string("\x7f"
                   "ELF\x02\x01\x01\0\0\0\0\x03\0>\0",
                   16),
       "expected a YAML text file, got binary data (NUL byte)", Kind::kScenario, false},
      {"TopLevelSequence", "- scenario\n- robot\n",
       "expected a YAML map at the top level, got a sequence of 2"},
      {"TopLevelScalar", "just some words\n",
       "expected a YAML map at the top level, got 'just some words'"},
      {"AliasCycle", scenario({{"description", "&d [1, *d]"}}),
       "got an alias (*) inside the node it refers to (a cycle)"},
      {"AliasBomb",
       "a: &a [x, x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
       "c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]\nd: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, "
       "*c]\n"
       "e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d]\nf: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, "
       "*e]\n"
       "g: [*f, *f, *f, *f, *f, *f, *f, *f, *f, *f]\n",
       "nodes with aliases expanded, got more"},
      // Keys.
      {"UnknownTopLevelKey", scenario({{"colour", "red"}}),
       "key 'colour': unknown key, expected one of: base, scenario"},
      {"KeyWithLineBreak", scenario({{"\"col\\nour\"", "red"}}),
       "key 'col\\nour': unknown key, expected one of: base"},  // escaped: the message is one line
      {"MisspeltKey", scenario({{"duration_s", "-"}, {"durations_s", "1"}}),
       "key 'durations_s': unknown key"},
      {"MissingRequiredKey", scenario({{"duration_s", "-"}}),
       "missing key 'duration_s' (required in a scenario without 'base')"},
      {"UnknownNestedKey", scenario({{"control", "{gains: {kp: 4}}"}}),
       "key 'control.gains.kp': unknown key, expected one of: kp_pos, kv_pos, kp_ori, kv_ori"},
      // Types and values.
      {"WrongTypeNumber", scenario({{"duration_s", "long"}}),
       "key 'duration_s': expected a number, got 'long'"},
      {"WrongTypeMap", scenario({{"initial", "[0, 0, 0, 0, 0, 0]"}}),
       "key 'initial': expected a map, got a sequence of 6"},
      {"WrongTypeBool", scenario({{"imperfections", "{plant_friction: maybe}"}}),
       "key 'imperfections.plant_friction': expected true or false, got 'maybe'"},
      {"OutOfRangeGain", scenario({{"control", "{gains: {kp_pos: -4}}"}}),
       "key 'control.gains.kp_pos': expected a number in [0, 1e+06], got '-4'"},
      {"OutOfRangeRate", scenario({{"control", "{rate_hz: 1}"}}),
       "key 'control.rate_hz': expected a number in [10, 100000], got '1'"},
      {"NegativeDuration", scenario({{"duration_s", "-1"}}),
       "key 'duration_s': expected a number in (0, 10000], got '-1'"},
      {"NegativeWaypointDuration",
       scenario({{"trajectory", "{waypoints: [{duration_s: -0.5, q_deg: [0, 0, 0, 0, 0, 0]}]}"}}),
       "key 'trajectory.waypoints[0].duration_s': expected a number in (0, 10000], got '-0.5'"},
      {"InfiniteDuration", scenario({{"duration_s", ".inf"}}),
       "key 'duration_s': expected a finite number, got '.inf'"},
      {"NanJointAngle", scenario({{"initial", "{q_deg: [0, .nan, 120, 0, 20, 0]}"}}),
       "key 'initial.q_deg[1]': expected a finite number, got '.nan'"},
      {"QWrongLength", scenario({{"initial", "{q_deg: [0, -30, 120]}"}}),
       "key 'initial.q_deg': expected a sequence of 6 numbers, got a sequence of 3"},
      {"QNeitherDegNorRad", scenario({{"initial", "{qd_deg_s: [0, 0, 0, 0, 0, 0]}"}}),
       "key 'initial': expected 'q_deg' or 'q_rad', got neither"},
      {"QBothDegAndRad",
       scenario({{"initial", "{q_deg: [0, 0, 0, 0, 0, 0], q_rad: [0, 0, 0, 0, 0, 0]}"}}),
       "key 'initial.q_rad': give either 'q_deg' or 'q_rad', not both"},
      {"UnknownPose", scenario({{"initial", "{pose: nowhere}"}}),
       "key 'initial.pose': expected a pose of"},
      {"EmptyWaypoints", scenario({{"trajectory", "{waypoints: []}"}}),
       "key 'trajectory.waypoints': expected a non-empty sequence of waypoints, got a sequence of "
       "0"},
      // Finite but huge or tiny values that made non-finite targets or model terms (fuzz_scenario).
      {"HugeJointSpeed",
       scenario(
           {{"initial", "{q_deg: [0, -30, 120, 0, 20, 0], qd_deg_s: [1e300, 0, 0, 0, 0, 0]}"}}),
       "key 'initial.qd_deg_s[0]': expected a number in [-10000, 10000], got '1e300'"},
      {"HugeDisplacement",
       scenario(
           {{"trajectory", "{waypoints: [{duration_s: 0.5, delta_position_m: [1e308, 0, 0]}]}"}}),
       "key 'trajectory.waypoints[0].delta_position_m[0]': expected a number in [-100, 100], got "
       "'1e308'"},
      {"WaypointTooShort",
       scenario({{"trajectory", "{waypoints: [{duration_s: 1e-300, q_deg: [0, 0, 0, 0, 0, 0]}]}"}}),
       "key 'trajectory.waypoints[0].duration_s': expected a duration of at least 0.001 s, got "
       "'1e-300'"},
      {"BadFrame",
       scenario({{"trajectory",
                  "{waypoints: [{duration_s: 1, frame: '7', delta_position_m: [0, 0, 0.1]}]}"}}),
       "key 'trajectory.waypoints[0].frame': expected one of \"0\", \"1\", \"B\", \"4\", \"6\", "
       "got '7'"},
      {"BadCompensation", scenario({{"control", "{null_space_compensation: partial}"}}),
       "key 'control.null_space_compensation': expected 'full' or 'task_only', got 'partial'"},
      {"NegativeSeed", scenario({{"seed", "-3"}}),
       "key 'seed': expected an integer in [0, 9223372036854775807], got '-3'"},
      {"FractionalSeed", scenario({{"seed", "1.5"}}),
       "key 'seed': expected an integer in [0, 9223372036854775807], got '1.5'"},
      {"DelayOutOfRange", scenario({{"imperfections", "{control_delay_cycles: 1000}"}}),
       "key 'imperfections.control_delay_cycles': expected an integer in [0, 100], got '1000'"},
      {"TooManyControlPeriods",
       scenario({{"duration_s", "10000"}, {"control", "{rate_hz: 100000}"}}),
       "key 'duration_s': expected a duration_s x rate_hz of 1 to 1e+06 control periods"},
      {"BadRotorMount", scenario({{"plant", "{rotor_mount: floating}"}}),
       "key 'plant.rotor_mount': expected 'ground' or 'parent', got 'floating'"},
      // The robot file.
      {"MissingRobotFile", scenario({{"robot", "/nonexistent/robot.yaml"}}),
       "key 'robot': bad robot description: /nonexistent/robot.yaml: cannot open file"},
      {"RobotFileIsADirectory", scenario({{"robot", "@DIR@"}}),
       "key 'robot': bad robot description: @DIR@: cannot open file: expected a YAML file, got a "
       "directory"},
      {"RobotNonPhysicalInertia",
       scenario({{"robot", "robot.yaml"}}),
       "key 'links[1].inertia_kgm2': expected principal moments with I1 + I2 >= I3 (triangle "
       "inequality), got",
       Kind::kScenario,
       true,
       {},
       {},
       {"[0.13, 0.524, 0.539", "[0.01, 0.02, 0.539"}},
      {"RobotNotPositiveDefinite",
       scenario({{"robot", "robot.yaml"}}),
       "key 'links[1].inertia_kgm2': expected a positive semi-definite inertia, got principal "
       "moment",
       Kind::kScenario,
       true,
       {},
       {},
       {"[0.13, 0.524, 0.539", "[-0.13, 0.524, 0.539"}},
      {"RobotNegativeMass",
       scenario({{"robot", "robot.yaml"}}),
       "key 'links[1].mass_kg': expected a mass >= 0, got '-17.4'",
       Kind::kScenario,
       true,
       {},
       {},
       {"mass_kg: 17.4", "mass_kg: -17.4"}},
      {"RobotHugeCentreOfMass",
       scenario({{"robot", "robot.yaml"}}),
       "key 'links[1].com_m[0]': expected a number in [-100, 100], got '1e200'",
       Kind::kScenario,
       true,
       {},
       {},
       {"com_m: [0.068, 0.006, -0.016]", "com_m: [1e200, 0.006, -0.016]"}},
      {"RobotJointNameNotAString",
       scenario({{"robot", "robot.yaml"}}),
       "key 'joints[2].name': expected a string, got a sequence of 0",
       Kind::kScenario,
       true,
       {},
       {},
       {"  - name: elbow\n", "  - name: []\n"}},
      // Plugins.
      {"UnknownPlugin", scenario({{"strategy", "{name: no_such_strategy}"}}),
       "key 'strategy.name': plugin 'no_such_strategy' not found in: "},
      {"PluginNameWithLineBreak", scenario({{"strategy", "{name: \"no\\nsuch\"}"}}),
       "key 'strategy.name': plugin 'no\\nsuch' not found in: "},
      {"UnknownPotential",
       scenario({{"potentials", "[{name: wrist_escape}, {name: no_such_potential}]"}}),
       "key 'potentials[1].name': plugin 'no_such_potential' not found in: "},
      {"PluginOfTheWrongKind", scenario({{"strategy", "{name: wrist_escape}"}}),
       "key 'strategy.name': plugin 'wrist_escape' ("},
      {"PluginPathIsADirectory",
       scenario({{"strategy", "{name: @DIR@/opspace_dir.so}"}}),
       "key 'strategy.name': @DIR@/opspace_dir.so: is a directory, expected a plugin library",
       Kind::kScenario,
       true,
       {},
       {"opspace_dir.so"}},
      {"PluginNotASharedLibrary",
       scenario({{"strategy", "{name: @DIR@/opspace_text.so}"}}),
       "key 'strategy.name': @DIR@/opspace_text.so: not a loadable shared library: ",
       Kind::kScenario,
       true,
       {{"opspace_text.so", "this is not a shared library\n"}}},
      {"PluginPathMissing", scenario({{"strategy", "{name: /nonexistent/opspace_x.so}"}}),
       "key 'strategy.name': /nonexistent/opspace_x.so: no such plugin library"},
      {"PluginUnknownParam", scenario({{"strategy", "{name: osc_plain, params: {nope: 1}}"}}),
       "key 'strategy.params.nope': unknown parameter of plugin 'osc_plain', expected one of: "
       "rcond_min"},
      {"PluginParamOutOfRange",
       scenario({{"strategy", "{name: osc_plain, params: {rcond_min: 5}}"}}),
       "key 'strategy.params.rcond_min': expected a number in [0, 0.01], got '5'"},
      {"PluginParamWrongType",
       scenario({{"strategy", "{name: osc_plain, params: {rcond_min: fast}}"}}),
       "key 'strategy.params.rcond_min': expected a number for parameter 'rcond_min' of plugin "
       "'osc_plain', got 'fast'"},
      {"PluginParamNotFinite",
       scenario({{"strategy", "{name: osc_plain, params: {rcond_min: .nan}}"}}),
       "key 'strategy.params.rcond_min': expected a finite number for parameter 'rcond_min'"},
      {"PluginParamsNotAMap", scenario({{"strategy", "{name: osc_plain, params: [1, 2]}"}}),
       "key 'strategy.params': expected a map of parameters, got a sequence of 2"},
      {"PotentialParamOutOfRange",
       scenario({{"potentials", "[{name: test_nan_potential, params: {after_s: -1}}]"},
                 {"plugin_dirs", "[" OPSPACE_VALIDATION_PLUGIN_DIR "]"}}),
       "key 'potentials[0].params.after_s': expected a number in [0, 10000] (s), got '-1'"},
      // Base chains.
      {"BaseMissing", "base: nope.yaml\nduration_s: 1\n",
       "key 'base': in base scenario: @DIR@/nope.yaml: cannot open file"},
      {"BaseCycle",
       "base: loop.yaml\n",
       "key 'base': expected a base scenario that does not include this file, got a cycle: ",
       Kind::kScenario,
       true,
       {{"loop.yaml", "base: config.yaml\n"}}},
      {"BaseWithBadKey",
       "base: base.yaml\nduration_s: 1\n",
       "key 'base': in base scenario: @DIR@/base.yaml:8: key 'control.gains.kv_pos': expected a "
       "number in [0, 10000], got '-1'",
       Kind::kScenario,
       true,
       {{"base.yaml", scenario({{"control", "{gains: {kv_pos: -1}}"}})}}},
      {"BaseWithUnknownPlugin",
       "base: base.yaml\nduration_s: 0.2\n",
       "@DIR@/base.yaml:6: key 'strategy.name': plugin 'gone' not found in: ",
       Kind::kScenario,
       true,
       {{"base.yaml", scenario({{"strategy", "{name: gone}"}})}}},
      // Bench files.
      {"BenchUnknownTopLevelKey", bench({{"colour", "red"}}),
       "key 'colour': unknown key, expected one of: bench", Kind::kBench},
      {"BenchMissingScenario", bench({{"scenarios", "[nope.yaml]"}}),
       "key 'scenarios[0]': bad scenario: @DIR@/nope.yaml: cannot open file", Kind::kBench},
      {"BenchBadScenario",
       bench({{"scenarios", "[bad.yaml]"}}),
       "key 'scenarios[0]': bad scenario: @DIR@/bad.yaml:7: key 'duration_s': expected a number in "
       "(0, 10000], got '0'",
       Kind::kBench,
       true,
       {{"bad.yaml", scenario({{"duration_s", "0"}})}}},
      {"BenchUnknownPluginParam",
       bench({{"controllers",
               "\n  - {label: a, strategy: {name: osc_plain}}\n  - {label: b, strategy: {name: "
               "osc_plain, params: {nope: 1}}}"}}),
       "config.yaml:6: key 'controllers[1].strategy.params.nope': unknown parameter of plugin "
       "'osc_plain'",
       Kind::kBench},
      {"BenchUnknownPlugin", bench({{"controllers", "[{label: a, strategy: {name: nope}}]"}}),
       "config.yaml:4: key 'controllers[0].strategy.name': plugin 'nope' not found in: ",
       Kind::kBench},
      {"BenchUnknownPotential",
       bench({{"controllers",
               "\n  - label: a\n    strategy: {name: osc_plain}\n    potentials: [{name: nope}]"}}),
       "config.yaml:7: key 'controllers[0].potentials[0].name': plugin 'nope' not found in: ",
       Kind::kBench},
      {"BenchControllerGain",
       bench({{"controllers",
               "[{label: a, strategy: {name: osc_plain}, control: {gains: {kp_ori: -2}}}]"}}),
       "config.yaml:4: key 'controllers[0].control.gains.kp_ori': expected a number in [0, 1e+06], "
       "got '-2'",
       Kind::kBench},
      {"BenchNegativeOverride", bench({{"overrides", "{duration_s: -2}"}}),
       "config.yaml:5: key 'overrides.duration_s': expected a number in (0, 10000], got '-2'",
       Kind::kBench},
      {"BenchOverrideBadImperfection",
       bench({{"overrides", "{imperfections: {q_noise_std_rad: .inf}}"}}),
       "config.yaml:5: key 'overrides.imperfections.q_noise_std_rad': expected a finite number, "
       "got '.inf'",
       Kind::kBench},
      {"BenchDuplicateLabel",
       bench({{"controllers",
               "[{label: a, strategy: {name: osc_plain}}, {label: a, strategy: {name: dls}}]"}}),
       "key 'controllers[1].label': duplicate controller label", Kind::kBench},
      {"BenchAliasCycle",
       bench({{"controllers", "[{label: a, strategy: &s {name: osc_plain, params: {x: *s}}}]"}}),
       "got an alias (*) inside the node it refers to (a cycle)", Kind::kBench},
      {"BenchRepeatsZero", bench({{"repeats", "0"}}),
       "key 'repeats': expected an integer in [1, 1000], got '0'", Kind::kBench},
      // Inputs within the size limit that yaml-cpp misreports or takes in silently.
      {"BaseIsDevZero", "base: /dev/zero\nduration_s: 1\n",
       "key 'base': in base scenario: /dev/zero: expected an input of at most 16 MiB"},
      {"RobotIsDevUrandom", scenario({{"robot", "/dev/urandom"}}),
       "key 'robot': bad robot description: /dev/urandom: expected an input of at most 16 MiB"},
      {"DeepFlowNesting",
       scenario({{"description", std::string(100000, '[') + std::string(100000, ']')}}),
       "config.yaml:8: key 'description" + repeated("[0]", 63) +
           "': nesting deeper than 64 levels: expected at most 64 maps and sequences inside one "
           "another, got more"},
      {"DeepBlockNesting",
       scenario() + "x:\n" +
           [] {
             std::string t;
             for (int i = 1; i < 3000; ++i)
               t += std::string(static_cast<std::size_t>(i), ' ') + "k:\n";
             return t;
           }(),
       "config.yaml:72: key 'x" + repeated(".k", 63) + "': nesting deeper than 64 levels"},
      {"SeedBeyondLong", scenario({{"seed", "18446744073709551615"}}),
       "key 'seed': expected an integer in [0, 9223372036854775807], got '18446744073709551615'"},
      {"BenchSeedBeyondLong", bench({{"seed", "18446744073709551615"}}),
       "config.yaml:6: key 'seed': expected an integer in [0, 9223372036854775807], got "
       "'18446744073709551615'",
       Kind::kBench},
      // A duplicate key: yaml-cpp keeps the first value, silently.
      {"DuplicateTopLevelKey", scenario({{"duration_s", "0.5\nduration_s: 5"}}),
       "config.yaml:8: key 'duration_s': duplicate key: expected each key once in a map, got it "
       "again (first at line 7)"},
      {"DuplicateKeyInFlowMap", scenario({{"control", "{rate_hz: 500, rate_hz: 1000}"}}),
       "config.yaml:8: key 'control.rate_hz': duplicate key"},
      {"DuplicatePluginParam",
       scenario({{"strategy", "{name: osc_plain, params: {rcond_min: 0.001, rcond_min: 0.002}}"}}),
       "key 'strategy.params.rcond_min': duplicate key"},
      {"DuplicateKeyInRobot",
       scenario({{"robot", "robot.yaml"}}),
       "key 'links[1].mass_kg': duplicate key: expected each key once in a map, got it again",
       Kind::kScenario,
       true,
       {},
       {},
       {"mass_kg: 17.4", "mass_kg: 17.4, mass_kg: 1"}},
      {"DuplicateKeyInBench", bench({{"repeats", "2\nrepeats: 3"}}),
       "config.yaml:7: key 'repeats': duplicate key", Kind::kBench},
      // Tiny magnitudes that underflow what is computed from them.
      {"TinyGearRatio",
       scenario({{"robot", "robot.yaml"}}),
       "key 'joints[0].motor.gear_ratio': expected a gear ratio of magnitude 1e-05 to 100000 "
       "(either sign), got '1e-300'",
       Kind::kScenario,
       true,
       {},
       {},
       {"gear_ratio: -62.6111", "gear_ratio: 1e-300"}},
      {"TinyTorqueLimit",
       scenario({{"robot", "robot.yaml"}}),
       "key 'joints[0].torque_limit_Nm': expected a torque limit in [0.001, 1e+06] Nm, got "
       "'1e-300'",
       Kind::kScenario,
       true,
       {},
       {},
       {"torque_limit_Nm: 97.6", "torque_limit_Nm: 1e-300"}},
      {"TinyEncoderQuantum", scenario({{"imperfections", "{q_quantum_rad: 5e-324}"}}),
       "key 'imperfections.q_quantum_rad': expected 0 (no quantisation) or a resolution in "
       "[1e-09, 0.1], got '5e-324'"},
      // A quoted number is a string (docs/scenario-config.md), in the scenario and in plugin
      // parameters alike.
      {"QuotedNumber", scenario({{"duration_s", "\"0.5\""}}),
       "key 'duration_s': expected a number, got a quoted string '0.5' (write it without quotes)"},
      {"QuotedInteger", scenario({{"seed", "'3'"}}),
       "key 'seed': expected an integer in [0, 9223372036854775807], got a quoted string '3'"},
      {"QuotedBool", scenario({{"imperfections", "{plant_friction: \"true\"}"}}),
       "key 'imperfections.plant_friction': expected true or false, got a quoted string 'true'"},
      {"QuotedPluginParam",
       scenario({{"strategy", "{name: osc_plain, params: {rcond_min: \"0.001\"}}"}}),
       "key 'strategy.params.rcond_min': expected a number for parameter 'rcond_min' of plugin "
       "'osc_plain', got a quoted string '0.001' (write it without quotes)"},
      {"StrTaggedNumber", scenario({{"duration_s", "!!str 0.5"}}),
       "key 'duration_s': expected a number, got a quoted string '0.5'"},
  };
  addBoundedInputCases(c);
  return c;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
  return s;
}

class Malformed : public ::testing::TestWithParam<Case> {
 protected:
  std::string dir_;

  std::string expand(const std::string& s) const {
    return replaceAll(replaceAll(replaceAll(s, "@ROBOT@", kRobot), "@DIR@", dir_), "@SRC@",
                      kSource);
  }

  /// Writes the case's files; returns the config's path.
  std::string writeCase(const Case& c) {
    dir_ = ::testing::TempDir() + "opspace_malformed/" + c.name;
    fs::remove_all(dir_);
    fs::create_directories(dir_ + "/validate");
    fs::create_directories(dir_ + "/run");
    for (const auto& d : c.dirs) fs::create_directories(dir_ + "/" + d);
    if (c.setup) c.setup(dir_);
    for (const auto& [name, text] : c.files) std::ofstream(dir_ + "/" + name) << expand(text);
    if (!c.robot_edit.first.empty()) {
      std::string robot = readAll(kRobot);
      const auto p = robot.find(c.robot_edit.first);
      EXPECT_NE(p, std::string::npos) << "robot edit not found: " << c.robot_edit.first;
      if (p != std::string::npos) robot.replace(p, c.robot_edit.first.size(), c.robot_edit.second);
      std::ofstream(dir_ + "/robot.yaml") << robot;
    }
    const std::string config = dir_ + "/config.yaml";
    if (!c.text.empty() || c.config_path.empty())
      std::ofstream(config, std::ios::binary) << expand(c.text);
    return c.config_path.empty() ? config : expand(c.config_path);
  }
};

TEST_P(Malformed, SameMessageFromValidateAndRunNoCrashNoOutput) {
  const Case& c = GetParam();
  const std::string config = writeCase(c);
  const std::string out = dir_ + "/out";

  const ProcessResult v = runProcess({kExe, "validate", config}, dir_ + "/validate");
  const ProcessResult r =
      c.kind == Kind::kScenario
          ? runProcess({kExe, "run", config, "--out", out, "--no-trace", "--quiet"}, dir_ + "/run")
          : runProcess({kExe, "bench", config, "--out", out, "--jobs", "1", "--no-report"},
                       dir_ + "/run");
  const char* other = c.kind == Kind::kScenario ? "run" : "bench";

  ASSERT_FALSE(v.signaled()) << "validate crashed: " << v.how() << "\n" << v.err;
  ASSERT_FALSE(r.signaled()) << other << " crashed: " << r.how() << "\n" << r.err;
  EXPECT_EQ(v.exitCode(), 2) << v.err;  // ConfigError or PluginError, nothing else
  EXPECT_EQ(r.exitCode(), 2) << r.err;
  EXPECT_EQ(v.out, "");
  EXPECT_EQ(v.err, r.err) << "validate and " << other << " differ";

  // One line: "opspace: error: <message>" or "opspace: plugin error: <message>".
  const std::string& e = v.err;
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 1) << e;
  EXPECT_EQ(e.rfind("opspace: ", 0), 0u) << e;
  const std::string fragment = expand(c.fragment);
  EXPECT_NE(e.find(fragment), std::string::npos) << "expected: " << fragment << "\ngot:      " << e;
  if (c.has_line) {
    static const std::regex kFileLine("[^ :]+\\.yaml:[0-9]+: ");
    EXPECT_TRUE(std::regex_search(e, kFileLine)) << "no <file>.yaml:<line>: in: " << e;
  }
  EXPECT_EQ(e.find("generated config"), std::string::npos) << "a line of generated text: " << e;

  // Nothing written: neither the output folder nor a bench's staging folder.
  EXPECT_FALSE(fs::exists(out)) << other << " created " << out;
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_EQ(entry.path().filename().string().find("out."), std::string::npos) << entry.path();
}

INSTANTIATE_TEST_SUITE_P(Inputs, Malformed, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.name; });

TEST(Malformed, AtLeastThirtyDistinctInputs) {
  const std::vector<Case> all = cases();
  EXPECT_GE(all.size(), 30u);
  std::vector<std::string> fragments;
  for (const auto& c : all) fragments.push_back(c.fragment);
  std::sort(fragments.begin(), fragments.end());
  // Each input has its own message, bar the few that are the same error reached two ways.
  const auto distinct = std::unique(fragments.begin(), fragments.end()) - fragments.begin();
  EXPECT_GE(distinct, static_cast<long>(all.size()) - 3);
}

// The valid files the malformed ones are made from pass, so each failure above is its change's.
TEST(Malformed, TheUnchangedFilesAreValid) {
  const std::string dir = ::testing::TempDir() + "opspace_malformed/valid";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string s = dir + "/scenario.yaml", b = dir + "/bench.yaml";
  std::ofstream(s) << replaceAll(scenario(), "@ROBOT@", kRobot);
  std::ofstream(b) << replaceAll(bench(), "@SRC@", kSource);
  for (const std::string& f : {s, b}) {
    const ProcessResult v = runProcess({kExe, "validate", f}, dir);
    EXPECT_EQ(v.exitCode(), 0) << v.err;
    EXPECT_EQ(v.out, "ok: " + f + "\n");
  }
}

}  // namespace
}  // namespace opspace::test
