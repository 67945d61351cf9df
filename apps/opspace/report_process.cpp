#include "report_process.hpp"

#include <cerrno>
#include <chrono>
#include <cstring>

#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "opspace/process/children.hpp"

namespace opspace::cli {

ReportProcess::ReportProcess(const std::vector<std::string>& command, const std::string& cwd) {
  // A socket rather than a pipe: send() with MSG_NOSIGNAL cannot raise SIGPIPE here if the
  // report has ended. Close-on-exec: no other child holds its input open.
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    throw ChildProcessError(std::string("report: cannot create a socket: ") + std::strerror(errno));
  try {
    ChildIo io;
    io.input_fd = fds[1];
    io.cwd = cwd;
    pid_ = spawnChild(command, io);
  } catch (...) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw;
  }
  ::close(fds[1]);
  ::shutdown(fds[0], SHUT_RD);
  feed_ = fds[0];
}

ReportProcess::~ReportProcess() {
  if (feed_ >= 0) ::close(feed_);  // end of input: it ends without reading or writing
  if (pid_ > 0) waitChildFor(pid_, std::chrono::seconds(5));  // reaped already: returns at once
}

int ReportProcess::run() {
  static const char go[] = "go\n";
  ::send(feed_, go, sizeof go - 1, MSG_NOSIGNAL);  // if it has ended, its status says so
  ::close(feed_);
  feed_ = -1;
  int status = 0;
  const pid_t pid = pid_;
  pid_ = -1;
  if (waitChild(pid, status) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace opspace::cli
