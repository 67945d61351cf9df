#include "posture.hpp"

namespace opspace::potentials {

const ParamTable<Posture::Config>& Posture::params() {
  using C = Config;
  static const auto t =
      ParamTable<C>()
          .vec6("target_deg", {0.0, -45.0, 135.0, 0.0, 45.0, 0.0}, "deg", -720.0, 720.0,
                "Target posture q_t (AKB joint zeros)", degToRad(&C::target))
          .real("kp", 4.0, "1/s^2", 0.0, 1e5, "Stiffness (N m/rad when inertia_weighted is false)",
                &C::kp)
          .real("kv", 4.0, "1/s", 0.0, 1e4, "Damping (N m s/rad when inertia_weighted is false)",
                &C::kv)
          .vec6("weights", {1.0, 1.0, 1.0, 1.0, 1.0, 1.0}, "", 0.0, 1e3,
                "Per-joint weights w of the PD", &C::weights)
          .real("activation", 1.0, "", 0.0, 1.0, "Constant scale of Gamma0", &C::activation)
          .flag("inertia_weighted", true, "Gamma0 = A(q) u (true) or u (false)",
                &C::inertia_weighted);
  return t;
}

void Posture::configure(const Params& p, const Model& /*model*/) {
  c_ = params().read(p);
}

void Posture::compute(const PotentialInput& in, Vec6& gamma0) {
  const Vec6 u = c_.weights.cwiseProduct(c_.kp * (c_.target - in.data.q) - c_.kv * in.data.qd);
  if (c_.inertia_weighted)
    gamma0.noalias() = c_.activation * (in.data.A * u);
  else
    gamma0 = c_.activation * u;
}

}  // namespace opspace::potentials
