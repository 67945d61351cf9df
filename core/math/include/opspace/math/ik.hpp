// Numerical inverse kinematics of the control point for any 6-joint arm of a Model: damped Newton
// (Levenberg-Marquardt) on the task error of opspace/math/osc.hpp, from a start configuration,
// so that it converges to the solution nearest the start (the previous target of a tracking
// loop). Closed forms, where an arm has one (opspace/puma/puma_ik.hpp), stay the first choice.
#pragma once

#include "opspace/math/robot_model.hpp"

namespace opspace {

struct IkNewtonOptions {
  int max_iterations = 50;
  double position_tol_m = 1e-10;    ///< |p - p_d| at convergence.
  double rotation_tol_rad = 1e-10;  ///< |log(R_d R^T)| at convergence.
  /// Damping lambda^2 of dq = J^T (J J^T + lambda^2 I)^-1 (-e), rows in m and rad; raised
  /// tenfold on a step that does not lower |e| (Levenberg-Marquardt), lowered tenfold after one
  /// that does.
  double damping_sq = 1e-6;
  double max_step_rad = 0.5;  ///< Largest |dq_i| of one step (the step is scaled down).
  /// > 0: when Newton from q_start does not converge, it starts once more from q_start + this on
  /// every joint (rad). At a singular q_start a pose that needs the lost direction has no
  /// first-order step toward it (J^T e has no part along it): the offset breaks that tie.
  double restart_offset_rad = 0.0;
};

enum class IkStatus {
  kConverged,      ///< Both tolerances met.
  kNotConverged,   ///< max_iterations spent (unreachable pose, or a start too far away).
  kInvalidTarget,  ///< A non-finite target or start.
};

/// The configuration q_out (rad, 6) whose control-point pose is T_0c (position p_06, rotation
/// R_06 in {0}), by damped Newton from q_start. `work` is a scratch workspace of `model` (its
/// contents are overwritten). q_out is the last iterate whatever the status (it may be the same
/// object as q_start). No allocation.
IkStatus solveIkNewton(const Model& model, Data& work, const Iso3& T_0c, const Vec6& q_start,
                       Vec6& q_out, const IkNewtonOptions& options = {});

}  // namespace opspace
