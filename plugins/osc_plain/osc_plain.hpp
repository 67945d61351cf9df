// osc_plain: Khatib's operational space formulation with no singularity handling (the control
// case of every benchmark). Gamma = J^T Lambda (F* - J'q') + b + g + N^T Gamma0.
#pragma once

#include "opspace/math/osc.hpp"
#include "opspace/plugin/strategy_util.hpp"

namespace opspace::strategies {

class OscPlain final : public Strategy {
 public:
  static ParamSchema schema() { return oscFallbackParams().schema(); }
  void configure(const Params& p, const Model& model) override;
  // Nothing is ever removed from the task: the reference is never re-anchored.
  void decide(const DecisionInput& /*in*/, StrategyDecision& /*d*/) override {}
  void compute(const StrategyInput& in, StrategyOutput& out) override;

 private:
  OscWorkspace ws_;
  OscFallback fallback_;
};

}  // namespace opspace::strategies
