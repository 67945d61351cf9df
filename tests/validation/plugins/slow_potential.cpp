// A null-space potential that returns zero after sleeping `sleep_us`: the compute budget must
// name it, not the strategy that calls it.
#include <chrono>
#include <thread>

#include "opspace/plugin/register.hpp"

namespace {

class TestSlowPotential final : public opspace::NullSpacePotential {
 public:
  static opspace::ParamSchema schema() {
    opspace::ParamSchema s;
    s.addInt("sleep_us", 20000, 0, 1000000, "Time to sleep in each compute");
    return s;
  }
  void configure(const opspace::Params& p, const opspace::Model&) override {
    sleep_us_ = p.getInt("sleep_us");
  }
  void compute(const opspace::PotentialInput&, opspace::Vec6& gamma0) override {
    gamma0.setZero();
    std::this_thread::sleep_for(std::chrono::microseconds(sleep_us_));
  }

 private:
  long sleep_us_ = 0;
};

}  // namespace

OPSPACE_REGISTER_POTENTIAL(TestSlowPotential, "test_slow_potential", "1.0.0",
                           "Test potential: zero, after a sleep")
