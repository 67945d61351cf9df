// Shared test helpers: the shipped PUMA description and seeded random states.
#pragma once

#include <random>
#include <string>

#include "opspace/config/robot_file.hpp"
#include "opspace/math/types.hpp"

namespace opspace::test {

inline std::string pumaPath() {
  return OPSPACE_SOURCE_DIR "/robots/puma560/puma560.yaml";
}

inline const RobotDescription& puma() {
  static const RobotDescription d = loadRobotDescription(pumaPath());
  return d;
}

/// Uniform random vector in [-scale, scale]^6, seeded for reproducible tests.
inline Vec6 randomVec6(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vec6 v;
  for (int i = 0; i < 6; ++i) v[i] = u(rng);
  return v;
}

}  // namespace opspace::test
