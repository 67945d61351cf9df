#include "friction_law.hpp"

#include <cmath>

namespace opspace::sim {

FrictionLaw frictionLaw(const PlantOptions& o) {
  FrictionLaw law;
  law.coulomb_v = o.coulomb_velocity_rad_s;
  law.breakaway_ratio = o.stiction ? o.breakaway_ratio : 1.0;
  law.stribeck_v = o.stribeck_velocity_rad_s;
  return law;
}

Vec6 jointFrictionTorque(const std::array<JointDescription, kDof>& joints, const FrictionLaw& law,
                         const Vec6& qd) {
  Vec6 tau;
  for (int i = 0; i < kDof; ++i) {
    const JointDescription& j = joints[static_cast<std::size_t>(i)];
    const double coulomb = qd[i] >= 0.0 ? j.coulomb_pos_Nm : j.coulomb_neg_Nm;
    const double x = qd[i] / law.stribeck_v;
    const double level = coulomb * (1.0 + (law.breakaway_ratio - 1.0) * std::exp(-x * x));
    tau[i] = -(j.viscous_Nms_per_rad * qd[i] + level * std::tanh(qd[i] / law.coulomb_v));
  }
  return tau;
}

}  // namespace opspace::sim
