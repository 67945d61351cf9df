// The frames of a run that the bench draws, recorded by the run itself (`opspace run
// --snapshot-frames` writes OUT/snapshot_frames.json) and drawn by `opspace snapshot --frames`:
// the pictures come from the run's own states, with no second simulation.
//
// Which frames: the start, and the first cycle after the start that the host detector flags;
// when there is none, or the run starts singular (the escapes), the middle of the run (its
// last cycle if it ended first). Each with the path of the control point so far.
#pragma once

#include <string>
#include <vector>

#include "opspace/config/scenario.hpp"
#include "opspace/runner/closed_loop.hpp"
#include "opspace/viewer/viewer.hpp"

namespace opspace::cli {

struct SnapshotFrame {
  double at = 0.0;  ///< The time the picture is named for (s): the cycle's, or the one asked.
  sim::ViewFrame frame;
  std::vector<Vec3> trail;  ///< Control-point positions up to the frame (every 10th cycle).
};

struct SnapshotFrames {
  std::string scenario;    ///< Its name: the pictures are <scenario>_t<at>.png.
  std::string robot_file;  ///< The robot description drawn (absolute path).
  std::vector<Vec3> desired_path;
  std::vector<SnapshotFrame> frames;
};

/// Builds the frames of one run cycle by cycle (RunOptions::on_cycle).
class SnapshotRecorder {
 public:
  explicit SnapshotRecorder(const Scenario& s);
  void observe(const CycleView& c);
  /// The start and the singular (or middle, or last) frame; empty before the first cycle.
  SnapshotFrames result() const;

 private:
  SnapshotFrames base_;
  long mid_cycle_ = 0;
  double mid_t_ = 0.0;
  long k_ = 0;
  bool start_singular_ = false;
  std::vector<Vec3> trail_;
  std::vector<SnapshotFrame> start_, singular_, mid_;  // empty, or the one frame
  sim::ViewFrame last_;
};

/// The file's text (JSON; deterministic for a run).
std::string snapshotFramesJson(const SnapshotFrames& f);
/// Reads a file written by snapshotFramesJson. Throws ConfigError naming the file, line and key.
SnapshotFrames readSnapshotFrames(const std::string& path);

}  // namespace opspace::cli
