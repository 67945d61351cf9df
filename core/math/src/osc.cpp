#include "opspace/math/osc.hpp"

#include "opspace/math/so3.hpp"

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
// Factors Lambda^-1 (already formed in ws.Lambda_inv) and derives Lambda and Jbar.
SolveStatus factorTaskInertia(OscWorkspace& ws, double rcond_min) {
  const int k = ws.rows();
  ws.llt.compute(ws.Lambda_inv);
  ws.rcond = ws.llt.info() == Eigen::Success ? ws.llt.rcond() : 0.0;
  if (ws.llt.info() != Eigen::Success || !(ws.rcond >= rcond_min)) {
    ws.Lambda.setZero(k, k);
    ws.Jbar.setZero(6, k);
    return SolveStatus::kSingular;
  }
  ws.Lambda.setIdentity(k, k);
  ws.llt.solveInPlace(ws.Lambda);
  ws.Jbar.noalias() = ws.Ainv_Jt * ws.Lambda;
  return SolveStatus::kOk;
}
}  // namespace

SolveStatus computeTaskInertia(const Data& data, OscWorkspace& ws, double damping_sq,
                               double rcond_min) {
  ws.Ainv_Jt = data.A_llt.solve(ws.J.transpose());
  ws.Lambda_inv.noalias() = ws.J * ws.Ainv_Jt;
  ws.Lambda_inv.diagonal().array() += damping_sq;
  return factorTaskInertia(ws, rcond_min);
}

SolveStatus computeTaskInertia(const Data& data, OscWorkspace& ws, const TaskVector& damping,
                               double rcond_min) {
  ws.Ainv_Jt = data.A_llt.solve(ws.J.transpose());
  ws.Lambda_inv.noalias() = ws.J * ws.Ainv_Jt;
  ws.Lambda_inv.diagonal() += damping;
  return factorTaskInertia(ws, rcond_min);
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
