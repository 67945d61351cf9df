#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include "opspace/process/children.hpp"
#include "opspace/process/find_program.hpp"
#include "opspace/viewer/viewer.hpp"

namespace opspace::sim {

namespace {

using Clock = std::chrono::steady_clock;

/// Appends what fd gives to out until EOF, the deadline, or (when stop_at_newline) a newline.
void readUntil(int fd, Clock::time_point deadline, std::string& out, bool stop_at_newline) {
  char buf[4096];
  while (!stop_at_newline || out.find('\n') == std::string::npos) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) break;
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(left.count()));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    const ssize_t n = ::read(fd, buf, stop_at_newline ? 16 : sizeof buf);
    if (n <= 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
}

/// True if something accepts connections on the X server of `display` (":N", ":N.S",
/// "unix:N", "host:N").
bool xServerReachable(const std::string& display) {
  const auto colon = display.rfind(':');
  if (colon == std::string::npos) return false;
  const std::string host = display.substr(0, colon);
  std::string num = display.substr(colon + 1);
  num = num.substr(0, num.find('.'));
  if (num.empty() || num.find_first_not_of("0123456789") != std::string::npos) return false;
  if (host.empty() || host == "unix") {
    const std::string path = "/tmp/.X11-unix/X" + num;
    for (const bool abstract : {false, true}) {
      const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
      if (fd < 0) return false;
      sockaddr_un addr{};
      addr.sun_family = AF_UNIX;
      const std::size_t off = abstract ? 1 : 0;  // Linux abstract socket: leading NUL
      std::memcpy(addr.sun_path + off, path.c_str(), path.size());
      const auto len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + off + path.size() +
                                              (abstract ? 0 : 1));
      const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&addr), len) == 0;
      ::close(fd);
      if (ok) return true;
    }
    return false;
  }
  addrinfo hints{};
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* res = nullptr;
  const std::string port = std::to_string(6000 + std::atoi(num.c_str()));
  if (::getaddrinfo(host.c_str(), port.c_str(), &hints, &res) != 0) return false;
  bool ok = false;
  for (addrinfo* a = res; a != nullptr && !ok; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    timeval tv{2, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
    ok = ::connect(fd, a->ai_addr, a->ai_addrlen) == 0;
    ::close(fd);
  }
  ::freeaddrinfo(res);
  return ok;
}

}  // namespace

std::string visualizerProgram() {
#ifdef OPSPACE_SIMBODY_VISUALIZER
  return OPSPACE_SIMBODY_VISUALIZER;
#else
  return "";
#endif
}

std::string displayProblem() {
  const char* d = std::getenv("DISPLAY");
  if (d == nullptr || *d == '\0') return "no display (DISPLAY is not set)";
  if (!xServerReachable(d))
    return std::string("no display (no X server answers on DISPLAY=") + d + ")";
  return "";
}

std::string VirtualDisplay::problem() {
  return findProgram("Xvfb").empty() ? "Xvfb is not installed (scripts/deps --visual installs it)"
                                     : "";
}

VirtualDisplay::VirtualDisplay(int width, int height) {
  const std::string xvfb = findProgram("Xvfb");
  if (xvfb.empty()) throw std::runtime_error(problem());
  char log_path[] = "/tmp/opspace-xvfb-XXXXXX";
  const int log = ::mkstemp(log_path);
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("Xvfb: cannot create a pipe");
  const std::string screen = std::to_string(width) + "x" + std::to_string(height) + "x24";
  ChildIo io;
  io.input_file = "/dev/null";
  io.output_fd = log;
  io.keep_fds = {fds[1]};       // Xvfb writes the display number here
  io.own_process_group = true;  // not in the caller's process group (terminal signals)
  pid_t pid = -1;
  try {
    pid = spawnChildWithEnd({xvfb, "-displayfd", std::to_string(fds[1]), "-screen", "0", screen,
                             "-nolisten", "tcp", "-noreset"},
                            io, fds);
  } catch (const ChildProcessError&) {  // the pipe is closed
    if (log >= 0) ::close(log);
    ::unlink(log_path);
    throw std::runtime_error("Xvfb: cannot fork");
  }
  pid_ = pid;
  std::string number;
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  readUntil(fds[0], deadline, number, true);
  ::close(fds[0]);
  while (!number.empty() && (number.back() == '\n' || number.back() == ' ')) number.pop_back();
  if (number.empty() || number.find_first_not_of("0123456789") != std::string::npos) {
    ::kill(pid_, SIGTERM);
    waitChildFor(pid_, std::chrono::seconds(2));
    pid_ = -1;
    std::string why;
    if (log >= 0) {
      char buf[512];
      const ssize_t n = ::pread(log, buf, sizeof buf - 1, 0);
      if (n > 0) why.assign(buf, static_cast<std::size_t>(n));
      for (char& ch : why)
        if (ch == '\n') ch = ' ';
    }
    if (log >= 0) ::close(log);
    ::unlink(log_path);
    throw std::runtime_error("Xvfb did not start" + (why.empty() ? std::string() : ": " + why));
  }
  if (log >= 0) ::close(log);
  ::unlink(log_path);
  name_ = ":" + number;
  const char* prev = std::getenv("DISPLAY");
  had_display_ = prev != nullptr;
  if (had_display_) previous_display_ = prev;
  ::setenv("DISPLAY", name_.c_str(), 1);
  // Xvfb writes the number once it listens; wait until it accepts connections too.
  for (int i = 0; i < 200 && !xServerReachable(name_); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

VirtualDisplay::~VirtualDisplay() {
  if (had_display_)
    ::setenv("DISPLAY", previous_display_.c_str(), 1);
  else
    ::unsetenv("DISPLAY");
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    waitChildFor(pid_, std::chrono::seconds(3));
  }
}

}  // namespace opspace::sim
