// The supervisor of `opspace sweep run`: worker processes per sub-shard, restarted on a crash.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>

#include <sys/wait.h>

#include <spdlog/spdlog.h>

#include "opspace/math/error.hpp"
#include "opspace/process/children.hpp"
#include "opspace/runner/progress.hpp"
#include "opspace/sweep/shard_run.hpp"

namespace opspace::sweep {

namespace {

struct Worker {
  long shard;
  pid_t pid = -1;
  int restarts = 0;
  bool done = false;
};

std::vector<std::string> workerArgs(const SweepMeta& m, const SweepRunOptions& o, long shard,
                                    long of) {
  std::vector<std::string> a = {
      o.self_exe,         "sweep",   "run", m.dir, "--shard", std::to_string(shard), "--of",
      std::to_string(of), "--worker"};
  if (o.traces) a.push_back("--traces");
  if (o.allow_mixed_revisions) a.push_back("--allow-mixed-revisions");
  return a;
}

/// Records in a results file (complete lines).
long records(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  long n = 0;
  for (char c; in.get(c);) n += c == '\n' ? 1 : 0;
  return n;
}

void progress(const SweepMeta& m, const std::vector<Worker>& w, long of, long todo, long before,
              std::chrono::steady_clock::time_point t0) {
  long n = -before;
  for (const Worker& k : w) n += records(shardFile(m.dir, k.shard, of, ".jsonl"));
  const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double eta = n > 0 ? el / static_cast<double>(n) * static_cast<double>(todo - n) : 0.0;
  char line[256];
  std::snprintf(line, sizeof line, "sweep %s: %ld/%ld runs, %.0f s elapsed, ETA %.0f s   ",
                m.name.c_str(), n, todo, el, eta);
  progressLine(line);
}

}  // namespace

int runShard(const SweepMeta& m, const SweepRunOptions& o) {
  checkManifest(m);
  const long of = o.of * o.jobs;  // shard I of N, job j: shard I + N j of N J (same runs)
  std::vector<Worker> workers;
  for (int j = 0; j < o.jobs; ++j) workers.push_back({o.shard + o.of * j});
  long todo = 0, already = 0;
  for (const Worker& k : workers) already += records(shardFile(m.dir, k.shard, of, ".jsonl"));
  const ResultSet r = readResults(m.dir);
  forEachRun(m, [&](const Json& run, long) {
    const std::string id = run.str("run_id");
    todo += shardOf(id, o.of) == o.shard && !r.status.count(id) ? 1 : 0;
    return true;
  });
  const auto t0 = std::chrono::steady_clock::now();
  int restarts = 0;
  const long limit = 2 * todo + 2;  // each crash starts one run once more: at most two each
  for (std::size_t left = workers.size(); left > 0;) {
    for (Worker& k : workers)
      if (!k.done && k.pid < 0) k.pid = spawnChild(workerArgs(m, o, k.shard, of));
    int status = 0;
    const pid_t pid = pollChild(status);
    if (pid <= 0) {
      if (o.progress) progress(m, workers, of, todo, already, t0);
      std::this_thread::sleep_for(std::chrono::milliseconds(pid == 0 ? 200 : 0));
      continue;
    }
    for (Worker& k : workers) {
      if (k.pid != pid) continue;
      k.pid = -1;
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        k.done = true;
        --left;
      } else if (WIFEXITED(status) && WEXITSTATUS(status) == 2) {
        throw ConfigError("sweep run: a worker refused the sweep (its message is above)");
      } else if (++restarts > limit) {
        throw std::runtime_error("sweep run: workers keep crashing (" + std::to_string(restarts) +
                                 " restarts)");
      } else {
        spdlog::warn("\nsweep run: worker of shard {} of {} crashed; resuming it", k.shard, of);
      }
    }
  }
  if (o.progress) {
    progress(m, workers, of, todo, already, t0);
    endProgressLine();
  }
  return restarts;
}

}  // namespace opspace::sweep
