// The PUMA's three singularities (paper eq. 6): flags, degenerate directions, blend weights.
#pragma once

#include "opspace/math/robot_model.hpp"
#include "opspace/math/types.hpp"

namespace opspace {

/// Bit flags of the PUMA singularities.
enum SingularityFlag : unsigned {
  kNoSingularity = 0u,
  kHeadLock = 1u << 0,
  kElbowLock = 1u << 1,
  kWristLock = 1u << 2,
};

/// Active singularities and their degenerate directions, unit vectors in {0}.
struct SingularitySet {
  unsigned active = kNoSingularity;  ///< SingularityFlag bits.
  Vec3 head_dir = Vec3::UnitY();     ///< Translation along y of {1}.
  Vec3 elbow_dir = Vec3::UnitX();    ///< Translation along x of {B}.
  Vec3 wrist_dir = Vec3::UnitX();    ///< Rotation about x of {4}.
  /// Per-singularity blend weight in [0, 1] (1: fully removed), for strategies that ramp.
  double head_weight = 0.0, elbow_weight = 0.0, wrist_weight = 0.0;
};

/// Fills the three degenerate directions (always, singular or not) from data.T_0:
/// y of {1}, x_B = cos(beta) x_2 + sin(beta) z_2 (eq. 10-11), x of {4}.
void computeDegenerateDirections(const Model& model, const Data& data, SingularitySet& set);

}  // namespace opspace
