// elbow_escape: null-space torque on joint 3 that moves the wrist centre along the elbow-lock
// degenerate direction x_B in the sense the task needs (paper Section 7.1, type 1: "null space
// motion of joint 3 would generate motion in the singular direction").
//   n         = v*' + velocity_gain v_d        (F* linear part, desired linear velocity; {0})
//   nu        = rampedSign(n.p_hat; need_min, need_full), p_hat = p_04 / |p_04| (= x_B at the lock)
//   sigma_s   = activation(elbow_weight, smoothstep on |elbow_m| from measure_full to measure_off)
//   Gamma0[2] = sigma_s (kp drive - kv q3'),  drive = -nu sin(s) + beta max(-nu cos(s), 0)
// with s = q3 - atan2(d4, a3): sin(s) = -elbow_m / R, cos(s) = (a3 C3 + d4 S3) / R,
// R = sqrt(a3^2 + d4^2), beta = bend_direction tan(tie_break_deg) (elbowEscapeDrive,
// potential_util.hpp). At the stretch d rho/d q3 = 0 but either bend shortens the arm (second
// order), so inward needs the tie-break; outward unbends toward s = 0.
// bend_direction 0: bend toward the farther limit of joint 3 in the model's description.
#include <cmath>

#include "opspace/plugin/register.hpp"
#include "opspace/potential_util.hpp"
#include "opspace/singularity_detector.hpp"

namespace {

const opspace::EscapeSchemaDefaults kDefaults{
    "m", "elbow_m = d4 C3 - a3 S3", 0.03, 0.05, "m/s^2", 0.02, 0.2, 20.0, 5.0,
    "bend_direction", 0,
    "Sign of the q3 bend at the stretch when the need is inward (0: toward the farther joint-3 "
    "limit)"};

constexpr double kTwoPi = 6.28318530717958647692;

class ElbowEscape final : public opspace::NullSpacePotential {
 public:
  static opspace::ParamSchema schema() {
    opspace::ParamSchema s;
    opspace::addEscapeParams(s, kDefaults);
    return s;
  }

  void configure(const opspace::Params& p, const opspace::Model& model) override {
    c_ = opspace::escapeConfigFromParams(p, kDefaults, "elbow_escape");
    a3_ = model.a3();
    d4_ = model.d4();
    R_ = std::hypot(a3_, d4_);
    long dir = c_.direction;
    if (dir == 0) {  // q3 of the stretch, moved by 2 pi k nearest the range centre
      const auto& j3 = model.description().joints[2];
      double q3s = std::atan2(d4_, a3_);
      q3s += kTwoPi * std::round((0.5 * (j3.q_min_rad + j3.q_max_rad) - q3s) / kTwoPi);
      dir = (j3.q_max_rad - q3s >= q3s - j3.q_min_rad) ? 1 : -1;
    }
    beta_ = static_cast<double>(dir) * c_.tie_break;
  }

  void compute(const opspace::PotentialInput& in, opspace::Vec6& gamma0) override {
    gamma0.setZero();
    const double elbow_m = in.data.measures.elbow_m;
    const double measure_w = opspace::singularityWeight(
        elbow_m, opspace::SingularityThresholds{c_.measure_full, c_.measure_off});
    const double sigma = opspace::singularActivation(c_.source, in.singular.elbow_weight, measure_w);
    if (sigma == 0.0) return;
    const opspace::Vec3 p = in.data.T_0[4].translation();
    const double rho = p.norm();
    if (!(rho > 1e-9)) return;
    const opspace::Vec3 n =
        in.task_accel.head<3>() + c_.velocity_gain * in.desired.twist.head<3>();
    const double nu = opspace::rampedSign(n.dot(p) / rho, c_.need_min, c_.need_full);
    const double q3 = in.data.q[2];
    const double sin_s = -elbow_m / R_;
    const double cos_s = (a3_ * std::cos(q3) + d4_ * std::sin(q3)) / R_;
    const double drive = opspace::elbowEscapeDrive(nu, sin_s, cos_s, beta_);
    gamma0[2] = sigma * (c_.kp * drive - c_.kv * in.data.qd[2]);
  }

 private:
  opspace::EscapeConfig c_;
  double a3_ = 0.0, d4_ = 1.0, R_ = 1.0, beta_ = 0.0;
};

}  // namespace

OPSPACE_REGISTER_POTENTIAL(ElbowEscape, "elbow_escape", "1.0.0",
                           "Elbow lock (type 1): drives joint 3 so that the wrist centre moves "
                           "along x_B in the needed sense (paper Section 7.1)")
