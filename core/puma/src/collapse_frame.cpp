#include "opspace/puma/collapse_frame.hpp"

#include <cmath>

namespace opspace {

namespace {

// Rows e1, e2, e3 of an orthonormal basis whose first row is the unit vector e1.
Mat3 basisFrom(const Vec3& e1) {
  Vec3 a = Vec3::Zero();
  int i_min = 0;
  e1.cwiseAbs().minCoeff(&i_min);  // the axis least aligned with e1
  a[i_min] = 1.0;
  const Vec3 e2 = (a - a.dot(e1) * e1).normalized();
  Mat3 R;
  R.row(0) = e1.transpose();
  R.row(1) = e2.transpose();
  R.row(2) = e1.cross(e2).transpose();
  return R;
}

// Rows e1, e2 (Gram-Schmidt of d2 against d1), e3; s = sin of the angle between d1 and d2.
Mat3 basisFrom(const Vec3& d1, const Vec3& d2, double& c, double& s) {
  const Vec3 e2 = (d2 - d2.dot(d1) * d1).normalized();
  c = d2.dot(d1);
  s = d2.dot(e2);
  Mat3 R;
  R.row(0) = d1.transpose();
  R.row(1) = e2.transpose();
  R.row(2) = d1.cross(e2).transpose();
  return R;
}

// w' of a row that carries the part rho sin^2 of a blended direction at angle theta to a
// removed one: rho = mu w / (1 - w), rho' = rho s^2, w' = rho' / (mu + rho').
double projectedWeight(double w, double s) {
  return w * s * s / (w * s * s + 1.0 - w);
}

// Translational block of pumaCollapseSpec: rows of R_t^T and their weights.
void translationRows(const SingularitySet& set, bool head, bool elbow, double wh, double we,
                     Mat3& R, Vec3& w) {
  w.setZero();
  if (head && elbow) {
    double c = 0.0, s = 0.0;
    if (we >= 1.0 && wh < 1.0) {  // elbow removed: it goes first, head's share of its plane
      R = basisFrom(set.elbow_dir, set.head_dir, c, s);
      w << 1.0, projectedWeight(wh, s), 0.0;
      return;
    }
    R = basisFrom(set.head_dir, set.elbow_dir, c, s);
    if (wh >= 1.0) {
      w << 1.0, (we >= 1.0 ? 1.0 : projectedWeight(we, s)), 0.0;
      return;
    }
    // Both blended: the damping rho_h d_h d_h^T + rho_e d_e d_e^T (eq. of collapseTask), in
    // units of mu and in the (e1, e2) plane, is G = [a b; b d]; its eigenvectors are the rows
    // to scale and lambda / (1 + lambda) their weights. Continuous in both weights, and tends
    // to the single-direction cases as either weight goes to 0 or 1.
    const double rh = wh / (1.0 - wh), re = we / (1.0 - we);
    const double a = rh + re * c * c, b = re * c * s, d = re * s * s;
    const double l1 = 0.5 * (a + d + std::hypot(a - d, 2.0 * b));
    const double l2 = l1 > 0.0 ? rh * re * s * s / l1 : 0.0;  // det / l1, no cancellation
    Eigen::Vector2d v = a >= d ? Eigen::Vector2d(l1 - d, b) : Eigen::Vector2d(b, l1 - a);
    v = v.norm() > 0.0 ? v.normalized() : Eigen::Vector2d(1.0, 0.0);
    const Vec3 e1 = R.row(0), e2 = R.row(1);
    R.row(0) = v[0] * e1 + v[1] * e2;
    R.row(1) = -v[1] * e1 + v[0] * e2;
    w << l1 / (1.0 + l1), l2 / (1.0 + l2), 0.0;
    return;
  }
  if (head || elbow) {
    R = basisFrom(head ? set.head_dir : set.elbow_dir);
    w[0] = head ? wh : we;
    return;
  }
  R.setIdentity();
}

}  // namespace

void pumaCollapseSpec(const SingularitySet& set, unsigned flags, double w_head, double w_elbow,
                      double w_wrist, double mu_t, double mu_r, CollapseSpec& spec) {
  const bool head = (flags & kHeadLock) && w_head > 0.0;
  const bool elbow = (flags & kElbowLock) && w_elbow > 0.0;
  const bool wrist = (flags & kWristLock) && w_wrist > 0.0;
  Mat3 R_t, R_r = Mat3::Identity();
  Vec3 w_t;
  translationRows(set, head, elbow, std::min(w_head, 1.0), std::min(w_elbow, 1.0), R_t, w_t);
  if (wrist) R_r = basisFrom(set.wrist_dir);
  // Eq. 13: ^BJ = diag(R^T, R^T) J_0, the same rotation for F* and J'q'.
  spec.T.setZero();
  spec.T.topLeftCorner<3, 3>() = R_t;
  spec.T.bottomRightCorner<3, 3>() = R_r;
  spec.weight << w_t, (wrist ? std::min(w_wrist, 1.0) : 0.0), 0.0, 0.0;
  spec.mu << mu_t, mu_t, mu_t, mu_r, mu_r, mu_r;
}

}  // namespace opspace
