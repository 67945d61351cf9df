#include "opspace/collapse.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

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

int collapseTask(const CollapseSpec& spec, const Data& data, const Vec6& F_star,
                 CollapseWorkspace& ws) {
  const Mat6 J = spec.T * data.J_0;
  const Vec6 f = spec.T * F_star;
  const Vec6 a = spec.T * data.Jdot_qdot_0;
  int k = 0;
  for (int i = 0; i < 6; ++i) k += spec.weight[i] >= 1.0 ? 0 : 1;
  ws.osc.resize(k);
  ws.damping.resize(k);
  ws.blended = 0;
  for (int i = 0, r = 0; i < 6; ++i) {
    if (spec.weight[i] >= 1.0) continue;  // Section 6: the degenerate row is removed
    const double w = std::max(0.0, spec.weight[i]);
    const double c = std::sqrt(1.0 - w);
    ws.osc.J.row(r) = c * J.row(i);
    ws.osc.F_star[r] = c * f[i];
    ws.osc.Jdot_qdot[r] = c * a[i];
    ws.damping[r] = w * spec.mu[i];
    ws.blended += w > 0.0 ? 1 : 0;
    ws.kept[r++] = i;
  }
  return 6 - k;
}

SolveStatus computeCollapsedTaskInertia(const Data& data, CollapseWorkspace& ws, double rcond_min) {
  // Lambda^-1 = J A^-1 J^T + diag(w_i mu_i): computeTaskInertia with a damping per row.
  if (ws.blended == 0) return computeTaskInertia(data, ws.osc, 0.0, rcond_min);
  return computeTaskInertia(data, ws.osc, ws.damping, rcond_min);
}

void computeCollapsedControl(const StrategyInput& in, const CollapseSpec& spec,
                             CollapseWorkspace& ws, const OscFallback& fallback,
                             StrategyOutput& out) {
  const Vec6 f_star = computeTaskAccel(in.gains, in.data, in.desired);
  out.rows_removed = collapseTask(spec, in.data, f_star, ws);
  out.damping = ws.damping.size() > 0 ? ws.damping.maxCoeff() : 0.0;
  out.mode = ws.blended > 0 ? "blending" : (out.rows_removed > 0 ? "collapsed" : "osc");
  if (ws.osc.rows() == 0) {  // every direction removed: N = I
    out.status = SolveStatus::kOk;
    const Vec6 gamma0 = computePotentialsTorque(in, f_star, out.singular);
    out.tau =
        gamma0 + (in.compensation == NullSpaceCompensation::kFull ? Vec6(in.data.b + in.data.g)
                                                                  : Vec6::Zero());
    return;
  }
  const SolveStatus status = computeCollapsedTaskInertia(in.data, ws, fallback.rcond_min);
  finishOscCycle(in, ws.osc, status, f_star, out);
}

double collapsedSigmaMin(const CollapseWorkspace& ws, unsigned linear_rows, double length_m) {
  const int k = ws.osc.rows();
  if (k == 0) return 0.0;
  TaskJacobian Jh = ws.osc.J;
  for (int r = 0; r < k; ++r)
    if ((linear_rows >> ws.kept[r]) & 1u) Jh.row(r) /= length_m;
  // Eigenvalues of the k x k Jh Jh^T, padded to 6 x 6 with values above its largest eigenvalue.
  Mat6 G = Mat6::Zero();
  G.topLeftCorner(k, k).noalias() = Jh * Jh.transpose();
  const double pad = G.trace() + 1.0;
  for (int i = k; i < 6; ++i) G(i, i) = pad;
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(G, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, eig.eigenvalues()[0]));
}

void blendDampingScale(const Data& data, double scale, double& mu_t, double& mu_r) {
  const Mat6 Ainv_Jt = data.A_llt.solve(data.J_0.transpose());
  const Vec6 diag = data.J_0.cwiseProduct(Ainv_Jt.transpose()).rowwise().sum();  // of J A^-1 J^T
  mu_t = scale * diag.head<3>().mean();
  mu_r = scale * diag.tail<3>().mean();
}

}  // namespace opspace
