// The closed loop of `opspace run`: plant <-> controller at the control rate. The controller sees
// the plant only through its sensors (q, q', with the scenario's noise) and its own, possibly
// perturbed, model. Each cycle, in this order (ClosedLoop::run in closed_loop.cpp):
//   readSensors     true state from the plant; measured q, q'; the controller's model updated
//   reAnchor        the strategy decides; the host restarts the reference if asked (Section 8)
//                   and evaluates the desired motion on the reference in use
//   computeGuarded  the strategy's torque; a throw, a potential's failure, a non-finite torque
//                   or a cycle over the compute budget fails the run (first cause wins)
//   holdIfFailed    once failed or diverged: the safe hold b + g - A kd q' to the end
//   actuate         saturation and the control delay (actuator.hpp): the torque applied
//   record          the true state into the metrics and the trace (on a thread of its own with
//                   RunOptions::log_thread); the per-cycle observer
//   step            the plant integrates one period under the applied torque
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "opspace/config/scenario.hpp"
#include "opspace/runner/metrics.hpp"
#include "opspace/runner/singular_window.hpp"

namespace opspace {

/// One control cycle as a per-cycle observer sees it (RunOptions::on_cycle), after the compute.
struct CycleView {
  double t = 0.0;                   ///< Time of the cycle (s).
  Vec6 q = Vec6::Zero();            ///< True joint positions (rad).
  Iso3 actual = Iso3::Identity();   ///< True control-point pose in {0}.
  Iso3 desired = Iso3::Identity();  ///< The pose the controller is asked for (after any restart).
  const char* mode = "";            ///< The strategy's mode this cycle.
  unsigned strategy_active = 0;     ///< SingularityFlag bits the strategy reports.
  unsigned host_active = 0;         ///< SingularityFlag bits of the host detector (true state).
  bool host_singular = false;       ///< The host detector flags the true state (host_measure.hpp).
  /// Degenerate directions in {0}: the strategy's for the singularities it reports, the true
  /// state's (computeDegenerateDirections) for the others.
  SingularitySet directions;
};

struct RunOptions {
  std::string out_dir;  ///< Where trace.csv, summary.json, timing.json go ("" = none).
  bool write_trace = true;
  std::vector<std::string> extra_plugin_dirs;
  /// Called once per cycle when set (e.g. the visualizer); runs without it are unchanged. It runs
  /// outside the timed section; what it throws ends the run.
  std::function<void(const CycleView&)> on_cycle;
  /// Where paths already followed for the singular window are kept, across the runs of one
  /// process (nullptr: followed for this run). Results are the same either way.
  SingularWindowCache* window_cache = nullptr;
  /// The log (the true state's kinematics, the metrics, trace.csv's text, the singular window)
  /// on a thread of its own beside the loop: the same results, sooner on an idle second core.
  /// Ignored with on_cycle, which needs the log's reading each cycle.
  bool log_thread = false;
};

struct RunTiming {
  double cycle_us_median = 0, cycle_us_p99 = 0;  ///< Model update + strategy compute per cycle.
  double heap_allocs_per_cycle = 0;              ///< In the same section (-1: not counted).
  double wall_s = 0;
  double plant_s = 0;    ///< Wall time in the plant's steps (all cycles).
  long plant_steps = 0;  ///< Integrator steps taken, and rejected by its error control.
  long plant_rejected_steps = 0;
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
