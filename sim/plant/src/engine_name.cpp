#include <stdexcept>

#include "opspace/plant/engine.hpp"

namespace opspace::sim {

Engine engineFromName(const std::string& name) {
  if (name == "simbody") return Engine::kSimbody;
  if (name == "mujoco") return Engine::kMujoco;
  throw std::invalid_argument("plant: engine must be 'simbody' or 'mujoco', got '" + name + "'");
}

}  // namespace opspace::sim
