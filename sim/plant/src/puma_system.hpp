// The Simbody MultibodySystem of a 6R arm built from a RobotDescription (plant internals).
#pragma once

#include <array>
#include <memory>

#include <Simbody.h>
#include <Eigen/Core>

#include "link_mass.hpp"
#include "opspace/math/robot_description.hpp"
#include "opspace/plant/plant.hpp"

namespace opspace::sim {

struct PumaSystem {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::Force::Gravity gravity;
  SimTK::Force::DiscreteForces torques;  ///< Held joint torques (a discrete state variable).
  std::array<SimTK::MobilizedBody, kDof> links;   ///< links[i] carries frame {i+1}.
  std::array<SimTK::MobilizedBody, kDof> rotors;  ///< Empty handle: joint i has no rotor.
  Vec6 gear = Vec6::Zero();                       ///< G of each rotor (0 where there is none).
  Vec6 armature = Vec6::Zero();  ///< G^2 Jm applied by ArmatureForce (kGround), else 0.
  /// Integrator error weights of the link speeds (1 / unit change, Simbody's default 1): |G|
  /// where the armature stands for a rotor (motor-side units; plant.cpp, setState).
  Vec6 u_weights = Vec6::Ones();
  int nu = 0;         ///< Mobilities: 6, plus one per rotor body.
  Eigen::MatrixXd P;  ///< nu x 6, u = P qd (rows of rotors hold G).
};

/// Builds and realizes the topology. Throws std::invalid_argument on a description Simbody
/// cannot take (negative mass, inertia violating the triangle inequality).
std::unique_ptr<PumaSystem> buildPumaSystem(const RobotDescription& description,
                                            const PlantOptions& options);

}  // namespace opspace::sim
