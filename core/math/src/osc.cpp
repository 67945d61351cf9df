#include "opspace/math/osc.hpp"

#include <cassert>

#include "opspace/math/so3.hpp"
#include "opspace/math/spd_inverse.hpp"

namespace opspace {

Vec6 computeTaskError(const Iso3& pose, const Iso3& desired) {
  Vec6 e;
  e.head<3>() = pose.translation() - desired.translation();
  e.tail<3>() = -rotationLog(desired.linear() * pose.linear().transpose());
  return e;
}

Vec6 computeTaskAccel(const TaskGains& k, const Data& data, const TaskTarget& desired) {
  const Vec6 e = computeTaskError(data.T_0c, desired.pose);
  const Vec6 ed = data.twist_0 - desired.twist;
  Vec6 f;
  f.head<3>() = desired.accel.head<3>() - k.kv_pos * ed.head<3>() - k.kp_pos * e.head<3>();
  f.tail<3>() = desired.accel.tail<3>() - k.kv_ori * ed.tail<3>() - k.kp_ori * e.tail<3>();
  return f;
}

void OscWorkspace::resize(int k) {
  J.resize(k, 6);
  F_star.resize(k);
  Jdot_qdot.resize(k);
  Lambda_inv.resize(k, k);
  Lambda.resize(k, k);
  Ainv_Jt.resize(6, k);
  Jbar.resize(6, k);
}

namespace {

// Lambda^-1 = J A^-1 J^T + diag(damping), then Lambda and Jbar = A^-1 J^T Lambda, at a
// compile-time row count K (fixed-size products, unrolled). rcond: the exact 1-norm reciprocal
// condition 1 / (|Lambda^-1|_1 |Lambda|_1) of Lambda^-1.
template <int K>
SolveStatus computeTaskInertiaK(const Data& data, OscWorkspace& ws, const double* damping,
                                double rcond_min) {
  using MatK = Eigen::Matrix<double, K, K>;
  ws.Ainv_Jt.resize(6, K);  // fixed maximum sizes: no allocation
  ws.Lambda_inv.resize(K, K);
  ws.Lambda.resize(K, K);
  ws.Jbar.resize(6, K);
  const Eigen::Map<const Eigen::Matrix<double, K, 6>> J(ws.J.data());
  Eigen::Map<Eigen::Matrix<double, 6, K>> Ainv_Jt(ws.Ainv_Jt.data());
  Ainv_Jt.noalias() = data.A_inv.lazyProduct(J.transpose());
  MatK Lambda_inv;
  Lambda_inv.noalias() = J.lazyProduct(Ainv_Jt);
  for (int r = 0; r < K; ++r) Lambda_inv(r, r) += damping[r];
  Eigen::Map<MatK>(ws.Lambda_inv.data()) = Lambda_inv;
  MatK L, Lambda = MatK::Zero();
  ws.rcond = 0.0;
  if (computeCholeskyLower<K>(Lambda_inv, L)) {
    computeInverseFromCholesky<K>(L, Lambda);
    ws.rcond = 1.0 / (Lambda_inv.cwiseAbs().colwise().sum().maxCoeff() *
                      Lambda.cwiseAbs().colwise().sum().maxCoeff());
  }
  if (!(ws.rcond >= rcond_min)) {
    ws.Lambda.setZero(K, K);
    ws.Jbar.setZero(6, K);
    return SolveStatus::kSingular;
  }
  Eigen::Map<MatK>(ws.Lambda.data()) = Lambda;
  Eigen::Map<Eigen::Matrix<double, 6, K>>(ws.Jbar.data()).noalias() = Ainv_Jt.lazyProduct(Lambda);
  return SolveStatus::kOk;
}

SolveStatus dispatchTaskInertia(const Data& data, OscWorkspace& ws, const double* damping,
                                double rcond_min) {
  switch (ws.rows()) {
    case 1:
      return computeTaskInertiaK<1>(data, ws, damping, rcond_min);
    case 2:
      return computeTaskInertiaK<2>(data, ws, damping, rcond_min);
    case 3:
      return computeTaskInertiaK<3>(data, ws, damping, rcond_min);
    case 4:
      return computeTaskInertiaK<4>(data, ws, damping, rcond_min);
    case 5:
      return computeTaskInertiaK<5>(data, ws, damping, rcond_min);
    case 6:
      return computeTaskInertiaK<6>(data, ws, damping, rcond_min);
    default:
      break;
  }
  assert(false && "a task has 1 to 6 rows");
  return SolveStatus::kSingular;
}

}  // namespace

SolveStatus computeTaskInertia(const Data& data, OscWorkspace& ws, double damping_sq,
                               double rcond_min) {
  const double damping[6] = {damping_sq, damping_sq, damping_sq,
                             damping_sq, damping_sq, damping_sq};
  return dispatchTaskInertia(data, ws, damping, rcond_min);
}

SolveStatus computeTaskInertia(const Data& data, OscWorkspace& ws, const TaskVector& damping,
                               double rcond_min) {
  assert(damping.size() == ws.rows());
  return dispatchTaskInertia(data, ws, damping.data(), rcond_min);
}

Vec6 computeNullSpaceTorque(const OscWorkspace& ws, const Vec6& gamma0) {
  const TaskVector JbarT_g0 = ws.Jbar.transpose() * gamma0;
  return gamma0 - ws.J.transpose() * JbarT_g0;
}

Vec6 computeOscTorque(const Data& data, const OscWorkspace& ws, const Vec6& gamma0,
                      NullSpaceCompensation compensation) {
  const TaskVector f = ws.Lambda * (ws.F_star - ws.Jdot_qdot);
  Vec6 tau = ws.J.transpose() * f;
  const Vec6 bg = data.b + data.g;
  if (compensation == NullSpaceCompensation::kFull) {
    tau += bg;
  } else {
    const TaskVector JbarT_bg = ws.Jbar.transpose() * bg;  // mu + p + Lambda J'q' (eq. 4)
    tau += ws.J.transpose() * JbarT_bg;
  }
  return tau + computeNullSpaceTorque(ws, gamma0);
}

Vec6 computeSafeHoldTorque(const Data& data, double kd_per_s) {
  return data.b + data.g - kd_per_s * (data.A * data.qd);
}

}  // namespace opspace
