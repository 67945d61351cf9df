// ChainDynamics (the armature force's M from the body poses) against Simbody's calcM.
#include <gtest/gtest.h>

#include <random>

#include "chain_dynamics.hpp"
#include "opspace/config/robot_file.hpp"
#include "puma_system.hpp"

namespace opspace::sim {
namespace {

TEST(ChainDynamics, MassMatrixEqualsSimbodyCalcM) {
  RobotDescription d = loadRobotDescription(OPSPACE_SOURCE_DIR "/robots/puma560/puma560.yaml");
  d.reflected_motor_inertia = false;  // the bare chain: calcM is the link-only M
  const std::unique_ptr<PumaSystem> ps = buildPumaSystem(d, PlantOptions{});
  const ChainDynamics chain(ps->links);
  SimTK::State s = ps->system.getDefaultState();
  SimTK::Matrix m;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3.2, 3.2);
  for (int trial = 0; trial < 50; ++trial) {
    for (std::size_t k = 0; k < kDof; ++k) ps->links[k].setOneQ(s, 0, angle(rng));
    ps->system.realize(s, SimTK::Stage::Position);
    ps->matter.calcM(s, m);
    const Mat6 a = chain.massMatrix(s);
    double scale = 0.0;
    for (int i = 0; i < kDof; ++i) scale = std::max(scale, std::abs(m(i, i)));
    for (int i = 0; i < kDof; ++i)
      for (int j = 0; j < kDof; ++j) EXPECT_NEAR(a(i, j), m(i, j), 1e-13 * scale) << i << "," << j;
  }
}

TEST(ChainDynamics, ResidualEqualsSimbodyResidual) {
  RobotDescription d = loadRobotDescription(OPSPACE_SOURCE_DIR "/robots/puma560/puma560.yaml");
  d.reflected_motor_inertia = false;
  const std::unique_ptr<PumaSystem> ps = buildPumaSystem(d, PlantOptions{});
  const ChainDynamics chain(ps->links);
  SimTK::State s = ps->system.getDefaultState();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-3.2, 3.2), speed(-3.0, 3.0), torque(-50.0, 50.0);
  SimTK::Vector f(kDof), zero(kDof, 0.0), expected;
  for (int trial = 0; trial < 50; ++trial) {
    Vec6 tau;
    for (std::size_t k = 0; k < kDof; ++k) {
      ps->links[k].setOneQ(s, 0, angle(rng));
      ps->links[k].setOneU(s, 0, speed(rng));
      tau[static_cast<int>(k)] = f[static_cast<int>(k)] = torque(rng);
    }
    ps->system.realize(s, SimTK::Stage::Dynamics);
    const SimTK::Vector_<SimTK::SpatialVec>& gravity = ps->gravity.getBodyForces(s);
    ps->matter.calcResidualForceIgnoringConstraints(s, f, gravity, zero, expected);
    const Vec6 r = chain.residual(s, gravity, tau);
    for (int i = 0; i < kDof; ++i)
      EXPECT_NEAR(r[i], expected[i], 1e-9) << i;  // torques up to about 100 N m
  }
}

}  // namespace
}  // namespace opspace::sim
