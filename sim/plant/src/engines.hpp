// Each engine's own factory, and the entry point of the engine modules (the program loads
// opspace_<engine>_engine.so on demand, engine_modules.cpp; tests link the engines, engine.cpp).
#pragma once

#include <memory>

#include "opspace/plant/engine.hpp"

namespace opspace::sim {

std::unique_ptr<PlantEngine> makeSimbodyPlant(const RobotDescription& description,
                                              const PlantOptions& options);
std::unique_ptr<PlantEngine> makeMujocoPlant(const RobotDescription& description,
                                             const PlantOptions& options,
                                             const MujocoOptions& mujoco);

/// The entry point of an engine module: a new plant (the caller owns it), or a C++ exception.
using MakePlantEntry = PlantEngine* (*)(const RobotDescription&, const PlantOptions&,
                                        const MujocoOptions&);
inline constexpr const char* kMakePlantEntry = "opspace_make_plant";

}  // namespace opspace::sim
