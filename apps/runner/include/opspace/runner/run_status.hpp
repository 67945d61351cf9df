// What a run ended as, one word of the summary: the highest of its flags (metrics.hpp's RunFlag)
// in the precedence failed > diverged > goal_not_reached > saturated > singular > ok. Text only
// where it is written out (summary.json, summary.csv, the run's line on stdout).
#pragma once

#include <iosfwd>

namespace opspace {

enum class RunStatus { kOk, kSingular, kSaturated, kGoalNotReached, kDiverged, kFailed };

/// The status of a run with these RunFlag bits (unreachable is a flag only: kOk).
RunStatus runStatus(unsigned flags);

/// "ok", "singular", "saturated", "goal_not_reached", "diverged", "failed".
const char* statusText(RunStatus status);

/// statusText, for test messages.
std::ostream& operator<<(std::ostream& os, RunStatus status);

}  // namespace opspace
