// test_crash: a strategy that behaves like osc_plain for 10 cycles, then aborts the process, so
// that the bench must record the run as 'crashed' and finish the other runs.
#include <cstdlib>

#include "opspace/math/osc.hpp"
#include "opspace/plugin/register.hpp"
#include "opspace/plugin/strategy_util.hpp"

namespace {

class TestCrash final : public opspace::Strategy {
 public:
  static opspace::ParamSchema schema() { return {}; }

  void configure(const opspace::Params& /*p*/, const opspace::Model& /*model*/) override {
    ws_.resize(6);
  }

  void decide(const opspace::DecisionInput&, opspace::StrategyDecision&) override {}
  void compute(const opspace::StrategyInput& in, opspace::StrategyOutput& out) override {
    if (++calls_ > 10) std::abort();
    const opspace::Vec6 f_star = opspace::computeTaskAccel(in.gains, in.data, in.desired);
    ws_.J = in.data.J_0;
    ws_.F_star = f_star;
    ws_.Jdot_qdot = in.data.Jdot_qdot_0;
    out.mode = "osc";
    out.rows_removed = 0;
    out.singularity_type = 0;
    out.status = opspace::computeTaskInertia(in.data, ws_, 0.0, 1e-12);
    if (out.status != opspace::SolveStatus::kOk) {
      out.mode = "singular_hold";
      out.tau = opspace::computeSafeHoldTorque(in.data, 20.0);
      return;
    }
    const opspace::Vec6 gamma0 = opspace::computePotentialsTorque(in, f_star, out.singular);
    out.tau = opspace::computeOscTorque(in.data, ws_, gamma0, in.compensation);
  }

 private:
  opspace::OscWorkspace ws_;
  int calls_ = 0;
};

}  // namespace

OPSPACE_REGISTER_STRATEGY(TestCrash, "test_crash", "1.0.0",
                          "Test strategy: osc_plain for 10 cycles, then std::abort()")
