#include "opspace/runner/friction_compensation.hpp"

#include <algorithm>
#include <cmath>

#include "opspace/plugin/potential_util.hpp"

namespace opspace {

FrictionCompensator::FrictionCompensator(const std::array<JointDescription, kDof>& joints,
                                         double band_rad_s)
    : band_(std::max(band_rad_s, kMinBand_rad_s)) {
  for (int i = 0; i < kDof; ++i) {
    const JointDescription& j = joints[static_cast<std::size_t>(i)];
    viscous_[i] = j.viscous_Nms_per_rad;
    pos_[i] = j.coulomb_pos_Nm;
    neg_[i] = j.coulomb_neg_Nm;
  }
}

double FrictionCompensator::bandFor(double speed_noise_std) {
  return std::max(3.0 * speed_noise_std, kMinBand_rad_s);
}

Vec6 FrictionCompensator::torque(const Vec6& tau, const Data& data, const Vec6& qd) const {
  Vec6 out;
  for (int i = 0; i < kDof; ++i) {
    const double v = qd[i];
    const double lambda = smoothStep(std::abs(v), 0.0, band_);
    const double moving = v > 0.0 ? pos_[i] : (v < 0.0 ? -neg_[i] : 0.0);
    const double u = tau[i] - data.g[i] - data.b[i];
    const double at_rest = u >= 0.0 ? std::min(u, pos_[i]) : std::max(u, -neg_[i]);
    out[i] = viscous_[i] * v + lambda * moving + (1.0 - lambda) * at_rest;
  }
  return out;
}

}  // namespace opspace
