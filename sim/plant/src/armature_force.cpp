#include "armature_force.hpp"

#include <stdexcept>

#include <Eigen/Cholesky>

#include "joint_friction.hpp"

namespace opspace::sim {

ArmatureForce::ArmatureForce(const SimTK::SimbodyMatterSubsystem& matter,
                             const std::array<SimTK::MobilizedBody, kDof>& links,
                             const SimTK::Force::Gravity& gravity,
                             const SimTK::Force::DiscreteForces& torques,
                             const std::array<JointDescription, kDof>& joints, bool friction,
                             const FrictionLaw& law, const Vec6& armature)
    : matter_(matter),
      gravity_(gravity),
      torques_(torques),
      joints_(joints),
      friction_(friction),
      law_(law),
      armature_(armature),
      chain_(links) {}

void checkArmatureLayout(const std::array<SimTK::MobilizedBody, kDof>& links,
                         const SimTK::State& state) {
  bool ok = state.getNU() == kDof;
  for (int k = 0; ok && k < kDof; ++k)
    ok = links[static_cast<std::size_t>(k)].getFirstUIndex(state) == k;
  if (!ok) throw std::logic_error("ArmatureForce: expected mobility k to be joint k+1 alone");
}

void ArmatureForce::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                              SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility_forces) const {
  // f: held torques (an empty Vector until the first setOneMobilityForce) plus friction.
  const SimTK::Vector& held = torques_.getAllMobilityForces(s);
  Vec6 f = Vec6::Zero();
  if (held.size() == kDof)
    for (int k = 0; k < kDof; ++k) f[k] = held[k];
  if (friction_) {
    const SimTK::Vector& u = s.getU();
    Vec6 qd;
    for (int k = 0; k < kDof; ++k) qd[k] = u[k];
    f += jointFrictionTorque(joints_, law_, qd);
  }
  // r0 = c - g - f, then (M + D) u' = -r0.
  const Vec6 r = chain_.residual(s, gravity_.getBodyForces(s), f);
  Mat6 a = chain_.massMatrix(s);
  a.diagonal() += armature_;
  const Vec6 udot = a.llt().solve(-r);
  for (int k = 0; k < kDof; ++k) mobility_forces[k] -= armature_[k] * udot[k];
}

}  // namespace opspace::sim
