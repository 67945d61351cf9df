#include "joint_friction.hpp"

namespace opspace::sim {

void JointFrictionForce::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                                   SimTK::Vector_<SimTK::Vec3>&,
                                   SimTK::Vector& mobility_forces) const {
  Vec6 qd;
  for (int i = 0; i < kDof; ++i) qd[i] = links_[static_cast<std::size_t>(i)].getOneU(state, 0);
  const Vec6 tau = jointFrictionTorque(joints_, law_, qd);
  for (int i = 0; i < kDof; ++i)
    links_[static_cast<std::size_t>(i)].applyOneMobilityForce(state, SimTK::MobilizerUIndex(0),
                                                              tau[i], mobility_forces);
}

}  // namespace opspace::sim
