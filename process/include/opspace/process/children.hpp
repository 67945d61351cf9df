// Child processes that end with the bench. While a SignalForwarding lives, SIGINT, SIGTERM and
// SIGHUP are caught and sent on to every live child; the wait functions then reap the children
// and throw Interrupted, so the caller can remove what it wrote and re-raise the signal. Each
// child also gets SIGTERM if the bench dies first (prctl PR_SET_PDEATHSIG).
#pragma once

#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/types.h>

namespace opspace {

/// Thrown by spawnChild/waitChild after a caught signal, once every child has been reaped.
struct Interrupted {
  int signal;
};

/// Installs the forwarding handlers (a signal ignored on entry stays ignored); restores the
/// previous ones when destroyed. One at a time.
class SignalForwarding {
 public:
  SignalForwarding();
  ~SignalForwarding();
  SignalForwarding(const SignalForwarding&) = delete;
  SignalForwarding& operator=(const SignalForwarding&) = delete;
};

/// The signal caught since the SignalForwarding was made, or 0.
int pendingSignal();

/// Ends the process with `signal` (default action), so its exit status shows the signal.
[[noreturn]] void reraise(int signal);

/// Starts `args` (args[0]: the program's path), its stdout and stderr into `output_file` (if not
/// empty), in `cwd` (if not empty), its stdin from `input_fd` (if >= 0). Throws Interrupted if a
/// signal came first.
pid_t spawnChild(const std::vector<std::string>& args, const std::string& output_file = "",
                 const std::string& cwd = "", int input_fd = -1);

/// Reaps `pid` (or, for -1, any child) and returns its pid, or -1 if there is none; `status` as
/// waitpid's, `usage` (if given) the child's resource use with its own reaped children's (wait4).
/// Throws Interrupted (after reaping every child) once a signal came.
pid_t waitChild(pid_t pid, int& status, struct rusage* usage = nullptr);

/// spawnChild then waitChild: the exit code, or -1 if it did not exit normally.
int runChild(const std::vector<std::string>& args, const std::string& output_file = "",
             const std::string& cwd = "");

}  // namespace opspace
