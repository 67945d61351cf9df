// What the host hands to strategies and potentials each cycle.
#pragma once

#include "opspace/robot_model.hpp"
#include "opspace/types.hpp"

namespace opspace {

/// Desired motion of the control point, in {0}: pose (position p_04, orientation R_06), twist
/// [v; w] and acceleration [v'; w'] (6 each).
struct TaskTarget {
  Iso3 pose = Iso3::Identity();
  Vec6 twist = Vec6::Zero();
  Vec6 accel = Vec6::Zero();
};

/// Task-space PD gains of eq. 3 (units 1/s^2 and 1/s), applied per axis of {0}.
struct TaskGains {
  double kp_pos = 400.0;
  double kv_pos = 40.0;
  double kp_ori = 400.0;
  double kv_ori = 40.0;
};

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
