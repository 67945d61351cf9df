// `opspace bench`: every scenario x every controller x every repeat, each run its own child
// process (a crashing plugin loses one row, never the benchmark), then the tables and the report.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "opspace/config/scenario_yaml.hpp"
#include "opspace/config/yaml_node.hpp"
#include "opspace/runner/bench_claims.hpp"

namespace opspace {

/// A controller entry: a label and what to put in a scenario's strategy/potentials keys, so
/// that variants of one plugin compare as easily as different plugins.
struct BenchController {
  std::string label;
  std::string description;
  YamlNode strategy;                   ///< The `strategy` block (name + params).
  std::optional<YamlNode> potentials;  ///< The `potentials` block, or none.
  std::optional<YamlNode> control;     ///< Optional `control` block (gains, compensation).
};

struct BenchScenario {
  std::string name;
  std::string file;  ///< Absolute path.
  std::string description;
  std::string reproduces;  ///< Paper figures, e.g. "A3/A4".
  std::string seed_name;   ///< Seeds are drawn by this name: a claim's twin uses its scenario's.
  Scenario base;           ///< The file as loadBench loaded it: every run of it starts from this.
};

struct BenchConfig {
  std::string file;
  std::string name;
  std::string conditions;  ///< Text: the default conditions of the scenarios.
  int repeats = 1;
  unsigned long seed = 1;
  std::vector<BenchScenario> scenarios;
  std::vector<BenchController> controllers;
  std::optional<YamlNode> overrides;  ///< Scenario keys applied to every run (e.g. duration_s).
  std::vector<BenchClaim> claims;     ///< `claims:`, or those of the file `claims_from:` names.
  std::string engine_override;        ///< `opspace bench --engine`: every run's plant.engine.
  std::string engine;                 ///< The plant engine of every run, or "mixed".
};

struct BenchOptions {
  std::string out_dir;
  int jobs = 0;        ///< 0: all cores.
  bool report = true;  ///< Run scripts/report.py at the end.
  bool progress = true;
  /// Every run writes its trace.csv, or (false) only repeat 0's, which the figures draw: the
  /// rest are 90 % of a bench's bytes, and each can be made again, byte for byte, by
  /// `opspace run` of its config.yaml. The tables are the same either way.
  bool all_traces = true;
  std::string self_exe;  ///< The opspace program to run each child with.
  /// Called with the staging folder as soon as the runs have ended, before the pictures' end and
  /// the tables: to start what `finish` completes (the report's interpreter loads meanwhile).
  std::function<void(const std::string& dir)> prepare;
  /// Called with the staging folder once the tables are in it, before the swap: what it writes
  /// there (figures, report) is part of the output.
  std::function<void(const std::string& dir)> finish;
  /// The pictures of the arm (opspace/runner/bench_pictures.hpp): given the folder to write them
  /// in (the staging folder's figures/), the command of the drawing process. Unset: none.
  std::function<std::vector<std::string>(const std::string& figures)> pictures;
};

/// Loads and validates a bench file, and every run it defines (scenario keys and plugin
/// parameters, through the plugin host), before anything runs. Throws ConfigError/PluginError.
/// A non-empty `engine` ("simbody", "mujoco") overrides every run's plant.engine.
BenchConfig loadBench(const std::string& path, const std::string& engine = "");

/// The scenario of one run: the bench scenario `base` (its file loaded), the overrides (the
/// controller's control block replacing theirs), the engine override, the controller's blocks
/// (controllers[ci]) and the repeat's seed; errors name the bench file's lines and keys.
Scenario benchRunScenario(const BenchConfig& bench, const BenchScenario& s, std::size_t ci,
                          const Scenario& base, int repeat);
/// The YAML text of one run's config.yaml: its benchRunScenario (from s.base) written whole
/// (writeScenarioYaml), after a comment line naming the run.
std::string runConfigText(const BenchConfig& bench, const BenchScenario& s,
                          const BenchController& c, int repeat);
/// The seed of (scenario, repeat): the same for every controller (common random numbers), and
/// for a claim's twin the same as for its scenario (paired repeats).
unsigned long runSeed(const BenchConfig& bench, const BenchScenario& s, int repeat);

/// Runs everything into options.out_dir (opspace/runner/bench_out.hpp: refused unless empty or
/// a bench's; built in a staging folder, swapped in at the end). After SIGINT, SIGTERM or SIGHUP
/// it stops the runs, removes the staging folder and ends by that signal. Returns the number of
/// runs that did not produce a summary (crashed).
int runBench(const BenchConfig& bench, const BenchOptions& options);

}  // namespace opspace
