// How a command's failure ends the program: one logged line and an exit code that says which
// kind (2: bad input, 1: anything else). main() and `opspace run-batch` (each run) share it.
#pragma once

namespace opspace::cli {

/// A command that must end the program with `code` after it logged why itself.
struct ExitCode {
  int code;
};

/// Inside a catch block: logs the exception in flight as main() does ("opspace: error: ..." or
/// "opspace: plugin error: ...") and returns its exit code: 2 for ConfigError, ChildProcessError
/// and PluginError, 1 for any other exception.
int logCurrentError();

}  // namespace opspace::cli
