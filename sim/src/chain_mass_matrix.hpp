// The joint-space mass matrix of the bare chain of six Pins from Simbody's body poses: the
// composite-rigid-body sum, in place of calcM's six O(n) operator passes (ArmatureForce).
#pragma once

#include <array>

#include <Simbody.h>

#include "opspace/types.hpp"

namespace opspace::sim {

/// Each link's mass, centre of mass (body frame) and inertia about it (body frame), read once
/// from the bodies' default mass properties (so kTinyMassKg is included as Simbody has it).
class ChainMassMatrix {
 public:
  explicit ChainMassMatrix(const std::array<SimTK::MobilizedBody, kDof>& links);

  /// M(q) at a state realized to Stage::Position. Link k's joint turns about the z axis of its
  /// body frame through the body origin (the Pin's M frame is Tz(-d) from it: puma_system.cpp).
  /// For i <= j, with C_j the bodies j..6 (mass m, centre c, inertia I_c about c, in Ground):
  ///   M_ij = z_i . (I_c z_j + m (c - p_i) x (z_j x (c - p_j))),  M_ji = M_ij.
  Mat6 compute(const SimTK::State& state) const;

 private:
  std::array<SimTK::MobilizedBody, kDof> links_;
  std::array<double, kDof> mass_{};
  std::array<Vec3, kDof> com_b_{};
  std::array<Mat3, kDof> inertia_com_b_{};
};

}  // namespace opspace::sim
