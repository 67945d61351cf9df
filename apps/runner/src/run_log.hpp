// The host's log of a run: each cycle's true state measured against the original path, the
// reference in use and the original goal, into the metrics and the trace (no allocation per
// cycle: the trace's buffer is reserved for the whole run).
#pragma once

#include <string>

#include "opspace/config/scenario.hpp"
#include "opspace/math/sigma_min_tracker.hpp"
#include "opspace/math/trajectory.hpp"
#include "opspace/plugin/strategy.hpp"
#include "opspace/runner/host_measure.hpp"
#include "opspace/runner/metrics.hpp"
#include "opspace/runner/singular_window.hpp"
#include "opspace/runner/trace.hpp"

namespace opspace {

/// One cycle as the host logs it, after the compute and the saturation.
struct LoggedCycle {
  double t;
  const Vec6& q;                ///< True joint positions.
  const Vec6& qd;               ///< True joint speeds.
  const TaskTarget& reference;  ///< What the controller was asked for this cycle.
  const StrategyOutput& out;
  const Vec6& tau_applied;
  bool saturated;
  bool reanchored;  ///< The reference was restarted (re-anchored) this cycle.
};

class RunLog {
 public:
  /// Computes the singular window (runSingularWindow, over `window_sibling` when set: may throw
  /// ConfigError; from `cache` when given) and the goal settings of `s`. `original` must outlive
  /// the log.
  RunLog(const Scenario& s, const Scenario* window_sibling, const Trajectory& original,
         bool write_trace, SingularWindowCache* cache = nullptr);
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  /// Logs one cycle; returns the host detector's reading of the true state.
  HostReading add(const LoggedCycle& c);
  /// The metrics and flags of the log; reference_end_s: the end of the reference in use.
  void finish(RunMetrics& m, double reference_end_s) const;

  const Model& truth() const { return truth_; }
  /// The measure the host's detector reads on this robot (hostMeasureOf).
  HostMeasure measure() const { return measure_; }
  /// The true state's kinematics of the last cycle logged.
  const Data& truthData() const { return truth_data_; }
  const std::string& traceText() const { return trace_.text(); }

 private:
  const Trajectory& original_;
  Model truth_;  ///< The host's measurement model (exact kinematics).
  Data truth_data_;
  SigmaMinTracker trace_sigma_;  ///< trace.csv's sigma_min, followed from the last cycle.
  HostMeasure measure_;
  MetricsAccumulator acc_;
  TraceWriter trace_;
  bool write_trace_;
};

}  // namespace opspace
