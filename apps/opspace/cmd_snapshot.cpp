// `opspace snapshot CONFIG --at T1,T2,... --out DIR [--size WxH] [--xvfb]`: the arm of a run at
// the given times, as PNG files DIR/<scenario>_t<T>.png. The run is simulated (deterministic for
// a config and seed) up to the last time, then each frame is drawn by Simbody's visualizer and
// captured with ImageMagick. Without DISPLAY (or with --xvfb) it starts its own Xvfb.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <filesystem>
#include <fstream>

#include "commands.hpp"
#include "opspace/error.hpp"
#include "opspace/runner/children.hpp"
#include "opspace/runner/closed_loop.hpp"
#include "opspace/sim/viewer.hpp"
#include "view_frames.hpp"

namespace opspace::cli {

namespace {

struct SnapshotOptions {
  std::string config;
  std::string at;
  std::string out = "results/snapshots";
  std::string size = "800x600";
  bool xvfb = false;
  bool quiet = false;
};

/// Thrown by the observer once the last frame is in: ends the simulation early.
struct EnoughFrames {};

std::vector<double> parseTimes(const std::string& text, double duration) {
  std::vector<double> v;
  std::string s = text;
  for (char& c : s)
    if (c == ',') c = ' ';
  std::istringstream in(s);
  std::string tok;
  while (in >> tok) {
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0' || !std::isfinite(x))
      throw ConfigError("option --at: expected times in seconds, got '" + tok + "'");
    if (x < 0.0 || x > duration)
      throw ConfigError("option --at: time " + tok + " s is outside the run [0, " +
                        std::to_string(duration) + "] s");
    v.push_back(x);
  }
  if (v.empty()) throw ConfigError("option --at: expected at least one time, e.g. --at 0,1.5");
  return v;
}

void parseSize(const std::string& text, int& w, int& h) {
  char x = 0;
  std::istringstream in(text);
  std::string rest;
  if (!(in >> w >> x >> h) || x != 'x' || (in >> rest) || w < 64 || h < 64 || w > 8192 || h > 8192)
    throw ConfigError("option --size: expected WIDTHxHEIGHT between 64 and 8192, got '" + text + "'");
}

std::string fileTime(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", t);
  return buf;
}

void runSnapshot(const SnapshotOptions& o) {
  const Scenario s = loadScenario(o.config);
  const std::vector<double> times = parseTimes(o.at, s.duration_s);
  int w = 0, h = 0;
  parseSize(o.size, w, h);

  // What is needed, before the simulation.
  const char* display = std::getenv("DISPLAY");
  const bool own_display = o.xvfb || display == nullptr || *display == '\0';
  if (sim::visualizerProgram().empty())
    throw std::runtime_error("snapshot: simbody-visualizer was not found at build time "
                             "(it ships in Debian's libsimbody3.7)");
  if (const std::string p = sim::imageToolProblem(); !p.empty())
    throw std::runtime_error("snapshot: " + p);
  if (own_display) {
    if (const std::string p = sim::VirtualDisplay::problem(); !p.empty())
      throw std::runtime_error("snapshot: " + p + (o.xvfb ? "" : ", and DISPLAY is not set"));
  }

  // The frames: the cycle nearest each time, and the actual path up to the last one.
  const double dt = s.dt();
  const long n = s.cycles();
  std::vector<long> want;
  for (double t : times) want.push_back(std::clamp(std::lround(t / dt), 0L, n - 1));
  const long last = *std::max_element(want.begin(), want.end());
  std::vector<std::optional<sim::ViewFrame>> frames(times.size());
  std::vector<std::vector<Vec3>> trails(times.size());
  std::vector<Vec3> trail;
  std::optional<sim::ViewFrame> final_frame;
  long k = 0;
  RunOptions ro;
  ro.write_trace = false;
  ro.on_cycle = [&](const CycleView& c) {
    if (k % 10 == 0) trail.push_back(c.actual.translation());
    final_frame = toViewFrame(c);
    for (std::size_t i = 0; i < want.size(); ++i)
      if (want[i] == k) {
        frames[i] = *final_frame;
        trails[i] = trail;
        trails[i].push_back(c.actual.translation());
      }
    if (k++ >= last) throw EnoughFrames{};
  };
  try {
    runScenario(s, ro);
  } catch (const EnoughFrames&) {
  }
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (!frames[i] && final_frame) {  // the run ended first (diverged): its last cycle
      std::fprintf(stderr, "opspace: snapshot: the run ended at t = %.3f s, before %s s: drawing "
                   "its last cycle\n", final_frame->t, fileTime(times[i]).c_str());
      frames[i] = final_frame;
      trails[i] = trail;
    }

  std::unique_ptr<sim::VirtualDisplay> vd;
  if (own_display) vd = std::make_unique<sim::VirtualDisplay>(std::max(w, 1280), std::max(h, 1024));
  sim::ViewerOptions vo;
  vo.title = s.name;
  vo.desired_path = desiredPath(s);
  vo.width = w;
  vo.height = h;
  sim::Viewer viewer(s.robot, vo);
  std::filesystem::create_directories(o.out);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (!frames[i]) continue;
    const std::string path = o.out + "/" + s.name + "_t" + fileTime(times[i]) + ".png";
    viewer.setTrail(trails[i]);
    viewer.draw(*frames[i]);
    viewer.saveImage(path);
    if (!o.quiet) std::printf("wrote %s\n", path.c_str());
  }
}

/// Time of the first row of a trace.csv with host_singular = 1, or a negative number.
double firstHostSingular(const std::string& trace_csv) {
  std::ifstream in(trace_csv);
  std::string line;
  if (!std::getline(in, line)) return -1.0;
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    std::string cell;
    while (std::getline(h, cell, ',')) header.push_back(cell);
  }
  const auto col = std::find(header.begin(), header.end(), "host_singular") - header.begin();
  if (static_cast<std::size_t>(col) >= header.size() || header.empty() || header[0] != "t")
    return -1.0;
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::string cell, t;
    for (long i = 0; std::getline(r, cell, ','); ++i) {
      if (i == 0) t = cell;
      if (i == col) {
        if (cell == "1") return std::strtod(t.c_str(), nullptr);
        break;
      }
    }
  }
  return -1.0;
}

}  // namespace

std::string snapshotProblem() {
  if (sim::visualizerProgram().empty())
    return "simbody-visualizer was not found at build time (Debian: libsimbody3.7)";
  if (const std::string p = sim::VirtualDisplay::problem(); !p.empty()) return p;
  return sim::imageToolProblem();
}

void writeBenchSnapshots(const BenchConfig& bench, const std::string& out_dir,
                         const std::string& shown_dir, const std::string& self_exe) {
  const std::string figures = out_dir + "/figures";
  int written = 0, failed = 0;
  for (const BenchScenario& bs : bench.scenarios) {
    const Scenario base = loadScenario(bs.file);
    const BenchController* c = &bench.controllers.front();
    for (const BenchController& cc : bench.controllers)
      if (cc.strategy.at("name").asString() == base.strategy.name) {
        c = &cc;
        break;
      }
    const std::string run = out_dir + "/runs/" + bs.name + "/" + c->label + "/0";
    if (!std::filesystem::exists(run + "/config.yaml")) {
      std::printf("snapshots: %s: no run folder %s/runs/%s/%s/0\n", bs.name.c_str(),
                  shown_dir.c_str(), bs.name.c_str(), c->label.c_str());
      ++failed;
      continue;
    }
    double t = firstHostSingular(run + "/trace.csv");
    // None, or the run starts singular (the escapes): the middle of the run shows more.
    if (t <= 0.0) t = 0.5 * loadScenario(run + "/config.yaml").duration_s;
    const int rc = runChild({self_exe, "snapshot", run + "/config.yaml", "--at", "0," + fileTime(t),
                             "--out", figures, "--size", "640x480", "--xvfb", "--quiet"});
    if (rc == 0) {
      written += 2;
    } else {
      std::printf("snapshots: %s failed (exit %d); the report goes on without them\n",
                  bs.name.c_str(), rc);
      ++failed;
    }
  }
  std::printf(
      "snapshots: %d picture(s) in %s (start and first host-singular moment, or mid-run, per "
      "scenario)%s\n",
      written, (shown_dir + "/figures").c_str(), failed > 0 ? ", some failed" : "");
  std::fflush(stdout);
}

void registerSnapshotCommand(CLI::App& app) {
  auto o = std::make_shared<SnapshotOptions>();
  CLI::App* cmd = app.add_subcommand("snapshot", "Render the arm of a run at given times to PNG");
  cmd->add_option("config", o->config, "Scenario file (YAML)")->required();
  cmd->add_option("--at", o->at, "Times (s), comma-separated, e.g. 0,1.5")->required();
  cmd->add_option("--out", o->out, "Output folder")->capture_default_str();
  cmd->add_option("--size", o->size, "Image size WIDTHxHEIGHT (pixels)")->capture_default_str();
  cmd->add_flag("--xvfb", o->xvfb, "Render on an Xvfb of its own even when DISPLAY is set");
  cmd->add_flag("-q,--quiet", o->quiet, "Print nothing on success");
  cmd->callback([o] {
    if (o->out.empty()) throw ConfigError("option --out: expected a folder, got an empty string");
    try {
      runSnapshot(*o);
    } catch (const ConfigError&) {
      throw;
    } catch (const PluginError&) {
      throw;
    } catch (const std::exception& e) {  // e.g. a tool's message: one line, as every error
      throw std::runtime_error(detail::oneLine(e.what()));
    }
  });
}

}  // namespace opspace::cli
