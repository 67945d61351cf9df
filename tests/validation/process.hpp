// Runs the real `opspace` program and captures its exit status, stdout and stderr.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace opspace::test {

struct ProcessResult {
  int status = 0;  ///< As from waitpid.
  std::string out, err;

  bool signaled() const { return WIFSIGNALED(status); }
  int exitCode() const { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }
  /// "exit 2" or "signal 11", for messages.
  std::string how() const {
    return signaled() ? "signal " + std::to_string(WTERMSIG(status))
                      : "exit " + std::to_string(exitCode());
  }
};

inline std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `args` (args[0] the program) with stdout and stderr to files in `scratch`, and waits.
/// `stdin_path`: the file standard input reads (default: /dev/null); `cwd`: the working folder
/// (default: this process's).
inline ProcessResult runProcess(const std::vector<std::string>& args, const std::string& scratch,
                                const std::string& stdin_path = "/dev/null",
                                const std::string& cwd = "") {
  const std::string out = scratch + "/stdout.txt", err = scratch + "/stderr.txt";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, stdin_path.c_str(), O_RDONLY, 0);
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&fa, cwd.c_str());
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> a = args;
  std::vector<char*> argv;
  for (auto& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, a[0].c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot start " + a[0] + ": " + std::strerror(rc));
  ProcessResult r;
  while (::waitpid(pid, &r.status, 0) < 0 && errno == EINTR) {
  }
  r.out = readAll(out);
  r.err = readAll(err);
  return r;
}

}  // namespace opspace::test
