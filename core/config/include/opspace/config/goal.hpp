// When a run has reached its goal: the floors and the settling allowance, defined once here and
// used by the run status (goal_not_reached), time_to_goal_s / goal_reached in summary.json and,
// through those, the benchmark's goal claims (which extend the deadline to what the run's
// nonsingular twin measured when that is later: docs/benchmark-claims.md).
//
// A run reaches its goal when, from some time on until its end, the errors against the original
// goal pose stay under both floors, and that time is at most the end of the reference in use
// (after any restarts) plus settle_s.
//
// settle_s, when not given, is the 2 % settling time of the PD error dynamics of eq. 3,
//   e'' + kv e' + kp e = 0,  e(0) = 1, e'(0) = 0:  the last time |e(t)| >= 0.02,
// the slower of the position (kp_pos, kv_pos) and orientation (kp_ori, kv_ori) loops. The 2 %
// band is the textbook settling criterion, a choice: an error of up to 50 floors (50 mm, 25 deg)
// left when the reference ends decays under the floors within settle_s under the decoupled
// closed loop. At kp = 400 1/s^2, kv = 40 1/s (critically damped, wn = 20 rad/s) it solves
// (1 + wn t) e^(-wn t) = 0.02: wn t = 5.834, settle_s = 0.2917 s. The restart's minimum duration
// (trajectory.restart_min_duration_s) is not added: a restart already moves the end of the
// reference in use to at least its start plus that duration.
#pragma once

#include <optional>

#include "opspace/plugin/task.hpp"

namespace opspace {

struct GoalConfig {
  double pos_floor_mm = 1.0;       ///< Position floor (quantisation alone gives about 0.1 mm).
  double ori_floor_deg = 0.5;      ///< Orientation floor (quantisation alone: about 0.02 deg).
  std::optional<double> settle_s;  ///< Absent: derived from the gains (goalSettleTime).
};

/// Band of the derived settling time (fraction of the initial error).
inline constexpr double kGoalSettleBand = 0.02;

/// The last time t >= 0 at which |e(t)| >= band for e'' + kv e' + kp e = 0, e(0) = 1,
/// e'(0) = 0 (closed form per damping case, refined by bisection); +inf when kp <= 0 or
/// kv <= 0 (the error does not decay).
double pdSettlingTime(double kp, double kv, double band = kGoalSettleBand);

/// settle_s of the goal: the configured value, or the slower loop's pdSettlingTime.
double goalSettleTime(const GoalConfig& goal, const TaskGains& gains);

}  // namespace opspace
