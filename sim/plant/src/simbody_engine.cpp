// The Simbody plant behind the engine interface.
#include "engines.hpp"

namespace opspace::sim {
namespace {

/// The Simbody Plant as a PlantEngine (forwarding only: plant.cpp stays as it is).
class SimbodyEngine final : public PlantEngine {
 public:
  SimbodyEngine(const RobotDescription& d, const PlantOptions& o) : p_(d, o) {}
  void setState(const Vec6& q, const Vec6& qd) override { p_.setState(q, qd); }
  Vec6 q() const override { return p_.q(); }
  Vec6 qd() const override { return p_.qd(); }
  double time() const override { return p_.time(); }
  Vec6 step(const Vec6& tau_cmd) override { return p_.step(tau_cmd); }
  Mat6 massMatrix() const override { return p_.massMatrix(); }
  Vec6 inverseDynamics(const Vec6& qdd) const override { return p_.inverseDynamics(qdd); }
  Vec6 forwardDynamics(const Vec6& tau) const override { return p_.forwardDynamics(tau); }
  Iso3 linkFrame(int i) const override { return p_.linkFrame(i); }
  double kineticEnergy() const override { return p_.kineticEnergy(); }
  double potentialEnergy() const override { return p_.potentialEnergy(); }
  long integratorSteps() const override { return p_.integratorSteps(); }
  long rejectedSteps() const override { return p_.rejectedSteps(); }

 private:
  Plant p_;
};

}  // namespace

std::unique_ptr<PlantEngine> makeSimbodyPlant(const RobotDescription& description,
                                              const PlantOptions& options) {
  return std::make_unique<SimbodyEngine>(description, options);
}

}  // namespace opspace::sim
