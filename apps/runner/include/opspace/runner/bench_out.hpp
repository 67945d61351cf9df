// The output folder of a bench. A bench only ever replaces what a bench wrote: its marker
// OUT/.opspace-bench.json lists every file and folder the bench wrote, and a folder that holds
// anything else is refused before any run. The new output is built in a staging folder next to
// OUT (OUT.partial-PID, held by a lock while its bench lives) and swapped in with one rename, so
// a failed or interrupted bench leaves the previous results as they were.
#pragma once

#include <string>

namespace opspace {

/// The marker's file name, in the output folder.
constexpr const char* kBenchMarker = ".opspace-bench.json";

/// `out` as an absolute path, symbolic links resolved, without a trailing '/'. Throws
/// ConfigError for an empty path or a folder that holds the working directory (`.`, `..`, `/`):
/// the swap replaces the folder itself.
std::string benchOutDir(const std::string& out);

/// Throws ConfigError unless `dir` (from benchOutDir) does not exist, is an empty folder, or
/// holds only what its marker lists.
void checkBenchOutDir(const std::string& dir);

/// The staging folder of one bench. The constructor removes the staging folders of earlier
/// benches into the same folder that no live bench holds (their lock is free), then makes and
/// locks its own; the destructor removes it (with the old output, after a commit).
class BenchStaging {
 public:
  explicit BenchStaging(const std::string& out_dir);
  ~BenchStaging();
  BenchStaging(const BenchStaging&) = delete;
  BenchStaging& operator=(const BenchStaging&) = delete;

  /// Where the new output is written.
  const std::string& dir() const { return dir_; }
  /// Writes the marker of dir(), checks the output folder again and swaps dir() in for it.
  void commit();

 private:
  std::string out_, root_, dir_;
  int lock_fd_ = -1;
};

}  // namespace opspace
