#include "report_process.hpp"

#include <chrono>

#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "opspace/process/children.hpp"

namespace opspace::cli {

ReportProcess::ReportProcess(const std::vector<std::string>& command, const std::string& cwd) {
  ChildIo io;
  io.cwd = cwd;
  const FedChild c = spawnFedChild(command, io);
  pid_ = c.pid;
  feed_ = c.feed;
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
