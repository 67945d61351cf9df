// `opspace run`'s work, shared with `opspace run-batch` (the bench's workers).
#pragma once

#include <string>

#include "opspace/runner/singular_window.hpp"

namespace opspace::cli {

struct RunCmdOptions {
  std::string config;
  std::string out;
  bool no_trace = false;
  bool quiet = false;
  bool visualize = false;
  bool snapshot_frames = false;
  double rate = 1.0;
  /// RunOptions::log_thread: `opspace run` on a machine with a second core unless
  /// --no-log-thread; not run-batch, whose workers fill the cores already.
  bool log_thread = false;
};

/// Runs o.config into o.out (default results/run/<scenario>) and prints its summary line unless
/// quiet. `windows`: the singular windows of the paths this process already followed (nullptr:
/// none kept). Throws what the run throws (ConfigError for bad input).
void runRun(const RunCmdOptions& o, SingularWindowCache* windows = nullptr);

}  // namespace opspace::cli
