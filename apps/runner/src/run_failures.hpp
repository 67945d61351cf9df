// How a run records what went wrong: the first cause wins (flag, plugin at fault, one line).
#pragma once

#include <string>
#include <vector>

#include "checked_potential.hpp"
#include "opspace/runner/metrics.hpp"

namespace opspace {

/// Diverged or failed: the run is in the safe hold from then on.
bool stopped(const RunMetrics& m);

/// Records `flag`, `who` and `what` unless the run already stopped.
void fail(RunMetrics& m, RunFlag flag, const std::string& who, const std::string& what);

/// A cycle over the compute budget: fails naming the plugin that took the most of it (the
/// strategy's own share is the cycle's time less its potentials', which it calls).
void overBudget(RunMetrics& m, const std::string& strategy,
                const std::vector<CheckedPotential>& pots, double us, double budget_us);

}  // namespace opspace
