// A strategy slower than any sensible budget: gravity compensation, then it sleeps `sleep_us`.
// For the host's compute-budget check (safety.compute_budget_us).
#include <chrono>
#include <thread>

#include "opspace/plugin/register.hpp"

namespace {

class TestSlow final : public opspace::Strategy {
 public:
  static opspace::ParamSchema schema() {
    opspace::ParamSchema s;
    s.addInt("sleep_us", 20000, 0, 1000000, "Time to sleep in each compute");
    return s;
  }
  void configure(const opspace::Params& p, const opspace::Model&) override {
    sleep_us_ = p.getInt("sleep_us");
  }
  void decide(const opspace::DecisionInput&, opspace::StrategyDecision&) override {}
  void compute(const opspace::StrategyInput& in, opspace::StrategyOutput& out) override {
    out.tau = in.data.g;
    out.mode = "slow";
    std::this_thread::sleep_for(std::chrono::microseconds(sleep_us_));
  }

 private:
  long sleep_us_ = 0;
};

}  // namespace

OPSPACE_REGISTER_STRATEGY(TestSlow, "test_slow", "1.0.0", "Test strategy: g, then sleeps")
