#include "opspace/runner/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace opspace {

void MetricsAccumulator::addCycle(double pos_err_m, double ori_err_rad, const Vec6& tau_cmd,
                                  const Vec6& tau_limit, bool saturated, const Vec6& qd,
                                  bool singular, double dt) {
  sum_pos2_ += pos_err_m * pos_err_m;
  sum_ori2_ += ori_err_rad * ori_err_rad;
  max_pos_ = std::max(max_pos_, pos_err_m);
  max_ori_ = std::max(max_ori_, ori_err_rad);
  last_pos_ = pos_err_m;
  last_ori_ = ori_err_rad;
  peak_ratio_ = std::max(peak_ratio_, (tau_cmd.cwiseAbs().cwiseQuotient(tau_limit)).maxCoeff());
  if (cycles_ > 0) peak_rate_ = std::max(peak_rate_, (tau_cmd - prev_tau_).cwiseAbs().maxCoeff() / dt);
  prev_tau_ = tau_cmd;
  peak_speed_ = std::max(peak_speed_, qd.cwiseAbs().maxCoeff());
  if (singular) singular_s_ += dt;
  if (saturated) ++saturated_;
  ++cycles_;
}

void MetricsAccumulator::finish(RunMetrics& m) const {
  const double n = std::max<long>(cycles_, 1);
  m.rms_pos_err_mm = 1e3 * std::sqrt(sum_pos2_ / n);
  m.max_pos_err_mm = 1e3 * max_pos_;
  m.final_pos_err_mm = 1e3 * last_pos_;
  const double deg = 180.0 / M_PI;
  m.rms_ori_err_deg = deg * std::sqrt(sum_ori2_ / n);
  m.max_ori_err_deg = deg * max_ori_;
  m.final_ori_err_deg = deg * last_ori_;
  m.peak_cmd_torque_ratio = peak_ratio_;
  m.saturated_fraction = saturated_ / n;
  m.peak_torque_rate_Nm_s = peak_rate_;
  m.peak_joint_speed_rad_s = peak_speed_;
  m.time_singular_s = singular_s_;
  m.cycles = cycles_;
}

}  // namespace opspace
