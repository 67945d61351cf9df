// The closed loop of `opspace run`: plant <-> controller at the control rate. The controller sees
// the plant only through its sensors (q, q', with the scenario's noise and delay) and its own,
// possibly perturbed, model.
#pragma once

#include <string>
#include <vector>

#include "opspace/runner/metrics.hpp"
#include "opspace/scenario.hpp"

namespace opspace {

struct RunOptions {
  std::string out_dir;        ///< Where trace.csv, summary.json, timing.json go ("" = none).
  bool write_trace = true;
  std::vector<std::string> extra_plugin_dirs;
};

struct RunTiming {
  double cycle_us_median = 0, cycle_us_p99 = 0;  ///< Model update + strategy compute per cycle.
  double heap_allocs_per_cycle = 0;              ///< In the same section (-1: not counted).
  double wall_s = 0;
};

struct PluginProvenance {
  std::string kind, name, version, file;
};

struct RunResult {
  RunMetrics metrics;
  RunTiming timing;
  std::vector<PluginProvenance> plugins;
  std::string config_hash;
};

/// Loads the plugins, runs the scenario to its end and writes the files (each to a temporary
/// name, renamed when all are complete). Plugin failures during the run are recorded in the
/// status; configuration errors (bad file, plugin not found, bad parameter) throw ConfigError or
/// PluginError before anything is written.
RunResult runScenario(const Scenario& scenario, const RunOptions& options);

/// The opspace source revision compiled in (git describe), or "unknown".
const char* opspaceRevision();

}  // namespace opspace
