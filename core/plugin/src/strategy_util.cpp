#include "opspace/plugin/strategy_util.hpp"

namespace opspace {

Vec6 computePotentialsTorque(const StrategyInput& in, const Vec6& task_accel,
                             const SingularitySet& singular) {
  Vec6 sum = Vec6::Zero();
  const PotentialInput pin{in.model, in.data, in.desired, task_accel, singular, in.t};
  for (std::size_t i = 0; i < in.num_potentials; ++i) {
    Vec6 g0 = Vec6::Zero();
    in.potentials[i]->compute(pin, g0);
    sum += g0;
  }
  return sum;
}

const ParamTable<OscFallback>& oscFallbackParams() {
  static const ParamTable<OscFallback> t = ParamTable<OscFallback>().real(
      "rcond_min", 1e-12, "", 0.0, 1e-2,
      "Reciprocal condition of J A^-1 J^T below which the solve reports 'singular' "
      "and the torque falls back to b + g - A kd q' (kd: safety.fallback_kd_per_s)",
      &OscFallback::rcond_min);
  return t;
}

void addOscFallbackParams(ParamSchema& s) {
  for (const auto& spec : oscFallbackParams().schema().specs()) s.add(spec);
}

OscFallback oscFallbackFromParams(const Params& p) {
  return oscFallbackParams().read(p);
}

void finishOscCycle(const StrategyInput& in, const OscWorkspace& ws, SolveStatus status,
                    const Vec6& task_accel, StrategyOutput& out) {
  out.status = status;
  if (status != SolveStatus::kOk) {
    out.mode = "singular_hold";
    out.tau = computeSafeHoldTorque(in.data, in.safe_hold_kd);
    return;
  }
  const Vec6 gamma0 = computePotentialsTorque(in, task_accel, out.singular);
  out.tau = computeOscTorque(in.data, ws, gamma0, in.compensation);
}

void computeCollapsedControl(const StrategyInput& in, const CollapseSpec& spec,
                             CollapseWorkspace& ws, const OscFallback& fallback,
                             StrategyOutput& out) {
  const Vec6 f_star = computeTaskAccel(in.gains, in.data, in.desired);
  out.rows_removed = collapseTask(spec, in.data, f_star, ws);
  out.damping = ws.damping.size() > 0 ? ws.damping.maxCoeff() : 0.0;
  out.mode = ws.blended > 0 ? "blending" : (out.rows_removed > 0 ? "collapsed" : "osc");
  if (ws.osc.rows() == 0) {  // every direction removed: N = I
    out.status = SolveStatus::kOk;
    const Vec6 gamma0 = computePotentialsTorque(in, f_star, out.singular);
    out.tau =
        gamma0 + (in.compensation == NullSpaceCompensation::kFull ? Vec6(in.data.b + in.data.g)
                                                                  : Vec6::Zero());
    return;
  }
  const SolveStatus status = computeCollapsedTaskInertia(in.data, ws, fallback.rcond_min);
  finishOscCycle(in, ws.osc, status, f_star, out);
}

}  // namespace opspace
