// The Simbody plant (ground rotors: the armature) against the controller's own model (core,
// recursive Newton-Euler): two independent implementations of the same dynamics must agree, on
// the PUMA (YAML), the UR5e (URDF) and a random arm with generic joint origins and axes (URDF).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "opspace/config/robot_file.hpp"
#include "opspace/config/urdf_file.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/plant/plant.hpp"
#include "urdf_fixture.hpp"

namespace opspace::sim {
namespace {

void compare(const RobotDescription& r) {
  Plant plant(r, PlantOptions{});
  const Model model(r);
  Data data(model);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto random6 = [&](double s) {
    Vec6 v;
    for (int i = 0; i < 6; ++i) v[i] = s * u(rng);
    return v;
  };
  for (int trial = 0; trial < 20; ++trial) {
    const Vec6 q = random6(M_PI), qd = random6(2.0), qdd = random6(5.0);
    plant.setState(q, qd);
    computeAll(model, data, q, qd);
    EXPECT_LT((plant.massMatrix() - data.A).cwiseAbs().maxCoeff(), 1e-9);
    for (int i = 1; i <= 6; ++i)
      EXPECT_TRUE(plant.linkFrame(i).matrix().isApprox(
          data.T_0[static_cast<std::size_t>(i)].matrix(), 1e-12));
    const Vec6 tau_model = computeInverseDynamics(model, data, qd, qdd);
    EXPECT_LT((plant.inverseDynamics(qdd) - tau_model).cwiseAbs().maxCoeff(), 1e-8)
        << (plant.inverseDynamics(qdd) - tau_model).transpose();
    // What the simulation integrates (Simbody's tree dynamics plus the armature force) against
    // A^-1 (tau - b - g) of the model: measured 1.5e-12 relative.
    const Vec6 tau = random6(20.0);
    const Vec6 qdd_model = data.A_llt.solve(tau - data.b - data.g);
    EXPECT_LT((plant.forwardDynamics(tau) - qdd_model).cwiseAbs().maxCoeff(),
              1e-10 * std::max(1.0, qdd_model.cwiseAbs().maxCoeff()));
  }
}

TEST(PlantVsModel, DynamicsAgreeWithGroundRotors) {
  compare(loadRobotDescription(OPSPACE_SOURCE_DIR "/robots/puma560/puma560.yaml"));
}

TEST(PlantVsModel, Ur5eFromUrdf) {
  compare(loadRobotDescription(OPSPACE_SOURCE_DIR "/robots/ur5e/ur5e.urdf"));
}

TEST(PlantVsModel, RandomArmWithGenericOrigins) {
  RobotDescription r = parseUrdfDescription(test::RandomUrdf(5).text(), "random.urdf", nullptr);
  for (auto& j : r.joints) j.motor_inertia_kgm2 = 1e-4, j.gear_ratio = 50.0;  // an armature too
  compare(r);
}

}  // namespace
}  // namespace opspace::sim
