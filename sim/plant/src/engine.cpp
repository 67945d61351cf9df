// makePlant with both engines linked in (opspace_plant: tests, benchmarks).
#include "engines.hpp"

namespace opspace::sim {

std::unique_ptr<PlantEngine> makePlant(Engine engine, const RobotDescription& description,
                                       const PlantOptions& options, const MujocoOptions& mujoco) {
  if (engine == Engine::kMujoco) return makeMujocoPlant(description, options, mujoco);
  return makeSimbodyPlant(description, options);
}

}  // namespace opspace::sim
