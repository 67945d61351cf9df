// The one way opspace starts a program: spawnChild, with the arguments as a vector (never a shell
// string), and waits for it: waitChild, waitChildFor, runChild. While a SignalForwarding lives,
// SIGINT, SIGTERM and SIGHUP are caught and sent on to every live child; the wait functions then
// reap the children and throw Interrupted, so the caller can remove what it wrote and re-raise
// the signal. Each child also gets SIGTERM if its parent dies first (prctl PR_SET_PDEATHSIG).
#pragma once

#include <chrono>
#include <csignal>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/types.h>

namespace opspace {

/// Thrown by spawnChild/waitChild after a caught signal, once every child has been reaped.
struct Interrupted {
  int signal;
};

/// A child that could not be started (fork failed, too many at once). The CLI treats it as a
/// configuration error (exit code 2).
class ChildProcessError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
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

/// Where a child's standard streams go and what else it gets; the defaults inherit the parent's.
struct ChildIo {
  std::string input_file;          ///< stdin read from this file ...
  int input_fd = -1;               ///< ... or from this descriptor.
  std::string output_file;         ///< stdout (and stderr, unless error_file) into this file ...
  int output_fd = -1;              ///< ... or into this descriptor.
  std::string error_file;          ///< stderr into its own file.
  std::string cwd;                 ///< The child's working folder.
  std::vector<int> keep_fds;       ///< Descriptors the child inherits (close-on-exec cleared).
  bool own_process_group = false;  ///< Not in the caller's group (the terminal's signals).
};

/// Starts `args` (args[0]: the program's path; no PATH search, no shell) with `io`. Throws
/// Interrupted if a signal came first, ChildProcessError if it cannot start it. A program that
/// cannot be run makes the child exit with 127.
pid_t spawnChild(const std::vector<std::string>& args, const ChildIo& io = {});

/// spawnChild for a child that gets one end of a descriptor pair (`io` names `fds[1]`: input_fd,
/// keep_fds, ...) while we keep `fds[0]`: if it cannot start, both are closed before the throw;
/// once it started, our copy of fds[1] is closed, so that only the child holds it.
pid_t spawnChildWithEnd(const std::vector<std::string>& args, const ChildIo& io, const int fds[2]);

/// A child whose standard input we feed, and our end of it.
struct FedChild {
  pid_t pid = -1;
  int feed = -1;  ///< Write to it with send(..., MSG_NOSIGNAL); close it to end the input.
};

/// spawnChild with stdin from a socket whose other end is returned (close-on-exec, so that no
/// later child holds the input open; a socket, so that writing after the child ended cannot raise
/// SIGPIPE). `io.input_*` are ignored. Throws as spawnChild, or ChildProcessError without socket.
FedChild spawnFedChild(const std::vector<std::string>& args, ChildIo io = {});

/// Reaps `pid` (or, for -1, any child) and returns its pid, or -1 if there is none; `status` as
/// waitpid's, `usage` (if given) the child's resource use with its own reaped children's (wait4).
/// Throws Interrupted (after reaping every child) once a signal came.
pid_t waitChild(pid_t pid, int& status, struct rusage* usage = nullptr);

/// Reaps one child that has ended, without waiting: its pid, 0 if none has ended yet, -1 if
/// there is no child. Throws Interrupted (after reaping every child) once a signal came.
pid_t pollChild(int& status);

/// Waits up to `timeout` for `pid` to end; past it sends `kill_signal` and reaps it. Returns the
/// wait status if it ended by itself, -1 otherwise. Never throws (for destructors).
int waitChildFor(pid_t pid, std::chrono::milliseconds timeout, int kill_signal = SIGKILL) noexcept;

/// spawnChild then waitChild: the exit code, or -1 if it did not exit normally.
int runChild(const std::vector<std::string>& args, const ChildIo& io = {});

}  // namespace opspace
