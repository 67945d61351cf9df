#include "run_log_thread.hpp"

namespace opspace {

RunLogThread::RunLogThread(bool threaded, const Scenario& s, const Scenario* window_sibling,
                           const Trajectory& original, bool write_trace,
                           SingularWindowCache* cache) {
  if (!threaded) {
    log_.emplace(s, window_sibling, original, write_trace, cache);
    return;
  }
  for (auto& c : chunks_) c.reserve(kChunkCycles);
  thread_ = std::thread([this, &s, window_sibling, &original, write_trace, cache] {
    consume(s, window_sibling, original, write_trace, cache);
  });
}

RunLogThread::~RunLogThread() {
  if (!thread_.joinable()) return;
  close();
  thread_.join();
}

void RunLogThread::add(const LoggedCycle& c) {
  if (!thread_.joinable()) {
    log_->add(c);
    return;
  }
  std::vector<Record>& chunk = chunks_[handed_ % kChunks];  // handed_ is ours to change
  chunk.push_back({c.t, c.q, c.qd, c.tau_applied, c.reference, c.out, c.saturated, c.reanchored});
  if (chunk.size() == kChunkCycles) handOver();
}

/// The chunk being filled goes to the thread; then wait until the next one is free.
void RunLogThread::handOver() {
  std::unique_lock<std::mutex> lock(mutex_);
  ++handed_;
  changed_.notify_all();
  changed_.wait(lock, [this] { return handed_ - logged_ < kChunks; });
}

void RunLogThread::close() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

void RunLogThread::finish() {
  if (!thread_.joinable()) return;
  if (!chunks_[handed_ % kChunks].empty()) handOver();
  close();
  thread_.join();
  if (error_) std::rethrow_exception(error_);
}

void RunLogThread::logChunk(std::vector<Record>& chunk) {
  if (!error_) {
    try {
      for (const Record& r : chunk)
        log_->add({r.t, r.q, r.qd, r.reference, r.out, r.tau_applied, r.saturated, r.reanchored});
    } catch (...) {
      error_ = std::current_exception();
    }
  }
  chunk.clear();
}

/// The thread: builds the log, then logs each chunk handed over, in order, until closed.
void RunLogThread::consume(const Scenario& s, const Scenario* window_sibling,
                           const Trajectory& original, bool write_trace,
                           SingularWindowCache* cache) {
  try {
    log_.emplace(s, window_sibling, original, write_trace, cache);
  } catch (...) {
    error_ = std::current_exception();
  }
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return logged_ < handed_ || closed_; });
    if (logged_ == handed_) return;  // closed, and every chunk logged
    std::vector<Record>& chunk = chunks_[logged_ % kChunks];
    lock.unlock();
    logChunk(chunk);
    lock.lock();
    ++logged_;
    changed_.notify_all();
  }
}

}  // namespace opspace
