// The simulator behind a run: Simbody (the reference, opspace/plant/plant.hpp) or MuJoCo
// (docs/mujoco-plant.md). Both take the same description and options and expose the same
// plant: joint-torque actuation held for one control period (zero-order hold), saturated at the
// description's torque limits. SimTK- and MuJoCo-free.
#pragma once

#include <memory>
#include <string>

#include "opspace/math/robot_description.hpp"
#include "opspace/math/types.hpp"
#include "opspace/plant/plant.hpp"

namespace opspace::sim {

enum class Engine { kSimbody, kMujoco };

/// "simbody" or "mujoco" (the scenario's plant.engine); throws std::invalid_argument otherwise.
Engine engineFromName(const std::string& name);

/// What a run and the cross-engine tests use of a plant (see Plant for each member's meaning).
class PlantEngine {
 public:
  virtual ~PlantEngine() = default;
  virtual void setState(const Vec6& q, const Vec6& qd) = 0;
  virtual Vec6 q() const = 0;
  virtual Vec6 qd() const = 0;
  virtual double time() const = 0;
  /// Saturates, holds for one control period, returns the torque applied.
  virtual Vec6 step(const Vec6& tau_cmd) = 0;
  /// A(q) + diag(G^2 Jm).
  virtual Mat6 massMatrix() const = 0;
  /// M qdd + C(q, q') + g(q) at the current state, friction excluded.
  virtual Vec6 inverseDynamics(const Vec6& qdd) const = 0;
  /// Accelerations under tau (no saturation; friction included when enabled).
  virtual Vec6 forwardDynamics(const Vec6& tau) const = 0;
  virtual Iso3 linkFrame(int i) const = 0;  ///< ^0T_i, i = 1..6.
  virtual double kineticEnergy() const = 0;
  virtual double potentialEnergy() const = 0;
  virtual long integratorSteps() const = 0;
  /// Steps the error control rejected (0 for a fixed-step integrator).
  virtual long rejectedSteps() const = 0;
};

/// MuJoCo's own settings (the Simbody plant ignores them).
struct MujocoOptions {
  /// RK4 steps per control period: the MuJoCo timestep is control_period_s / substeps.
  int substeps = 1;
};

/// The plant of an engine. MuJoCo: at most one per process (its passive-force callback, which
/// applies the friction at every integrator stage, is a process global): a second one while the
/// first lives throws std::logic_error. It refuses RotorMount::kParent (std::invalid_argument).
std::unique_ptr<PlantEngine> makePlant(Engine engine, const RobotDescription& description,
                                       const PlantOptions& options,
                                       const MujocoOptions& mujoco = MujocoOptions{});

}  // namespace opspace::sim
