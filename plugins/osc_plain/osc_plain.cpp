#include "osc_plain.hpp"

namespace opspace::strategies {

void OscPlain::configure(const Params& p, const Model& /*model*/) {
  fallback_ = oscFallbackParams().read(p);
  ws_.resize(6);
}

void OscPlain::compute(const StrategyInput& in, StrategyOutput& out) {
  const Vec6 f_star = computeTaskAccel(in.gains, in.data, in.desired);
  ws_.J = in.data.J_0;
  ws_.F_star = f_star;
  ws_.Jdot_qdot = in.data.Jdot_qdot_0;
  out.mode = "osc";
  out.rows_removed = 0;
  out.singularity_type = 0;
  const SolveStatus status = computeTaskInertia(in.data, ws_, 0.0, fallback_.rcond_min);
  finishOscCycle(in, ws_, status, f_star, out);
}

}  // namespace opspace::strategies
