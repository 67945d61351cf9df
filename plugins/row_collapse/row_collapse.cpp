#include "row_collapse.hpp"

#include <limits>

namespace opspace::strategies {

ParamSchema RowCollapse::schema() {
  ParamSchema s;
  addSingularityDetectorParams(s);
  s.addBool("blend", false,
            "Ramp each degenerate row out with the detector's C1 weight (soft constraint of "
            "weight 1/rho, rho = mu w/(1-w); core/collapse.hpp) instead of switching");
  s.addDouble("blend_damping", 1.0, "", 1e-6, 1e6,
              "mu of the blend over the mean diagonal of the linear/angular block of J A^-1 J^T");
  s.addBool("restart_on_exit", true,
            "Ask the host to re-anchor the reference (Sec. 8) before a removed row regains "
            "weight: a lock released (full or partial exit) or, with blend, a weight leaving 1 "
            "(once per activation)");
  s.addBool("restart_on_entry", true,
            "Ask the host to re-anchor the reference when a lock becomes active (full or "
            "partial entry): the kept rows continue with zero PD error");
  addOscFallbackParams(s);
  s.addBool("report_sigma_min", false,
            "Report sigma_min of the homogeneous collapsed J (k x k eigenvalues; else NaN)");
  s.addDouble("sigma_length_m", 0.5, "m", 1e-3, 10.0,
              "Characteristic length L of sigma_min: linear rows divided by L");
  return s;
}

void RowCollapse::configure(const Params& p, const Model& /*model*/) {
  detector_ = SingularityDetector(singularityDetectorConfig(p));
  blend_ = p.getBool("blend");
  blend_damping_ = p.getDouble("blend_damping");
  restart_on_exit_ = p.getBool("restart_on_exit");
  restart_on_entry_ = p.getBool("restart_on_entry");
  fallback_ = oscFallbackFromParams(p);
  report_sigma_ = p.getBool("report_sigma_min");
  length_m_ = p.getDouble("sigma_length_m");
  reset();
}

void RowCollapse::reset() {
  detector_.reset();
  singular_ = SingularitySet{};
}

void RowCollapse::decide(const DecisionInput& in, StrategyDecision& decision) {
  detector_.update(in.model, in.data, singular_);
  // On every change of the active set (Section 8). Switched, a row returns whole when its lock is
  // released; blended, it starts to return when its weight leaves 1 (it fades in from there,
  // against the re-anchored reference) and the lock is released when the weight is back at 0.
  const unsigned returning =
      detector_.released() | (blend_ ? detector_.weightReleased() : kNoSingularity);
  decision.reanchor = (restart_on_exit_ && returning != kNoSingularity) ||
                      (restart_on_entry_ && detector_.entered() != kNoSingularity);
}

void RowCollapse::compute(const StrategyInput& in, StrategyOutput& out) {
  out.singular = singular_;
  const SingularitySet& s = out.singular;
  unsigned treated = s.active;  // switched: remove the active rows at once (the paper)
  double mu_t = 0.0, mu_r = 0.0;
  if (blend_) {  // blended: every row with a positive weight, whatever the hysteresis state
    treated = (s.head_weight > 0.0 ? kHeadLock : 0u) | (s.elbow_weight > 0.0 ? kElbowLock : 0u) |
              (s.wrist_weight > 0.0 ? kWristLock : 0u);
    blendDampingScale(in.data, blend_damping_, mu_t, mu_r);
    pumaCollapseSpec(s, treated, s.head_weight, s.elbow_weight, s.wrist_weight, mu_t, mu_r, spec_);
  } else {
    pumaCollapseSpec(s, treated, 1.0, 1.0, 1.0, 0.0, 0.0, spec_);
  }
  computeCollapsedControl(in, spec_, ws_, fallback_, out);
  out.singularity_type = singularityType(treated);
  out.sigma_min = report_sigma_ ? collapsedSigmaMin(ws_, 0x7u, length_m_)
                                : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace opspace::strategies
