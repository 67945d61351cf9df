#include "row_collapse.hpp"

#include <limits>

#include "opspace/puma/collapse_frame.hpp"

namespace opspace::strategies {

const ParamTable<RowCollapse::Config>& RowCollapse::params() {
  using C = Config;
  static const auto t =
      ParamTable<C>()
          .include(&C::detector, singularityDetectorParams())
          .flag("blend", false,
                "Ramp each degenerate row out with the detector's C1 weight (soft constraint of "
                "weight 1/rho, rho = mu w/(1-w); core/collapse.hpp) instead of switching",
                &C::blend)
          .real("blend_damping", 1.0, "", 1e-6, 1e6,
                "mu of the blend over the mean diagonal of the linear/angular block of "
                "J A^-1 J^T",
                &C::blend_damping)
          .flag("restart_on_exit", true,
                "Ask the host to re-anchor the reference (Sec. 8) before a removed row regains "
                "weight: a lock released (full or partial exit) or, with blend, a weight "
                "leaving 1 (once per activation)",
                &C::restart_on_exit)
          .flag("restart_on_entry", true,
                "Ask the host to re-anchor the reference when a lock becomes active (full or "
                "partial entry): the kept rows continue with zero PD error",
                &C::restart_on_entry)
          .include(&C::fallback, oscFallbackParams())
          .flag("report_sigma_min", false,
                "Report sigma_min of the homogeneous collapsed J (k x k eigenvalues; else NaN)",
                &C::report_sigma)
          .real("sigma_length_m", 0.5, "m", 1e-3, 10.0,
                "Characteristic length L of sigma_min: linear rows divided by L",
                &C::sigma_length_m);
  return t;
}

void RowCollapse::configure(const Params& p, const Model& /*model*/) {
  c_ = params().read(p);
  detector_ = SingularityDetector(c_.detector);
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
      detector_.released() | (c_.blend ? detector_.weightReleased() : kNoSingularity);
  decision.reanchor = (c_.restart_on_exit && returning != kNoSingularity) ||
                      (c_.restart_on_entry && detector_.entered() != kNoSingularity);
}

void RowCollapse::compute(const StrategyInput& in, StrategyOutput& out) {
  out.singular = singular_;
  const SingularitySet& s = out.singular;
  unsigned treated = s.active;  // switched: remove the active rows at once (the paper)
  double mu_t = 0.0, mu_r = 0.0;
  if (c_.blend) {  // blended: every row with a positive weight, whatever the hysteresis state
    treated = (s.head_weight > 0.0 ? kHeadLock : 0u) | (s.elbow_weight > 0.0 ? kElbowLock : 0u) |
              (s.wrist_weight > 0.0 ? kWristLock : 0u);
    blendDampingScale(in.data, c_.blend_damping, mu_t, mu_r);
    pumaCollapseSpec(s, treated, s.head_weight, s.elbow_weight, s.wrist_weight, mu_t, mu_r, spec_);
  } else {
    pumaCollapseSpec(s, treated, 1.0, 1.0, 1.0, 0.0, 0.0, spec_);
  }
  computeCollapsedControl(in, spec_, ws_, c_.fallback, out);
  out.singularity_type = singularityType(treated);
  out.sigma_min = c_.report_sigma ? collapsedSigmaMin(ws_, 0x7u, c_.sigma_length_m)
                                  : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace opspace::strategies
