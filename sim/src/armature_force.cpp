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
      mass_(links),
      applied_(kDof, 0.0),
      zero_udot_(kDof, 0.0),
      residual_(kDof, 0.0) {}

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
  if (held.size() == kDof)
    applied_ = held;
  else
    applied_ = 0.0;
  const SimTK::Vector& u = s.getU();
  if (friction_) {
    Vec6 qd;
    for (int k = 0; k < kDof; ++k) qd[k] = u[k];
    const Vec6 tau_f = jointFrictionTorque(joints_, law_, qd);
    for (int k = 0; k < kDof; ++k) applied_[k] += tau_f[k];
  }
  // r0 = c - g - f, then (M + D) u' = -r0.
  matter_.calcResidualForceIgnoringConstraints(s, applied_, gravity_.getBodyForces(s), zero_udot_,
                                               residual_);
  Mat6 a = mass_.compute(s);
  Vec6 r;
  for (int i = 0; i < kDof; ++i) r[i] = residual_[i];
  a.diagonal() += armature_;
  const Vec6 udot = a.llt().solve(-r);
  for (int k = 0; k < kDof; ++k) mobility_forces[k] -= armature_[k] * udot[k];
}

}  // namespace opspace::sim
