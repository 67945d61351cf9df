// Run metrics, measured by the host against the ORIGINAL trajectory (a restart cannot flatter a
// strategy), from the plant's true state, with a fixed singularity detector for every strategy.
#pragma once

#include <cmath>
#include <string>

#include "opspace/plugin/task.hpp"
#include "opspace/robot_model.hpp"
#include "opspace/types.hpp"

namespace opspace {

/// The host's own singular-region detector (fixed, the same for every strategy): |head| and
/// |elbow| below 0.03 m, or |S5| below 0.1 (about 5.7 deg).
struct HostDetector {
  static constexpr double kHeadM = 0.03;
  static constexpr double kElbowM = 0.03;
  static constexpr double kWrist = 0.1;
  /// SingularityFlag bits (task.hpp) of the locks these thresholds detect in `m`; 0: regular.
  static unsigned activeFlags(const SingularityMeasures& m) {
    return (std::abs(m.head_m) < kHeadM ? kHeadLock : 0u) |
           (std::abs(m.elbow_m) < kElbowM ? kElbowLock : 0u) |
           (std::abs(m.wrist) < kWrist ? kWristLock : 0u);
  }
};

struct RunMetrics {
  std::string status = "ok";  ///< ok, saturated, singular, diverged, failed
  std::string failed_plugin;  ///< Plugin (or "plant") at fault when diverged or failed.
  std::string failure;        ///< What happened, one line.
  double rms_pos_err_mm = 0, max_pos_err_mm = 0, final_pos_err_mm = 0;
  double rms_ori_err_deg = 0, max_ori_err_deg = 0, final_ori_err_deg = 0;
  double peak_cmd_torque_ratio = 0;  ///< max_i,k |tau_cmd,i| / tau_max,i before saturation
  double saturated_fraction = 0;     ///< Cycles with any joint saturated / all cycles.
  double peak_torque_rate_Nm_s = 0;  ///< max_i,k |tau_cmd,i(k) - tau_cmd,i(k-1)| / dt
  double peak_joint_speed_rad_s = 0;
  double time_singular_s = 0;        ///< Host detector.
  long restarts = 0;
  long cycles = 0;
};

/// Accumulates the metrics cycle by cycle (no allocation).
class MetricsAccumulator {
 public:
  void addCycle(double pos_err_m, double ori_err_rad, const Vec6& tau_cmd, const Vec6& tau_limit,
                bool saturated, const Vec6& qd, bool singular, double dt);
  /// Fills the error, torque and speed fields of m (status fields are the host's).
  void finish(RunMetrics& m) const;

 private:
  double sum_pos2_ = 0, sum_ori2_ = 0, max_pos_ = 0, max_ori_ = 0, last_pos_ = 0, last_ori_ = 0;
  double peak_ratio_ = 0, peak_rate_ = 0, peak_speed_ = 0, singular_s_ = 0;
  long cycles_ = 0, saturated_ = 0;
  Vec6 prev_tau_ = Vec6::Zero();
};

}  // namespace opspace
