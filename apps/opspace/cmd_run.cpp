// `opspace run CONFIG [--out DIR] [--visualize [--rate X]] [--snapshot-frames]`: one closed-loop
// simulation, its trace and summary; with --visualize, the arm on screen as it runs (Simbody's
// visualizer); with --snapshot-frames, the frames the bench draws (snapshot_frames.hpp).
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "log_options.hpp"
#include "opspace/math/error.hpp"
#include "opspace/runner/closed_loop.hpp"
#include "opspace/viewer/viewer.hpp"
#include "option_checks.hpp"
#include "run_command.hpp"
#include "snapshot_frames.hpp"
#include "view_frames.hpp"

namespace opspace::cli {

namespace {
/// OUT/snapshot_frames.json, written whole under a temporary name and renamed.
void writeSnapshotFrames(const SnapshotRecorder& rec, const std::string& out_dir) {
  const std::string path = out_dir + "/snapshot_frames.json", tmp = path + ".tmp";
  std::ofstream f(tmp, std::ios::binary);
  f << snapshotFramesJson(rec.result());
  f.close();
  if (!f || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path);
  }
}

}  // namespace

void runRun(const RunCmdOptions& o, SingularWindowCache* windows) {
  const Scenario s = loadScenario(o.config);
  RunOptions ro;
  ro.out_dir = o.out.empty() ? "results/run/" + s.name : o.out;
  ro.write_trace = !o.no_trace;
  ro.window_cache = windows;
  ro.log_thread = o.log_thread;
  std::unique_ptr<sim::Viewer> viewer;
  if (o.visualize) {
    sim::ViewerOptions vo;
    vo.title = s.name;
    vo.rate = o.rate;
    vo.desired_path = desiredPath(s);
    try {
      viewer = std::make_unique<sim::Viewer>(s.robot, vo);
    } catch (const sim::ViewerUnavailable& e) {
      spdlog::warn("opspace: --visualize: {}; running without the visualizer", e.what());
    }
    if (viewer) ro.on_cycle = [&viewer](const CycleView& c) { viewer->observe(toViewFrame(c)); };
  }
  std::optional<SnapshotRecorder> frames;
  if (o.snapshot_frames) {
    frames.emplace(s);
    ro.on_cycle = [&frames, viewer = ro.on_cycle](const CycleView& c) {
      frames->observe(c);
      if (viewer) viewer(c);
    };
  }
  const RunResult r = runScenario(s, ro);
  if (frames) writeSnapshotFrames(*frames, ro.out_dir);
  if (viewer) {
    viewer->finish(1.5);  // the final pose, a moment
    viewer.reset();
  }
  if (o.quiet) return;
  const RunMetrics& m = r.metrics;
  std::printf(
      "%s: status %s%s%s | pos err rms %.3f max %.3f final %.3f mm | ori err rms %.3f "
      "max %.3f final %.3f deg | peak torque %.2f x limit | cycle %.1f us median\n",
      s.name.c_str(), statusText(m.status), m.failed_plugin.empty() ? "" : " by ",
      m.failed_plugin.c_str(), m.rms_pos_err_mm, m.max_pos_err_mm, m.final_pos_err_mm,
      m.rms_ori_err_deg, m.max_ori_err_deg, m.final_ori_err_deg, m.peak_cmd_torque_ratio,
      r.timing.cycle_us_median);
  if (!m.failure.empty()) std::printf("  %s: %s\n", m.failed_plugin.c_str(), m.failure.c_str());
  std::printf("  wrote %s/{summary.json,timing.json%s%s}\n", ro.out_dir.c_str(),
              ro.write_trace ? ",trace.csv" : "", frames ? ",snapshot_frames.json" : "");
}

void registerRunCommand(CLI::App& app) {
  auto o = std::make_shared<RunCmdOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Simulate one scenario under its controller");
  cmd->add_option("config", o->config, "Scenario file (YAML)")->required();
  CLI::Option* out =
      cmd->add_option("--out", o->out, "Output folder (default results/run/<scenario>)");
  cmd->add_flag("--no-trace", o->no_trace, "Do not write trace.csv");
  CLI::Option* inline_log = cmd->add_flag(
      "--no-log-thread",
      "Log each cycle (metrics, trace) in the loop's thread; by default a second core, "
      "when there is one, logs beside the loop (the same results)");
  quietFlag(*cmd, o->quiet, "Print nothing on success (log errors only)");
  CLI::Option* vis = cmd->add_flag(
      "--visualize", o->visualize,
      "Show the arm in Simbody's visualizer as it runs (without a display: says so, runs anyway)");
  cmd->add_flag("--snapshot-frames", o->snapshot_frames,
                "Also write OUT/snapshot_frames.json: the start and the first host-singular moment "
                "(else mid-run), for `opspace snapshot --frames`");
  cmd->add_option("--rate", o->rate, "With --visualize: playback speed, 1 = real time")
      ->check(numberAbove(0.0))
      ->needs(vis)
      ->capture_default_str();
  cmd->callback([o, out, inline_log] {
    if (out->count() > 0 && o->out.empty())
      throw ConfigError("option --out: expected a folder, got an empty string");
    o->log_thread = inline_log->count() == 0 && std::thread::hardware_concurrency() >= 2;
    runRun(*o);
  });
}

}  // namespace opspace::cli
