// A strategy whose compute throws, for the host's exception safety.
#include <stdexcept>

#include "opspace/plugin/register.hpp"

namespace {

class TestThrow final : public opspace::Strategy {
 public:
  static opspace::ParamSchema schema() { return {}; }
  void configure(const opspace::Params&, const opspace::Model&) override {}
  void decide(const opspace::DecisionInput&, opspace::StrategyDecision&) override {}
  void compute(const opspace::StrategyInput&, opspace::StrategyOutput&) override {
    throw std::runtime_error("test_throw: compute failed");
  }
};

}  // namespace

OPSPACE_REGISTER_STRATEGY(TestThrow, "test_throw", "1.0.0", "Test strategy: compute throws")
