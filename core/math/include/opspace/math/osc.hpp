// Operational-space control maths (Khatib 1987; paper eq. 1-4 and 14) for a task Jacobian of
// k <= 6 rows. Collapsed Jacobians (rows removed in a rotated frame) use the same code.
// Fixed maximum sizes: nothing here allocates.
#pragma once

#include "opspace/math/robot_model.hpp"
#include "opspace/math/task_target.hpp"

namespace opspace {

/// How a solve went. kSingular: Lambda^-1 too ill-conditioned to factor (the torque is then the
/// strategy's best effort, e.g. gravity and Coriolis compensation only).
enum class SolveStatus { kOk, kSingular };

/// Whether the torque compensates b + g in full (Gamma = J^T Lambda (F* - J'q') + b + g + N^T G0)
/// or only through the task, as the paper writes it (Gamma = J^T (Lambda F* + mu + p) + N^T G0).
enum class NullSpaceCompensation { kFull, kTaskOnly };

using TaskJacobian = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6>;             // k x 6
using TaskVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;               // k
using TaskMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;  // k x k
using JointTaskMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;          // 6 x k

/// Task error e = [p - p_d; -log(R_d R^T)] (6, in {0}): e = 0 on the target, and the PD of eq. 3
/// drives it to zero. The orientation part is the axis-angle of the rotation from R to R_d.
Vec6 computeTaskError(const Iso3& pose, const Iso3& desired);

/// F* = x_d'' - k_v (x' - x_d') - k_p e (eq. 3), with x' = J_0 q' (data.twist_0).
Vec6 computeTaskAccel(const TaskGains& gains, const Data& data, const TaskTarget& desired);

/// Workspace for one OSC solve; size it by calling resize(k) (no allocation: fixed max sizes).
struct OscWorkspace {
  TaskJacobian J;           ///< k x 6 task Jacobian (input).
  TaskVector F_star;        ///< k: task acceleration command (input).
  TaskVector Jdot_qdot;     ///< k: J' q' in the task's axes (input).
  TaskMatrix Lambda_inv;    ///< J A^-1 J^T (+ damping I).
  TaskMatrix Lambda;        ///< (J A^-1 J^T + damping I)^-1.
  JointTaskMatrix Ainv_Jt;  ///< A^-1 J^T (6 x k).
  JointTaskMatrix Jbar;     ///< A^-1 J^T Lambda (eq. 14).
  double rcond = 0.0;       ///< 1 / (|Lambda^-1|_1 |Lambda|_1), exact; 0 if Lambda^-1 is not SPD.

  void resize(int k);
  int rows() const { return static_cast<int>(J.rows()); }
};

/// Solves Lambda, Jbar for ws.J at the state in data (needs computeAll): Lambda^-1 = J A^-1 J^T
/// + damping_sq I, factored with Cholesky (opspace/math/spd_inverse.hpp). Returns kSingular (and
/// leaves Lambda = 0) when the factorization fails or its 1-norm reciprocal condition is below
/// rcond_min.
SolveStatus computeTaskInertia(const Data& data, OscWorkspace& ws, double damping_sq = 0.0,
                               double rcond_min = 1e-12);
/// The same with a damping per task row: Lambda^-1 = J A^-1 J^T + diag(damping) (k).
SolveStatus computeTaskInertia(const Data& data, OscWorkspace& ws, const TaskVector& damping,
                               double rcond_min);

/// Gamma = J^T Lambda (F* - J'q') + comp + N^T Gamma0 with N^T G0 = G0 - J^T Jbar^T G0 and
/// comp = b + g (kFull) or J^T Jbar^T (b + g) (kTaskOnly: the paper's J^T (mu + p)).
/// Needs computeTaskInertia (status kOk).
Vec6 computeOscTorque(const Data& data, const OscWorkspace& ws, const Vec6& gamma0,
                      NullSpaceCompensation compensation);

/// N^T Gamma0 = Gamma0 - J^T Jbar^T Gamma0 (needs computeTaskInertia).
Vec6 computeNullSpaceTorque(const OscWorkspace& ws, const Vec6& gamma0);

/// Fallback torque when the task cannot be solved: b + g plus mass-scaled joint damping
/// -A k_d q' (k_d in 1/s).
Vec6 computeSafeHoldTorque(const Data& data, double kd_per_s);

}  // namespace opspace
