// The desired motion of the control point and the task-space gains of eq. 3.
#pragma once

#include "opspace/math/types.hpp"

namespace opspace {

/// Desired motion of the control point, in {0}: pose (position p_04, orientation R_06), twist
/// [v; w] and acceleration [v'; w'] (6 each).
struct TaskTarget {
  Iso3 pose = Iso3::Identity();
  Vec6 twist = Vec6::Zero();
  Vec6 accel = Vec6::Zero();
};

/// Task-space PD gains of eq. 3 (units 1/s^2 and 1/s), applied per axis of {0}.
struct TaskGains {
  double kp_pos = 400.0;
  double kv_pos = 40.0;
  double kp_ori = 400.0;
  double kv_ori = 40.0;
};

}  // namespace opspace
