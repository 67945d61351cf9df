#include "opspace/sweep/slurm.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "opspace/math/error.hpp"
#include "opspace/process/children.hpp"
#include "opspace/process/find_program.hpp"
#include "opspace/sweep/shard_run.hpp"

namespace opspace::sweep {

namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

/// The header every job shares; one CPU a task (a task asking for more than a node has pends
/// forever), its log under DIR/slurm/logs.
std::string header(const SweepMeta& m, const SlurmOptions& o, const std::string& job,
                   const std::string& log) {
  std::string h = "#!/bin/bash\n";
  h += "#SBATCH --job-name=" + job + "\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  h += "#SBATCH --output=" + m.dir + "/slurm/logs/" + log + "\n";
  if (!o.partition.empty()) h += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time.empty()) h += "#SBATCH --time=" + o.time + "\n";
  return h + "set -euo pipefail\n";
}

/// `name` on PATH (spawnChild runs a path), or `name` itself.
std::string onPath(const std::string& name) {
  const std::string path = findProgram(name);
  return path.empty() ? name : path;
}

/// sbatch ARGS; returns the job id it prints (--parsable: "ID" or "ID;cluster").
std::string sbatch(const SweepMeta& m, std::vector<std::string> args) {
  const std::string out = m.dir + "/slurm/sbatch.out";
  args.insert(args.begin(), {onPath("sbatch"), "--parsable"});
  ChildIo io;
  io.output_file = out;
  const int rc = runChild(args, io);
  std::ifstream in(out);
  std::string line, all;
  while (std::getline(in, line)) all += (all.empty() ? "" : " ") + line;
  if (rc != 0) throw ConfigError("sbatch failed (exit " + std::to_string(rc) + "): " + all);
  return all.substr(0, all.find(';'));
}

}  // namespace

long lastShardCount(const std::string& dir, long fallback) {
  std::ifstream in(dir + "/slurm/slurm.json");
  if (!in) return fallback;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    return std::stol(parseJson(text).str("shards"));
  } catch (const std::exception&) {
    return fallback;
  }
}

void writeSlurm(const SweepMeta& m, const SlurmOptions& o) {
  checkManifest(m);
  fs::create_directories(m.dir + "/slurm/logs");
  const std::string n = std::to_string(o.shards);
  const std::string array = m.dir + "/slurm/array.sbatch", merge = m.dir + "/slurm/merge.sbatch";
  writeAtomically(array, header(m, o, "opspace-" + m.name, "shard-%a.log") + "#SBATCH --array=0-" +
                             std::to_string(o.shards - 1) + "\n" + "exec " + quoted(o.self_exe) +
                             " sweep run " + quoted(m.dir) +
                             " --shard \"$SLURM_ARRAY_TASK_ID\" --of " + n + "\n");
  writeAtomically(merge, header(m, o, "opspace-" + m.name + "-merge", "merge-%j.log") + "exec " +
                             quoted(o.self_exe) + " sweep merge " + quoted(m.dir) + "\n");
  writeAtomically(m.dir + "/slurm/slurm.json", "{\"shards\": " + n + "}\n");
  std::printf("wrote %s, %s\n", array.c_str(), merge.c_str());
  if (!o.submit) return;
  const std::string spec = arraySpec(sweepStatus(m, o.shards).missing_shards);
  std::string dep;
  if (spec.empty()) {
    std::printf("no shard has runs to do\n");
  } else {
    std::vector<std::string> args = {"--array=" + spec};
    if (o.hold) args.push_back("--hold");
    args.push_back(array);
    const std::string id = sbatch(m, args);
    std::printf("array %s (shards %s)\n", id.c_str(), spec.c_str());
    dep = "--dependency=afterany:" + id;
  }
  std::vector<std::string> margs;
  if (!dep.empty()) margs.push_back(dep);
  margs.push_back(merge);
  std::printf("merge %s\n", sbatch(m, margs).c_str());
}

}  // namespace opspace::sweep
