#include "opspace/runner/bench_pictures.hpp"

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <utility>

#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <spdlog/spdlog.h>

#include "opspace/config/scenario.hpp"
#include "opspace/process/children.hpp"

namespace opspace {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(const timeval& t) {
  return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
}

int countPictures(const std::string& dir) {
  namespace fs = std::filesystem;
  int n = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".png") ++n;
  return n;
}

}  // namespace

const BenchController& pictureController(const BenchConfig& bench, const BenchScenario& s) {
  const std::string& own = s.base.strategy.name;
  for (const BenchController& c : bench.controllers)
    if (c.strategy.at("name").asString() == own) return c;
  return bench.controllers.front();
}

BenchPictures::BenchPictures(const std::vector<std::string>& command, std::string figures,
                             std::string shown)
    : figures_(std::move(figures)), shown_(std::move(shown)), start_(Clock::now()) {
  // Fed through a socket (spawnFedChild): a send() after it ended cannot raise SIGPIPE here.
  const FedChild c = spawnFedChild(command);
  pid_ = c.pid;
  feed_ = c.feed;
}

BenchPictures::~BenchPictures() {
  if (feed_ >= 0) ::close(feed_);
  if (pid_ <= 0 || ended_) return;
  // Still our child (not reaped after a signal, with every other child)? Then end it.
  siginfo_t info{};
  if (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) != 0) return;
  ::kill(pid_, SIGTERM);
  int status = 0;
  try {
    waitChild(pid_, status);
  } catch (const Interrupted&) {  // a signal meanwhile: every child reaped
  }
}

void BenchPictures::runDone(const std::string& scenario, const std::string& run_dir, bool ok) {
  if (!ok) {  // named in the output folder, not the staging folder it is swapped in from
    const std::string staging = figures_.substr(0, figures_.rfind('/'));
    spdlog::warn("\nsnapshots: {}: its run {}{} did not finish; no pictures of it", scenario,
                 shown_, run_dir.substr(staging.size()));
    ++failed_runs_;
    return;
  }
  const std::string line = run_dir + "/snapshot_frames.json\n";
  if (feed_ < 0 || ended_) return;
  ::send(feed_, line.data(), line.size(), MSG_NOSIGNAL);  // if it ended, finish() says so
}

void BenchPictures::reaped(int status, const struct rusage& usage) {
  ended_ = true;
  status_ = status;
  usage_ = usage;
}

void BenchPictures::finish(Clock::time_point runs_done) {
  ::close(feed_);  // end of input: the process draws what it has, then ends
  feed_ = -1;
  if (!ended_) {
    int status = 0;
    struct rusage usage {};
    if (waitChild(pid_, status, &usage) == pid_) reaped(status, usage);
    ended_ = true;
  }
  const Clock::time_point now = Clock::now();
  const double beside = std::chrono::duration<double>(std::min(now, runs_done) - start_).count();
  const double after = std::chrono::duration<double>(now - std::max(runs_done, start_)).count();
  const double cpu = seconds(usage_.ru_utime) + seconds(usage_.ru_stime);
  const bool failed = failed_runs_ > 0 || !WIFEXITED(status_) || WEXITSTATUS(status_) != 0;
  std::printf(
      "snapshots: %d picture(s) in %s (start and first host-singular moment, or mid-run, per "
      "scenario)%s; drawn beside the runs (%.1f s), %.2f s after them, %.1f s CPU (Xvfb and "
      "visualizer included)\n",
      countPictures(figures_), (shown_ + "/figures").c_str(), failed ? ", some failed" : "", beside,
      after, cpu);
  std::fflush(stdout);
}

}  // namespace opspace
