// Joint-space dynamics of the bare chain of six Pins from Simbody's own body quantities (poses,
// centrifugal forces, applied body forces), projected onto the joint axes here: the mass matrix
// (composite rigid bodies) in place of calcM's six operator passes, and the residual at q'' = 0
// in place of calcResidualForceIgnoringConstraints' two passes (ArmatureForce).
#pragma once

#include <array>

#include <Simbody.h>

#include "opspace/math/types.hpp"

namespace opspace::sim {

/// Each link's mass, centre of mass (body frame) and inertia about it (body frame), read once
/// from the bodies' default mass properties (so kTinyMassKg is included as Simbody has it).
class ChainDynamics {
 public:
  explicit ChainDynamics(const std::array<SimTK::MobilizedBody, kDof>& links);

  /// M(q) at a state realized to Stage::Position. Link k's joint turns about the z axis of its
  /// body frame through the body origin (the Pin's M frame is Tz(-d) from it: puma_system.cpp).
  /// For i <= j, with C_j the bodies j..6 (mass m, centre c, inertia I_c about c, in Ground):
  ///   M_ij = z_i . (I_c z_j + m (c - p_i) x (z_j x (c - p_j))),  M_ji = M_ij.
  Mat6 massMatrix(const SimTK::State& state) const;

  /// Simbody's residual at q'' = 0, constraints ignored: r0 = c(q, q') - J^T F - f, at a state
  /// realized to Stage::Velocity. c = J^T F_c with F_c Simbody's total centrifugal force of each
  /// body (spatial inertia times Coriolis acceleration plus gyroscopic force); F the applied body
  /// forces (moment about the body origin, force; Ground), f the applied mobility forces. With
  /// (T_k, F_k) = F_c,k - F_k at body origin p_k:
  ///   r0_i = z_i . sum_{k >= i} (T_k + (p_k - p_i) x F_k) - f_i.
  Vec6 residual(const SimTK::State& state, const SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                const Vec6& mobility_forces) const;

 private:
  std::array<SimTK::MobilizedBody, kDof> links_;
  std::array<double, kDof> mass_{};
  std::array<Vec3, kDof> com_b_{};
  std::array<Mat3, kDof> inertia_com_b_{};
};

}  // namespace opspace::sim
