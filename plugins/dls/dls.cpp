#include "dls.hpp"

namespace opspace::strategies {

const ParamTable<Dls::Config>& Dls::params() {
  using C = Config;
  static const auto t =
      ParamTable<C>()
          .choice<bool>("mode", "variable", {{"constant", false}, {"variable", true}},
                        "constant: lambda always; variable: lambda^2 = (1 - (sigma_min/epsilon)^2) "
                        "lambda_max^2 below epsilon, 0 (plain OSC) above",
                        &C::variable)
          .real("lambda", 0.1, "1/(m kg^0.5)", 0.0, 1e3,
                "Constant mode: damping lambda; lambda^2 is added to the homogeneous "
                "J_h A^-1 J_h^T (1/(kg m^2)), J_h = diag(I/L, I) J_0",
                &C::lambda)
          .real("epsilon", 0.04, "", 1e-9, 10.0,
                "Variable mode: threshold on sigma_min of the homogeneous J_h (unitless; with "
                "L = 0.5 m, 0.04 is about q5 = 5 deg at the wrist lock or |elbow_m| = 5 cm)",
                &C::epsilon)
          .real("lambda_max", 0.2, "1/(m kg^0.5)", 0.0, 1e3,
                "Variable mode: damping at sigma_min = 0 (lambda^2 in 1/(kg m^2), as lambda); 0.2 "
                "keeps the wrist-lock torque at its regular level (tests/baselines)",
                &C::lambda_max)
          .real("length_m", 0.5, "m", 1e-3, 10.0,
                "Characteristic length L: linear task rows divided by L (H = diag(I/L, I))",
                &C::length_m)
          .include(&C::fallback, oscFallbackParams());
  return t;
}

void Dls::configure(const Params& p, const Model& /*model*/) {
  c_ = params().read(p);
  ws_.resize(6);
}

void Dls::compute(const StrategyInput& in, StrategyOutput& out) {
  const Vec6 f_star = computeTaskAccel(in.gains, in.data, in.desired);
  const double sigma = sigma_.computeSigmaMin(in.data, c_.length_m);
  double damping_sq = c_.lambda * c_.lambda;
  if (c_.variable) {
    const double ratio = sigma / c_.epsilon;
    damping_sq = sigma < c_.epsilon ? (1.0 - ratio * ratio) * c_.lambda_max * c_.lambda_max : 0.0;
  }
  ws_.J = in.data.J_0;
  ws_.F_star = f_star;
  ws_.Jdot_qdot = in.data.Jdot_qdot_0;
  if (damping_sq > 0.0) {  // homogeneous axes: rows of J, F*, J'q' scaled by H
    ws_.J.topRows(3) /= c_.length_m;
    ws_.F_star.head(3) /= c_.length_m;
    ws_.Jdot_qdot.head(3) /= c_.length_m;
  }
  out.mode = damping_sq > 0.0 ? "damped" : "osc";
  out.sigma_min = sigma;
  out.damping = damping_sq;
  out.rows_removed = 0;
  out.singularity_type = 0;
  const SolveStatus status = computeTaskInertia(in.data, ws_, damping_sq, c_.fallback.rcond_min);
  finishOscCycle(in, ws_, status, f_star, out);
}

}  // namespace opspace::strategies
