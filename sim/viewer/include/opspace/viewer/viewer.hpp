// The arm on screen: Simbody's Visualizer (the simbody-visualizer program) drawing the PUMA from
// its RobotDescription, for `opspace run --visualize` and `opspace snapshot`. SimTK-free on
// purpose (pimpl): only sim/plant/src and sim/viewer/src include Simbody.
//
// What is drawn (sim/viewer/src/viewer.cpp): links as cylinders and boxes sized from the DH
// lengths, the joint housings and axes, the wrist centre, the actual and desired control-point
// frames, the desired path and the path so far, the mode and active singularities as text, and each
// active singularity's degenerate direction as an arrow at the wrist centre.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "opspace/math/robot_description.hpp"
#include "opspace/math/types.hpp"
#include "opspace/puma/singularity_set.hpp"

namespace opspace::sim {

/// The visualizer cannot be used here; what() is one line saying why.
class ViewerUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One frame of a run.
struct ViewFrame {
  double t = 0.0;                   ///< Time (s).
  Vec6 q = Vec6::Zero();            ///< Joint positions (rad); the actual frame follows from them.
  Iso3 desired = Iso3::Identity();  ///< Desired control-point pose in {0}.
  std::string mode;                 ///< The strategy's mode.
  unsigned strategy_active = 0;     ///< SingularityFlag bits the strategy reports.
  unsigned host_active = 0;         ///< SingularityFlag bits of the host detector.
  SingularitySet directions;        ///< Degenerate directions (unit vectors in {0}).
};

struct ViewerOptions {
  std::string title = "opspace";  ///< First text line (e.g. the scenario name).
  /// Playback speed for Viewer::observe: simulated seconds per wall-clock second (1: real time).
  double rate = 1.0;
  double frames_per_s = 30.0;      ///< Wall-clock frame rate of observe().
  std::vector<Vec3> desired_path;  ///< Desired control-point positions, drawn as a line.
  int width = 0, height = 0;       ///< Window size in pixels (0: the visualizer's own).
};

/// The simbody-visualizer program this build uses, or "" if none was found at configure time.
std::string visualizerProgram();

/// "" when a display looks usable (DISPLAY set and its X server accepting connections), else
/// why not, in a few words ("DISPLAY is not set").
std::string displayProblem();

class Viewer {
 public:
  /// Starts simbody-visualizer on $DISPLAY. Throws ViewerUnavailable (no display, program not
  /// found, or it did not start).
  Viewer(const RobotDescription& description, const ViewerOptions& options);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  /// For every control cycle of a live run: keeps the path so far and, when a frame is due,
  /// waits until its wall-clock time (at options.rate) and draws it.
  void observe(const ViewFrame& frame);
  /// Draws the frame now.
  void draw(const ViewFrame& frame);
  /// Replaces the path drawn so far (snapshots: the actual path up to the frame's time).
  void setTrail(const std::vector<Vec3>& positions);
  /// Draws the last frame observed again and keeps the window for hold_s seconds.
  void finish(double hold_s);
  /// Another scenario in the same window (one viewer for many pictures): its title and desired
  /// path; the path so far is cleared and the camera framed again at the next frame.
  void setScene(const std::string& title, const std::vector<Vec3>& desired_path);

  /// Writes the last frame drawn to a PNG of options.width x options.height, read from the X
  /// server once the visualizer has drawn it (the window resized to that size at the first
  /// picture; scaled when a window manager refuses). Throws std::runtime_error on failure.
  void saveImage(const std::string& png_path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// An X server of its own (Xvfb) on a free display number, for rendering without a display.
/// Sets DISPLAY for this process (and so for the visualizer it starts) while it lives.
class VirtualDisplay {
 public:
  /// "" when Xvfb can be started, else why not ("Xvfb is not installed").
  static std::string problem();
  /// Starts Xvfb with one screen of at least width x height. Throws std::runtime_error.
  VirtualDisplay(int width, int height);
  ~VirtualDisplay();
  VirtualDisplay(const VirtualDisplay&) = delete;
  VirtualDisplay& operator=(const VirtualDisplay&) = delete;
  const std::string& name() const { return name_; }  ///< ":N"

 private:
  int pid_ = -1;
  std::string name_;
  std::string previous_display_;
  bool had_display_ = false;
};

}  // namespace opspace::sim
