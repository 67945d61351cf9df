// dls: damped least-squares operational space control (baseline). Damped inverse of Nakamura &
// Hanafusa 1986 and Wampler 1986 applied to Lambda^-1, variable damping of Maciejewski & Klein 1988
// and Chiaverini 1997. Task axes made homogeneous by H = diag(I/L, I), L = length_m, so that
// J_h = H J_0 maps q' (rad/s) to [v/L; w] (rad/s) and sigma_min(J_h) is unitless:
//   Lambda_h = (J_h A^-1 J_h^T + lambda^2 I)^-1,
// lambda^2 in 1/(kg m^2) (the unit of J_h A^-1 J_h^T), and back in the task axes of {0}
//   Lambda   = H Lambda_h H = (J A^-1 J^T + lambda^2 H^-2)^-1,
// i.e. linear rows damped by lambda^2 L^2 (1/kg), angular rows by lambda^2 (1/(kg m^2)).
//   Gamma = J_h^T Lambda_h H (F* - J'q') + b + g + N^T Gamma0 = J^T Lambda (F* - J'q') + ...
// Variable mode: lambda^2 = (1 - (sigma/epsilon)^2) lambda_max^2 for sigma = sigma_min(J_h) <
// epsilon, else 0; with lambda^2 = 0 the solve is osc_plain's on the same matrices (same torque).
#include "opspace/osc.hpp"
#include "opspace/plugin/register.hpp"

namespace {

class Dls final : public opspace::Strategy {
 public:
  static opspace::ParamSchema schema() {
    opspace::ParamSchema s;
    s.addChoice("mode", "variable", {"constant", "variable"},
                "constant: lambda always; variable: lambda^2 = (1 - (sigma_min/epsilon)^2) "
                "lambda_max^2 below epsilon, 0 (plain OSC) above");
    s.addDouble("lambda", 0.1, "1/(m kg^0.5)", 0.0, 1e3,
                "Constant mode: damping lambda; lambda^2 is added to the homogeneous "
                "J_h A^-1 J_h^T (1/(kg m^2)), J_h = diag(I/L, I) J_0");
    s.addDouble(
        "epsilon", 0.04, "", 1e-9, 10.0,
        "Variable mode: threshold on sigma_min of the homogeneous J_h (unitless; with L = 0.5 m, "
        "0.04 is about q5 = 5 deg at the wrist lock or |elbow_m| = 5 cm)");
    s.addDouble(
        "lambda_max", 0.2, "1/(m kg^0.5)", 0.0, 1e3,
        "Variable mode: damping at sigma_min = 0 (lambda^2 in 1/(kg m^2), as lambda); 0.2 keeps "
        "the wrist-lock torque at its regular level (tests/baselines)");
    s.addDouble("length_m", 0.5, "m", 1e-3, 10.0,
                "Characteristic length L: linear task rows divided by L (H = diag(I/L, I))");
    opspace::addOscFallbackParams(s);
    return s;
  }

  void configure(const opspace::Params& p, const opspace::Model& /*model*/) override {
    variable_ = p.getString("mode") == "variable";
    lambda_ = p.getDouble("lambda");
    epsilon_ = p.getDouble("epsilon");
    lambda_max_ = p.getDouble("lambda_max");
    length_m_ = p.getDouble("length_m");
    fallback_ = opspace::oscFallbackFromParams(p);
    ws_.resize(6);
  }

  // Nothing is ever removed from the task: the reference is never re-anchored.
  void decide(const opspace::DecisionInput& /*in*/, opspace::StrategyDecision& /*d*/) override {}

  void compute(const opspace::StrategyInput& in, opspace::StrategyOutput& out) override {
    const opspace::Vec6 f_star = opspace::computeTaskAccel(in.gains, in.data, in.desired);
    const double sigma = opspace::computeJacobianSigmaMin(in.data, length_m_);
    double damping_sq = lambda_ * lambda_;
    if (variable_) {
      const double ratio = sigma / epsilon_;
      damping_sq = sigma < epsilon_ ? (1.0 - ratio * ratio) * lambda_max_ * lambda_max_ : 0.0;
    }
    ws_.J = in.data.J_0;
    ws_.F_star = f_star;
    ws_.Jdot_qdot = in.data.Jdot_qdot_0;
    if (damping_sq > 0.0) {  // homogeneous axes: rows of J, F*, J'q' scaled by H
      ws_.J.topRows(3) /= length_m_;
      ws_.F_star.head(3) /= length_m_;
      ws_.Jdot_qdot.head(3) /= length_m_;
    }
    out.mode = damping_sq > 0.0 ? "damped" : "osc";
    out.sigma_min = sigma;
    out.damping = damping_sq;
    out.rows_removed = 0;
    out.singularity_type = 0;
    const opspace::SolveStatus status =
        opspace::computeTaskInertia(in.data, ws_, damping_sq, fallback_.rcond_min);
    opspace::finishOscCycle(in, ws_, status, f_star, fallback_, out);
  }

 private:
  opspace::OscWorkspace ws_;
  bool variable_ = true;
  double lambda_ = 0.1, epsilon_ = 0.04, lambda_max_ = 0.2, length_m_ = 0.5;
  opspace::OscFallback fallback_;
};

}  // namespace

OPSPACE_REGISTER_STRATEGY(Dls, "dls", "1.0.0",
                          "Damped least-squares OSC (baseline): Lambda = (J A^-1 J^T + lambda^2 "
                          "H^-2)^-1, variable damping on sigma_min of the homogeneous J")
