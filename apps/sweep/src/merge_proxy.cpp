// mergeSweep in the program: the merge and SQLite are in the module opspace_sweep_merge.so,
// loaded by `opspace sweep merge|local` only (docs/performance.md, "Start-up").
#include "../merge/sweep_merge_entry.hpp"
#include "opspace/modules/module.hpp"

namespace opspace::sweep {

MergeSummary mergeSweep(const SweepMeta& m) {
  const auto merge =
      reinterpret_cast<MergeSweepEntry>(moduleEntry("sweep_merge", kMergeSweepEntry));
  MergeSummary summary;
  merge(m, summary);
  return summary;
}

}  // namespace opspace::sweep
