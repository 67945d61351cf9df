// Joint friction of the Simbody plant: the law of friction_law.hpp as a Simbody force.
#pragma once

#include <array>

#include <Simbody.h>

#include "friction_law.hpp"
#include "opspace/math/robot_description.hpp"
#include "opspace/math/types.hpp"
#include "opspace/plant/plant.hpp"

namespace opspace::sim {

/// Applies jointFrictionTorque to the link mobilities (joint side; the rotors follow through the
/// couplers, so the motor-side friction the description lumps onto the joints is the same).
class JointFrictionForce : public SimTK::Force::Custom::Implementation {
 public:
  JointFrictionForce(const std::array<JointDescription, kDof>& joints, const FrictionLaw& law,
                     const std::array<SimTK::MobilizedBody, kDof>& links)
      : joints_(joints), law_(law), links_(links) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  std::array<JointDescription, kDof> joints_;
  FrictionLaw law_;
  std::array<SimTK::MobilizedBody, kDof> links_;
};

}  // namespace opspace::sim
