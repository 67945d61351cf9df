// wrist_escape: null-space torque on joint 4 that turns the wrist-lock degenerate axis x4 away
// from the rotation the task needs (paper Section 7.2, Fig. 4: "null space torque is used to turn
// joint 4, so that the YZ plane of Frame{4} is shifted out of the way of the desired trajectory").
//   n         = w*' + velocity_gain w_d        (F* angular part, desired angular velocity; {0})
//   path      = w_d' + velocity_gain w_d       (the path's part of n)
//   sigma_s   = activation(wrist_weight, smoothstep on |S5| from measure_full to measure_off)
//   Gamma0[3] = sigma_s (w sign M - kv_w q4'),   other joints 0
// typeTwoEscapeTorque (potential_util.hpp): the sense latched when the path needs rotation about
// x4 (the one that turns x4 away from n, dx4/dq4 = z4 x x4 = y4; turn_direction in the tie band),
// held until the need about x4 or the lock is gone; w ramps with the need. M >= friction_factor x
// the model's Coulomb friction along the null-space motion, which at the lock (z6 = z4) is
// q4' = -q6': c4 + c6 (2.1 N m for the robot file's levels).
#include <cmath>

#include "opspace/plugin/register.hpp"
#include "opspace/potential_util.hpp"

namespace {

const opspace::EscapeSchemaDefaults kDefaults{
    "", "S5", 0.10, 0.17, "rad/s^2", 0.05, 0.5, 5.0, 2.0, "turn_direction", 1,
    "Sense of the q4 turn when the needed rotation lies within tie_break_deg of x4 (0: none)",
    10.0};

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
  void reset() override { latch_ = opspace::EscapeLatch{}; }

  void compute(const opspace::PotentialInput& in, opspace::Vec6& gamma0) override {
    gamma0.setZero();
    const opspace::Mat3& R_04 = in.data.T_0[4].linear();
    const opspace::Vec3 w_d = in.desired.twist.tail<3>();
    opspace::TypeTwoEscapeInput e;
    e.measure = in.data.measures.wrist;
    e.strategy_weight = in.singular.wrist_weight;
    e.need = in.task_accel.tail<3>() + c_.velocity_gain * w_d;
    e.path = in.desired.accel.tail<3>() + c_.velocity_gain * w_d;
    e.d = R_04.col(0);
    e.d_q = R_04.col(1);
    e.degenerate << opspace::Vec3::Zero(), e.d;
    e.joint = 3;
    e.sense = 0.0;
    gamma0[3] = opspace::typeTwoEscapeTorque(c_, latch_, in.model, in.data, e);
  }

 private:
  opspace::EscapeConfig c_;
  opspace::EscapeLatch latch_;
};

}  // namespace

OPSPACE_REGISTER_POTENTIAL(WristEscape, "wrist_escape", "2.0.0",
                           "Wrist lock (type 2): turns joint 4 so that x4 leaves the needed "
                           "rotation axis (paper Section 7.2, Fig. 4)")
