// A null-space potential whose Gamma0 turns NaN after `after_s` seconds of the run.
#include <limits>

#include "opspace/plugin/register.hpp"

namespace {

class TestNanPotential final : public opspace::NullSpacePotential {
 public:
  static opspace::ParamSchema schema() {
    opspace::ParamSchema s;
    s.addDouble("after_s", 0.1, "s", 0.0, 1e4, "Time from which Gamma0 is NaN");
    return s;
  }
  void configure(const opspace::Params& p, const opspace::Model&) override {
    after_s_ = p.getDouble("after_s");
  }
  void compute(const opspace::PotentialInput& in, opspace::Vec6& gamma0) override {
    gamma0.setZero();
    if (in.t >= after_s_) gamma0[3] = std::numeric_limits<double>::quiet_NaN();
  }

 private:
  double after_s_ = 0.0;
};

}  // namespace

OPSPACE_REGISTER_POTENTIAL(TestNanPotential, "test_nan_potential", "1.0.0",
                           "Test potential: Gamma0 NaN after a time")
