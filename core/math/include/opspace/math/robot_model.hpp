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

/// The paper's singularity measures (eq. 6 with the erratum of docs/robot-description.md):
/// det(J11) = -a2 * elbow_m * head_m, det(J22) = -wrist, for J_0 of the wrist centre.
struct SingularityMeasures {
  double head_m = 0.0;   ///< a2 C2 + a3 C23 + d4 S23: head lock at 0 (degenerate: y of {1}).
  double elbow_m = 0.0;  ///< d4 C3 - a3 S3: elbow lock at 0 (degenerate: x of {B}).
  double wrist = 0.0;    ///< S5: wrist lock at 0 (degenerate: rotation about x of {4}).
};

class Model {
 public:
  explicit Model(const RobotDescription& description);

  const RobotDescription& description() const { return description_; }
  /// Fixed part of ^{i-1}T_i: Rx(alpha_{i-1}) Tx(a_{i-1}) (i = 1..6 at index i-1).
  const Iso3& jointPlacement(int i) const { return placement_[static_cast<std::size_t>(i)]; }
  double d(int i) const { return d_[static_cast<std::size_t>(i)]; }
  double mass(int i) const { return mass_[static_cast<std::size_t>(i)]; }
  const Vec3& com(int i) const { return com_[static_cast<std::size_t>(i)]; }
  const Mat3& inertiaCom(int i) const { return inertia_[static_cast<std::size_t>(i)]; }
  /// G^2 Jm per joint, or zeros when the description does not enable reflected inertia.
  const Vec6& armature() const { return armature_; }
  const Vec3& gravity() const { return gravity_; }
  const Vec6& torqueLimits() const { return torque_limits_; }

  // PUMA lengths of eq. 6-11 (m), read from the DH table.
  double a2() const { return a_[2]; }
  double a3() const { return a_[3]; }
  double d2() const { return d_[1]; }
  double d3() const { return d_[2]; }
  double d4() const { return d_[3]; }

 private:
  RobotDescription description_;
  std::array<Iso3, kDof> placement_;
  std::array<double, kDof> a_{}, d_{}, mass_{};
  std::array<Vec3, kDof> com_;
  std::array<Mat3, kDof> inertia_;
  Vec6 armature_ = Vec6::Zero();
  Vec3 gravity_ = Vec3::Zero();
  Vec6 torque_limits_ = Vec6::Zero();
};

/// Per-cycle workspace. Everything the compute* functions produce lives here.
struct Data {
  explicit Data(const Model& model);

  Vec6 q = Vec6::Zero();
  Vec6 qd = Vec6::Zero();
  std::array<Iso3, kDof + 1> T_0;  ///< T_0[i] = ^0T_i; T_0[0] = identity.
  Iso3 T_0c;                       ///< Control point: position p_04 (wrist centre), rotation R_06.
  Mat6 J_0 = Mat6::Zero();  ///< [v; w] of the control point = J_0 q' (rows vx vy vz wx wy wz).
  Vec6 Jdot_qdot_0 =
      Vec6::Zero();             ///< J_0' q' (classical acceleration of the point, w' of link 6).
  Vec6 twist_0 = Vec6::Zero();  ///< J_0 q'.
  Mat6 A = Mat6::Zero();        ///< Joint-space inertia, armature on the diagonal.
  Eigen::LLT<Mat6> A_llt;       ///< Cholesky factor of A (computeDynamics).
  Vec6 b = Vec6::Zero();        ///< Coriolis and centrifugal torques b(q, q').
  Vec6 g = Vec6::Zero();        ///< Gravity torques g(q): A q'' + b + g = tau.
  SingularityMeasures measures;

  // Recursion workspaces (world frame).
  std::array<Vec3, kDof> z, p, c, w, wd, a_origin, a_com, f, n;
  std::array<Mat3, kDof> I_0;
  std::array<Eigen::Matrix<double, 3, kDof>, kDof> Jv_com, Jw;
};

/// ^0T_i (i = 1..6), the control-point pose and the eq. 6 measures. q: joint angles (rad, 6).
void computeForwardKinematics(const Model& model, Data& data, const Vec6& q);
/// J_0 of the control point (needs computeForwardKinematics).
void computeJacobian(const Model& model, Data& data);
/// J_0' q' and the twist J_0 q' (needs computeJacobian). qd: joint speeds (rad/s, 6).
void computeJdotQdot(const Model& model, Data& data, const Vec6& qd);
/// A(q), its Cholesky factor, b(q, q'), g(q) (needs computeForwardKinematics).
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
