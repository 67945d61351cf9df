// `opspace bench [BENCH.yaml] [--out DIR] [--jobs N] [--engine E] [--traces all|first]`: the
// comparative benchmark.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "data_dir.hpp"
#include "opspace/math/error.hpp"
#include "opspace/process/children.hpp"
#include "opspace/runner/bench.hpp"
#include "opspace/runner/bench_out.hpp"
#include "option_checks.hpp"
#include "report_process.hpp"
#include "view_frames.hpp"

namespace opspace::cli {

namespace {
struct BenchCmdOptions {
  std::string config = dataPath("configs/bench/paper.yaml");
  std::string out = "results/latest";
  int jobs = 0;
  std::string engine;  ///< "": each scenario's plant.engine.
  std::string traces = "all";
  bool no_report = false;
  bool snapshots = false, no_snapshots = false;
};

void runBenchCmd(const BenchCmdOptions& o) {
  checkBenchOutDir(benchOutDir(o.out));  // before loading: refused folders fail at once
  const BenchConfig bench = loadBench(o.config, o.engine);  // validates every run first
  const bool want_snapshots = o.snapshots || (!o.no_snapshots && !o.no_report);
  const std::string snapshots_off = want_snapshots ? snapshotProblem() : "";
  if (o.snapshots && !snapshots_off.empty()) throw ConfigError("--snapshots: " + snapshots_off);
  std::string shown = o.out;  // as given, without trailing '/' ("T2/" is T2)
  while (shown.size() > 1 && shown.back() == '/') shown.pop_back();
  BenchOptions bo;
  bo.out_dir = o.out;
  bo.jobs = o.jobs;
  bo.self_exe = selfExe();
  bo.all_traces = o.traces == "all";
  std::string report_failed;
  // Pictures and report go into the staging folder, so the marker lists them and the swap
  // brings them in with the tables. The pictures are drawn while the runs go on.
  if (want_snapshots && snapshots_off.empty())
    bo.pictures = [&bo](const std::string& figures) {
      return snapshotDrawCommand(bo.self_exe, figures);
    };
  // The report runs in the folder itself, so that the paths it prints are not the staging
  // folder's; it starts as the runs end and reads the tables once they are written.
  const std::string script = dataPath("scripts/report.py");
  std::unique_ptr<ReportProcess> report;
  if (!o.no_report)
    bo.prepare = [&](const std::string& dir) {
      report = std::make_unique<ReportProcess>(
          std::vector<std::string>{"/usr/bin/python3", script, ".", "--start-on-input"}, dir);
    };
  bo.finish = [&](const std::string&) {
    if (want_snapshots && !snapshots_off.empty())
      std::printf("snapshots: off (%s)\n", snapshots_off.c_str());
    std::fflush(stdout);  // before the report's own lines
    if (report && report->run() != 0)
      report_failed = "the report script failed (/usr/bin/python3 " + script + " " + shown + ")";
  };
  const std::size_t n =
      bench.scenarios.size() * bench.controllers.size() * static_cast<std::size_t>(bench.repeats);
  std::printf("bench %s: %zu scenarios x %zu controllers x %d repeats = %zu runs\n",
              bench.name.c_str(), bench.scenarios.size(), bench.controllers.size(), bench.repeats,
              n);
  const int crashed = runBench(bench, bo);
  if (crashed > 0)
    std::printf("%d run(s) crashed; see their log.txt under %s/runs\n", crashed, shown.c_str());
  std::printf("wrote %s/summary.csv, timing.csv, bench.json, runs/\n", shown.c_str());
  if (!report_failed.empty()) throw ConfigError(report_failed + "; the tables are in " + shown);
  if (!o.no_report) std::printf("report: %s/report.md\n", shown.c_str());
}
}  // namespace

void registerBenchCommand(CLI::App& app) {
  auto o = std::make_shared<BenchCmdOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "Run every scenario x controller and report");
  cmd->add_option("bench", o->config, "Bench file (YAML)")->capture_default_str();
  cmd->add_option("--out", o->out,
                  "Output folder: new, empty or a bench's (it holds a marker listing what the "
                  "bench wrote); replaced whole when the bench is complete")
      ->capture_default_str();
  cmd->add_option("-j,--jobs", o->jobs, "Runs at a time (default: all cores)")
      ->check(integerIn(0, 256));
  cmd->add_option("--engine", o->engine,
                  "Plant engine of every run, over plant.engine (docs/mujoco-plant.md)")
      ->check(CLI::IsMember({"simbody", "mujoco"}));
  cmd->add_option("--traces", o->traces,
                  "Which runs write trace.csv: all, or first (repeat 0 only, which the figures "
                  "draw; any other is made again byte for byte by `opspace run` of its "
                  "config.yaml; the tables are the same)")
      ->check(CLI::IsMember({"all", "first"}))
      ->capture_default_str();
  cmd->add_flag("--no-report", o->no_report, "Write the tables only, not report.md and figures");
  cmd->add_flag("--snapshots", o->snapshots,
                "Render each scenario's start and singular moment into OUT/figures (default: on "
                "with the report when Xvfb is installed; drawn while the runs go on)");
  cmd->add_flag("--no-snapshots", o->no_snapshots, "No pictures of the arm")
      ->excludes("--snapshots");
  cmd->callback([o] { runBenchCmd(*o); });
}

}  // namespace opspace::cli
