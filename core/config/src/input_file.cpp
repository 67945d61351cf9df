#include "opspace/config/input_file.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <optional>

#include "opspace/math/error.hpp"

namespace opspace {

namespace {

using Clock = std::chrono::steady_clock;

[[noreturn]] void tooLarge(const std::string& name, const std::string& got) {
  throw ConfigError(name + ": expected an input of at most 16 MiB (" +
                    std::to_string(kMaxInputBytes) + " bytes), got " + got);
}

[[noreturn]] void readError(const std::string& name, int err) {
  throw ConfigError(name + ": cannot read file: " + std::strerror(err));
}

/// Closes what it opened (not standard input).
struct FileDescriptor {
  int fd = -1;
  bool owned = false;
  ~FileDescriptor() {
    if (owned && fd >= 0) ::close(fd);
  }
};

/// Waits until `fd` is readable or the deadline passes (then throws).
void waitReadable(int fd, Clock::time_point deadline, const std::string& name) {
  for (;;) {
    const auto left = std::chrono::duration<double, std::milli>(deadline - Clock::now()).count();
    pollfd p{fd, POLLIN, 0};
    const int r = left > 0.0 ? ::poll(&p, 1, static_cast<int>(std::ceil(left))) : 0;
    if (r > 0) return;
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) readError(name, errno);
    char secs[16];
    std::snprintf(secs, sizeof secs, "%g", kInputTimeout_s);
    throw ConfigError(name + ": expected the whole input within " + secs +
                      " s, got no end of input (a FIFO or device nobody writes?)");
  }
}

/// Reads `fd` to its end, at most kMaxInputBytes + 1 bytes. `wait`: not a regular file, so each
/// read waits (poll) with what is left of kInputTimeout_s.
std::string readBounded(int fd, bool wait, const std::string& name) {
  const Clock::time_point deadline =
      Clock::now() +
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kInputTimeout_s));
  std::string out;
  char buf[1 << 16];
  for (;;) {
    if (wait) waitReadable(fd, deadline, name);
    const std::size_t want = std::min(sizeof buf, kMaxInputBytes + 1 - out.size());
    const ssize_t n = ::read(fd, buf, want);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) {
      if (!wait) waitReadable(fd, deadline, name);  // non-blocking standard input
      continue;
    }
    if (n < 0) readError(name, errno);
    if (n == 0) return out;
    out.append(buf, static_cast<std::size_t>(n));
    if (out.size() > kMaxInputBytes) tooLarge(name, "more");
  }
}

std::string readPath(const std::string& path) {
  const bool is_stdin = path == kStdinPath;
  const std::string name = inputName(path);
  FileDescriptor f;
  if (is_stdin) {
    f.fd = STDIN_FILENO;
  } else {
    // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer, forever.
    f.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    f.owned = true;
    if (f.fd < 0 && errno == ENOENT) throw ConfigError(name + ": cannot open file");
    if (f.fd < 0) throw ConfigError(name + ": cannot open file: " + std::strerror(errno));
  }
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) readError(name, errno);
  if (S_ISDIR(st.st_mode))
    throw ConfigError(name + ": cannot open file: expected a YAML file, got a directory");
  const bool regular = S_ISREG(st.st_mode);
  if (regular && static_cast<unsigned long long>(st.st_size) > kMaxInputBytes)
    tooLarge(name, std::to_string(st.st_size) + " bytes");  // before reading any (sparse files)
  return readBounded(f.fd, !regular, name);
}

}  // namespace

std::string inputName(const std::string& path) {
  return path == kStdinPath ? std::string(kStdinName) : path;
}

std::string readInputFile(const std::string& path) {
  if (path != kStdinPath) return readPath(path);
  // Standard input can be read once: keep its text (or its error) for later reads.
  static std::mutex mutex;
  static std::optional<std::string> text, error;
  const std::lock_guard<std::mutex> lock(mutex);
  if (!text && !error) {
    try {
      text = readPath(path);
    } catch (const ConfigError& e) {
      error = e.what();
    }
  }
  if (error) throw ConfigError(*error);
  return *text;
}

}  // namespace opspace
