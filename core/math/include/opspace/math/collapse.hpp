// Removing the degenerate components of the task (paper Section 6, eq. 12-13): J_0, F* and J'q'
// are expressed in a frame whose first axes are the degenerate directions, those rows are
// dropped, and the OSC of eq. 1, 4, 14 runs on the k = 6 - removed remaining rows. A blended
// variant ramps a row out instead of switching (collapseTask). Fixed sizes: no allocation.
#pragma once

#include "opspace/math/osc.hpp"

namespace opspace {

/// The task rows in a new frame, x_new = T x_0, and what to do with each row of T.
struct CollapseSpec {
  Mat6 T = Mat6::Identity();   ///< Invertible; a rotation for the analytic PUMA frame.
  Vec6 weight = Vec6::Zero();  ///< Per row: 0 keep, 1 remove, in (0, 1) blend (see collapseTask).
  Vec6 mu = Vec6::Zero();      ///< Per row: damping scale mu_i of the blend (units of Lambda^-1).
};

/// Per-cycle workspace of the collapsed solve.
struct CollapseWorkspace {
  OscWorkspace osc;               ///< The k kept rows (k = 6 - rows dropped).
  TaskVector damping;             ///< Per kept row: w_i mu_i added to Lambda^-1 (blend).
  Eigen::Matrix<int, 6, 1> kept;  ///< Row of T each kept row came from.
  int blended = 0;                ///< Kept rows with 0 < w < 1.
  CollapseWorkspace() {
    osc.resize(6);
    damping.setZero(6);
    kept.setZero();
  }
};

/// Fills ws from T J_0, T F*, T J'q' (data: computeAll done): rows with weight >= 1 are dropped
/// (paper Section 6), rows with weight w in (0, 1) are kept scaled by c = sqrt(1 - w) with
/// w mu added to their diagonal of Lambda^-1. Returns the number of rows dropped.
///
/// Blend formula and why. With S = diag(c_i) and D = diag(w_i mu_i), the torque
///   Gamma = (S J)^T (S J A^-1 J^T S + D)^-1 S f = J^T (J A^-1 J^T + diag(rho_i))^-1 f,
///   rho_i = mu_i w_i / (1 - w_i),                                      (f = F* - J'q')
/// i.e. Khatib's OSC with the degenerate row turned into a soft constraint of weight 1/rho_i:
/// Gamma minimizes 1/2 |Gamma|^2_{A^-1} + 1/2 sum_i (J A^-1 Gamma - f)_i^2 / rho_i. The
/// kept rows still get exactly their command (J_r A^-1 J^T Lambda = [I 0]) and N^T keeps their
/// accelerations zero at any w; only the degenerate row fades. At w = 0 it is plain OSC; as
/// w -> 1, rho -> inf and Lambda -> [M_rr^-1 0; 0 0], the row-removed result, which the scaled
/// form reaches with a well-conditioned matrix (c = 0, damping mu). So Gamma is continuous
/// (C1 with a C1 weight) from OSC to collapsed, unlike scaling the row by (1 - w) alone.
int collapseTask(const CollapseSpec& spec, const Data& data, const Vec6& F_star,
                 CollapseWorkspace& ws);

/// computeTaskInertia with the per-row damping of ws.damping on the diagonal of Lambda^-1
/// (computeTaskInertia itself when all of it is zero). Same status and rcond_min semantics.
SolveStatus computeCollapsedTaskInertia(const Data& data, CollapseWorkspace& ws, double rcond_min);

/// Smallest singular value of the kept rows of the last collapseTask, homogeneous: rows of T
/// listed in `linear_rows` (bit i = row i of T) divided by length_m. Eigenvalues of the k x k
/// J J^T (no SVD, no allocation).
double collapsedSigmaMin(const CollapseWorkspace& ws, unsigned linear_rows, double length_m);

/// mu of the blend for translation and rotation rows: `scale` times the mean diagonal of the
/// linear and angular blocks of J_0 A^-1 J_0^T (frame-invariant traces; data: computeAll done).
void blendDampingScale(const Data& data, double scale, double& mu_t, double& mu_r);

}  // namespace opspace
