// The host's log of a run (RunLog: the true state's kinematics, the metrics, the trace text and
// the singular window it needs first) inline in the loop, or on a thread of its own. Nothing of
// the log feeds back into the loop but the per-cycle observer's host reading, so a log thread
// gives the same metrics and trace, byte for byte, while the loop goes on: on an idle second
// core a single run's wall time loses the log's share (docs/performance.md, fifth pass).
//
// The loop copies each cycle into a chunk of kChunkCycles records; a full chunk is handed to the
// thread, which logs it in order. kChunks chunks are reserved at the start, so the loop neither
// allocates nor waits while the thread keeps up, and waits for a free chunk when it does not.
#pragma once

#include <array>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "run_log.hpp"

namespace opspace {

class RunLogThread {
 public:
  /// RunLog(s, window_sibling, original, write_trace, cache), built on the log thread when
  /// `threaded` (what it throws is rethrown by finish()), else here. The arguments must outlive
  /// this object; `cache` is used by the log thread alone until finish().
  RunLogThread(bool threaded, const Scenario& s, const Scenario* window_sibling,
               const Trajectory& original, bool write_trace, SingularWindowCache* cache);
  /// Ends and joins the thread (a run that did not reach finish(): the cycles not yet handed
  /// over are dropped).
  ~RunLogThread();
  RunLogThread(const RunLogThread&) = delete;
  RunLogThread& operator=(const RunLogThread&) = delete;

  /// Logs one cycle: at once inline, else copied for the thread (no allocation).
  void add(const LoggedCycle& c);
  /// Inline only: logs one cycle now and returns the host detector's reading.
  HostReading addNow(const LoggedCycle& c) { return log_->add(c); }
  /// Waits until every cycle added is logged; rethrows what the thread threw. Then log() reads.
  void finish();
  /// The log: inline at any time, threaded after finish().
  const RunLog& log() const { return *log_; }

 private:
  // The last chunk is logged after the loop: 64 cycles, about 0.3 ms of a 4 s run's wall time.
  static constexpr std::size_t kChunkCycles = 64, kChunks = 16;

  /// One cycle's LoggedCycle, with what it refers to copied.
  struct Record {
    double t;
    Vec6 q, qd, tau_applied;
    TaskTarget reference;
    StrategyOutput out;
    bool saturated, reanchored;
  };

  void consume(const Scenario& s, const Scenario* window_sibling, const Trajectory& original,
               bool write_trace, SingularWindowCache* cache);
  void logChunk(std::vector<Record>& chunk);
  void handOver();
  void close();

  std::optional<RunLog> log_;
  std::array<std::vector<Record>, kChunks> chunks_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::size_t handed_ = 0;  ///< Chunks handed to the thread (guarded by mutex_).
  std::size_t logged_ = 0;  ///< Chunks it logged (guarded by mutex_).
  bool closed_ = false;     ///< No more chunks (guarded by mutex_).
  std::exception_ptr error_;
  std::thread thread_;  // last: started once the members it uses exist
};

}  // namespace opspace
