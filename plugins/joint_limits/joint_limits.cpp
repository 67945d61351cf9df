#include "joint_limits.hpp"

#include <algorithm>

#include "opspace/math/joint_range.hpp"
#include "opspace/plugin/potential_util.hpp"

namespace opspace::potentials {

const ParamTable<JointLimits::Config>& JointLimits::params() {
  using C = Config;
  static const auto t =
      ParamTable<C>()
          .real("band_deg", 10.0, "deg", 0.01, 180.0, "Width b of the band next to each limit",
                degToRad(&C::band))
          .real("gain", 10.0, "N m", 0.0, 1e4, "Torque at the limit (f = 1)", &C::gain)
          .real("kv", 2.0, "N m s/rad", 0.0, 1e4, "Damping inside the bands", &C::kv)
          .real("max_torque", 30.0, "N m", 0.0, 1e4, "Clamp of each joint's |Gamma0_i|",
                &C::max_torque)
          .vec6("weights", {1.0, 1.0, 1.0, 1.0, 1.0, 1.0}, "", 0.0, 1e3,
                "Per-joint weights w (0 disables a joint)", &C::weights);
  return t;
}

void JointLimits::configure(const Params& p, const Model& model) {
  c_ = params().read(p);
  for (int i = 0; i < kDof; ++i) {
    const auto& j = model.description.joints[static_cast<std::size_t>(i)];
    lo_[i] = j.q_min_rad;
    hi_[i] = j.q_max_rad;
  }
}

void JointLimits::compute(const PotentialInput& in, Vec6& gamma0) {
  const double b = c_.band;
  for (int i = 0; i < kDof; ++i) {
    const double q = wrapIntoRange(in.data.q[i], lo_[i], hi_[i]);
    const double f_lo = jointLimitProfile((lo_[i] + b - q) / b);
    const double f_hi = jointLimitProfile((q - hi_[i] + b) / b);
    const double t = c_.gain * (f_lo - f_hi) - c_.kv * std::min(1.0, f_lo + f_hi) * in.data.qd[i];
    gamma0[i] = c_.weights[i] * std::clamp(t, -c_.max_torque, c_.max_torque);
  }
}

}  // namespace opspace::potentials
