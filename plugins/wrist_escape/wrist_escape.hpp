// wrist_escape: null-space torque on joint 4 that turns the wrist-lock degenerate axis x4 away
// from the rotation the task needs (paper Section 7.2, Fig. 4: "null space torque is used to turn
// joint 4, so that the YZ plane of Frame{4} is shifted out of the way of the desired trajectory").
//   n         = w*' + velocity_gain w_d        (F* angular part, desired angular velocity; {0})
//   path      = w_d' + velocity_gain w_d       (the path's part of n)
//   sigma_s   = activation(wrist_weight, smoothstep on |S5| from measure_full to measure_off)
//   Gamma0[3] = sigma_s (w sign M - kv_w q4'),   other joints 0
// typeTwoEscapeTorque (potential_util.hpp): the sense latched when the path needs rotation about
// x4 (the one that turns x4 away from n, dx4/dq4 = z4 x x4 = y4; turn_direction in the tie band),
// held until the need about x4 or the lock is gone; w ramps with the need. M >= friction_factor x
// the model's Coulomb friction along the null-space motion, which at the lock (z6 = z4) is
// q4' = -q6': c4 + c6 (2.1 N m for the robot file's levels).
#pragma once

#include "opspace/plugin/type_two_escape.hpp"

namespace opspace::potentials {

class WristEscape final : public TypeTwoEscape {
 public:
  /// Its analytic directions and measures assume the PUMA's structure (the host checks it).
  static constexpr const char* kRequires = "puma_geometry";
  WristEscape();
  static const ParamTable<EscapeConfig>& params();
  static ParamSchema schema() { return params().schema(); }
};

}  // namespace opspace::potentials
