// Closed-form inverse kinematics of the PUMA 560 in the AKB modified-DH frames (docs/notation.md)
// for the control point T_0c (position p_04, the wrist centre; orientation R_06). Uses the model's
// own a2 a3 d2 d3 d4; assumes the AKB twists (0, -90, 0, +90, -90, +90 deg) and a0 = a1 = a4 =
// a5 = 0, d1 = d5 = 0 (pumaGeometryMismatch, opspace/puma/puma_geometry.hpp, checks this; d6 does
// not move the wrist centre). Nothing here allocates.
//
// The eight branches are the eight sign combinations of the eq. 6 measures: head_m (shoulder),
// elbow_m (elbow) and S5 (wrist flip); the singular surfaces are where two branches meet.
#pragma once

#include <array>

#include "opspace/math/robot_model.hpp"

namespace opspace {

/// Branch bits of a solution: set when the measure is negative.
enum PumaIkBranch : unsigned {
  kIkHeadNegative = 1u << 0,   ///< head_m = a2 C2 + a3 C23 + d4 S23 < 0
  kIkElbowNegative = 1u << 1,  ///< elbow_m = d4 C3 - a3 S3 < 0
  kIkWristNegative = 1u << 2,  ///< S5 < 0
};

struct PumaIkOptions {
  /// |S5| below which the wrist is treated as locked: q4 is kept at the reference value and a
  /// single wrist solution is returned (the pose fixes only q4 + q6 or q6 - q4 there).
  double wrist_eps = 1e-10;
  /// A solution is kept only if its forward kinematics reproduce the pose to this tolerance:
  /// position error (m) and rotation error |log(R^T R_d)| (rad).
  double tolerance = 1e-9;
};

struct PumaIkSolutions {
  std::array<Vec6, 8> q;             ///< Joint angles (rad), each in (-pi, pi].
  std::array<unsigned, 8> branch{};  ///< PumaIkBranch bits of q[i].
  int count = 0;                     ///< 0 when the pose is unreachable.
};

/// True when the model's DH table has the AKB PUMA structure this solver assumes
/// (pumaGeometryMismatch(model) is "").
bool pumaIkApplies(const Model& model);

/// Control-point pose T_0c (p_04, R_06) of q, without a Data workspace.
Iso3 pumaControlPointPose(const Model& model, const Vec6& q);

/// All closed-form solutions for the pose T_0c (translation p_04, rotation R_06, in {0}), each
/// verified by forward kinematics. Coincident branches (at head or elbow lock, or a locked
/// wrist) are returned once. q4_ref: the q4 used when the wrist is locked (rad).
PumaIkSolutions solvePumaIk(const Model& model, const Iso3& T_0c, double q4_ref = 0.0,
                            const PumaIkOptions& options = {});

/// q wrapped joint by joint to the equivalent (mod 2 pi) nearest to ref: ref + wrap(q - ref).
Vec6 wrapToNearest(const Vec6& q, const Vec6& ref);

/// Index of the solution nearest to q_ref in the weighted distance sum w_i (q_i - ref_i)^2 after
/// wrapToNearest, or -1 if there is none.
int nearestPumaIk(const PumaIkSolutions& solutions, const Vec6& q_ref, const Vec6& weights);

/// The solution of the pose nearest to q_ref (wrapped to q_ref's equivalents, locked wrist with
/// q4 = q_ref[3]) in q_out. Returns false (q_out untouched) when the pose is unreachable.
bool solvePumaIkNearest(const Model& model, const Iso3& T_0c, const Vec6& q_ref,
                        const Vec6& weights, Vec6& q_out, const PumaIkOptions& options = {});

}  // namespace opspace
