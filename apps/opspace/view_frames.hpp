// What `opspace run --visualize` and `opspace snapshot` hand the viewer
// (opspace/viewer/viewer.hpp): a runner cycle as a frame, and the scenario's desired path.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "opspace/config/scenario.hpp"
#include "opspace/runner/bench.hpp"
#include "opspace/runner/closed_loop.hpp"
#include "opspace/viewer/viewer.hpp"

namespace opspace::cli {

inline sim::ViewFrame toViewFrame(const CycleView& c) {
  sim::ViewFrame f;
  f.t = c.t;
  f.q = c.q;
  f.desired = c.desired;
  f.mode = c.mode != nullptr ? c.mode : "";
  f.strategy_active = c.strategy_active;
  f.host_active = c.host_active;
  f.directions = c.directions;
  return f;
}

/// The desired control-point positions of the scenario's (original) trajectory, n + 1 samples.
inline std::vector<Vec3> desiredPath(const Scenario& s, int n = 200) {
  const Trajectory tr = buildTrajectory(s);
  const double t1 = std::max(tr.endTime(), tr.startTime());
  std::vector<Vec3> out;
  for (int i = 0; i <= n; ++i)
    out.push_back(tr.evaluate(tr.startTime() + (t1 - tr.startTime()) * i / n).pose.translation());
  return out;
}

/// "" when `opspace snapshot --xvfb` can run here, else why not (one line).
std::string snapshotProblem();

/// The bench's drawing process (cmd_snapshot.cpp; opspace/runner/bench_pictures.hpp): `opspace
/// snapshot --frames -` (self_exe) on an Xvfb of its own, 640x480 pictures into `figures`.
std::vector<std::string> snapshotDrawCommand(const std::string& self_exe,
                                             const std::string& figures);

}  // namespace opspace::cli
