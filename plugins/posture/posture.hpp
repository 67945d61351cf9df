// posture: joint-space PD toward a target posture, for the null space (Khatib 1987; paper eq. 1).
//   u      = w o (kp (q_t - q) - kv q')                     (o: element-wise; w: weights)
//   Gamma0 = activation * A(q) u   (inertia_weighted: kp in 1/s^2, kv in 1/s)
//   Gamma0 = activation * u        (otherwise: kp in N m/rad, kv in N m s/rad)
// Always on (activation is a constant in [0, 1]); no angle wrapping: q_t is taken as given.
#pragma once

#include "opspace/plugin/param_table.hpp"
#include "opspace/plugin/potential.hpp"

namespace opspace::potentials {

class Posture final : public NullSpacePotential {
 public:
  struct Config {
    Vec6 target = Vec6::Zero();  ///< q_t (rad).
    double kp = 0.0, kv = 0.0;
    Vec6 weights = Vec6::Ones();
    double activation = 1.0;
    bool inertia_weighted = true;
  };
  static const ParamTable<Config>& params();
  static ParamSchema schema() { return params().schema(); }

  void configure(const Params& p, const Model& model) override;
  void compute(const PotentialInput& in, Vec6& gamma0) override;

 private:
  Config c_;
};

}  // namespace opspace::potentials
