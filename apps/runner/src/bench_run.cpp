// The benchmark's process pool and tables.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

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
  std::string outcome;    ///< "" until done; "ok" or what went wrong with the process.
  bool pictures = false;  ///< Records the frames of its scenario's pictures (bench_pictures.hpp).
  bool written = false;   ///< Its folder and config.yaml made (as its first worker starts).
  bool trace = true;      ///< Writes its trace.csv (BenchOptions::all_traces).
};

/// The run's folder and config.yaml, made when the run is first handed to a worker rather than
/// all before the first (660 of them took the bench 0.4 s on one core while the other idled).
void writeRunConfig(const BenchConfig& b, RunSlot& r) {
  if (r.written) return;
  fs::create_directories(r.dir);
  std::ofstream(r.dir + "/config.yaml") << runConfigText(b, *r.scenario, *r.controller, r.repeat);
  r.written = true;
}

const char* const kTiming[] = {"cycle_us_median", "cycle_us_p99", "heap_allocs_per_cycle",
                               "wall_s"};

/// A child of the pool: `opspace run` for a picture run, else `opspace run-batch` for a few runs
/// in turn (cmd_run_batch.cpp), which writes each finished run's folder to its pipe.
struct Worker {
  pid_t pid = -1;
  std::vector<std::size_t> slots;  ///< Indices into the runs, in the order it runs them.
  int done_fd = -1;                ///< Read end of the run-batch's --done-fd pipe (-1: none).
};

/// Runs per worker: enough to spread the start-up (about 15 ms a process, and the path's
/// singular window, about 10 % of a 4 s MuJoCo run) over several runs, few enough that the
/// last workers end together: a quarter of each job's share of what is left, 1 to 10.
std::size_t batchSize(std::size_t pending, int jobs) {
  return std::clamp<std::size_t>(pending / (4 * static_cast<std::size_t>(jobs)), 1, 10);
}

Worker spawnWorker(const std::string& exe, const BenchConfig& b, std::vector<RunSlot>& runs,
                   std::vector<std::size_t> slots) {
  for (const std::size_t i : slots) writeRunConfig(b, runs[i]);
  Worker w;
  w.slots = std::move(slots);
  const RunSlot& first = runs[w.slots.front()];
  ChildIo io;
  io.output_file = first.dir + "/log.txt";
  // --verbose: the run's log (debug messages, its summary line) is its folder's log.txt.
  if (first.pictures) {
    spdlog::debug("opspace: bench: starting {}", first.dir);
    w.pid = spawnChild({exe, "run", first.dir + "/config.yaml", "--out", first.dir, "--verbose",
                        "--snapshot-frames"},
                       io);
    return w;
  }
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw ChildProcessError("bench: cannot make a pipe");
  std::vector<std::string> args = {exe, "run-batch", "--verbose", "--done-fd",
                                   std::to_string(fds[1])};
  if (!first.trace) args.push_back("--no-trace");  // a batch's runs agree (takeBatch)
  for (const std::size_t i : w.slots) {
    args.push_back(runs[i].dir);
    spdlog::debug("opspace: bench: starting {}", runs[i].dir);
  }
  io.keep_fds = {fds[1]};
  w.pid = spawnChildWithEnd(args, io, fds);
  w.done_fd = fds[0];
  return w;
}

/// The folders a reaped run-batch reported done (its pipe read to the end, then closed).
std::set<std::string> readDone(Worker& w) {
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = ::read(w.done_fd, buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  ::close(w.done_fd);
  w.done_fd = -1;
  std::set<std::string> done;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) done.insert(line);
  return done;
}

/// The next worker's runs: a picture run alone, else up to batchSize runs that are not, all
/// writing a trace or none.
std::vector<std::size_t> takeBatch(std::deque<std::size_t>& pending,
                                   const std::vector<RunSlot>& runs, int jobs) {
  std::vector<std::size_t> slots = {pending.front()};
  pending.pop_front();
  if (runs[slots.front()].pictures) return slots;
  const std::size_t n = batchSize(pending.size() + 1, jobs);
  const bool trace = runs[slots.front()].trace;
  while (slots.size() < n && !pending.empty() && !runs[pending.front()].pictures &&
         runs[pending.front()].trace == trace) {
    slots.push_back(pending.front());
    pending.pop_front();
  }
  return slots;
}

/// The order runs start in: those the pictures need first, so that the pictures are drawn while
/// the others run; then those that write a trace, then the rest (so that batches agree). The
/// tables keep the order of `runs`.
std::deque<std::size_t> startOrder(const std::vector<RunSlot>& runs) {
  std::deque<std::size_t> order;
  for (const int group : {0, 1, 2})
    for (std::size_t i = 0; i < runs.size(); ++i)
      if ((runs[i].pictures ? 0 : runs[i].trace ? 1 : 2) == group) order.push_back(i);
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

std::string benchJson(const BenchConfig& b, double wall_s, bool all_traces) {
  JsonWriter w(10);
  w.beginObject();
  w.key("bench").value(b.name);
  w.key("file").value(b.file);
  w.key("repeats").value(b.repeats);
  w.key("traces").value(all_traces ? "all" : "first");
  w.key("conditions").value(b.conditions);
  const RobotDescription& robot = b.scenarios.front().base.robot;
  w.key("torque_limits_Nm").value(Eigen::VectorXd(robot.torqueLimits()));
  w.key("scenarios").beginArray();
  for (const auto& s : b.scenarios) {
    const Scenario& sc = s.base;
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

/// A run that has ended: its outcome checked against its files, and handed to the pictures.
void finishSlot(RunSlot& r, BenchPictures* pictures) {
  if (r.outcome == "ok" && !fs::exists(r.dir + "/summary.json")) r.outcome = "crashed (no summary)";
  spdlog::debug("opspace: bench: {}: {}", r.dir, r.outcome);
  if (pictures && r.pictures) pictures->runDone(r.scenario->name, r.dir, r.outcome == "ok");
}

/// Records how the runs of a reaped worker ended; returns how many did. A run-batch stops at the
/// first run that fails: the first run it did not report done gets its exit status, and the runs
/// after that go back to the front of `pending`, so that each run's outcome is its own, as if it
/// had run alone. One that crashed after its last run gives that run its status.
std::size_t settleWorker(Worker& w, int status, std::vector<RunSlot>& runs,
                         std::deque<std::size_t>& pending, BenchPictures* pictures) {
  if (w.done_fd < 0) {  // a picture run, alone
    runs[w.slots.front()].outcome = exitText(status);
    finishSlot(runs[w.slots.front()], pictures);
    return 1;
  }
  const std::set<std::string> done = readDone(w);
  std::vector<std::size_t> ended, again;
  for (const std::size_t i : w.slots) {
    RunSlot& r = runs[i];
    if (done.count(r.dir)) {
      r.outcome = "ok";
    } else if (ended.size() == done.size()) {  // the first one not done: where it stopped
      r.outcome = exitText(status);
      if (r.outcome == "ok") r.outcome = "crashed (its worker ended before it)";
    } else {
      again.push_back(i);
      continue;
    }
    ended.push_back(i);
  }
  if (again.empty() && ended.size() == done.size()) runs[ended.back()].outcome = exitText(status);
  for (const std::size_t i : ended) finishSlot(runs[i], pictures);
  pending.insert(pending.begin(), again.begin(), again.end());
  return ended.size();
}

void showProgress(const BenchConfig& b, std::chrono::steady_clock::time_point t0, std::size_t done,
                  std::size_t total) {
  const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double eta = el / static_cast<double>(done) * static_cast<double>(total - done);
  char line[256];
  std::snprintf(line, sizeof line, "bench %s: %zu/%zu runs done, %.0f s elapsed, ETA %.0f s   ",
                b.name.c_str(), done, total, el, eta);
  progressLine(line);
}

/// Runs every slot, `jobs` workers at a time, handing the frames of each picture run to
/// `pictures` (if any) as it ends; throws Interrupted (children reaped) after a signal.
void runPool(std::vector<RunSlot>& runs, int jobs, const BenchConfig& b, const BenchOptions& o,
             BenchPictures* pictures) {
  const auto t0 = std::chrono::steady_clock::now();
  std::deque<std::size_t> pending = startOrder(runs);
  std::vector<Worker> workers;
  std::size_t done = 0;
  try {
    while (done < runs.size()) {
      while (workers.size() < static_cast<std::size_t>(jobs) && !pending.empty())
        workers.push_back(spawnWorker(o.self_exe, b, runs, takeBatch(pending, runs, jobs)));
      int status = 0;
      struct rusage usage {};
      const pid_t pid = waitChild(-1, status, &usage);
      if (pid < 0) throw std::logic_error("bench: no child process to wait for");
      if (pictures && pid == pictures->pid()) pictures->reaped(status, usage);
      const auto w = std::find_if(workers.begin(), workers.end(),
                                  [pid](const Worker& x) { return x.pid == pid; });
      if (w == workers.end()) continue;
      done += settleWorker(*w, status, runs, pending, pictures);
      workers.erase(w);
      if (o.progress) showProgress(b, t0, done, runs.size());
    }
  } catch (...) {
    for (const Worker& w : workers)
      if (w.done_fd >= 0) ::close(w.done_fd);
    throw;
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
        runs.push_back(
            {&s, &c, r, dir + "/runs/" + s.name + "/" + c.label + "/" + std::to_string(r), ""});
        runs.back().trace = o.all_traces || r == 0;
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
  if (o.prepare) o.prepare(dir);
  if (pictures) pictures->finish(std::chrono::steady_clock::now());
  const int crashed = writeTables(b, runs, dir);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeFileAtomically(dir + "/bench.json", benchJson(b, wall, o.all_traces));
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
