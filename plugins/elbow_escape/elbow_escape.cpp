#include "elbow_escape.hpp"

#include <cmath>

#include "opspace/puma/puma_geometry.hpp"
#include "opspace/puma/singularity_detector.hpp"

namespace opspace::potentials {

namespace {

constexpr double kTwoPi = 6.28318530717958647692;

EscapeDefaults elbowDefaults() {
  EscapeDefaults d;
  d.plugin = "elbow_escape";
  d.measure_unit = "m";
  d.measure_text = "elbow_m = d4 C3 - a3 S3";
  d.measure_full = 0.03;
  d.measure_off = 0.05;
  d.need_unit = "m/s^2";
  d.need_min = 0.02;
  d.need_full = 0.2;
  d.kp = 20.0;
  d.kv = 5.0;
  d.direction_key = "bend_direction";
  d.direction = 0;
  d.direction_text =
      "Sense of the q3 bend within tie_break_deg of the stretch or fold (0: toward the farther "
      "joint-3 limit)";
  d.tie_break_deg = 1.0;
  return d;
}

}  // namespace

const ParamTable<EscapeConfig>& ElbowEscape::params() {
  static const ParamTable<EscapeConfig> t = escapeParams(elbowDefaults());
  return t;
}

void ElbowEscape::configure(const Params& p, const Model& model) {
  c_ = params().read(p);
  const PumaLengths l = pumaLengths(model);
  a3_ = l.a3;
  d4_ = l.d4;
  R_ = std::hypot(a3_, d4_);
  long dir = c_.direction;
  if (dir == 0) {  // q3 of the stretch, moved by 2 pi k nearest the range centre
    const auto& j3 = model.description.joints[2];
    double q3s = std::atan2(d4_, a3_);
    q3s += kTwoPi * std::round((0.5 * (j3.q_min_rad + j3.q_max_rad) - q3s) / kTwoPi);
    dir = (j3.q_max_rad - q3s >= q3s - j3.q_min_rad) ? 1 : -1;
  }
  tie_sign_ = static_cast<double>(dir);
}

void ElbowEscape::compute(const PotentialInput& in, Vec6& gamma0) {
  gamma0.setZero();
  const double elbow_m = computeSingularityMeasures(in.model, in.data.q).elbow_m;
  const double measure_w =
      singularityWeight(elbow_m, SingularityThresholds{c_.measure_full, c_.measure_off});
  const double sigma_s = singularActivation(c_.source, in.singular.elbow_weight, measure_w);
  const Vec3 p = in.data.T_0[4].translation();
  const double rho = p.norm();
  if (sigma_s == 0.0 || !(rho > 1e-9)) {
    latch_ = EscapeLatch{};
    return;
  }
  const Vec3 p_hat = p / rho;
  const Vec3 v_d = in.desired.twist.head<3>();
  const double a = (in.task_accel.head<3>() + c_.velocity_gain * v_d).dot(p_hat);
  const double path = (in.desired.accel.head<3>() + c_.velocity_gain * v_d).dot(p_hat);
  const double q3 = in.data.q[2];
  const double sin_s = -elbow_m / R_;
  const double cos_s = (a3_ * std::cos(q3) + d4_ * std::sin(q3)) / R_;
  // inward at the stretch, outward at the fold
  const bool feasible = a * elbowReachableSense(in.model, in.data) > 0.0;
  bool latched_now = false;
  double w = updateEscapeLatch(c_, latch_, sigma_s, a, path, feasible, latched_now);
  if (latched_now) {
    const bool in_band = std::abs(sin_s) < std::sin(c_.tie_band);
    const double sign = in_band ? tie_sign_ : (sin_s * cos_s > 0.0 ? 1.0 : -1.0);
    Vec6 e;
    e << p_hat, Vec3::Zero();
    setEscapeLatch(c_, in.model, in.data, e, 2, sign, latch_);
    if (sign == 0.0) w = 0.0;
  }
  gamma0[2] = escapeTorque(c_, latch_, sigma_s, w, in.data.qd[2]);
}

}  // namespace opspace::potentials
