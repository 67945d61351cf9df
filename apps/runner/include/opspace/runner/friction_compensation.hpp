// Controller-side joint friction compensation from the controller's own (possibly perturbed)
// model: viscous plus direction-dependent Coulomb, the levels of the robot description
// (control.friction_compensation: model; the host adds it to the strategy's torque before
// saturation). No allocation.
//
// Sign law of the Coulomb term, per joint, with v_b the band (bandFor):
//   tau_fc = b qd + lambda c(qd) sign(qd) + (1 - lambda) clamp(u, -c(u), c(u)),
//   lambda = smoothStep(|qd|, 0, v_b),  u = tau - g - b(q, q') (the model's gravity and bias),
// qd the measured (estimated) speed, c(x) = coulomb_pos for x >= 0, coulomb_neg otherwise.
// Why: the desired joint speed is undefined at a singularity and zero for null-space motion, so
// the sign comes from the measured speed; a speed inside the noise band (>= 3 sigma) says nothing
// about the direction, and at breakaway the arm is at rest, so there the sign is that of u, the
// drive the controller commands beyond gravity and bias. Clamped to |u| it never exceeds the
// commanded drive: with no drive commanded an arm at rest gets no compensation (no negative
// friction when the model's levels are too high), and a commanded drive is at most doubled.
// Continuous in qd and u (lambda sign(qd) c -> 0 at qd = 0).
#pragma once

#include "opspace/math/robot_description.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/math/types.hpp"

namespace opspace {

class FrictionCompensator {
 public:
  /// joints: the controller model's description (levels with its seeded error applied).
  FrictionCompensator(const std::array<JointDescription, kDof>& joints, double band_rad_s);

  /// The smallest band used: 1e-3 rad/s (0.06 deg/s) when the speed estimate has no noise.
  static constexpr double kMinBand_rad_s = 1e-3;
  /// v_b = max(3 sigma, kMinBand) for speed-estimate noise of standard deviation sigma (rad/s).
  static double bandFor(double speed_noise_std);

  /// The compensation torque for the strategy's command tau at the model state data (gravity g,
  /// bias b) and the measured speed qd.
  Vec6 torque(const Vec6& tau, const Data& data, const Vec6& qd) const;
  double band() const { return band_; }

 private:
  Vec6 viscous_, pos_, neg_;
  double band_;
};

}  // namespace opspace
