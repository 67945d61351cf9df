// The bench's report (scripts/report.py --start-on-input), started as the runs end: Python loads
// its libraries (about 0.5 s, one core) while the bench waits for its pictures and writes the
// tables, and run() then lets it read them.
#pragma once

#include <string>
#include <vector>

#include <sys/types.h>

namespace opspace::cli {

class ReportProcess {
 public:
  /// Starts `command` (ending in --start-on-input) in folder `cwd`, its stdin fed by us.
  ReportProcess(const std::vector<std::string>& command, const std::string& cwd);
  /// Without run() (the bench failed): its input ends, so it ends writing nothing; reaped.
  ~ReportProcess();
  ReportProcess(const ReportProcess&) = delete;
  ReportProcess& operator=(const ReportProcess&) = delete;

  /// Sends "go" and waits: the report's exit code, or -1 if it did not exit normally. Throws
  /// Interrupted (every child reaped) after a signal, as waitChild does.
  int run();

 private:
  pid_t pid_ = -1;
  int feed_ = -1;  // our end of its stdin
};

}  // namespace opspace::cli
