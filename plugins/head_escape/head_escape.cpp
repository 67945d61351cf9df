// head_escape: null-space torque on joint 1 that turns the head-lock degenerate direction y1
// (translation) away from the linear motion the task needs (paper Section 7.2: "a null space
// motion of joint 1 is required to shift the degenerate direction out of the desired path").
//   n         = v*' + velocity_gain v_d        (F* linear part, desired linear velocity; {0})
//   path      = v_d' + velocity_gain v_d       (the path's part of n)
//   sigma_s   = activation(head_weight, smoothstep on |head_m| from measure_full to measure_off)
//   Gamma0[0] = sigma_s (w sign M - kv_w q1'),   other joints 0
// typeTwoEscapeTorque (potential_util.hpp) with d = y1, dd/dq1 = z0 x y1 = -x1.
// Head lock is an inner boundary: the wrist centre is at (head_m, d2 + d3, z) in {1}, never
// nearer than |d2 + d3| to the z0 axis (puma560-parameters.md), so at the lock only a need
// along sign(d2 + d3) y1 (away from the axis) can be met; a need toward the axis is unreachable
// and not attempted (sense = sign(d2 + d3)).
#include <cmath>

#include "opspace/plugin/register.hpp"
#include "opspace/potential_util.hpp"

namespace {

const opspace::EscapeSchemaDefaults kDefaults{
    "m", "head_m = a2 C2 + a3 C23 + d4 S23", 0.04, 0.07, "m/s^2", 0.02, 0.2, 20.0, 10.0,
    "turn_direction", 1,
    "Sense of the q1 turn when the needed motion lies within tie_break_deg of y1 (0: none)",
    10.0};

class HeadEscape final : public opspace::NullSpacePotential {
 public:
  static opspace::ParamSchema schema() {
    opspace::ParamSchema s;
    opspace::addEscapeParams(s, kDefaults);
    return s;
  }

  void configure(const opspace::Params& p, const opspace::Model& model) override {
    c_ = opspace::escapeConfigFromParams(p, kDefaults, "head_escape");
    outward_ = opspace::headReachableSense(model);
  }
  void reset() override { latch_ = opspace::EscapeLatch{}; }

  void compute(const opspace::PotentialInput& in, opspace::Vec6& gamma0) override {
    gamma0.setZero();
    const opspace::Mat3& R_01 = in.data.T_0[1].linear();
    const opspace::Vec3 v_d = in.desired.twist.head<3>();
    opspace::TypeTwoEscapeInput e;
    e.measure = in.data.measures.head_m;
    e.strategy_weight = in.singular.head_weight;
    e.need = in.task_accel.head<3>() + c_.velocity_gain * v_d;
    e.path = in.desired.accel.head<3>() + c_.velocity_gain * v_d;
    e.d = R_01.col(1);
    e.d_q = -R_01.col(0);
    e.degenerate << e.d, opspace::Vec3::Zero();
    e.joint = 0;
    e.sense = outward_;
    gamma0[0] = opspace::typeTwoEscapeTorque(c_, latch_, in.model, in.data, e);
  }

 private:
  opspace::EscapeConfig c_;
  opspace::EscapeLatch latch_;
  double outward_ = 0.0;
};

}  // namespace

OPSPACE_REGISTER_POTENTIAL(HeadEscape, "head_escape", "2.0.0",
                           "Head lock (type 2): turns joint 1 so that y1 leaves the needed "
                           "linear motion, outward only (paper Section 7.2)")
