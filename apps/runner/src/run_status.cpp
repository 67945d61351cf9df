#include "opspace/runner/run_status.hpp"

#include <ostream>

#include "opspace/runner/metrics.hpp"

namespace opspace {

RunStatus runStatus(unsigned flags) {
  if (flags & kRunFailed) return RunStatus::kFailed;
  if (flags & kRunDiverged) return RunStatus::kDiverged;
  if (flags & kRunGoalNotReached) return RunStatus::kGoalNotReached;
  if (flags & kRunSaturated) return RunStatus::kSaturated;
  if (flags & kRunSingular) return RunStatus::kSingular;
  return RunStatus::kOk;
}

const char* statusText(RunStatus status) {
  switch (status) {
    case RunStatus::kOk:
      return "ok";
    case RunStatus::kSingular:
      return runFlagName(kRunSingular);
    case RunStatus::kSaturated:
      return runFlagName(kRunSaturated);
    case RunStatus::kGoalNotReached:
      return runFlagName(kRunGoalNotReached);
    case RunStatus::kDiverged:
      return runFlagName(kRunDiverged);
    case RunStatus::kFailed:
      return runFlagName(kRunFailed);
  }
  return "?";
}

std::ostream& operator<<(std::ostream& os, RunStatus status) {
  return os << statusText(status);
}

}  // namespace opspace
