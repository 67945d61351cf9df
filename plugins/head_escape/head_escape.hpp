// head_escape: null-space torque on joint 1 that turns the head-lock degenerate direction y1
// (translation) away from the linear motion the task needs (paper Section 7.2: "a null space
// motion of joint 1 is required to shift the degenerate direction out of the desired path").
//   n         = v*' + velocity_gain v_d        (F* linear part, desired linear velocity; {0})
//   path      = v_d' + velocity_gain v_d       (the path's part of n)
//   sigma_s   = activation(head_weight, smoothstep on |head_m| from measure_full to measure_off)
//   Gamma0[0] = sigma_s (w sign M - kv_w q1'),   other joints 0
// typeTwoEscapeTorque (potential_util.hpp) with d = y1, dd/dq1 = z0 x y1 = -x1.
// Head lock is an inner boundary: the wrist centre is at (head_m, d2 + d3, z) in {1}, never
// nearer than |d2 + d3| to the z0 axis (puma560-parameters.md), so at the lock only a need
// along sign(d2 + d3) y1 (away from the axis) can be met; a need toward the axis is unreachable
// and not attempted (sense = sign(d2 + d3)).
#pragma once

#include "opspace/plugin/type_two_escape.hpp"

namespace opspace::potentials {

class HeadEscape final : public TypeTwoEscape {
 public:
  /// Its analytic directions and measures assume the PUMA's structure (the host checks it).
  static constexpr const char* kRequires = "puma_geometry";
  HeadEscape();
  static const ParamTable<EscapeConfig>& params();
  static ParamSchema schema() { return params().schema(); }
};

}  // namespace opspace::potentials
