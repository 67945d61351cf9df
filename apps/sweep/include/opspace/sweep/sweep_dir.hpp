// A sweep's folder: DIR/sweep.json (what was planned: the sweep, its axes and controllers, the
// manifest's hash and run count), DIR/manifest.jsonl (one run a line, streamed), DIR/results/
// (one file per shard, written by `run`), DIR/slurm/ (scripts and logs), and what merge writes.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "opspace/sweep/json_line.hpp"
#include "opspace/sweep/sweep_file.hpp"

namespace opspace::sweep {

/// What `plan` recorded, read back from DIR/sweep.json.
struct SweepMeta {
  std::string dir;  ///< Absolute.
  Json json;        ///< The whole of sweep.json.
  std::string name, manifest_hash, bench_dir;
  long runs = 0;
  struct AxisInfo {
    std::string path, column, type;
  };
  std::vector<AxisInfo> axes;
};

/// `dir` made absolute; refuses (ConfigError) a folder that is neither new, empty nor a sweep's
/// (it holds sweep.json), and the working folder or one of its parents.
std::string sweepDir(const std::string& dir, bool must_exist);

/// Writes DIR/manifest.jsonl (streamed through a temporary file and a rename) and sweep.json.
/// Returns the number of runs.
long planSweep(const SweepConfig& s, const std::string& dir);

/// Reads sweep.json (ConfigError if it is missing or bad).
SweepMeta readMeta(const std::string& dir);

/// Hashes the manifest and throws ConfigError unless it is the one plan recorded.
void checkManifest(const SweepMeta& m);

/// Streams the manifest's lines (parsed) in order; `f` returns false to stop.
void forEachRun(const SweepMeta& m, const std::function<bool(const Json& run, long line)>& f);

/// The shard of a run: its run_id's value modulo `of`. A re-plan keeps every run's shard.
long shardOf(const std::string& run_id, long of);

/// Writes `text` to `path` through a temporary file in the same folder and a rename.
void writeAtomically(const std::string& path, const std::string& text);

}  // namespace opspace::sweep
