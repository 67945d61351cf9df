// `opspace run-batch --done-fd N [--no-trace] DIR...`: the bench's worker
// (apps/runner/src/bench_run.cpp). Runs DIR/config.yaml into DIR for each DIR in turn, as `opspace
// run DIR/config.yaml --out DIR` would, its output into DIR/log.txt, all in one process: the
// start-up, and the singular window of each path, are paid once per batch rather than once per run.
// After each run that ends well it writes "DIR\n" to descriptor N; the first run that fails ends
// the worker with that run's exit code (its error line in its log.txt), so the bench records that
// run as before and starts the ones after it again. Not in --help: the bench is its one user.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "commands.hpp"
#include "error_exit.hpp"
#include "opspace/math/error.hpp"
#include "run_command.hpp"

namespace opspace::cli {

namespace {

struct RunBatchOptions {
  int done_fd = -1;
  bool no_trace = false;
  std::vector<std::string> dirs;
};

/// Standard output and error (what `opspace run` prints and logs) into `path`, from here on.
void redirectOutputTo(const std::string& path) {
  std::fflush(stdout);
  std::fflush(stderr);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw ConfigError(path + ": cannot open for writing: " + std::strerror(errno));
  const bool ok = ::dup2(fd, STDOUT_FILENO) >= 0 && ::dup2(fd, STDERR_FILENO) >= 0;
  ::close(fd);
  if (!ok) throw std::runtime_error(path + ": cannot redirect the output: " + std::strerror(errno));
}

void writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("run-batch: cannot write to --done-fd");
    done += static_cast<std::size_t>(n);
  }
}

void runBatch(const RunBatchOptions& o) {
  // 0-2 become each run's log.txt (redirectOutputTo): the done lines would land there.
  if (o.done_fd <= STDERR_FILENO || ::fcntl(o.done_fd, F_GETFD) < 0)
    throw ConfigError("option --done-fd: expected an open file descriptor above 2, got " +
                      std::to_string(o.done_fd));
  SingularWindowCache windows;
  for (const std::string& dir : o.dirs) {
    redirectOutputTo(dir + "/log.txt");
    RunCmdOptions r;
    r.config = dir + "/config.yaml";
    r.out = dir;
    r.no_trace = o.no_trace;
    try {
      runRun(r, &windows);
    } catch (const std::exception&) {
      const int code = logCurrentError();
      std::fflush(stdout);
      throw ExitCode{code};
    }
    std::fflush(stdout);
    writeAll(o.done_fd, dir + "\n");
  }
}

}  // namespace

void registerRunBatchCommand(CLI::App& app) {
  auto o = std::make_shared<RunBatchOptions>();
  CLI::App* cmd = app.add_subcommand("run-batch",
                                     "The bench's worker: runs DIR/config.yaml "
                                     "into DIR for each DIR, in one process");
  cmd->group("");  // internal: not listed in --help
  cmd->add_option("--done-fd", o->done_fd, "Descriptor that gets \"DIR\\n\" after each run")
      ->required();
  cmd->add_flag("--no-trace", o->no_trace, "Do not write the runs' trace.csv");
  cmd->add_option("dirs", o->dirs, "Run folders, each with its config.yaml")->required();
  cmd->callback([o] { runBatch(*o); });
}

}  // namespace opspace::cli
