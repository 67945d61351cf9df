// `opspace sweep merge`: the one writer of DIR/results.sqlite (workers never touch it: SQLite's
// locking does not hold on network file systems) and of DIR/summary.csv, both in manifest order
// from the manifest and the results files, so their content does not depend on the backend, the
// shard count or the order runs finished in (the runs table's wall_s and the sweeps table's host
// and date aside).
#pragma once

#include <string>

#include "opspace/sweep/sweep_dir.hpp"

namespace opspace::sweep {

struct MergeSummary {
  long done = 0, failed = 0, missing = 0;
};

/// Builds DIR/results.sqlite (tables sweeps, controllers, axes, runs) and DIR/summary.csv, each
/// through a temporary file and a rename. Missing runs are rows with status 'missing'; the
/// sweeps row says whether the set is complete.
MergeSummary mergeSweep(const SweepMeta& m);

/// Runs the sweep report script (/usr/bin/python3 SCRIPT DIR): DIR/report.md and DIR/figures/.
/// Throws ConfigError when it fails.
void writeReport(const SweepMeta& m, const std::string& script);

}  // namespace opspace::sweep
