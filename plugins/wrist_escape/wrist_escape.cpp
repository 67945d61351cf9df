// wrist_escape: null-space torque on joint 4 that turns the wrist-lock degenerate axis x4 away
// from the rotation the task needs (paper Section 7.2, Fig. 4: "null space torque is used to turn
// joint 4, so that the YZ plane of Frame{4} is shifted out of the way of the desired trajectory").
//   n         = w*' + velocity_gain w_d        (F* angular part, desired angular velocity; {0})
//   sigma_s   = activation(wrist_weight, smoothstep on |S5| from measure_full to measure_off)
//   Gamma0[3] = sigma_s (kp drive(n; x4, y4) - kv q4'),   other joints 0
// drive = typeTwoEscapeDrive (potential_util.hpp): gradient descent on (n.x4)^2 / 2, since
// turning q4 turns x4 about z4, dx4/dq4 = z4 x x4 = y4, plus the tie-break at n || x4.
// At the lock z6 = z4 and the null-space motion is q4' = -q6'; the strategy applies N^T.
#include <cmath>

#include "opspace/plugin/register.hpp"
#include "opspace/potential_util.hpp"

namespace {

const opspace::EscapeSchemaDefaults kDefaults{
    "", "S5", 0.10, 0.17, "rad/s^2", 0.05, 0.5, 5.0, 2.0, "turn_direction", 1,
    "Sign of the q4 turn when the needed rotation lies exactly along x4 (0: no tie-break)"};

class WristEscape final : public opspace::NullSpacePotential {
 public:
  static opspace::ParamSchema schema() {
    opspace::ParamSchema s;
    opspace::addEscapeParams(s, kDefaults);
    return s;
  }

  void configure(const opspace::Params& p, const opspace::Model& /*model*/) override {
    c_ = opspace::escapeConfigFromParams(p, kDefaults, "wrist_escape");
  }

  void compute(const opspace::PotentialInput& in, opspace::Vec6& gamma0) override {
    gamma0.setZero();
    const opspace::Mat3& R_04 = in.data.T_0[4].linear();
    const opspace::Vec3 n =
        in.task_accel.tail<3>() + c_.velocity_gain * in.desired.twist.tail<3>();
    gamma0[3] = opspace::typeTwoEscapeTorque(c_, in.data.measures.wrist, in.singular.wrist_weight,
                                             n, R_04.col(0), R_04.col(1), in.data.qd[3]);
  }

 private:
  opspace::EscapeConfig c_;
};

}  // namespace

OPSPACE_REGISTER_POTENTIAL(WristEscape, "wrist_escape", "1.0.0",
                           "Wrist lock (type 2): turns joint 4 so that x4 leaves the needed "
                           "rotation axis (paper Section 7.2, Fig. 4)")
