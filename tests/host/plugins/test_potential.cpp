// A well-formed null-space potential: Gamma0 = -stiffness q.
#include "opspace/plugin/register.hpp"

namespace {

class TestPotential final : public opspace::NullSpacePotential {
 public:
  static opspace::ParamSchema schema() {
    opspace::ParamSchema s;
    s.addDouble("stiffness", 2.0, "N m/rad", 0.0, 100.0, "Joint stiffness");
    return s;
  }
  void configure(const opspace::Params& p, const opspace::Model& /*model*/) override {
    k_ = p.getDouble("stiffness");
  }
  void compute(const opspace::PotentialInput& in, opspace::Vec6& gamma0) override {
    gamma0 = -k_ * in.data.q;
  }

 private:
  double k_ = 0.0;
};

}  // namespace

OPSPACE_REGISTER_POTENTIAL(TestPotential, "test_potential", "0.1.0", "Test potential: -k q")
