// elbow_escape: null-space torque on joint 3 that moves the wrist centre along the elbow-lock
// degenerate direction x_B in the sense the task needs (paper Section 7.1, type 1: "null space
// motion of joint 3 would generate motion in the singular direction").
//   n         = v*' + velocity_gain v_d        (F* linear part, desired linear velocity; {0})
//   path      = v_d' + velocity_gain v_d       (the path's part of n)
//   a         = n . p_hat, p_hat = p_04 / |p_04| (= x_B at the lock: the radial direction)
//   sigma_s   = activation(elbow_weight, smoothstep on |elbow_m| from measure_full to measure_off)
//   Gamma0[2] = sigma_s (w sign M - kv_w q3')     (updateEscapeLatch, escapeTorque)
// s = q3 - atan2(d4, a3) is the elbow bend: sin(s) = -elbow_m / R, cos(s) = (a3 C3 + d4 S3) / R,
// R = sqrt(a3^2 + d4^2); the wrist-centre distance rho from the base origin has
// d rho / d q3 = -a2 R sin(s) / rho, so rho is largest stretched (s = 0), smallest folded (s = pi).
// At the stretch only inward is feasible (either bend shortens the arm), at the fold only
// outward: a need the other way is unreachable and not attempted. The sense, latched when the
// path needs radial motion and held until the need or the lock is gone, is the one that moves
// s away from the extremum, sign(sin s cos s), or bend_direction within tie_break_deg of it
// (bend_direction 0: toward the farther limit of joint 3 in the model's description). Tie band
// 1 deg: bending the configured way from s = 1 deg first lengthens the arm by at most
// a2 R (1 - cos 1 deg) / rho = 0.03 mm (rho 0.85 m), far under the 1 mm floor; a wider band
// (the region is |s| < 6.6 deg) would send the elbow across the stretch first.
// M >= friction_factor x the model's Coulomb friction along the null-space motion.
#pragma once

#include "opspace/plugin/potential.hpp"
#include "opspace/plugin/potential_util.hpp"

namespace opspace::potentials {

class ElbowEscape final : public NullSpacePotential {
 public:
  /// Its analytic directions and measures assume the PUMA's structure (the host checks it).
  static constexpr const char* kRequires = "puma_geometry";
  static const ParamTable<EscapeConfig>& params();
  static ParamSchema schema() { return params().schema(); }

  void configure(const Params& p, const Model& model) override;
  void reset() override { latch_ = EscapeLatch{}; }
  void compute(const PotentialInput& in, Vec6& gamma0) override;

 private:
  EscapeConfig c_;
  EscapeLatch latch_;
  double a3_ = 0.0, d4_ = 1.0, R_ = 1.0, tie_sign_ = 1.0;
};

}  // namespace opspace::potentials
