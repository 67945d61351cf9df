// A strategy whose torque is NaN, for the host's output checks.
#include <limits>

#include "opspace/plugin/register.hpp"

namespace {

class TestNan final : public opspace::Strategy {
 public:
  static opspace::ParamSchema schema() { return {}; }
  void configure(const opspace::Params&, const opspace::Model&) override {}
  void decide(const opspace::DecisionInput&, opspace::StrategyDecision&) override {}
  void compute(const opspace::StrategyInput&, opspace::StrategyOutput& out) override {
    out.tau.setConstant(std::numeric_limits<double>::quiet_NaN());
    out.mode = "nan";
  }
};

}  // namespace

OPSPACE_REGISTER_STRATEGY(TestNan, "test_nan", "1.0.0", "Test strategy: tau is NaN")
