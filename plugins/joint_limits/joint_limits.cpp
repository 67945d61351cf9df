// joint_limits: repulsion from the joint ranges of the model's description (joints[i].q_min_rad,
// q_max_rad) inside a band of width b next to each limit.
//   s_lo = (q_min + b - q) / b,   s_hi = (q - q_max + b) / b       (penetration, 1 at the limit)
//   f(s) = 0 (s <= 0), s^2 (0 < s <= 1), 2 s - 1 (s > 1)            (jointLimitProfile: C1)
//   Gamma0_i = w_i clamp(gain (f(s_lo) - f(s_hi)) - kv min(1, f(s_lo) + f(s_hi)) q_i',
//                        -max_torque, max_torque)
// Zero outside the bands, C1 at their inner edges; continuous (not C1) where the clamp acts.
// q is compared with a range of less than one turn through its equivalent nearest to the range
// (wrapIntoRange: q and q + 2 pi are the same pose of a joint without stops, the plant counts
// turns); a multi-turn joint (range >= 360 deg, the PUMA's q4 and q6) is never wrapped. Half way
// through the gap outside such a range both limits are equally far and the push changes side.
#include <algorithm>

#include "opspace/joint_range.hpp"

#include "opspace/plugin/register.hpp"
#include "opspace/potential_util.hpp"

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

class JointLimits final : public opspace::NullSpacePotential {
 public:
  static opspace::ParamSchema schema() {
    opspace::ParamSchema s;
    s.addDouble("band_deg", 10.0, "deg", 0.01, 180.0, "Width b of the band next to each limit");
    s.addDouble("gain", 10.0, "N m", 0.0, 1e4, "Torque at the limit (f = 1)");
    s.addDouble("kv", 2.0, "N m s/rad", 0.0, 1e4, "Damping inside the bands");
    s.addDouble("max_torque", 30.0, "N m", 0.0, 1e4, "Clamp of each joint's |Gamma0_i|");
    s.addVector("weights", {1.0, 1.0, 1.0, 1.0, 1.0, 1.0}, 6, "", 0.0, 1e3,
                "Per-joint weights w (0 disables a joint)");
    return s;
  }

  void configure(const opspace::Params& p, const opspace::Model& model) override {
    band_ = p.getDouble("band_deg") * kDegToRad;
    gain_ = p.getDouble("gain");
    kv_ = p.getDouble("kv");
    max_torque_ = p.getDouble("max_torque");
    weights_ = p.getVec6("weights");
    for (int i = 0; i < opspace::kDof; ++i) {
      const auto& j = model.description().joints[static_cast<std::size_t>(i)];
      lo_[i] = j.q_min_rad;
      hi_[i] = j.q_max_rad;
    }
  }

  void compute(const opspace::PotentialInput& in, opspace::Vec6& gamma0) override {
    for (int i = 0; i < opspace::kDof; ++i) {
      const double q = opspace::wrapIntoRange(in.data.q[i], lo_[i], hi_[i]);
      const double f_lo = opspace::jointLimitProfile((lo_[i] + band_ - q) / band_);
      const double f_hi = opspace::jointLimitProfile((q - hi_[i] + band_) / band_);
      const double t = gain_ * (f_lo - f_hi) - kv_ * std::min(1.0, f_lo + f_hi) * in.data.qd[i];
      gamma0[i] = weights_[i] * std::clamp(t, -max_torque_, max_torque_);
    }
  }

 private:
  opspace::Vec6 lo_ = opspace::Vec6::Zero(), hi_ = opspace::Vec6::Zero();
  opspace::Vec6 weights_ = opspace::Vec6::Ones();
  double band_ = 0.1, gain_ = 0.0, kv_ = 0.0, max_torque_ = 0.0;
};

}  // namespace

OPSPACE_REGISTER_POTENTIAL(JointLimits, "joint_limits", "1.1.0",
                           "Repulsion from the joint ranges of the robot description, C1 band")
