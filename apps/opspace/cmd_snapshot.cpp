// `opspace snapshot CONFIG --at T1,T2,... --out DIR [--size WxH] [--xvfb]`: the arm of a run at
// the given times, as PNG files DIR/<scenario>_t<T>.png. The run is simulated (deterministic for
// a config and seed) up to the last time, then each frame is drawn by Simbody's visualizer and
// read from the X server. Without DISPLAY (or with --xvfb) it starts its own Xvfb.
// `opspace snapshot --frames FILE|- ...`: the frames a run recorded (snapshot_frames.hpp), no
// simulation; `-` reads such files' names from stdin, one a line, drawing each as it comes in one
// window (the bench's pictures).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <filesystem>

#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "log_options.hpp"
#include "opspace/config/robot_file.hpp"
#include "opspace/math/error.hpp"
#include "opspace/runner/closed_loop.hpp"
#include "opspace/viewer/viewer.hpp"
#include "snapshot_frames.hpp"
#include "view_frames.hpp"

namespace opspace::cli {

namespace {

struct SnapshotOptions {
  std::string config;
  std::string at;
  std::string frames;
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
    throw ConfigError("option --size: expected WIDTHxHEIGHT between 64 and 8192, got '" + text +
                      "'");
}

std::string fileTime(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", t);
  return buf;
}

/// What is needed, before any simulation: the visualizer, and an Xvfb when there is no display.
void checkTools(bool own_display, bool xvfb_asked) {
  if (sim::visualizerProgram().empty())
    throw std::runtime_error(
        "snapshot: simbody-visualizer was not found at build time "
        "(it ships in Debian's libsimbody3.7)");
  if (own_display) {
    if (const std::string p = sim::VirtualDisplay::problem(); !p.empty())
      throw std::runtime_error("snapshot: " + p + (xvfb_asked ? "" : ", and DISPLAY is not set"));
  }
}

/// Every picture of one call: one Xvfb (when needed) and one visualizer window, made at the
/// first picture and kept while the robot stays the same.
class Pictures {
 public:
  Pictures(int w, int h, bool own_display) : w_(w), h_(h), own_display_(own_display) {}

  /// Starts the Xvfb (when one is needed) now, e.g. before the first frames file comes in.
  void startDisplay() {
    if (own_display_ && !vd_)
      vd_ = std::make_unique<sim::VirtualDisplay>(std::max(w_, 1280), std::max(h_, 1024));
  }

  /// Draws each frame into out/<scenario>_t<at>.png and returns the files written.
  std::vector<std::string> draw(const SnapshotFrames& f, const RobotDescription& robot,
                                const std::string& out) {
    startDisplay();
    if (!viewer_ || robot_file_ != f.robot_file) {
      viewer_.reset();  // its window goes before the new one comes
      sim::ViewerOptions vo;
      vo.title = f.scenario;
      vo.width = w_;
      vo.height = h_;
      viewer_ = std::make_unique<sim::Viewer>(robot, vo);
      robot_file_ = f.robot_file;
    }
    viewer_->setScene(f.scenario, f.desired_path);
    std::filesystem::create_directories(out);
    std::vector<std::string> written;
    try {
      for (const SnapshotFrame& s : f.frames) {
        const std::string path = out + "/" + f.scenario + "_t" + fileTime(s.at) + ".png";
        viewer_->setTrail(s.trail);
        viewer_->draw(s.frame);
        viewer_->saveImage(path);
        written.push_back(path);
      }
    } catch (const std::exception&) {
      viewer_.reset();  // a new window for the next scenario
      throw;
    }
    return written;
  }

 private:
  int w_, h_;
  bool own_display_;
  std::unique_ptr<sim::VirtualDisplay> vd_;
  std::unique_ptr<sim::Viewer> viewer_;
  std::string robot_file_;
};

/// The frames at the given times of a run simulated here, with the path so far.
SnapshotFrames simulateFrames(const Scenario& s, const std::vector<double>& times) {
  const double dt = s.dt();
  const long n = s.cycles();
  std::vector<long> want;
  for (double t : times) want.push_back(std::clamp(std::lround(t / dt), 0L, n - 1));
  const long last = *std::max_element(want.begin(), want.end());
  SnapshotFrames f;
  f.scenario = s.name;
  f.robot_file = s.robot_file;
  f.desired_path = desiredPath(s);
  f.frames.resize(times.size());
  std::vector<bool> have(times.size(), false);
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
        f.frames[i] = SnapshotFrame{times[i], *final_frame, trail};
        f.frames[i].trail.push_back(c.actual.translation());
        have[i] = true;
      }
    if (k++ >= last) throw EnoughFrames{};
  };
  try {
    runScenario(s, ro);
  } catch (const EnoughFrames&) {
  }
  for (std::size_t i = 0; i < times.size(); ++i)
    if (!have[i] && final_frame) {  // the run ended first (diverged): its last cycle
      spdlog::warn(
          "opspace: snapshot: the run ended at t = {:.3f} s, before {} s: drawing its "
          "last cycle",
          final_frame->t, fileTime(times[i]));
      f.frames[i] = SnapshotFrame{times[i], *final_frame, trail};
    }
  return f;
}

void print(const std::vector<std::string>& written, bool quiet) {
  if (quiet) return;
  for (const std::string& p : written) std::printf("wrote %s\n", p.c_str());
  std::fflush(stdout);
}

/// --frames -: each line of stdin a frames file, drawn as it comes; a file that fails costs its
/// own pictures, with one line. Returns the number of files that failed.
int drawFramesFromInput(Pictures& pictures, const SnapshotOptions& o) {
  int failed = 0;
  pictures.startDisplay();
  std::string file;
  while (std::getline(std::cin, file)) {
    if (file.empty()) continue;
    try {
      const SnapshotFrames f = readSnapshotFrames(file);
      print(pictures.draw(f, loadRobotDescription(f.robot_file), o.out), o.quiet);
    } catch (const std::exception& e) {
      spdlog::error("opspace: snapshot: {}", detail::oneLine(e.what()));
      ++failed;
    }
  }
  return failed;
}

void runSnapshot(const SnapshotOptions& o) {
  if (o.frames.empty() == o.config.empty())
    throw ConfigError(o.config.empty() ? "snapshot: expected CONFIG --at T1,... or --frames FILE"
                                       : "snapshot: expected CONFIG or --frames, got both");
  if (!o.config.empty() && o.at.empty())
    throw ConfigError("option --at: expected the times to draw, e.g. --at 0,1.5");
  int w = 0, h = 0;
  parseSize(o.size, w, h);
  const char* display = std::getenv("DISPLAY");
  const bool own_display = o.xvfb || display == nullptr || *display == '\0';
  std::optional<Scenario> s;
  std::vector<double> times;
  if (!o.config.empty()) {
    s = loadScenario(o.config);
    times = parseTimes(o.at, s->duration_s);
  }
  checkTools(own_display, o.xvfb);
  Pictures pictures(w, h, own_display);
  if (s) {
    print(pictures.draw(simulateFrames(*s, times), s->robot, o.out), o.quiet);
  } else if (o.frames != "-") {
    const SnapshotFrames f = readSnapshotFrames(o.frames);
    print(pictures.draw(f, loadRobotDescription(f.robot_file), o.out), o.quiet);
  } else if (const int failed = drawFramesFromInput(pictures, o); failed > 0) {
    throw std::runtime_error("snapshot: " + std::to_string(failed) + " frames file(s) failed");
  }
}

}  // namespace

std::string snapshotProblem() {
  if (sim::visualizerProgram().empty())
    return "simbody-visualizer was not found at build time (Debian: libsimbody3.7)";
  return sim::VirtualDisplay::problem();
}

std::vector<std::string> snapshotDrawCommand(const std::string& self_exe,
                                             const std::string& figures) {
  return {self_exe, "snapshot", "--frames", "-",      "--out",
          figures,  "--size",   "640x480",  "--xvfb", "--quiet"};
}

void registerSnapshotCommand(CLI::App& app) {
  auto o = std::make_shared<SnapshotOptions>();
  CLI::App* cmd = app.add_subcommand("snapshot", "Render the arm of a run at given times to PNG");
  cmd->add_option("config", o->config, "Scenario file (YAML)");
  cmd->add_option("--at", o->at, "Times (s), comma-separated, e.g. 0,1.5");
  cmd->add_option("--frames", o->frames,
                  "Draw the frames a run recorded (run --snapshot-frames) instead of simulating; "
                  "- reads such files' names from standard input, one a line")
      ->excludes("--at");
  cmd->add_option("--out", o->out, "Output folder")->capture_default_str();
  cmd->add_option("--size", o->size, "Image size WIDTHxHEIGHT (pixels)")->capture_default_str();
  cmd->add_flag("--xvfb", o->xvfb, "Render on an Xvfb of its own even when DISPLAY is set");
  quietFlag(*cmd, o->quiet, "Print nothing on success (log errors only)");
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
