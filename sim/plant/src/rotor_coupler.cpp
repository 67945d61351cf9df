#include "rotor_coupler.hpp"

#include <stdexcept>

namespace opspace::sim {

using CU = SimTK::ConstrainedUIndex;

RotorSpeedCoupler::RotorSpeedCoupler(SimTK::SimbodyMatterSubsystem& matter,
                                     const std::vector<RotorPair>& pairs)
    : Implementation(matter, 0, static_cast<int>(pairs.size()), 0) {
  for (const RotorPair& p : pairs) {
    addConstrainedMobilizer(p.rotor);
    addConstrainedMobilizer(p.link);
    gear_.push_back(p.gear);
  }
}

void checkRotorCouplerLayout(const SimTK::Constraint& coupler, const SimTK::State& state) {
  for (int k = 0; k < coupler.getNumConstrainedMobilizers(); ++k)
    if (coupler.getConstrainedUIndex(state, SimTK::ConstrainedMobilizerIndex(k),
                                     SimTK::MobilizerUIndex(0)) != k)
      throw std::logic_error("RotorSpeedCoupler: unexpected constrained-u ordering");
}

void RotorSpeedCoupler::calcVelocityErrors(
    const SimTK::State&, const SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
    const SimTK::Array_<SimTK::Real, CU>& u, SimTK::Array_<SimTK::Real>& verr) const {
  for (unsigned k = 0; k < gear_.size(); ++k) verr[k] = u[CU(2 * k)] - gear_[k] * u[CU(2 * k + 1)];
}

void RotorSpeedCoupler::calcVelocityDotErrors(
    const SimTK::State&, const SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
    const SimTK::Array_<SimTK::Real, CU>& udot, SimTK::Array_<SimTK::Real>& vaerr) const {
  for (unsigned k = 0; k < gear_.size(); ++k)
    vaerr[k] = udot[CU(2 * k)] - gear_[k] * udot[CU(2 * k + 1)];
}

// Constraint force ~G lambda, G the Jacobian of calcVelocityErrors: (+1, -G) per pair.
void RotorSpeedCoupler::addInVelocityConstraintForces(
    const SimTK::State&, const SimTK::Array_<SimTK::Real>& multipliers,
    SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
    SimTK::Array_<SimTK::Real, CU>& mobility_forces) const {
  for (unsigned k = 0; k < gear_.size(); ++k) {
    mobility_forces[CU(2 * k)] += multipliers[k];
    mobility_forces[CU(2 * k + 1)] -= gear_[k] * multipliers[k];
  }
}

}  // namespace opspace::sim
