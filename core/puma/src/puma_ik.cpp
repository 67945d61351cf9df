// Closed-form PUMA IK in the AKB frames. Derivation (docs/notation.md names):
//  Arm. p_04 = Rz(q1) [r, h, z]^T with r = a2 C2 + a3 C23 + d4 S23 (= head_m), h = d2 + d3,
//   z = -a2 S2 - a3 S23 + d4 C23.
//   q1: px^2 + py^2 = r^2 + h^2, r = +-sqrt(px^2 + py^2 - h^2), q1 = atan2(py, px) - atan2(h, r).
//   q3: r^2 + z^2 = a2^2 + a3^2 + d4^2 + 2 a2 K, K = a3 C3 + d4 S3 = rho cos(q3 - phi), with
//   rho = |(a3, d4)|, phi = atan2(d4, a3): q3 = phi -+ acos(K / rho), and then
//   elbow_m = d4 C3 - a3 S3 = rho sin(phi - q3) = +-rho sin(acos(K / rho)).
//   q2: [r; z] = [k1 k2; k2 -k1] [C2; S2], k1 = a2 + a3 C3 + d4 S3, k2 = d4 C3 - a3 S3, so
//   q2 = atan2(k2 r - k1 z, k1 r + k2 z).
//  Wrist. ^3R_6 = Rx(90) Rz(q4) Rx(-90) Rz(q5) Rx(90) Rz(q6) = Ry(-q4) Rz(q5) Ry(-q6) Rx(90)
//   (Rx(90) Rz(a) Rx(-90) = Ry(-a)). With M = R_03^T R_06 Rx(-90) = Ry(-q4) Rz(q5) Ry(-q6):
//   M11 = C5, (M01, M21) = -S5 (C4, S4), (M10, M12) = S5 (C6, -S6).
//   Locked wrist (S5 ~ 0): q4 fixed, P = Ry(q4) M = Rz(q5) Ry(-q6):
//   (P01, P11) = (-S5, C5), (P20, P22) = (S6, C6).
#include "opspace/puma/puma_ik.hpp"

#include <cmath>

#include "opspace/math/joint_range.hpp"
#include "opspace/math/so3.hpp"
#include "opspace/puma/puma_geometry.hpp"

namespace opspace {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Below this a discriminant (r^2 in m^2, 1 - |K / rho|) is treated as zero: the two branches
// coincide (head or elbow lock) and one is returned; the position error this causes is < 1e-12 m.
constexpr double kCoincide = 1e-13;

// Eigen::AngleAxisd(q, z or y).toRotationMatrix() to the bit (its zeros +0, its (1 - c) + c on the
// axis), without the products by the axis' zeros.
Mat3 rotZ(double q) {
  const double c = std::cos(q), s = std::sin(q);
  Mat3 R;
  R << c, 0.0 - s, 0.0, 0.0 + s, c, 0.0, 0.0, 0.0, (1.0 - c) + c;
  return R;
}
Mat3 rotY(double q) {
  const double c = std::cos(q), s = std::sin(q);
  Mat3 R;
  R << c, 0.0, 0.0 + s, 0.0, (1.0 - c) + c, 0.0, 0.0 - s, 0.0, c;
  return R;
}

// ^0R_1 and ^0R_3 from the model's placements (R_03 from R_01, shared by both elbow branches).
Mat3 rotation01(const Model& model, double q1) {
  return model.joints[0].placement.linear() * rotZ(q1);
}
Mat3 rotation03(const Model& model, const Mat3& R_01, double q2, double q3) {
  const auto& j = model.joints;
  return R_01 * j[1].placement.linear() * rotZ(q2) * j[2].placement.linear() * rotZ(q3);
}

}  // namespace

bool pumaIkApplies(const Model& model) {
  return pumaGeometryMismatch(model).empty();
}

Iso3 pumaControlPointPose(const Model& model, const Vec6& q) {
  Iso3 t = Iso3::Identity(), t4 = Iso3::Identity();
  for (std::size_t i = 0; i < static_cast<std::size_t>(kDof); ++i) {
    Iso3 m = Iso3::Identity();
    m.linear() = rotZ(q[static_cast<int>(i)]);
    m.translation() = Vec3(0.0, 0.0, model.joints[i].d_m);
    t = t * model.joints[i].placement * m;
    if (i == 3) t4 = t;
  }
  Iso3 out = Iso3::Identity();
  out.linear() = t.linear();
  out.translation() = t4.translation();
  return out;
}

namespace {

// The closed-form candidates of solvePumaIk, before the forward-kinematics check.
PumaIkSolutions computeCandidates(const Model& model, const Iso3& T_0c, double q4_ref,
                                  const PumaIkOptions& opt) {
  PumaIkSolutions out;
  const PumaLengths l = pumaLengths(model);
  const double a2 = l.a2, a3 = l.a3, d4 = l.d4, h = l.d2 + l.d3;
  const Vec3 p = T_0c.translation();
  const Mat3 R_06 = T_0c.linear();
  static const Mat3 Rx_m90 = Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()).toRotationMatrix();

  const double r2 = p.x() * p.x() + p.y() * p.y() - h * h;
  if (r2 < -kCoincide) return out;
  const double rho = std::hypot(a3, d4), phi = std::atan2(d4, a3);
  const double K = (std::max(r2, 0.0) + p.z() * p.z() - a2 * a2 - a3 * a3 - d4 * d4) / (2.0 * a2);
  const double c = K / rho;
  if (std::abs(c) > 1.0 + kCoincide) return out;
  const double r_abs = r2 < kCoincide ? 0.0 : std::sqrt(r2);
  const double acos_c = 1.0 - std::abs(c) < kCoincide ? 0.0 : std::acos(c);
  const int n_shoulder = r_abs > 0.0 ? 2 : 1, n_elbow = acos_c > 0.0 ? 2 : 1;

  const double azimuth = std::atan2(p.y(), p.x());
  for (int is = 0; is < n_shoulder; ++is) {
    const double r = is == 0 ? r_abs : -r_abs;
    const double q1 = azimuth - std::atan2(h, r);
    const Mat3 R_01 = rotation01(model, q1);
    for (int ie = 0; ie < n_elbow; ++ie) {
      const double q3 = ie == 0 ? phi - acos_c : phi + acos_c;
      const double c3 = std::cos(q3), s3 = std::sin(q3);
      const double k1 = a2 + a3 * c3 + d4 * s3, k2 = d4 * c3 - a3 * s3;
      const double q2 = std::atan2(k2 * r - k1 * p.z(), k1 * r + k2 * p.z());
      const Mat3 M = rotation03(model, R_01, q2, q3).transpose() * R_06 * Rx_m90;
      const double s = std::hypot(M(0, 1), M(2, 1));
      const bool locked = s < opt.wrist_eps;
      for (int iw = 0; iw < (locked ? 1 : 2); ++iw) {
        double q4, q5, q6;
        if (locked) {
          const Mat3 P = rotY(q4_ref) * M;
          q4 = q4_ref;
          q5 = std::atan2(-P(0, 1), P(1, 1));
          q6 = std::atan2(P(2, 0), P(2, 2));
        } else {
          const double sg = iw == 0 ? 1.0 : -1.0;
          q5 = std::atan2(sg * s, M(1, 1));
          q4 = std::atan2(-sg * M(2, 1), -sg * M(0, 1));
          q6 = std::atan2(-sg * M(1, 2), sg * M(1, 0));
        }
        const auto i = static_cast<std::size_t>(out.count++);
        out.q[i] << wrapAngle(q1), wrapAngle(q2), wrapAngle(q3), wrapAngle(q4), q5, q6;
        out.branch[i] = (r < 0.0 ? kIkHeadNegative : 0u) | (ie == 1 ? kIkElbowNegative : 0u) |
                        (std::sin(q5) < 0.0 ? kIkWristNegative : 0u);
      }
    }
  }
  return out;
}

// Forward kinematics of q reproduce T_0c to the tolerance: position (m) and |log(R^T R_d)| (rad).
bool reproducesPose(const Model& model, const Iso3& T_0c, const Vec6& q, double tolerance) {
  const Iso3 T = pumaControlPointPose(model, q);
  const double e_p = (T.translation() - T_0c.translation()).norm();
  const double e_r = rotationLog(T.linear().transpose() * T_0c.linear()).norm();
  return e_p <= tolerance && e_r <= tolerance;
}

double weightedDistance(const Vec6& q, const Vec6& q_ref, const Vec6& weights) {
  return (wrapToNearest(q, q_ref) - q_ref).cwiseAbs2().dot(weights);
}

}  // namespace

PumaIkSolutions solvePumaIk(const Model& model, const Iso3& T_0c, double q4_ref,
                            const PumaIkOptions& opt) {
  const PumaIkSolutions candidates = computeCandidates(model, T_0c, q4_ref, opt);
  PumaIkSolutions out;
  for (int i = 0; i < candidates.count; ++i) {
    const auto c = static_cast<std::size_t>(i);
    if (!reproducesPose(model, T_0c, candidates.q[c], opt.tolerance)) continue;
    const auto o = static_cast<std::size_t>(out.count++);
    out.q[o] = candidates.q[c];
    out.branch[o] = candidates.branch[c];
  }
  return out;
}

Vec6 wrapToNearest(const Vec6& q, const Vec6& ref) {
  Vec6 out;
  for (int i = 0; i < kDof; ++i) out[i] = ref[i] + wrapAngle(q[i] - ref[i]);
  return out;
}

int nearestPumaIk(const PumaIkSolutions& sols, const Vec6& q_ref, const Vec6& weights) {
  int best = -1;
  double best_d = 0.0;
  for (int i = 0; i < sols.count; ++i) {
    const double d = weightedDistance(sols.q[static_cast<std::size_t>(i)], q_ref, weights);
    if (best < 0 || d < best_d) {
      best = i;
      best_d = d;
    }
  }
  return best;
}

bool solvePumaIkNearest(const Model& model, const Iso3& T_0c, const Vec6& q_ref,
                        const Vec6& weights, Vec6& q_out, const PumaIkOptions& options) {
  // nearestPumaIk's choice over solvePumaIk's list, with one forward kinematics instead of up to
  // eight: the candidates in order of distance (ties by index), the first that reproduces the pose.
  const PumaIkSolutions c = computeCandidates(model, T_0c, q_ref[3], options);
  std::array<double, 8> d{};
  std::array<std::size_t, 8> order{};
  for (std::size_t i = 0; i < static_cast<std::size_t>(c.count); ++i) {
    d[i] = weightedDistance(c.q[i], q_ref, weights);
    std::size_t k = i;  // insertion: stable, so equal distances keep the index order
    for (; k > 0 && d[i] < d[order[k - 1]]; --k) order[k] = order[k - 1];
    order[k] = i;
  }
  for (std::size_t k = 0; k < static_cast<std::size_t>(c.count); ++k) {
    if (!reproducesPose(model, T_0c, c.q[order[k]], options.tolerance)) continue;
    q_out = wrapToNearest(c.q[order[k]], q_ref);
    return true;
  }
  return false;
}

}  // namespace opspace
