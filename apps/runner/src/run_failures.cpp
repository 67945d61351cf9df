#include "run_failures.hpp"

#include <cstdio>

namespace opspace {

namespace {

std::string microseconds(double us) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f us", us);
  return buf;
}

}  // namespace

bool stopped(const RunMetrics& m) {
  return (m.flags & (kRunDiverged | kRunFailed)) != 0;
}

void fail(RunMetrics& m, RunFlag flag, const std::string& who, const std::string& what) {
  if (stopped(m)) return;  // first cause wins
  m.flags |= flag;
  m.failed_plugin = who;
  m.failure = what;
}

void overBudget(RunMetrics& m, const std::string& strategy,
                const std::vector<CheckedPotential>& pots, double us, double budget_us) {
  std::string who = strategy;
  double own = us, worst = 0.0;
  for (const auto& p : pots) own -= p.cycleUs();
  for (const auto& p : pots)
    if (p.cycleUs() > own && p.cycleUs() > worst) {
      who = p.name();
      worst = p.cycleUs();
    }
  const double share = who == strategy ? own : worst;
  fail(m, kRunFailed, who,
       "compute took " + microseconds(us) + " (" + who + ": " + microseconds(share) +
           "), over the budget of " + microseconds(budget_us) + " (safety.compute_budget_us)");
}

}  // namespace opspace
