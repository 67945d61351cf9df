#include "run_log.hpp"

#include <cmath>

#include "opspace/math/osc.hpp"
#include "opspace/math/so3.hpp"
#include "opspace/plugin/potential_util.hpp"
#include "opspace/runner/singular_window.hpp"

namespace opspace {

namespace {

MetricSettings settingsOf(const Scenario& s, const Scenario* window_sibling,
                          SingularWindowCache* cache) {
  MetricSettings m;
  m.tau_limit = s.robot.torqueLimits();
  m.dt = s.dt();
  m.expected_cycles = s.cycles();
  m.goal = s.goal;
  m.settle_s = goalSettleTime(s.goal, s.gains);
  const std::optional<TimeWindow> w = runSingularWindow(s, window_sibling, cache);
  m.has_window = w.has_value();
  if (w) m.window = *w;
  m.exit_cycles = exitWindowCycles(s.gains, s.dt());
  return m;
}

}  // namespace

RunLog::RunLog(const Scenario& s, const Scenario* window_sibling, const Trajectory& original,
               bool write_trace, SingularWindowCache* cache)
    : original_(original),
      truth_(s.robot),
      truth_data_(truth_),
      measure_(hostMeasureOf(truth_)),
      acc_(settingsOf(s, window_sibling, cache)),
      trace_(write_trace ? s.cycles() : 0, measure_),
      write_trace_(write_trace) {}

HostReading RunLog::add(const LoggedCycle& c) {
  computeForwardKinematics(truth_, truth_data_, c.q);
  computeJacobian(truth_, truth_data_);
  const TaskTarget path = original_.evaluate(c.t);
  const Vec6 e = computeTaskError(truth_data_.T_0c, path.pose);
  const Vec6 e_ref = computeTaskError(truth_data_.T_0c, c.reference.pose);
  const Vec6 e_goal = computeTaskError(truth_data_.T_0c, original_.goal());
  const HostReading host = readHostMeasure(measure_, truth_, truth_data_, c.q);

  CycleSample cs;
  cs.t = c.t;
  cs.pos_err_m = e.head<3>().norm();
  cs.ori_err_rad = e.tail<3>().norm();
  cs.pos_err_ref_m = e_ref.head<3>().norm();
  cs.ori_err_ref_rad = e_ref.tail<3>().norm();
  cs.goal_pos_err_m = e_goal.head<3>().norm();
  cs.goal_ori_err_rad = e_goal.tail<3>().norm();
  cs.tau_cmd = c.out.tau;
  cs.qd = c.qd;
  cs.saturated = c.saturated;
  cs.singular_solve = c.out.status == SolveStatus::kSingular;
  cs.host_singular = host.singular;
  cs.reanchored = c.reanchored;
  cs.unreachable_m_s =
      unreachableSpeed(truth_, truth_data_, c.reference.twist.head<3>(), host.flags);
  acc_.addCycle(cs);
  if (!write_trace_) return host;

  TraceRow r;
  r.t = c.t;
  r.q = c.q;
  r.qd = c.qd;
  r.tau_cmd = c.out.tau;
  r.tau_applied = c.tau_applied;
  r.pos = truth_data_.T_0c.translation();
  r.pos_des = path.pose.translation();
  r.rot = rotationLog(truth_data_.T_0c.linear());
  r.rot_des = rotationLog(path.pose.linear());
  r.pos_err_mm = 1e3 * cs.pos_err_m;
  r.ori_err_deg = cs.ori_err_rad * 180.0 / M_PI;
  r.pos_err_ref_mm = 1e3 * cs.pos_err_ref_m;
  r.ori_err_ref_deg = cs.ori_err_ref_rad * 180.0 / M_PI;
  for (int i = 0; i < 3; ++i) r.measures[i] = host.values[i];
  r.sigma_min = trace_sigma_.computeSigmaMin(truth_data_, 1.0);
  r.host_singular = cs.host_singular;
  r.mode = c.out.mode;
  r.active = c.out.singular.active;
  r.rows_removed = c.out.rows_removed;
  r.restart = c.reanchored;
  trace_.add(r);
  return host;
}

void RunLog::finish(RunMetrics& m, double reference_end_s) const {
  acc_.finish(m, reference_end_s);
}

}  // namespace opspace
