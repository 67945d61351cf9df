// osc_plain: Khatib's operational space formulation with no singularity handling (the control
// case of every benchmark). Gamma = J^T Lambda (F* - J'q') + b + g + N^T Gamma0.
#include "opspace/osc.hpp"
#include "opspace/plugin/register.hpp"

namespace {

class OscPlain final : public opspace::Strategy {
 public:
  static opspace::ParamSchema schema() {
    opspace::ParamSchema s;
    opspace::addOscFallbackParams(s);
    return s;
  }

  void configure(const opspace::Params& p, const opspace::Model& /*model*/) override {
    fallback_ = opspace::oscFallbackFromParams(p);
    ws_.resize(6);
  }

  // Nothing is ever removed from the task: the reference is never re-anchored.
  void decide(const opspace::DecisionInput& /*in*/, opspace::StrategyDecision& /*d*/) override {}

  void compute(const opspace::StrategyInput& in, opspace::StrategyOutput& out) override {
    const opspace::Vec6 f_star = opspace::computeTaskAccel(in.gains, in.data, in.desired);
    ws_.J = in.data.J_0;
    ws_.F_star = f_star;
    ws_.Jdot_qdot = in.data.Jdot_qdot_0;
    out.mode = "osc";
    out.rows_removed = 0;
    out.singularity_type = 0;
    const opspace::SolveStatus status =
        opspace::computeTaskInertia(in.data, ws_, 0.0, fallback_.rcond_min);
    opspace::finishOscCycle(in, ws_, status, f_star, fallback_, out);
  }

 private:
  opspace::OscWorkspace ws_;
  opspace::OscFallback fallback_;
};

}  // namespace

OPSPACE_REGISTER_STRATEGY(OscPlain, "osc_plain", "1.0.0",
                          "Operational space control, no singularity handling (control case); "
                          "control point: wrist centre")
