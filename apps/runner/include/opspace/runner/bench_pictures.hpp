// The bench's pictures of the arm, drawn while the runs go on. Per scenario one run records the
// frames to draw (`opspace run --snapshot-frames`): the run of the controller that uses the
// scenario's own strategy (else the first controller), repeat 0; these runs start first. As each
// of them ends, its frames file goes, one line, to the standard input of one drawing process for
// the whole bench (`opspace snapshot --frames -`: one Xvfb, one visualizer), which the bench
// waits for after the last run. A failure costs that scenario's pictures only, with one line.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/types.h>

#include "opspace/runner/bench.hpp"

namespace opspace {

/// The controller whose repeat-0 run of `s` records the frames for its pictures.
const BenchController& pictureController(const BenchConfig& bench, const BenchScenario& s);

class BenchPictures {
 public:
  /// Starts `command` (a child, ended with the bench) with the frames files on its stdin;
  /// `figures` is the folder it writes, `shown` the name to print for it.
  BenchPictures(const std::vector<std::string>& command, std::string figures, std::string shown);
  /// Without finish() (an error): ends the process and reaps it, so that it writes nothing more.
  ~BenchPictures();
  BenchPictures(const BenchPictures&) = delete;
  BenchPictures& operator=(const BenchPictures&) = delete;

  pid_t pid() const { return pid_; }
  /// A frames-recording run has ended: its frames file is drawn, or (failed) its scenario is
  /// reported without pictures.
  void runDone(const std::string& scenario, const std::string& run_dir, bool ok);
  /// The pool reaped the process (it ended before its input did).
  void reaped(int status, const struct rusage& usage);
  /// Ends the input, waits for the process, prints how many pictures and what they cost.
  void finish(std::chrono::steady_clock::time_point runs_done);

 private:
  pid_t pid_ = -1;
  int feed_ = -1;  // our end of the process's stdin
  bool ended_ = false;
  int status_ = 0;
  struct rusage usage_ {};
  int failed_runs_ = 0;
  std::string figures_, shown_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace opspace
