// Runs the real `opspace` program (spawnChild) and captures its exit status, stdout and stderr.
#pragma once

#include <sys/wait.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "opspace/process/children.hpp"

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
  ChildIo io;
  io.input_file = stdin_path;
  io.output_file = scratch + "/stdout.txt";
  io.error_file = scratch + "/stderr.txt";
  io.cwd = cwd;
  const pid_t pid = spawnChild(args, io);
  ProcessResult r;
  if (waitChild(pid, r.status) != pid) throw std::runtime_error("cannot wait for " + args[0]);
  r.out = readAll(io.output_file);
  r.err = readAll(io.error_file);
  return r;
}

}  // namespace opspace::test
