// Gear constraint between each motor rotor and its joint: u_rotor,k = G_k u_joint,k.
#pragma once

#include <vector>

#include <Simbody.h>

namespace opspace::sim {

struct RotorPair {
  SimTK::MobilizedBody rotor;  ///< Pin, one mobility, spinning about its own axis.
  SimTK::MobilizedBody link;   ///< Pin of the joint it drives.
  double gear;                 ///< G: u_rotor = G u_link.
};

/// One nonholonomic Custom constraint holding all the speed couplings u_r - G u = 0.
/// Velocity level only is exact here: a rotor is axisymmetric about its spin axis, so its angle
/// enters neither the kinetic nor the potential energy, and no position projection is needed.
/// Written out instead of six Constraint::CoordinateCouplers (Function objects, q-space forces,
/// per-call index lookups), which dominated step(): 2.1x real time with them, 5.3x with this
/// (passive 2 s run, docs/plant.md).
class RotorSpeedCoupler : public SimTK::Constraint::Custom::Implementation {
 public:
  RotorSpeedCoupler(SimTK::SimbodyMatterSubsystem& matter, const std::vector<RotorPair>& pairs);

  Implementation* clone() const override { return new RotorSpeedCoupler(*this); }

  void calcVelocityErrors(const SimTK::State&,
                          const SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
                          const SimTK::Array_<SimTK::Real, SimTK::ConstrainedUIndex>& u,
                          SimTK::Array_<SimTK::Real>& verr) const override;
  void calcVelocityDotErrors(const SimTK::State&,
                             const SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
                             const SimTK::Array_<SimTK::Real, SimTK::ConstrainedUIndex>& udot,
                             SimTK::Array_<SimTK::Real>& vaerr) const override;
  void addInVelocityConstraintForces(
      const SimTK::State&, const SimTK::Array_<SimTK::Real>& multipliers,
      SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
      SimTK::Array_<SimTK::Real, SimTK::ConstrainedUIndex>& mobility_forces) const override;

 private:
  // Constrained mobilizers are added as (rotor_k, link_k), one u each, so rotor_k's u is
  // ConstrainedUIndex 2k and link_k's is 2k+1 (checkRotorCouplerLayout).
  std::vector<double> gear_;
};

/// Throws std::logic_error unless constrained mobilizer k has ConstrainedUIndex k (state realized
/// to Instance), the layout the coupler's index arithmetic assumes.
void checkRotorCouplerLayout(const SimTK::Constraint& coupler, const SimTK::State& state);

}  // namespace opspace::sim
