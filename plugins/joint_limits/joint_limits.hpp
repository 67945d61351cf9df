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
#pragma once

#include "opspace/plugin/param_table.hpp"
#include "opspace/plugin/potential.hpp"

namespace opspace::potentials {

class JointLimits final : public NullSpacePotential {
 public:
  struct Config {
    double band = 0.1;  ///< b (rad).
    double gain = 0.0, kv = 0.0, max_torque = 0.0;
    Vec6 weights = Vec6::Ones();
  };
  static const ParamTable<Config>& params();
  static ParamSchema schema() { return params().schema(); }

  void configure(const Params& p, const Model& model) override;
  void compute(const PotentialInput& in, Vec6& gamma0) override;

 private:
  Config c_;
  Vec6 lo_ = Vec6::Zero(), hi_ = Vec6::Zero();
};

}  // namespace opspace::potentials
