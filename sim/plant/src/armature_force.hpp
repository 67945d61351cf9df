// Reflected motor inertia as a joint-space armature, without rotor bodies or constraints.
#pragma once

#include <array>

#include <Simbody.h>

#include "chain_dynamics.hpp"
#include "joint_friction.hpp"

#include "opspace/math/robot_description.hpp"
#include "opspace/math/types.hpp"

namespace opspace::sim {

/// Applies the reaction of a diagonal armature D = diag(G^2 Jm) on the six link mobilities, so
/// that Simbody's tree forward dynamics solves (M(q) + D) u' = f - c(q, u) + g(q): the AKB model
/// and the controller's, A(q) + diag(G^2 Jm).
///
/// Simbody has no armature on a mobilizer, and a force may not depend on u'. But at Stage::Dynamics
/// everything else that acts is known: the held torques, the friction and gravity. With
///   r0 = c(q, u) - g(q) - f   (Simbody's residual force at u' = 0, constraints ignored),
///   u'* = -(M + D)^-1 r0,      f_D = -D u'*,
/// the tree's own solve M u' = -r0 + f_D gives u' = u'* exactly (M u'* = -r0 - D u'*).
/// So f_D must be computed from every other applied force: gravity, the DiscreteForces torques
/// and JointFrictionForce (recomputed here with the same function). A force added to the system
/// later must be added here too (test: ArmatureMatchesRotorBodies).
///
/// Cost per evaluation: M and r0 projected from Simbody's body quantities (ChainDynamics, equal
/// to calcM and calcResidualForceIgnoringConstraints to rounding, several times cheaper than
/// their operator passes) and a 6x6 Cholesky solve (docs/plant.md, docs/performance.md).
class ArmatureForce : public SimTK::Force::Custom::Implementation {
 public:
  /// friction: also include jointFrictionTorque(joints, law, u) (as applied by the system's
  /// JointFrictionForce); false: the system has no friction.
  ArmatureForce(const SimTK::SimbodyMatterSubsystem& matter,
                const std::array<SimTK::MobilizedBody, kDof>& links,
                const SimTK::Force::Gravity& gravity, const SimTK::Force::DiscreteForces& torques,
                const std::array<JointDescription, kDof>& joints, bool friction,
                const FrictionLaw& law, const Vec6& armature);

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  // Mobility k is joint k+1: the system is the bare chain of six Pins (checkArmatureLayout).
  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::Force::Gravity gravity_;
  SimTK::Force::DiscreteForces torques_;
  std::array<JointDescription, kDof> joints_;
  bool friction_;
  FrictionLaw law_;
  Vec6 armature_;
  ChainDynamics chain_;
};

/// Throws std::logic_error unless the state (realized to Instance) has exactly six mobilities
/// and links[k] owns mobility k, the layout ArmatureForce assumes.
void checkArmatureLayout(const std::array<SimTK::MobilizedBody, kDof>& links,
                         const SimTK::State& state);

}  // namespace opspace::sim
