// Joint friction of the plant: viscous plus smoothed, direction-dependent Coulomb friction.
#pragma once

#include <array>

#include <Simbody.h>

#include "opspace/robot_description.hpp"
#include "opspace/types.hpp"

namespace opspace::sim {

/// Friction torque on the joints at speeds qd:
///   tau_f,i = -(b_i qd_i + c_i(qd_i) tanh(qd_i / v)),  c_i = coulomb_pos if qd_i >= 0 else
///   coulomb_neg.
/// Continuous (zero at qd = 0); only the slope jumps at 0 when pos != neg (pos/v against neg/v).
Vec6 jointFrictionTorque(const std::array<JointDescription, kDof>& joints, double v,
                         const Vec6& qd);

/// Applies jointFrictionTorque to the link mobilities (joint side; the rotors follow through the
/// couplers, so the motor-side friction the description lumps onto the joints is the same).
class JointFrictionForce : public SimTK::Force::Custom::Implementation {
 public:
  JointFrictionForce(const std::array<JointDescription, kDof>& joints, double v,
                     const std::array<SimTK::MobilizedBody, kDof>& links)
      : joints_(joints), v_(v), links_(links) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  std::array<JointDescription, kDof> joints_;
  double v_;
  std::array<SimTK::MobilizedBody, kDof> links_;
};

}  // namespace opspace::sim
