// ChainMassMatrix (the armature force's M from the body poses) against Simbody's calcM.
#include <gtest/gtest.h>

#include <random>

#include "chain_mass_matrix.hpp"
#include "opspace/robot_description.hpp"
#include "puma_system.hpp"

namespace opspace::sim {
namespace {

TEST(ChainMassMatrix, EqualsSimbodyCalcM) {
  RobotDescription d = loadRobotDescription(OPSPACE_SOURCE_DIR "/robots/puma560/puma560.yaml");
  d.reflected_motor_inertia = false;  // the bare chain: calcM is the link-only M
  const std::unique_ptr<PumaSystem> ps = buildPumaSystem(d, PlantOptions{});
  const ChainMassMatrix chain(ps->links);
  SimTK::State s = ps->system.getDefaultState();
  SimTK::Matrix m;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3.2, 3.2);
  for (int trial = 0; trial < 50; ++trial) {
    for (std::size_t k = 0; k < kDof; ++k) ps->links[k].setOneQ(s, 0, angle(rng));
    ps->system.realize(s, SimTK::Stage::Position);
    ps->matter.calcM(s, m);
    const Mat6 a = chain.compute(s);
    double scale = 0.0;
    for (int i = 0; i < kDof; ++i) scale = std::max(scale, std::abs(m(i, i)));
    for (int i = 0; i < kDof; ++i)
      for (int j = 0; j < kDof; ++j) EXPECT_NEAR(a(i, j), m(i, j), 1e-13 * scale) << i << "," << j;
  }
}

}  // namespace
}  // namespace opspace::sim
