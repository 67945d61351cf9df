// The entry point of opspace_simbody_engine.so (engines.hpp).
#include "engines.hpp"

extern "C" __attribute__((visibility("default"))) opspace::sim::PlantEngine* opspace_make_plant(
    const opspace::RobotDescription& description, const opspace::sim::PlantOptions& options,
    const opspace::sim::MujocoOptions&) {
  return opspace::sim::makeSimbodyPlant(description, options).release();
}
