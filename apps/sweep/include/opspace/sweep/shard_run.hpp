// `opspace sweep run`: a shard's runs, in-process, each record appended to the shard's results
// file (DIR/results/shard-I-of-N.jsonl) and flushed when the run completes. Before each run its
// id is appended to the shard's .attempts file: a run started twice without a record crashed its
// shard twice and is recorded as failed instead of being started a third time.
#pragma once

#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "opspace/sweep/sweep_dir.hpp"

namespace opspace::sweep {

/// What the results files of a sweep hold (a torn or bad line is skipped).
struct ResultSet {
  std::unordered_map<std::string, std::string> status;  ///< run_id -> its record's status.
  std::unordered_map<std::string, int> starts;          ///< run_id -> times started.
  std::set<std::string> revisions;                      ///< The opspace revisions that ran.
};
ResultSet readResults(const std::string& dir);

/// The file names of shard `shard` of `of` in DIR/results.
std::string shardFile(const std::string& dir, long shard, long of, const char* ext);

struct SweepRunOptions {
  long shard = 0, of = 1;
  int jobs = 1;         ///< Worker processes: shard I of N splits into I + N j of N J.
  bool traces = false;  ///< Keep each run's trace.csv under DIR/traces/<run_id>/.
  bool allow_mixed_revisions = false;
  bool progress = false;  ///< A progress line with ETA on stderr.
  std::string self_exe;   ///< The opspace program the workers run.
};

/// The worker: runs shard (shard, of)'s runs that have no record yet, in this process. Throws
/// ConfigError for a changed manifest or results of another revision (unless allowed).
void runShardWorker(const SweepMeta& m, const SweepRunOptions& o);

/// The supervisor: starts `jobs` workers, restarts one that crashed (it resumes; the crash rule
/// above ends the restarts), and returns when every run of the shard has a record. Returns the
/// number of worker restarts.
int runShard(const SweepMeta& m, const SweepRunOptions& o);

/// Counts over the manifest: done (a record that is not failed), failed, missing; and the
/// shards of `of` with missing runs.
struct SweepStatus {
  long done = 0, failed = 0, missing = 0;
  std::set<long> missing_shards;
  std::set<std::string> revisions;
};
SweepStatus sweepStatus(const SweepMeta& m, long of);

/// Shard indices in the `--array=` syntax of sbatch: "0,3-5,7" ("" for none).
std::string arraySpec(const std::set<long>& shards);

}  // namespace opspace::sweep
