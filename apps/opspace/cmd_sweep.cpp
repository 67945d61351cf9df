// `opspace sweep plan|run|status|missing|slurm|merge|local` (docs/sweeps.md).
#include <cstdio>
#include <memory>
#include <string>

#include <unistd.h>

#include "commands.hpp"
#include "data_dir.hpp"
#include "opspace/math/error.hpp"
#include "opspace/runner/closed_loop.hpp"
#include "opspace/sweep/merge.hpp"
#include "opspace/sweep/shard_run.hpp"
#include "opspace/sweep/slurm.hpp"
#include "opspace/sweep/sweep_dir.hpp"
#include "option_checks.hpp"

namespace opspace::cli {

namespace {

struct SweepCmdOptions {
  std::string file, dir;
  sweep::SweepRunOptions run;
  bool worker = false;
  long of = 0;  // missing/status: 0 = the shard count of the last `sweep slurm`, else 1
  sweep::SlurmOptions slurm;
  bool no_report = false;
};

void plan(const SweepCmdOptions& o) {
  const std::string dir = sweep::sweepDir(o.dir, false);
  const sweep::SweepConfig s = sweep::loadSweep(o.file);
  const long n = sweep::planSweep(s, dir);
  std::printf("sweep %s: %zu points x %zu scenarios x %zu controllers x %d repeats = %ld runs\n",
              s.name.c_str(), sweep::sweepPoints(s).size(), s.bench.scenarios.size(),
              s.bench.controllers.size(), s.bench.repeats, n);
  std::printf("wrote %s/manifest.jsonl, sweep.json\n", o.dir.c_str());
}

void run(const SweepCmdOptions& o) {
  const sweep::SweepMeta m = sweep::readMeta(sweep::sweepDir(o.dir, true));
  sweep::SweepRunOptions r = o.run;
  if (r.shard >= r.of)
    throw ConfigError("--shard: expected an index below --of " + std::to_string(r.of) + ", got " +
                      std::to_string(r.shard));
  if (o.worker) return sweep::runShardWorker(m, r);
  r.self_exe = selfExe();
  r.progress = ::isatty(2) != 0;
  const int restarts = sweep::runShard(m, r);
  if (restarts > 0) std::printf("%d worker restart(s) after crashes\n", restarts);
}

long shardCount(const SweepCmdOptions& o, const sweep::SweepMeta& m) {
  return o.of > 0 ? o.of : sweep::lastShardCount(m.dir, 1);
}

void status(const SweepCmdOptions& o) {
  const sweep::SweepMeta m = sweep::readMeta(sweep::sweepDir(o.dir, true));
  sweep::checkManifest(m);
  const sweep::SweepStatus s = sweep::sweepStatus(m, shardCount(o, m));
  std::printf("sweep %s: %ld runs: %ld done, %ld failed, %ld missing\n", m.name.c_str(), m.runs,
              s.done, s.failed, s.missing);
  std::string revs;
  for (const auto& r : s.revisions) revs += (revs.empty() ? "" : ", ") + r;
  if (!revs.empty()) std::printf("opspace revisions: %s\n", revs.c_str());
}

void missing(const SweepCmdOptions& o) {
  const sweep::SweepMeta m = sweep::readMeta(sweep::sweepDir(o.dir, true));
  sweep::checkManifest(m);
  const std::string spec = sweep::arraySpec(sweep::sweepStatus(m, shardCount(o, m)).missing_shards);
  if (!spec.empty()) std::printf("%s\n", spec.c_str());
}

void merge(const SweepCmdOptions& o) {
  const sweep::SweepMeta m = sweep::readMeta(sweep::sweepDir(o.dir, true));
  const sweep::MergeSummary s = sweep::mergeSweep(m);
  std::printf(
      "sweep %s: merged %ld runs (%ld failed, %ld missing) into %s/results.sqlite, "
      "summary.csv\n",
      m.name.c_str(), s.done + s.failed, s.failed, s.missing, o.dir.c_str());
  if (!o.no_report) sweep::writeReport(m, dataPath("scripts/sweep_report.py"));
}

void slurm(const SweepCmdOptions& o) {
  const sweep::SweepMeta m = sweep::readMeta(sweep::sweepDir(o.dir, true));
  sweep::SlurmOptions s = o.slurm;
  s.self_exe = selfExe();
  sweep::writeSlurm(m, s);
}

void local(const SweepCmdOptions& o) {
  plan(o);
  SweepCmdOptions r = o;
  r.run.shard = 0;
  r.run.of = 1;
  run(r);
  merge(o);
}

CLI::App* addDir(CLI::App* cmd, SweepCmdOptions& o) {
  cmd->add_option("dir", o.dir, "Sweep folder (made by `opspace sweep plan`)")->required();
  return cmd;
}

void addJobs(CLI::App* cmd, SweepCmdOptions& o) {
  cmd->add_option("-j,--jobs", o.run.jobs, "Worker processes (runs at a time)")
      ->check(integerIn(1, 256));
  cmd->add_flag("--traces", o.run.traces, "Keep each run's trace.csv (DIR/traces/RUN_ID/)");
  cmd->add_flag("--allow-mixed-revisions", o.run.allow_mixed_revisions,
                "Run although DIR holds results of another opspace revision");
}

void registerRunLike(CLI::App* sweep, const std::shared_ptr<SweepCmdOptions>& o) {
  CLI::App* r = addDir(sweep->add_subcommand("run", "Run a shard's runs (resumable)"), *o);
  r->add_option("--shard", o->run.shard, "Shard index I (0-based)")->check(integerIn(0, LONG_MAX));
  r->add_option("--of", o->run.of, "Shard count N")->check(integerIn(1, LONG_MAX));
  addJobs(r, *o);
  r->add_flag("--worker", o->worker, "Internal: run in this process, without a supervisor")
      ->group("");
  r->callback([o] { run(*o); });
  CLI::App* l = sweep->add_subcommand("local", "Plan, run and merge on this machine");
  l->add_option("sweep", o->file, "Sweep file (YAML)")->required();
  l->add_option("--out", o->dir, "Sweep folder: new, empty or a sweep's")->required();
  l->add_flag("--no-report", o->no_report, "Write the database and summary.csv only");
  addJobs(l, *o);
  l->callback([o] { local(*o); });
}

}  // namespace

void registerSweepCommand(CLI::App& app) {
  auto o = std::make_shared<SweepCmdOptions>();
  CLI::App* sweep =
      app.add_subcommand("sweep", "Sweeps of bench runs over conditions (docs/sweeps.md)");
  sweep->require_subcommand(1);
  CLI::App* p = sweep->add_subcommand("plan", "Write DIR/manifest.jsonl and sweep.json");
  p->add_option("sweep", o->file, "Sweep file (YAML)")->required();
  p->add_option("--out", o->dir, "Sweep folder: new, empty or a sweep's")->required();
  p->callback([o] { plan(*o); });
  registerRunLike(sweep, o);
  for (const char* name : {"status", "missing"}) {
    CLI::App* c =
        addDir(sweep->add_subcommand(name, std::string(name) == "status"
                                               ? "Done, failed and missing counts"
                                               : "Shards with runs to do (sbatch --array syntax)"),
               *o);
    c->add_option("--of", o->of, "Shard count (default: that of the last `sweep slurm`, else 1)")
        ->check(integerIn(1, LONG_MAX));
    c->callback([o, name] { std::string(name) == "status" ? status(*o) : missing(*o); });
  }
  CLI::App* m =
      addDir(sweep->add_subcommand("merge", "DIR/results.sqlite, summary.csv, report"), *o);
  m->add_flag("--no-report", o->no_report, "Write the database and summary.csv only");
  m->callback([o] { merge(*o); });
  CLI::App* s = addDir(sweep->add_subcommand("slurm", "Write (and submit) a Slurm job array"), *o);
  s->add_option("--shards", o->slurm.shards, "Array tasks (shards)")
      ->required()
      ->check(integerIn(1, 1000000));
  s->add_option("--partition", o->slurm.partition, "sbatch --partition");
  s->add_option("--time", o->slurm.time, "sbatch --time per task (e.g. 02:00:00)");
  s->add_flag("--submit", o->slurm.submit, "Submit with sbatch (only the shards with runs to do)");
  s->add_flag("--hold", o->slurm.hold, "Submit the array held (scontrol release to start it)");
  s->callback([o] { slurm(*o); });
}

}  // namespace opspace::cli
