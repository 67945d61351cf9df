// The MuJoCo plant (docs/mujoco-plant.md): the arm of mujoco_model.hpp advanced by fixed-step
// RK4, the joint friction of joint_friction.hpp applied by mjcb_passive at every RK4 stage.
#pragma once

#include <mujoco/mujoco.h>

#include "opspace/plant/engine.hpp"

namespace opspace::sim {

class MujocoPlant final : public PlantEngine {
 public:
  /// Throws std::invalid_argument for RotorMount::kParent or options out of range, and
  /// std::logic_error while another MujocoPlant lives in this process.
  MujocoPlant(const RobotDescription& description, const PlantOptions& options,
              const MujocoOptions& mujoco);
  ~MujocoPlant() override;
  MujocoPlant(const MujocoPlant&) = delete;
  MujocoPlant& operator=(const MujocoPlant&) = delete;

  void setState(const Vec6& q, const Vec6& qd) override;
  Vec6 q() const override;
  Vec6 qd() const override;
  double time() const override;
  Vec6 step(const Vec6& tau_cmd) override;
  Mat6 massMatrix() const override;
  Vec6 inverseDynamics(const Vec6& qdd) const override;
  Vec6 forwardDynamics(const Vec6& tau) const override;
  Iso3 linkFrame(int i) const override;
  double kineticEnergy() const override;
  double potentialEnergy() const override;
  long integratorSteps() const override;
  long rejectedSteps() const override { return 0; }  // fixed-step RK4

 private:
  /// The scratch data at the current state (qfrc_applied = tau) after mj_forward.
  mjData* scratchAt(const Vec6& tau) const;

  RobotDescription description_;
  PlantOptions options_;
  int substeps_ = 1;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  mjData* scratch_ = nullptr;  ///< For the const queries: d_ is only changed by step/setState.
  long steps_ = 0;
  long control_steps_ = 0;
};

}  // namespace opspace::sim
