// elbow_escape: null-space torque on joint 3 that moves the wrist centre along the elbow-lock
// degenerate direction x_B in the sense the task needs (paper Section 7.1, type 1: "null space
// motion of joint 3 would generate motion in the singular direction").
//   n         = v*' + velocity_gain v_d        (F* linear part, desired linear velocity; {0})
//   path      = v_d' + velocity_gain v_d       (the path's part of n)
//   a         = n . p_hat, p_hat = p_04 / |p_04| (= x_B at the lock: the radial direction)
//   sigma_s   = activation(elbow_weight, smoothstep on |elbow_m| from measure_full to measure_off)
//   Gamma0[2] = sigma_s (w sign M - kv_w q3')     (updateEscapeLatch, escapeTorque)
// s = q3 - atan2(d4, a3) is the elbow bend: sin(s) = -elbow_m / R, cos(s) = (a3 C3 + d4 S3) / R,
// R = sqrt(a3^2 + d4^2); the wrist-centre distance rho from the base origin has
// d rho / d q3 = -a2 R sin(s) / rho, so rho is largest stretched (s = 0), smallest folded (s = pi).
// At the stretch only inward is feasible (either bend shortens the arm), at the fold only
// outward: a need the other way is unreachable and not attempted. The sense, latched when the
// path needs radial motion and held until the need or the lock is gone, is the one that moves
// s away from the extremum, sign(sin s cos s), or bend_direction within tie_break_deg of it
// (bend_direction 0: toward the farther limit of joint 3 in the model's description). Tie band
// 1 deg: bending the configured way from s = 1 deg first lengthens the arm by at most
// a2 R (1 - cos 1 deg) / rho = 0.03 mm (rho 0.85 m), far under the 1 mm floor; a wider band
// (the region is |s| < 6.6 deg) would send the elbow across the stretch first.
// M >= friction_factor x the model's Coulomb friction along the null-space motion.
#include <cmath>

#include "opspace/plugin/register.hpp"
#include "opspace/potential_util.hpp"
#include "opspace/singularity_detector.hpp"

namespace {

const opspace::EscapeSchemaDefaults kDefaults{
    "m", "elbow_m = d4 C3 - a3 S3", 0.03, 0.05, "m/s^2", 0.02, 0.2, 20.0, 5.0,
    "bend_direction", 0,
    "Sense of the q3 bend within tie_break_deg of the stretch or fold (0: toward the farther "
    "joint-3 limit)",
    1.0};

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
    tie_sign_ = static_cast<double>(dir);
  }
  void reset() override { latch_ = opspace::EscapeLatch{}; }

  void compute(const opspace::PotentialInput& in, opspace::Vec6& gamma0) override {
    gamma0.setZero();
    const double elbow_m = in.data.measures.elbow_m;
    const double measure_w = opspace::singularityWeight(
        elbow_m, opspace::SingularityThresholds{c_.measure_full, c_.measure_off});
    const double sigma_s =
        opspace::singularActivation(c_.source, in.singular.elbow_weight, measure_w);
    const opspace::Vec3 p = in.data.T_0[4].translation();
    const double rho = p.norm();
    if (sigma_s == 0.0 || !(rho > 1e-9)) {
      latch_ = opspace::EscapeLatch{};
      return;
    }
    const opspace::Vec3 p_hat = p / rho;
    const opspace::Vec3 v_d = in.desired.twist.head<3>();
    const double a = (in.task_accel.head<3>() + c_.velocity_gain * v_d).dot(p_hat);
    const double path = (in.desired.accel.head<3>() + c_.velocity_gain * v_d).dot(p_hat);
    const double q3 = in.data.q[2];
    const double sin_s = -elbow_m / R_;
    const double cos_s = (a3_ * std::cos(q3) + d4_ * std::sin(q3)) / R_;
    // inward at the stretch, outward at the fold
    const bool feasible = a * opspace::elbowReachableSense(in.model, in.data) > 0.0;
    bool latched_now = false;
    double w = opspace::updateEscapeLatch(c_, latch_, sigma_s, a, path, feasible, latched_now);
    if (latched_now) {
      const bool in_band = std::abs(sin_s) < std::sin(c_.tie_band);
      const double sign = in_band ? tie_sign_ : (sin_s * cos_s > 0.0 ? 1.0 : -1.0);
      opspace::Vec6 e;
      e << p_hat, opspace::Vec3::Zero();
      opspace::setEscapeLatch(c_, in.model, in.data, e, 2, sign, latch_);
      if (sign == 0.0) w = 0.0;
    }
    gamma0[2] = opspace::escapeTorque(c_, latch_, sigma_s, w, in.data.qd[2]);
  }

 private:
  opspace::EscapeConfig c_;
  opspace::EscapeLatch latch_;
  double a3_ = 0.0, d4_ = 1.0, R_ = 1.0, tie_sign_ = 1.0;
};

}  // namespace

OPSPACE_REGISTER_POTENTIAL(ElbowEscape, "elbow_escape", "2.0.0",
                           "Elbow lock (type 1): drives joint 3 so that the wrist centre moves "
                           "along x_B in the feasible needed sense (paper Section 7.1)")
