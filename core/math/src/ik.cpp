// Damped Newton (Levenberg-Marquardt) inverse kinematics of the control point.
#include "opspace/math/ik.hpp"

#include <algorithm>

#include <Eigen/Cholesky>

#include "opspace/math/osc.hpp"

namespace opspace {

namespace {

// e = [p - p_d; -log(R_d R^T)] at q (computeTaskError): J_0 de/dq = J_0, so dq = -J^+ e.
Vec6 errorAt(const Model& model, Data& work, const Iso3& T_0c, const Vec6& q) {
  computeForwardKinematics(model, work, q);
  return computeTaskError(work.T_0c, T_0c);
}

bool converged(const Vec6& e, const IkNewtonOptions& o) {
  return e.head<3>().norm() <= o.position_tol_m && e.tail<3>().norm() <= o.rotation_tol_rad;
}

IkStatus newton(const Model& model, Data& work, const Iso3& T_0c, const Vec6& q_start, Vec6& q_out,
                const IkNewtonOptions& o) {
  q_out = q_start;
  if (!q_start.allFinite() || !T_0c.matrix().allFinite()) return IkStatus::kInvalidTarget;
  Vec6 e = errorAt(model, work, T_0c, q_out);
  double lambda_sq = o.damping_sq;
  for (int it = 0; it < o.max_iterations; ++it) {
    if (converged(e, o)) return IkStatus::kConverged;
    computeJacobian(model, work);
    const Mat6 J = work.J_0;
    const Mat6 JJt = J * J.transpose() + lambda_sq * Mat6::Identity();
    Vec6 dq = -J.transpose() * JJt.ldlt().solve(e);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > o.max_step_rad) dq *= o.max_step_rad / largest;
    const Vec6 q_try = q_out + dq;
    const Vec6 e_try = errorAt(model, work, T_0c, q_try);
    if (e_try.norm() < e.norm()) {
      q_out = q_try;
      e = e_try;
      lambda_sq = std::max(lambda_sq * 0.1, 1e-12);
    } else {
      computeForwardKinematics(model, work, q_out);  // the Jacobian of the next try is at q_out
      lambda_sq *= 10.0;
    }
  }
  return converged(e, o) ? IkStatus::kConverged : IkStatus::kNotConverged;
}

}  // namespace

IkStatus solveIkNewton(const Model& model, Data& work, const Iso3& T_0c, const Vec6& q_start,
                       Vec6& q_out, const IkNewtonOptions& o) {
  const Vec6 start = q_start;  // q_out may be q_start
  const IkStatus first = newton(model, work, T_0c, start, q_out, o);
  if (first != IkStatus::kNotConverged || !(o.restart_offset_rad > 0.0)) return first;
  return newton(model, work, T_0c, start + Vec6::Constant(o.restart_offset_rad), q_out, o);
}

}  // namespace opspace
