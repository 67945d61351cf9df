// makePlant from the engine modules (the `opspace` program): an engine's libraries (Simbody and
// LAPACK, or MuJoCo and its own) are loaded only by a run that uses it (docs/performance.md,
// "Start-up").
#include "engines.hpp"
#include "opspace/modules/module.hpp"

namespace opspace::sim {

std::unique_ptr<PlantEngine> makePlant(Engine engine, const RobotDescription& description,
                                       const PlantOptions& options, const MujocoOptions& mujoco) {
  const char* module = engine == Engine::kMujoco ? "mujoco_engine" : "simbody_engine";
  const auto make = reinterpret_cast<MakePlantEntry>(moduleEntry(module, kMakePlantEntry));
  return std::unique_ptr<PlantEngine>(make(description, options, mujoco));
}

}  // namespace opspace::sim
