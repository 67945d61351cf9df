// `opspace sweep slurm`: an sbatch job array (one task per shard, each
// `opspace sweep run DIR --shard $SLURM_ARRAY_TASK_ID --of N`) and a merge job that depends on
// it (afterany), written to DIR/slurm/; with --submit, sbatch is called for the shards that still
// have runs to do (all of them the first time) and a new merge job.
#pragma once

#include <string>

#include "opspace/sweep/sweep_dir.hpp"

namespace opspace::sweep {

struct SlurmOptions {
  long shards = 1;
  std::string partition, time;
  bool submit = false;
  bool hold = false;  ///< sbatch --hold for the array.
  std::string self_exe;
};

/// Writes DIR/slurm/array.sbatch, merge.sbatch and slurm.json (the shard count, which
/// `missing` and `status` then use); with submit, prints "array JOBID" and "merge JOBID".
void writeSlurm(const SweepMeta& m, const SlurmOptions& o);

/// The shard count of DIR/slurm/slurm.json, or `fallback` when there is none.
long lastShardCount(const std::string& dir, long fallback);

}  // namespace opspace::sweep
