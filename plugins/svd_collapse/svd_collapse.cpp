#include "svd_collapse.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "opspace/math/error.hpp"
#include "opspace/puma/puma_geometry.hpp"

namespace opspace::strategies {

const ParamTable<SvdCollapse::Config>& SvdCollapse::params() {
  using C = Config;
  static const auto t =
      ParamTable<C>()
          .real("length_m", 0.5, "m", 1e-3, 10.0,
                "Characteristic length L: linear rows of J_0 divided by L before the SVD",
                &C::length_m)
          .choice<bool>("decomposition", "svd", {{"svd", false}, {"inertia", true}},
                        "svd: left singular vectors of diag(I/L, I) J_0; inertia: eigenvectors of "
                        "J_h A^-1 J_h^T, values sqrt(lambda trace(A)/6)",
                        &C::inertia)
          .real("sigma_enter", 0.04, "", 0.0, 10.0, "A direction is removed below this value",
                [](C& c, double v) { c.th.enter = v; })
          .real("sigma_exit", 0.06, "", 0.0, 10.0, "A removed direction returns above this value",
                [](C& c, double v) { c.th.exit = v; })
          .flag("blend", false,
                "Ramp each direction out between sigma_exit and sigma_enter (C1 weight; soft "
                "constraint of core/collapse.hpp) instead of switching",
                &C::blend)
          .real("blend_damping", 1.0, "", 1e-6, 1e6,
                "mu of the blend over the mean diagonal of J_h A^-1 J_h^T", &C::blend_damping)
          .flag("restart_on_exit", true,
                "Ask the host to re-anchor the reference (Sec. 8) before a removed direction "
                "regains weight: fewer directions removed or, with blend, fewer of weight 1 "
                "(once per rise of the removed count)",
                &C::restart_on_exit)
          .flag("restart_on_entry", true,
                "Ask the host to re-anchor the reference when more directions are removed (the "
                "hysteresis count rises): the kept rows continue with zero PD error",
                &C::restart_on_entry)
          .include(&C::fallback, oscFallbackParams())
          .include(&C::detector, singularityDetectorParams())
          .choice<C::Report>("detector", "auto",
                             {{"auto", C::Report::kAuto},
                              {"measures", C::Report::kMeasures},
                              {"sigma_min", C::Report::kSigma}},
                             "What out.singular reports (the control is the same): measures = "
                             "the PUMA's eq. 6 detector (needs puma_geometry); sigma_min = no "
                             "PUMA flag, the singular values alone; auto = measures where the "
                             "arm has the PUMA geometry, else sigma_min",
                             &C::report)
          .check([](const C& c) {
            if (!(c.th.enter > 0.0) || !(c.th.exit > c.th.enter))
              throw ConfigError("svd_collapse: need 0 < sigma_enter < sigma_exit");
          });
  return t;
}

void SvdCollapse::configure(const Params& p, const Model& model) {
  c_ = params().read(p);
  const std::string not_puma = pumaGeometryMismatch(model);
  if (!not_puma.empty() && c_.report == Config::Report::kMeasures)
    throw ConfigError(
        "svd_collapse: detector 'measures' (the PUMA's eq. 6 measures) needs puma_geometry, "
        "which robot '" +
        model.description.name + "' does not meet (" + not_puma +
        "); expected detector: sigma_min or auto");
  measures_ = c_.report == Config::Report::kMeasures ||
              (c_.report == Config::Report::kAuto && not_puma.empty());
  detector_ = SingularityDetector(c_.detector);
  H_.setIdentity();
  H_.topLeftCorner<3, 3>() /= c_.length_m;
  reset();
}

void SvdCollapse::reset() {
  detector_.reset();
  singular_ = SingularitySet{};
  removed_ = full_ = 0;
  weight_armed_ = false;
}

void SvdCollapse::decompose(const Data& data) {
  const Mat6 Jh = H_ * data.J_0;
  if (!c_.inertia) {
    svd_.compute(Jh, Eigen::ComputeFullU);  // fixed size: no allocation
    sigma_ = svd_.singularValues();         // descending
    U_ = svd_.matrixU();
    return;
  }
  const Mat6 M = Jh * data.A_inv * Jh.transpose();
  eig_.compute(M);  // ascending eigenvalues: reverse to match the SVD's order
  const double a = data.A.trace() / 6.0;
  for (int i = 0; i < 6; ++i) {
    sigma_[i] = std::sqrt(std::max(0.0, eig_.eigenvalues()[5 - i]) * a);
    U_.col(i) = eig_.eigenvectors().col(5 - i);
  }
}

void SvdCollapse::decide(const DecisionInput& in, StrategyDecision& decision) {
  if (measures_) detector_.update(in.model, in.data, singular_);  // else nothing is flagged
  decompose(in.data);
  // Hysteresis on the count of removed (smallest) directions: at least those below enter, at
  // most those not above exit.
  int n_enter = 0, n_exit = 0, n_full = 0;
  for (int i = 0; i < 6; ++i) {
    n_enter += sigma_[i] < c_.th.enter ? 1 : 0;
    n_exit += sigma_[i] <= c_.th.exit ? 1 : 0;
    n_full += singularityWeight(sigma_[i], c_.th) >= 1.0 ? 1 : 0;
  }
  const int removed_before = removed_, full_before = full_;
  removed_ = std::clamp(removed_, n_enter, n_exit);
  full_ = n_full;
  // Every change of the active set (the hysteresis count); blended, also the first fall of the
  // weight-1 count after a rise of it (noise at sigma_enter cannot repeat it:
  // singularity_detector.hpp).
  const bool entering = removed_ > removed_before;
  weight_armed_ = weight_armed_ || entering;
  const bool weight_returning = c_.blend && weight_armed_ && full_ < full_before;
  if (weight_returning) weight_armed_ = false;
  const bool returning = removed_ < removed_before || weight_returning;
  decision.reanchor = (c_.restart_on_exit && returning) || (c_.restart_on_entry && entering);
}

void SvdCollapse::compute(const StrategyInput& in, StrategyOutput& out) {
  out.singular = singular_;
  spec_.T.noalias() = U_.transpose() * H_;  // rows u_i^T H: the rotated homogeneous task
  spec_.mu.setZero();
  for (int i = 0; i < 6; ++i)
    spec_.weight[i] =
        c_.blend ? singularityWeight(sigma_[i], c_.th) : (i >= 6 - removed_ ? 1.0 : 0.0);
  if (c_.blend) {
    const Mat6 Jh = H_ * in.data.J_0;
    const Mat6 M = Jh * in.data.A_inv * Jh.transpose();
    spec_.mu.setConstant(c_.blend_damping * M.trace() / 6.0);
  }
  computeCollapsedControl(in, spec_, ws_, c_.fallback, out);
  out.singularity_type = singularityType(out.singular.active);  // PUMA names, reporting only
  const int last_kept = 5 - out.rows_removed;
  out.sigma_min = last_kept >= 0 ? sigma_[last_kept] : 0.0;
}

}  // namespace opspace::strategies
