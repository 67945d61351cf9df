// The simulated PUMA: a Simbody multibody model built from a RobotDescription. This header is
// SimTK-free on purpose (pimpl): only sim/plant/src and sim/viewer/src include Simbody, and only
// sim/ links it.
#pragma once

#include <memory>

#include "opspace/math/robot_description.hpp"
#include "opspace/math/types.hpp"

namespace opspace::sim {

/// How the reflected motor inertia G^2 Jm is simulated (when the description enables it).
enum class RotorMount {
  /// The diagonal armature of the AKB model and of the controller's model: kinetic energy
  /// 1/2 G^2 Jm q'^2 per joint, mass matrix A(q) + diag(G^2 Jm). Simulated as a joint-space
  /// armature force on the six links (no rotor bodies, no constraint; docs/plant.md).
  kGround,
  /// Rotor body on a Pin on the parent link at the joint frame, coupled u_rotor = G u_joint: adds
  /// the rotor's gyroscopic and cross terms (|G| Jm, about 1 % of G^2 Jm) that the controller's
  /// model leaves out.
  kParent,
  /// The same dynamics as kGround, simulated by rotor bodies on Pins to Ground coupled
  /// u_rotor = G u_joint (kGround's implementation before the armature force, several times
  /// slower): the reference kGround is tested against.
  kGroundBodies,
};

struct PlantOptions {
  bool friction = false;                 ///< Joint friction: viscous plus smooth Coulomb.
  double coulomb_velocity_rad_s = 0.01;  ///< Coulomb smoothing: tau_c * tanh(q' / v).
  /// With friction: a breakaway (Stribeck) peak, level c (1 + (r - 1) exp(-(q'/v_s)^2)); r and
  /// v_s are representative values (docs/plant.md, "Stiction").
  bool stiction = false;
  double breakaway_ratio = 1.3;
  double stribeck_velocity_rad_s = 0.1;
  RotorMount rotor_mount = RotorMount::kGround;
  double control_period_s = 1e-3;     ///< Zero-order-hold period of step().
  double integrator_accuracy = 1e-6;  ///< RungeKuttaMerson accuracy (docs/plant.md).
};

/// A Simbody model of the arm with joint-torque actuation, advanced one control period at a time
/// with the torque held (zero-order hold).
class Plant {
 public:
  Plant(const RobotDescription& description, const PlantOptions& options);
  ~Plant();
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  /// Sets joint positions and speeds (rotors follow: q_r = G q), and time 0.
  void setState(const Vec6& q, const Vec6& qd);
  Vec6 q() const;
  Vec6 qd() const;
  double time() const;

  /// Saturates tau_cmd (N m, 6) at the description's torque limits, holds it for one control
  /// period, and returns the torque applied.
  Vec6 step(const Vec6& tau_cmd);

  /// Kinetic energy (links and rotors or armature) and gravitational potential energy (J).
  double kineticEnergy() const;
  double potentialEnergy() const;

  /// Joint-space mass matrix from Simbody's calcM, projected onto the joint coordinates through
  /// the rotor couplers, P^T M P with P = [I; diag(G)] (6x6), plus the armature (kGround).
  Mat6 massMatrix() const;
  /// Joint torques for joint accelerations qdd at the current state (Simbody inverse dynamics,
  /// projected like massMatrix), gravity included, friction excluded.
  Vec6 inverseDynamics(const Vec6& qdd) const;
  /// Joint accelerations under joint torques tau at the current state (no saturation; friction
  /// included when enabled), from Simbody's constrained forward dynamics.
  Vec6 forwardDynamics(const Vec6& tau) const;
  /// Friction torque (acting on the joints) at speeds qd, as the plant applies it.
  Vec6 frictionTorque(const Vec6& qd) const;
  /// ^0T_i of link frame i (1..6) as Simbody computes it.
  Iso3 linkFrame(int i) const;

  /// Integrator steps taken since construction (for accuracy and cost reports).
  long integratorSteps() const;
  /// Integrator steps attempted and rejected by the error control since construction.
  long rejectedSteps() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace opspace::sim
