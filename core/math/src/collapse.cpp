#include "opspace/math/collapse.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

namespace opspace {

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
  const Mat6 Ainv_Jt = data.A_inv * data.J_0.transpose();
  const Vec6 diag = data.J_0.cwiseProduct(Ainv_Jt.transpose()).rowwise().sum();  // of J A^-1 J^T
  mu_t = scale * diag.head<3>().mean();
  mu_r = scale * diag.tail<3>().mean();
}

}  // namespace opspace
