#include "opspace/runner/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace opspace {

namespace {
constexpr double kMm = 1e3;
constexpr double kDegPerRad = 180.0 / M_PI;
constexpr double kTimeEps = 1e-9;  // s: window edges are multiples of the control period
}  // namespace

const char* runFlagName(RunFlag f) {
  switch (f) {
    case kRunSingular:
      return "singular";
    case kRunSaturated:
      return "saturated";
    case kRunGoalNotReached:
      return "goal_not_reached";
    case kRunDiverged:
      return "diverged";
    case kRunFailed:
      return "failed";
    case kRunUnreachable:
      return "unreachable";
  }
  return "?";
}

std::string flagsText(unsigned flags) {
  std::string out;
  for (int i = 0; i < kRunFlagCount; ++i)
    if (flags & (1u << i))
      out += (out.empty() ? "" : "+") + std::string(runFlagName(static_cast<RunFlag>(1u << i)));
  return out;
}

long exitWindowCycles(const TaskGains& g, double dt) {
  const double kp = std::min(g.kp_pos, g.kp_ori);
  if (!(kp > 0.0)) return std::numeric_limits<long>::max() / 2;  // no restoring loop: all
  return std::max(1L, std::lround(1.0 / (std::sqrt(kp) * dt)));
}

void MetricsAccumulator::Errors::add(double pos, double ori) {
  sum_pos2 += pos * pos;
  sum_ori2 += ori * ori;
  max_pos = std::max(max_pos, pos);
  max_ori = std::max(max_ori, ori);
  ++n;
}

MetricsAccumulator::MetricsAccumulator(const MetricSettings& settings) : set_(settings) {}

void MetricsAccumulator::addCycle(const CycleSample& c) {
  path_.add(c.pos_err_m, c.ori_err_rad);
  ref_.add(c.pos_err_ref_m, c.ori_err_ref_rad);
  if (set_.has_window && c.t >= set_.window.start_s - kTimeEps &&
      c.t <= set_.window.end_s + kTimeEps) {
    win_path_.add(c.pos_err_m, c.ori_err_rad);
    win_ref_.add(c.pos_err_ref_m, c.ori_err_ref_rad);
  }
  last_pos_ = c.pos_err_m;
  last_ori_ = c.ori_err_rad;
  const double ratio = c.tau_cmd.cwiseAbs().cwiseQuotient(set_.tau_limit).maxCoeff();
  peak_ratio_ = std::max(peak_ratio_, ratio);
  if (c.reanchored) {
    exit_left_ = set_.exit_cycles + 1;  // this cycle and the window after it
    any_reanchor_ = true;
  }
  if (exit_left_ > 0) {
    peak_exit_ratio_ = std::max(peak_exit_ratio_, ratio);
    --exit_left_;
  }
  if (cycles_ > 0)
    peak_rate_ = std::max(peak_rate_, (c.tau_cmd - prev_tau_).cwiseAbs().maxCoeff() / set_.dt);
  prev_tau_ = c.tau_cmd;
  peak_speed_ = std::max(peak_speed_, c.qd.cwiseAbs().maxCoeff());
  if (c.host_singular) singular_s_ += set_.dt;
  unreachable_m_ += c.unreachable_m_s * set_.dt;
  if (c.saturated) ++saturated_;
  any_singular_solve_ = any_singular_solve_ || c.singular_solve;
  const bool under = c.goal_pos_err_m * kMm <= set_.goal.pos_floor_mm &&
                     c.goal_ori_err_rad * kDegPerRad <= set_.goal.ori_floor_deg;
  if (!under) {
    goal_since_ = -1;
  } else if (goal_since_ < 0) {
    goal_since_ = c.t;
  }
  ++cycles_;
}

void MetricsAccumulator::finish(RunMetrics& m, double reference_end_s) const {
  const auto rms = [](double sum2, long n) { return std::sqrt(sum2 / std::max<long>(n, 1)); };
  m.rms_pos_err_mm = kMm * rms(path_.sum_pos2, path_.n);
  m.max_pos_err_mm = kMm * path_.max_pos;
  m.final_pos_err_mm = kMm * last_pos_;
  m.rms_ori_err_deg = kDegPerRad * rms(path_.sum_ori2, path_.n);
  m.max_ori_err_deg = kDegPerRad * path_.max_ori;
  m.final_ori_err_deg = kDegPerRad * last_ori_;
  m.rms_pos_err_ref_mm = kMm * rms(ref_.sum_pos2, ref_.n);
  m.max_pos_err_ref_mm = kMm * ref_.max_pos;
  m.rms_ori_err_ref_deg = kDegPerRad * rms(ref_.sum_ori2, ref_.n);
  m.max_ori_err_ref_deg = kDegPerRad * ref_.max_ori;
  m.has_window = set_.has_window && win_path_.n > 0;
  if (m.has_window) {
    m.win_start_s = set_.window.start_s;
    m.win_end_s = set_.window.end_s;
    m.win_rms_pos_err_mm = kMm * rms(win_path_.sum_pos2, win_path_.n);
    m.win_max_pos_err_mm = kMm * win_path_.max_pos;
    m.win_rms_ori_err_deg = kDegPerRad * rms(win_path_.sum_ori2, win_path_.n);
    m.win_max_ori_err_deg = kDegPerRad * win_path_.max_ori;
    m.win_rms_pos_err_ref_mm = kMm * rms(win_ref_.sum_pos2, win_ref_.n);
    m.win_max_pos_err_ref_mm = kMm * win_ref_.max_pos;
    m.win_rms_ori_err_ref_deg = kDegPerRad * rms(win_ref_.sum_ori2, win_ref_.n);
    m.win_max_ori_err_ref_deg = kDegPerRad * win_ref_.max_ori;
  }
  // The goal: under the floors from time_to_goal_s to the end of a run that ran to its end.
  m.reference_end_s = reference_end_s;
  m.goal_deadline_s = reference_end_s + set_.settle_s;
  m.has_time_to_goal = goal_since_ >= 0 && cycles_ >= set_.expected_cycles;
  m.time_to_goal_s = m.has_time_to_goal ? goal_since_ : 0.0;
  m.goal_reached = m.has_time_to_goal && m.time_to_goal_s <= m.goal_deadline_s + kTimeEps;
  if (!m.goal_reached) m.flags |= kRunGoalNotReached;
  m.peak_cmd_torque_ratio = peak_ratio_;
  m.peak_exit_torque_ratio = peak_exit_ratio_;
  m.has_exit = any_reanchor_;
  m.saturated_fraction = static_cast<double>(saturated_) / std::max<long>(cycles_, 1);
  if (saturated_ > 0) m.flags |= kRunSaturated;
  if (any_singular_solve_) m.flags |= kRunSingular;
  m.peak_torque_rate_Nm_s = peak_rate_;
  m.peak_joint_speed_rad_s = peak_speed_;
  m.time_singular_s = singular_s_;
  m.unreachable_mm = kMm * unreachable_m_;
  if (m.unreachable_mm > set_.goal.pos_floor_mm) m.flags |= kRunUnreachable;
  m.cycles = cycles_;
}

}  // namespace opspace
