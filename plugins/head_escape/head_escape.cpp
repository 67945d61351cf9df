// head_escape: null-space torque on joint 1 that turns the head-lock degenerate direction y1
// (translation) away from the linear motion the task needs (paper Section 7.2: "a null space
// motion of joint 1 is required to shift the degenerate direction out of the desired path").
//   n         = v*' + velocity_gain v_d        (F* linear part, desired linear velocity; {0})
//   sigma_s   = activation(head_weight, smoothstep on |head_m| from measure_full to measure_off)
//   Gamma0[0] = sigma_s (kp drive(n; y1, -x1) - kv q1'),   other joints 0
// drive = typeTwoEscapeDrive (potential_util.hpp): gradient descent on (n.y1)^2 / 2, since
// turning q1 turns y1 about z1 = z0, dy1/dq1 = z0 x y1 = -x1, plus the tie-break at n || y1.
// Note: the wrist centre is at (head_m, d2 + d3, z) in {1}, never nearer than |d2 + d3| to the
// z0 axis (puma560-parameters.md): a need toward that axis at the lock is infeasible anyway.
#include <cmath>

#include "opspace/plugin/register.hpp"
#include "opspace/potential_util.hpp"

namespace {

const opspace::EscapeSchemaDefaults kDefaults{
    "m", "head_m = a2 C2 + a3 C23 + d4 S23", 0.04, 0.07, "m/s^2", 0.02, 0.2, 20.0, 10.0,
    "turn_direction", 1,
    "Sign of the q1 turn when the needed motion lies exactly along y1 (0: no tie-break)"};

class HeadEscape final : public opspace::NullSpacePotential {
 public:
  static opspace::ParamSchema schema() {
    opspace::ParamSchema s;
    opspace::addEscapeParams(s, kDefaults);
    return s;
  }

  void configure(const opspace::Params& p, const opspace::Model& /*model*/) override {
    c_ = opspace::escapeConfigFromParams(p, kDefaults, "head_escape");
  }

  void compute(const opspace::PotentialInput& in, opspace::Vec6& gamma0) override {
    gamma0.setZero();
    const opspace::Mat3& R_01 = in.data.T_0[1].linear();
    const opspace::Vec3 n =
        in.task_accel.head<3>() + c_.velocity_gain * in.desired.twist.head<3>();
    gamma0[0] = opspace::typeTwoEscapeTorque(c_, in.data.measures.head_m, in.singular.head_weight,
                                             n, R_01.col(1), -R_01.col(0), in.data.qd[0]);
  }

 private:
  opspace::EscapeConfig c_;
};

}  // namespace

OPSPACE_REGISTER_POTENTIAL(HeadEscape, "head_escape", "1.0.0",
                           "Head lock (type 2): turns joint 1 so that y1 leaves the needed "
                           "linear motion (paper Section 7.2)")
