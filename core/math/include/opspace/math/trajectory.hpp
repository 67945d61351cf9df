// Task-space trajectories owned by the host: pose waypoints with durations, straight lines for
// position, slerp for orientation, quintic timing (zero speed and acceleration at each waypoint);
// and the restart of the paper's Section 8.
#pragma once

#include <vector>

#include "opspace/math/task_target.hpp"
#include "opspace/math/types.hpp"

namespace opspace {

/// A waypoint: the pose to reach and the time (s) to take from the previous one.
struct Waypoint {
  Iso3 pose = Iso3::Identity();  ///< position p_04 and orientation R_06 in {0}
  double duration_s = 1.0;
};

/// A piecewise trajectory. Evaluation never allocates.
class Trajectory {
 public:
  Trajectory() = default;
  /// Starts at `start` at time t0 (s) and visits the waypoints in order.
  Trajectory(const Iso3& start, const std::vector<Waypoint>& waypoints, double t0 = 0.0);

  /// Desired pose, twist and acceleration at time t; before t0 the start, after the end the
  /// last pose at rest.
  TaskTarget evaluate(double t) const;
  double startTime() const;
  double endTime() const;
  const Iso3& goal() const;

  /// Paper Section 8: a new trajectory from the current pose, twist and acceleration (at time t)
  /// to the same final goal, ending at the original end time, or after `min_duration_s` if less
  /// remains. The first segment is a quintic (in position, and in theta with R = R0 exp(theta))
  /// that matches pose, twist and acceleration at t and the original's pose, twist and
  /// acceleration at its end (a waypoint, at rest); the rest of the original waypoints that lie
  /// after t are kept.
  Trajectory restartedFrom(double t, const Iso3& pose, const Vec6& twist, const Vec6& accel,
                           double min_duration_s) const;

 private:
  struct Segment {
    double t0 = 0.0, t1 = 0.0;
    Iso3 from = Iso3::Identity(), to = Iso3::Identity();
    Vec6 v0 = Vec6::Zero();  ///< Initial twist (restart segments only).
    Vec6 a0 = Vec6::Zero();  ///< Initial acceleration [v'; w'] (restart segments only).
  };
  std::vector<Segment> segments_;
  Iso3 start_ = Iso3::Identity();
  double t0_ = 0.0;
};

}  // namespace opspace
