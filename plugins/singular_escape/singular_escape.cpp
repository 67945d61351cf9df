#include "singular_escape.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "opspace/math/error.hpp"

namespace opspace::potentials {

void jacobianDerivative(const Mat6& J, int k, Mat6& dJ) {
  const Vec3 zk = J.col(k).tail<3>();
  for (int i = 0; i < kDof; ++i) {
    const Vec3 zi = J.col(i).tail<3>();
    if (k <= i) {
      dJ.col(i).head<3>() = zk.cross(Vec3(J.col(i).head<3>()));
      dJ.col(i).tail<3>() = zk.cross(zi);
    } else {
      dJ.col(i).head<3>() = zi.cross(Vec3(J.col(k).head<3>()));
      dJ.col(i).tail<3>().setZero();
    }
  }
}

void lostSubspace(const Vec6& sigma, const Mat6& U, const Mat6& V, double sigma_full,
                  double sigma_off, LostSubspace& out) {
  out.Pu.setZero();
  out.Pv.setZero();
  out.activation = 0.0;
  out.sigma_min = sigma.minCoeff();
  for (int i = 0; i < kDof; ++i) {
    const double w = 1.0 - smoothStep(sigma[i], sigma_full, sigma_off);
    if (w == 0.0) continue;
    out.Pu.noalias() += w * U.col(i) * U.col(i).transpose();
    out.Pv.noalias() += w * V.col(i) * V.col(i).transpose();
    out.activation = std::max(out.activation, w);
  }
}

double alignment(const Mat6& J, const Mat6& H, const Vec6& e, double eps) {
  const Vec6 g = J.transpose() * (H.transpose() * e);
  return std::sqrt(g.squaredNorm() + eps * eps);
}

// d h / d q_k = e^T H (dJ/dq_k) g / h with g = J^T H^T e (H diagonal: H^T = H).
Vec6 alignmentGradient(const Mat6& J, const Mat6& H, const Vec6& e, double eps) {
  const Vec6 He = H.transpose() * e;
  const Vec6 g = J.transpose() * He;
  const double h = std::sqrt(g.squaredNorm() + eps * eps);
  Vec6 grad = Vec6::Zero();
  Mat6 dJ;
  for (int k = 0; k < kDof; ++k) {
    jacobianDerivative(J, k, dJ);
    grad[k] = He.dot(dJ * g) / h;
  }
  return grad;
}

Vec6 nullAcceleration(const Mat6& J, const Mat6& H, const Vec6& d) {
  Vec6 c = Vec6::Zero();
  Mat6 dJ;
  for (int k = 0; k < kDof; ++k) {
    if (d[k] == 0.0) continue;
    jacobianDerivative(J, k, dJ);
    c.noalias() += d[k] * (dJ * d);
  }
  return H * c;
}

const ParamTable<SingularEscape::Config>& SingularEscape::params() {
  using C = Config;
  static const auto t =
      ParamTable<C>()
          .real("length_m", 0.5, "m", 1e-3, 10.0,
                "Characteristic length L: linear rows of J_0 and of the need divided by L "
                "(as svd_collapse's)",
                &C::length_m)
          .real("sigma_full", 0.04, "", 0.0, 10.0,
                "A singular value of diag(I/L, I) J_0 below this is fully lost (weight 1)",
                &C::sigma_full)
          .real("sigma_off", 0.06, "", 0.0, 10.0,
                "A singular value above this is not lost (weight 0; smoothstep between)",
                &C::sigma_off)
          .real("need_min", 0.05, "rad/s^2", 1e-9, 1e6,
                "Lost part of the homogeneous need |P_u n| below which the drive is zero",
                [](C& c, double v) { c.latch.need_min = v; })
          .real("need_full", 0.5, "rad/s^2", 1e-9, 1e6,
                "Lost part of the need from which the drive is full",
                [](C& c, double v) { c.latch.need_full = v; })
          .real("velocity_gain", 10.0, "1/s", 0.0, 1e4,
                "need = F* + velocity_gain * desired twist (in {0})",
                [](C& c, double v) { c.latch.velocity_gain = v; })
          .real("kp", 5.0, "N m", 0.0, 1e4,
                "Drive along the gradient of h = sqrt(|J_h^T e|^2 + smoothing^2) in the lost "
                "joint directions (norm of the joint torque; raised to the friction floor)",
                &C::kp)
          .real("gradient_band", 0.1, "1/rad", 1e-6, 10.0,
                "The drive is kp along the unit gradient, linear in it below this |P_v grad h| "
                "(continuous through the tie)",
                &C::gradient_band)
          .real("kv", 2.0, "N m s/rad", 0.0, 1e4,
                "Damping of the lost joint directions while singular", &C::kv)
          .real("smoothing", 0.01, "", 1e-6, 1.0,
                "eps of h: the gradient is linear within |J_h^T e| < eps of the tie", &C::smoothing)
          .real("tie_bias", 0.5, "N m", 0.0, 1e3,
                "Drive toward the joint-range centres in the lost joint directions: breaks the "
                "exact-singularity tie (0: no drive at an exact tie)",
                &C::tie_bias)
          .real("friction_factor", 2.0, "", 0.0, 10.0,
                "Drive >= this x the model's Coulomb friction along it (0: kp alone)",
                &C::friction_factor)
          .real("boundary_tol", 0.025, "1/rad", 1e-6, 10.0,
                "Type 1 gate: off when the null motion's task acceleration along the lost need, "
                "x (1 - sigma_min / sigma_off), is below -2 x this (the need points past a "
                "workspace boundary); PUMA: wrist <= 0.027 in its region, head 0.072, elbow 0.26",
                &C::boundary_tol)
          .check([](const C& c) {
            if (!(c.sigma_full < c.sigma_off))
              throw ConfigError("singular_escape: need sigma_full < sigma_off, got " +
                                std::to_string(c.sigma_full) + " and " +
                                std::to_string(c.sigma_off));
            if (!(c.latch.need_min < c.latch.need_full))
              throw ConfigError("singular_escape: need need_min < need_full, got " +
                                std::to_string(c.latch.need_min) + " and " +
                                std::to_string(c.latch.need_full));
          });
  return t;
}

void SingularEscape::configure(const Params& p, const Model& model) {
  c_ = params().read(p);
  H_.setIdentity();
  H_.topLeftCorner<3, 3>() /= c_.length_m;
  for (int i = 0; i < kDof; ++i) {
    const JointDescription& j = model.description.joints[static_cast<std::size_t>(i)];
    q_mid_[i] = 0.5 * (j.q_min_rad + j.q_max_rad);
    half_range_[i] = std::max(0.5 * (j.q_max_rad - j.q_min_rad), 1e-6);
  }
  reset();
}

void SingularEscape::compute(const PotentialInput& in, Vec6& gamma0) {
  svd_.compute(H_ * in.data.J_0, Eigen::ComputeFullU | Eigen::ComputeFullV);  // fixed size
  computeFrom(in, svd_.singularValues(), svd_.matrixU(), svd_.matrixV(), gamma0);
}

void SingularEscape::computeFrom(const PotentialInput& in, const Vec6& sigma, const Mat6& U,
                                 const Mat6& V, Vec6& gamma0) {
  gamma0.setZero();
  lostSubspace(sigma, U, V, c_.sigma_full, c_.sigma_off, lost_);
  const double s = lost_.activation;
  if (s == 0.0) {
    latch_ = EscapeLatch{};
    return;
  }
  const Vec6 x_d = in.desired.twist;
  const Vec6 need = lost_.Pu * (H_ * (in.task_accel + c_.latch.velocity_gain * x_d));
  const Vec6 path = lost_.Pu * (H_ * (in.desired.accel + c_.latch.velocity_gain * x_d));
  const double a = need.norm();
  bool latched_now = false;
  const double w = updateEscapeLatch(c_.latch, latch_, s, a, path.norm(), true, latched_now);
  if (latched_now) {
    latch_.sign = 1.0;  // engaged; the sense comes from the gradient at this cycle
    sense_.setZero();
  }
  gamma0.noalias() = -s * c_.kv * (lost_.Pv * in.data.qd);
  if (w == 0.0) return;
  const Vec6 full = H_ * (in.task_accel + c_.latch.velocity_gain * x_d);
  gamma0 += (s * w) * drive(in, full.normalized(), need / a);
}

// The gated, sized drive for the unit need e and its unit lost part e_lost (file comment).
Vec6 SingularEscape::drive(const PotentialInput& in, const Vec6& e, const Vec6& e_lost) {
  const Mat6& J = in.data.J_0;
  const Vec6 grad = lost_.Pv * alignmentGradient(J, H_, e, c_.smoothing);
  Vec6 D = (c_.kp / std::max(grad.norm(), c_.gradient_band)) * grad;
  const Vec6 r = (q_mid_ - in.data.q).cwiseQuotient(half_range_);
  const Vec6 bias = lost_.Pv * r;
  if (bias.norm() > 1e-12) D += c_.tie_bias * bias / bias.norm();
  const double size = D.norm();
  if (!(size > 0.0)) return Vec6::Zero();
  // The sense is held while latched (as the paper's escapes hold theirs): near the tie the
  // gradient changes sign across it, and measurement noise and friction would make it chatter.
  if (D.dot(sense_) < 0.0) D = -D;
  sense_ = D / size;
  // kappa's sign marks a boundary only near the singular set: off it the first-order motion
  // sigma u moves the task both ways along u, and even a type-2 null motion picks up a kappa
  // that grows with sigma (the PUMA wrist: 0.05 at q5 = 0.06). Trusted in proportion to
  // 1 - sigma_min / sigma_off.
  const double trust = std::max(0.0, 1.0 - lost_.sigma_min / c_.sigma_off);
  const double kappa = trust * nullAcceleration(J, H_, D / size).dot(e_lost);
  const double gate = smoothStep(kappa, -2.0 * c_.boundary_tol, -c_.boundary_tol);
  if (gate == 0.0) return Vec6::Zero();
  return gate * sized(in.model, D);
}

// D raised to friction_factor x F, F = sum |d_i| c_i(sense of d_i), d = D / |D| (the work of
// Coulomb friction per unit of motion along d), linear below |D| = max(tie_bias, kp / 10)
// (continuous through D = 0); then every joint within its torque limit.
Vec6 SingularEscape::sized(const Model& model, const Vec6& D) const {
  const double size = D.norm();
  const Vec6 d = D / size;
  double f = 0.0;
  for (int i = 0; i < kDof; ++i) {
    const JointDescription& j = model.description.joints[static_cast<std::size_t>(i)];
    f += std::abs(d[i]) * (d[i] >= 0.0 ? j.coulomb_pos_Nm : j.coulomb_neg_Nm);
  }
  const double floor = c_.friction_factor * f;
  const double band = std::max(c_.tie_bias, 0.1 * c_.kp);
  Vec6 out = D * std::max(1.0, floor / std::max(size, band));
  double cap = 1.0;
  for (int i = 0; i < kDof; ++i)
    if (std::abs(out[i]) > model.torque_limits[i])
      cap = std::min(cap, model.torque_limits[i] / std::abs(out[i]));
  return cap * out;
}

}  // namespace opspace::potentials
