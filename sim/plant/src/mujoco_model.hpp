// The MuJoCo model of the arm, written as MJCF text from a RobotDescription and compiled through
// MuJoCo's virtual file system (MuJoCo 2.2.2 has no mjSpec). Plant internals.
#pragma once

#include <string>

#include <mujoco/mujoco.h>

#include "opspace/math/robot_description.hpp"
#include "opspace/plant/plant.hpp"

namespace opspace::sim {

/// mjData's stack (mjtNums). MuJoCo's default for this model, 1.26 million (10 MB) plus 3 MB for
/// contacts and constraint rows (none here: njmax = nconmax = 1), is zeroed by every mj_makeData,
/// three per plant (compile, state, scratch): about 15 ms of a run's start. A step and the queries
/// were measured to use 168 (mjData::maxuse_stack); 10000 leaves 60x, and running out is a MuJoCo
/// error, which the plant throws.
inline constexpr int kMujocoStack = 10000;

/// MJCF of the chain: body i+1 at ^{i}T_{i+1}(q = 0) = Rx(alpha) Tx(a) Tz(d) on its parent, a
/// hinge about its own z, the link's mass, centre of mass and inertia (about the centre of mass,
/// axes of {i}); armature G^2 Jm when the description enables it; no geoms, contacts off.
/// A zero mass (AKB link 1) becomes kTinyMassKg on the joint axis, as in the Simbody plant.
/// Integrator RK4 at `timestep_s`; gravity the description's.
std::string mujocoModelXml(const RobotDescription& description, const PlantOptions& options,
                           double timestep_s);

/// Compiles MJCF text held in memory; throws std::invalid_argument with MuJoCo's message.
mjModel* compileMujocoModel(const std::string& xml);

}  // namespace opspace::sim
