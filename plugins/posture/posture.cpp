// posture: joint-space PD toward a target posture, for the null space (Khatib 1987; paper eq. 1).
//   u      = w o (kp (q_t - q) - kv q')                     (o: element-wise; w: weights)
//   Gamma0 = activation * A(q) u   (inertia_weighted: kp in 1/s^2, kv in 1/s)
//   Gamma0 = activation * u        (otherwise: kp in N m/rad, kv in N m s/rad)
// Always on (activation is a constant in [0, 1]); no angle wrapping: q_t is taken as given.
#include "opspace/plugin/register.hpp"

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

class Posture final : public opspace::NullSpacePotential {
 public:
  static opspace::ParamSchema schema() {
    opspace::ParamSchema s;
    s.addVector("target_deg", {0.0, -45.0, 135.0, 0.0, 45.0, 0.0}, 6, "deg", -720.0, 720.0,
                "Target posture q_t (AKB joint zeros)");
    s.addDouble("kp", 4.0, "1/s^2", 0.0, 1e5,
                "Stiffness (N m/rad when inertia_weighted is false)");
    s.addDouble("kv", 4.0, "1/s", 0.0, 1e4, "Damping (N m s/rad when inertia_weighted is false)");
    s.addVector("weights", {1.0, 1.0, 1.0, 1.0, 1.0, 1.0}, 6, "", 0.0, 1e3,
                "Per-joint weights w of the PD");
    s.addDouble("activation", 1.0, "", 0.0, 1.0, "Constant scale of Gamma0");
    s.addBool("inertia_weighted", true, "Gamma0 = A(q) u (true) or u (false)");
    return s;
  }

  void configure(const opspace::Params& p, const opspace::Model& /*model*/) override {
    target_ = p.getVec6("target_deg") * kDegToRad;
    kp_ = p.getDouble("kp");
    kv_ = p.getDouble("kv");
    weights_ = p.getVec6("weights");
    activation_ = p.getDouble("activation");
    inertia_weighted_ = p.getBool("inertia_weighted");
  }

  void compute(const opspace::PotentialInput& in, opspace::Vec6& gamma0) override {
    const opspace::Vec6 u =
        weights_.cwiseProduct(kp_ * (target_ - in.data.q) - kv_ * in.data.qd);
    if (inertia_weighted_)
      gamma0.noalias() = activation_ * (in.data.A * u);
    else
      gamma0 = activation_ * u;
  }

 private:
  opspace::Vec6 target_ = opspace::Vec6::Zero(), weights_ = opspace::Vec6::Ones();
  double kp_ = 0.0, kv_ = 0.0, activation_ = 1.0;
  bool inertia_weighted_ = true;
};

}  // namespace

OPSPACE_REGISTER_POTENTIAL(Posture, "posture", "1.0.0",
                           "Joint-space PD toward a target posture (null-space secondary task)")
