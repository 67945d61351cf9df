// The benchmark's process pool and tables.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include <sys/wait.h>

#include <spdlog/spdlog.h>

#include "opspace/config/json_writer.hpp"
#include "opspace/config/scenario.hpp"
#include "opspace/config/scenario_keys.hpp"
#include "opspace/math/error.hpp"
#include "opspace/math/robot_description.hpp"
#include "opspace/process/children.hpp"
#include "opspace/runner/bench.hpp"
#include "opspace/runner/bench_out.hpp"
#include "opspace/runner/bench_pictures.hpp"
#include "opspace/runner/progress.hpp"
#include "run_files.hpp"

namespace opspace {

namespace fs = std::filesystem;

namespace {

struct RunSlot {
  const BenchScenario* scenario;
  const BenchController* controller;
  int repeat;
  std::string dir;
  pid_t pid = -1;
  std::string outcome;    ///< "" until done; "ok" or what went wrong with the process.
  bool pictures = false;  ///< Records the frames of its scenario's pictures (bench_pictures.hpp).
};

const char* const kTiming[] = {"cycle_us_median", "cycle_us_p99", "heap_allocs_per_cycle",
                               "wall_s"};

pid_t spawnRun(const std::string& exe, const RunSlot& r) {
  // --verbose: the run's log (debug messages, its summary line) is its folder's log.txt.
  std::vector<std::string> args = {exe, "run", r.dir + "/config.yaml", "--out", r.dir, "--verbose"};
  if (r.pictures) args.push_back("--snapshot-frames");
  ChildIo io;
  io.output_file = r.dir + "/log.txt";
  spdlog::debug("opspace: bench: starting {}", r.dir);
  return spawnChild(args, io);
}

/// The order runs start in: those the pictures need first, so that the pictures are drawn while
/// the others run. The tables keep the order of `runs`.
std::vector<std::size_t> startOrder(const std::vector<RunSlot>& runs) {
  std::vector<std::size_t> order;
  for (const bool first : {true, false})
    for (std::size_t i = 0; i < runs.size(); ++i)
      if (runs[i].pictures == first) order.push_back(i);
  return order;
}

std::string exitText(int status) {
  if (WIFSIGNALED(status)) return "crashed (signal " + std::to_string(WTERMSIG(status)) + ")";
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    return "crashed (exit code " + std::to_string(WEXITSTATUS(status)) + ")";
  return "ok";
}

std::string shownName(std::string out) {  // as given, without trailing '/' ("T2/" is T2)
  while (out.size() > 1 && out.back() == '/') out.pop_back();
  return out;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

std::string potentialsText(const BenchController& c) {
  std::string out;
  if (!c.potentials) return out;
  for (std::size_t i = 0; i < c.potentials->size(); ++i)
    out += (out.empty() ? "" : "+") + c.potentials->at(i).at("name").asString();
  return out;
}

// Scalar values of a JSON file written by `opspace run`, as the text written there.
YAML::Node readJson(const std::string& path) {
  try {
    const YAML::Node n = YAML::LoadFile(path);
    if (n.IsMap()) return n;
  } catch (const std::exception&) {
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

std::string scalar(const YAML::Node& n, const char* key) {
  const YAML::Node v = n[key];
  return v && v.IsScalar() ? v.Scalar() : "";
}

// A summary.json value as a CSV field: a list (the flags) joined by '+', null empty.
std::string summaryField(const YAML::Node& n, const char* key) {
  const YAML::Node v = n[key];
  if (!v || !v.IsSequence()) return scalar(n, key);
  std::string out;
  for (const auto& e : v) out += (out.empty() ? "" : "+") + (e.IsScalar() ? e.Scalar() : "");
  return out;
}

std::string benchJson(const BenchConfig& b, double wall_s) {
  JsonWriter w(10);
  w.beginObject();
  w.key("bench").value(b.name);
  w.key("file").value(b.file);
  w.key("repeats").value(b.repeats);
  w.key("conditions").value(b.conditions);
  const RobotDescription robot = loadScenario(b.scenarios.front().file).robot;
  w.key("torque_limits_Nm").value(Eigen::VectorXd(robot.torqueLimits()));
  w.key("scenarios").beginArray();
  for (const auto& s : b.scenarios) {
    const Scenario sc = loadScenario(s.file);
    w.beginObject();
    w.key("name").value(s.name);
    w.key("file").value(s.file);
    w.key("description").value(s.description);
    w.key("reproduces").value(s.reproduces);
    w.key("duration_s").value(sc.duration_s);
    w.key("imperfections");
    writeImperfectionsJson(w, sc);
    w.endObject();
  }
  w.endArray();
  w.key("controllers").beginArray();
  for (const auto& c : b.controllers) {
    w.beginObject();
    w.key("label").value(c.label);
    w.key("strategy").value(c.strategy.at("name").asString());
    w.key("potentials").beginArray();
    if (c.potentials)
      for (std::size_t i = 0; i < c.potentials->size(); ++i)
        w.value(c.potentials->at(i).at("name").asString());
    w.endArray();
    w.key("description").value(c.description);
    w.endObject();
  }
  w.endArray();
  w.key("engine").value(b.engine);
  w.key("claims");
  writeClaimsJson(w, b.claims);
  w.key("metrics");  // the columns of summary.csv
  writeColumnsJson(w);
  w.key("wall_s").value(wall_s);
  w.endObject();
  return w.str();
}

/// Runs every slot, `jobs` at a time, handing the frames of each picture run to `pictures` (if
/// any) as it ends; throws Interrupted (children reaped) after a signal.
void runPool(std::vector<RunSlot>& runs, int jobs, const BenchConfig& b, const BenchOptions& o,
             BenchPictures* pictures) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<std::size_t> order = startOrder(runs);
  std::size_t next = 0, done = 0, running = 0;
  while (done < runs.size()) {
    while (running < static_cast<std::size_t>(jobs) && next < runs.size()) {
      RunSlot& r = runs[order[next]];
      r.pid = spawnRun(o.self_exe, r);
      ++next;
      ++running;
    }
    int status = 0;
    struct rusage usage {};
    const pid_t pid = waitChild(-1, status, &usage);
    if (pid < 0) throw std::logic_error("bench: no child process to wait for");
    if (pictures && pid == pictures->pid()) pictures->reaped(status, usage);
    for (auto& r : runs)
      if (r.pid == pid && r.outcome.empty()) {
        r.outcome = exitText(status);
        if (r.outcome == "ok" && !fs::exists(r.dir + "/summary.json"))
          r.outcome = "crashed (no summary)";
        spdlog::debug("opspace: bench: {}: {}", r.dir, r.outcome);
        if (pictures && r.pictures) pictures->runDone(r.scenario->name, r.dir, r.outcome == "ok");
        ++done;
        --running;
      }
    if (o.progress) {
      const double el =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double eta = el / static_cast<double>(done) * static_cast<double>(runs.size() - done);
      char line[256];
      std::snprintf(line, sizeof line, "bench %s: %zu/%zu runs done, %.0f s elapsed, ETA %.0f s   ",
                    b.name.c_str(), done, runs.size(), el, eta);
      progressLine(line);
    }
  }
  if (o.progress) endProgressLine();
}

/// summary.csv and timing.csv in `dir`; returns the number of crashed runs.
int writeTables(const BenchConfig& b, const std::vector<RunSlot>& runs, const std::string& dir) {
  int crashed = 0;
  std::string summary;
  for (const ColumnInfo& c : benchRunColumns()) summary += std::string(c.name) + ",";
  summary.pop_back();
  for (const SummaryField& f : summaryFields()) summary += std::string(",") + f.name;
  summary += "\n";
  std::string timing = "scenario,controller,repeat";
  for (const char* m : kTiming) timing += std::string(",") + m;
  timing += "\n";
  for (const auto& r : runs) {
    summary += csvField(r.scenario->name) + "," + csvField(r.controller->label) + "," +
               csvField(r.controller->strategy.at("name").asString()) + "," +
               csvField(potentialsText(*r.controller)) + "," + std::to_string(r.repeat) + "," +
               std::to_string(runSeed(b, *r.scenario, r.repeat));
    const YAML::Node js = r.outcome == "ok" ? readJson(r.dir + "/summary.json")
                                            : YAML::Node(YAML::NodeType::Undefined);
    if (!js.IsDefined()) ++crashed;
    for (const SummaryField& f : summaryFields()) {  // a crashed run: how it died, no metrics
      const std::string name = f.name;
      summary += "," + (js.IsDefined()            ? csvField(summaryField(js, f.name))
                        : name == "status"        ? std::string("crashed")
                        : name == "failed_plugin" ? csvField(r.outcome)
                                                  : std::string());
    }
    summary += "\n";
    timing += csvField(r.scenario->name) + "," + csvField(r.controller->label) + "," +
              std::to_string(r.repeat);
    const YAML::Node tj = readJson(r.dir + "/timing.json");
    for (const char* m : kTiming) timing += "," + (tj.IsDefined() ? scalar(tj, m) : std::string());
    timing += "\n";
  }
  writeFileAtomically(dir + "/summary.csv", summary);
  writeFileAtomically(dir + "/timing.csv", timing);
  return crashed;
}

int benchInto(const BenchConfig& b, const BenchOptions& o, const std::string& out) {
  const auto t0 = std::chrono::steady_clock::now();
  BenchStaging staging(out);  // removed on any exception: the old results stay as they are
  const std::string& dir = staging.dir();
  std::vector<RunSlot> runs;
  for (const auto& s : b.scenarios)
    for (const auto& c : b.controllers)
      for (int r = 0; r < b.repeats; ++r) {
        // Names are safe path components (checked at load: opspace/config/names.hpp).
        RunSlot slot{&s, &c, r, dir + "/runs/" + s.name + "/" + c.label + "/" + std::to_string(r),
                     -1, ""};
        fs::create_directories(slot.dir);
        std::ofstream(slot.dir + "/config.yaml") << runConfigText(b, s, c, r);
        runs.push_back(slot);
      }
  std::unique_ptr<BenchPictures> pictures;
  if (o.pictures) {
    for (const BenchScenario& s : b.scenarios) {
      const BenchController* c = &pictureController(b, s);
      for (RunSlot& r : runs) r.pictures |= r.scenario == &s && r.controller == c && r.repeat == 0;
    }
    fs::create_directories(dir + "/figures");
    pictures = std::make_unique<BenchPictures>(o.pictures(dir + "/figures"), dir + "/figures",
                                               shownName(o.out_dir));
  }
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  runPool(runs, jobs, b, o, pictures.get());
  if (pictures) pictures->finish(std::chrono::steady_clock::now());
  const int crashed = writeTables(b, runs, dir);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeFileAtomically(dir + "/bench.json", benchJson(b, wall));
  if (o.finish) o.finish(dir);
  if (const int sig = pendingSignal()) throw Interrupted{sig};  // came when no child ran
  staging.commit();
  return crashed;
}

}  // namespace

int runBench(const BenchConfig& b, const BenchOptions& o) {
  const std::string out = benchOutDir(o.out_dir);
  checkBenchOutDir(out);
  SignalForwarding forwarding;
  try {
    return benchInto(b, o, out);
  } catch (const Interrupted& i) {
    reraise(i.signal);  // children reaped, staging folder removed
  }
}

}  // namespace opspace
