// What `opspace run --visualize` and `opspace snapshot` hand the viewer (opspace/sim/viewer.hpp):
// a runner cycle as a frame, and the scenario's desired path.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "opspace/runner/bench.hpp"
#include "opspace/runner/closed_loop.hpp"
#include "opspace/scenario.hpp"
#include "opspace/sim/viewer.hpp"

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

/// The bench report's pictures (cmd_snapshot.cpp): per scenario, `opspace snapshot` of the run
/// of the controller that uses the scenario's own strategy (else the first controller), repeat
/// 0, at the start and at the first cycle the host detector flags (from its trace.csv; the
/// middle of the run if it never does), into out_dir/figures/<scenario>_t<T>.png. Each is its
/// own process (self_exe); a failure costs that scenario's pictures only, with one line.
/// Messages name shown_dir (the output folder out_dir, a staging folder, is swapped in for).
void writeBenchSnapshots(const BenchConfig& bench, const std::string& out_dir,
                         const std::string& shown_dir, const std::string& self_exe);

}  // namespace opspace::cli
