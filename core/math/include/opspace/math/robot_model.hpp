// The controller's own model of a 6R arm: kinematics and dynamics in fixed-size Eigen, independent
// of the plant. Pinocchio-style: an immutable Model built once from a description, and a Data
// workspace sized once from it; the compute* functions fill Data and never allocate.
// Frame notation (docs/notation.md): T_0[i] = ^0T_i, J_0 = Jacobian in frame {0}.
#pragma once

#include <array>

#include <Eigen/Cholesky>

#include "opspace/math/robot_description.hpp"
#include "opspace/math/types.hpp"

namespace opspace {

/// Joint i and the link it moves (i = 1..6), at index i - 1 of Model::joints like the
/// description's joints and links: ^{i-1}T_i = placement Rz(q_i) Tz(d_i).
struct ModelJoint {
  /// Modified DH: Rx(alpha_{i-1}) Tx(a_{i-1}); a generic joint: its origin (then d_m = 0).
  Iso3 placement = Iso3::Identity();
  double d_m = 0.0;                      ///< d_i, offset along z_i (m).
  double mass_kg = 0.0;                  ///< Link i.
  Vec3 com_m = Vec3::Zero();             ///< Centre of mass of link i in {i} (m).
  Mat3 inertia_com_kgm2 = Mat3::Zero();  ///< Link i about its centre of mass, axes of {i}.
};

/// Plain data, built once from a description and then only read (callers hold a const Model&).
/// Nothing robot-specific: the PUMA's lengths and measures are in opspace/puma/puma_geometry.hpp.
struct Model {
  explicit Model(const RobotDescription& description);

  RobotDescription description;         ///< What the model was built from.
  std::array<ModelJoint, kDof> joints;  ///< joints[i - 1]: joint i and link i.
  /// G^2 Jm per joint (kg m^2), or zeros when the description does not enable reflected inertia.
  Vec6 armature = Vec6::Zero();
  Vec3 gravity = Vec3::Zero();        ///< In {0} (m/s^2).
  Vec6 torque_limits = Vec6::Zero();  ///< Per joint (N m).
};

/// Per-cycle workspace. Everything the compute* functions produce lives here.
struct Data {
  explicit Data(const Model& model);

  Vec6 q = Vec6::Zero();
  Vec6 qd = Vec6::Zero();
  std::array<Iso3, kDof + 1> T_0;  ///< T_0[i] = ^0T_i; T_0[0] = identity.
  /// Control point: the frame {6} (position p_06, rotation R_06), fixed in link 6. On the PUMA
  /// (spherical wrist, d_6 = 0) p_06 is the wrist centre p_04.
  Iso3 T_0c;
  Mat6 J_0 = Mat6::Zero();  ///< [v; w] of the control point = J_0 q' (rows vx vy vz wx wy wz).
  Vec6 Jdot_qdot_0 =
      Vec6::Zero();               ///< J_0' q' (classical acceleration of the point, w' of link 6).
  Vec6 twist_0 = Vec6::Zero();    ///< J_0 q'.
  Mat6 A = Mat6::Zero();          ///< Joint-space inertia, armature on the diagonal.
  Eigen::LLT<Mat6> A_llt;         ///< Cholesky factor of A (computeDynamics).
  Mat6 A_inv = Mat6::Identity();  ///< A^-1 = L^-T L^-1 from A_llt (NaN if A is not SPD).
  Vec6 b = Vec6::Zero();          ///< Coriolis and centrifugal torques b(q, q').
  Vec6 g = Vec6::Zero();          ///< Gravity torques g(q): A q'' + b + g = tau.

  // Recursion workspaces (world frame).
  std::array<Vec3, kDof> z, p, c, w, wd, a_origin, a_com, f, n;
  std::array<Mat3, kDof> I_0;  ///< Link i about its centre of mass, world axes.
};

/// ^0T_i (i = 1..6) and the control-point pose. q: joint angles (rad, 6).
void computeForwardKinematics(const Model& model, Data& data, const Vec6& q);
/// J_0 of the control point (needs computeForwardKinematics).
void computeJacobian(const Model& model, Data& data);
/// J_0' q' and the twist J_0 q' (needs computeJacobian). qd: joint speeds (rad/s, 6).
void computeJdotQdot(const Model& model, Data& data, const Vec6& qd);
/// A(q) and g(q) by composite rigid bodies (Featherstone, Rigid Body Dynamics Algorithms, sec.
/// 6.2, in frame {0}), A's Cholesky factor and A^-1, b(q, q') by Newton-Euler at q'' = 0 (needs
/// computeForwardKinematics). qd: joint speeds (rad/s, 6).
void computeDynamics(const Model& model, Data& data, const Vec6& qd);
/// Everything above, in order: what a controller calls once per cycle.
void computeAll(const Model& model, Data& data, const Vec6& q, const Vec6& qd);

/// Recursive Newton-Euler: tau = A(q) qdd + b(q, q') + g(q), armature included (needs
/// computeForwardKinematics at q). Used by controllers in joint space and by tests.
Vec6 computeInverseDynamics(const Model& model, Data& data, const Vec6& qd, const Vec6& qdd,
                            bool with_gravity = true);

/// Smallest singular value of diag(I/L, I) J_0: the linear rows divided by a characteristic
/// length L (m) so that all rows are in rad/s (needs computeJacobian). From the eigenvalues of
/// J J^T, accurate to about 1e-8 * sigma_max near zero.
double computeJacobianSigmaMin(const Data& data, double length_m);

/// Wrist-centre position p_04 alone (m), for finite-difference tests and IK.
Vec3 computeWristCentre(const Model& model, const Vec6& q);

}  // namespace opspace
