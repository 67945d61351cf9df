#include "opspace/process/children.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <thread>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

namespace opspace {

namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
constexpr std::size_t kNumSignals = sizeof kSignals / sizeof kSignals[0];
// The live children, read by the handler: lock-free atomics, 0 for a free slot. A bench runs at
// most 256 jobs at a time (cmd_bench's --jobs range) plus one snapshot or report child.
constexpr std::size_t kMaxChildren = 1024;
std::atomic<pid_t> g_children[kMaxChildren];
volatile std::sig_atomic_t g_signal = 0;
struct sigaction g_previous[kNumSignals];
bool g_installed[kNumSignals] = {};

extern "C" void forwardSignal(int sig) {
  g_signal = sig;
  for (auto& c : g_children) {
    const pid_t p = c.load();
    if (p > 0) ::kill(p, sig);
  }
}

sigset_t forwardedSet() {
  sigset_t set;
  sigemptyset(&set);
  for (const int s : kSignals) sigaddset(&set, s);
  return set;
}

bool addChild(pid_t pid) {
  for (auto& c : g_children) {
    pid_t expected = 0;
    if (c.compare_exchange_strong(expected, pid)) return true;
  }
  return false;
}

void removeChild(pid_t pid) {
  for (auto& c : g_children)
    if (c.load() == pid) c.store(0);
}

[[noreturn]] void reapAllAndThrow() {
  for (auto& c : g_children) {
    const pid_t p = c.load();
    if (p <= 0) continue;
    int status = 0;
    while (::waitpid(p, &status, 0) < 0 && errno == EINTR) {
    }
    c.store(0);
  }
  throw Interrupted{g_signal};
}

/// What the child does between fork and exec, prepared before the fork (no allocation there).
struct ChildPlan {
  char* const* argv;
  const char* input_file;
  int input_fd;
  const char* output_file;
  int output_fd;
  const char* error_file;
  const char* cwd;
  const int* keep_fds;
  std::size_t num_keep_fds;
  bool own_process_group;
};

const char* orNull(const std::string& s) {
  return s.empty() ? nullptr : s.c_str();
}

int openOutput(const char* path) {
  return ::open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
}

// In the child, between fork and exec: async-signal-safe calls only.
[[noreturn]] void execChild(const ChildPlan& p, pid_t parent, const sigset_t& mask) {
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(127);  // the parent died before the prctl
  for (std::size_t i = 0; i < kNumSignals; ++i)
    if (g_installed[i]) ::signal(kSignals[i], SIG_DFL);
  ::sigprocmask(SIG_SETMASK, &mask, nullptr);
  if (p.cwd && ::chdir(p.cwd) != 0) ::_exit(127);
  int in = p.input_fd;
  if (p.input_file) in = ::open(p.input_file, O_RDONLY | O_CLOEXEC);
  if ((p.input_file || in >= 0) && (in < 0 || ::dup2(in, 0) < 0)) ::_exit(127);
  int out = p.output_fd;
  if (p.output_file) out = openOutput(p.output_file);
  if ((p.output_file || out >= 0) && (out < 0 || ::dup2(out, 1) < 0 || ::dup2(out, 2) < 0))
    ::_exit(127);
  if (p.error_file) {
    const int err = openOutput(p.error_file);
    if (err < 0 || ::dup2(err, 2) < 0) ::_exit(127);
  }
  for (std::size_t i = 0; i < p.num_keep_fds; ++i) ::fcntl(p.keep_fds[i], F_SETFD, 0);
  if (p.own_process_group) ::setpgid(0, 0);
  ::execv(p.argv[0], p.argv);
  ::_exit(127);
}

}  // namespace

SignalForwarding::SignalForwarding() {
  g_signal = 0;
  for (std::size_t i = 0; i < kNumSignals; ++i) {
    ::sigaction(kSignals[i], nullptr, &g_previous[i]);
    g_installed[i] = g_previous[i].sa_handler != SIG_IGN;  // e.g. nohup: keep ignoring
    if (!g_installed[i]) continue;
    struct sigaction sa {};
    sa.sa_handler = forwardSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;  // no SA_RESTART: waitpid returns EINTR
    ::sigaction(kSignals[i], &sa, nullptr);
  }
}

SignalForwarding::~SignalForwarding() {
  for (std::size_t i = 0; i < kNumSignals; ++i)
    if (g_installed[i]) ::sigaction(kSignals[i], &g_previous[i], nullptr);
  for (bool& b : g_installed) b = false;
}

int pendingSignal() {
  return g_signal;
}

void reraise(int signal) {
  std::fflush(nullptr);
  ::signal(signal, SIG_DFL);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, signal);
  ::sigprocmask(SIG_UNBLOCK, &set, nullptr);
  ::raise(signal);
  ::_exit(128 + signal);
}

pid_t spawnChild(const std::vector<std::string>& args, const ChildIo& io) {
  std::fflush(nullptr);  // what the parent printed comes before what the child prints
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const ChildPlan plan{
      argv.data(),        orNull(io.input_file), io.input_fd,    orNull(io.output_file),
      io.output_fd,       orNull(io.error_file), orNull(io.cwd), io.keep_fds.data(),
      io.keep_fds.size(), io.own_process_group};
  // Signals blocked from the check to the registration: a child is either never started or
  // registered before the handler can run, so it is always sent the signal.
  const sigset_t set = forwardedSet();
  sigset_t old;
  ::sigprocmask(SIG_BLOCK, &set, &old);
  if (g_signal) {
    ::sigprocmask(SIG_SETMASK, &old, nullptr);
    reapAllAndThrow();
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) execChild(plan, parent, old);
  const int err = errno;
  const bool registered = pid > 0 && addChild(pid);
  ::sigprocmask(SIG_SETMASK, &old, nullptr);
  if (pid < 0)
    throw ChildProcessError(args[0] + ": cannot start a child process: " + std::strerror(err));
  if (!registered) {
    ::kill(pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    throw ChildProcessError(args[0] + ": too many child processes at once");
  }
  return pid;
}

pid_t waitChild(pid_t pid, int& status, struct rusage* usage) {
  for (;;) {
    if (g_signal) reapAllAndThrow();
    const pid_t r = ::wait4(pid, &status, 0, usage);
    if (r > 0) {
      removeChild(r);
      return r;
    }
    if (errno != EINTR) return -1;
  }
}

pid_t pollChild(int& status) {
  if (g_signal) reapAllAndThrow();
  pid_t r = -1;
  while ((r = ::waitpid(-1, &status, WNOHANG)) < 0 && errno == EINTR) {
    if (g_signal) reapAllAndThrow();
  }
  if (r > 0) removeChild(r);
  return r;
}

pid_t spawnChildWithEnd(const std::vector<std::string>& args, const ChildIo& io, const int fds[2]) {
  pid_t pid = -1;
  try {
    pid = spawnChild(args, io);
  } catch (...) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw;
  }
  ::close(fds[1]);
  return pid;
}

FedChild spawnFedChild(const std::vector<std::string>& args, ChildIo io) {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    throw ChildProcessError(std::string("cannot create a socket for a child's input: ") +
                            std::strerror(errno));
  FedChild c;
  io.input_file.clear();
  io.input_fd = fds[1];
  c.pid = spawnChildWithEnd(args, io, fds);
  ::shutdown(fds[0], SHUT_RD);
  c.feed = fds[0];
  return c;
}

int waitChildFor(pid_t pid, std::chrono::milliseconds timeout, int kill_signal) noexcept {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  for (;;) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) {
      status = -1;
      break;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, kill_signal);
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      status = -1;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  removeChild(pid);
  return status;
}

int runChild(const std::vector<std::string>& args, const ChildIo& io) {
  const pid_t pid = spawnChild(args, io);
  int status = 0;
  if (waitChild(pid, status) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace opspace
