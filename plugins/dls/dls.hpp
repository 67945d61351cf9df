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
#pragma once

#include "opspace/math/osc.hpp"
#include "opspace/math/sigma_min_tracker.hpp"
#include "opspace/plugin/strategy_util.hpp"

namespace opspace::strategies {

class Dls final : public Strategy {
 public:
  struct Config {
    bool variable = true;  ///< mode: variable (true) or constant damping.
    double lambda = 0.1, epsilon = 0.04, lambda_max = 0.2, length_m = 0.5;
    OscFallback fallback;
  };
  static const ParamTable<Config>& params();
  static ParamSchema schema() { return params().schema(); }

  void configure(const Params& p, const Model& model) override;
  void reset() override { sigma_.reset(); }
  // Nothing is ever removed from the task: the reference is never re-anchored.
  void decide(const DecisionInput& /*in*/, StrategyDecision& /*d*/) override {}
  void compute(const StrategyInput& in, StrategyOutput& out) override;

 private:
  OscWorkspace ws_;
  SigmaMinTracker sigma_;  ///< sigma_min(J_h), followed from the last cycle.
  Config c_;
};

}  // namespace opspace::strategies
