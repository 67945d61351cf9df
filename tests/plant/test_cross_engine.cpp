// Simbody (the reference plant) against MuJoCo (the second engine), built from the same
// description (the AKB PUMA, the UR5e, a random arm with generic joint origins): two independent
// multibody codes must give the same dynamics and, within their integrators' local errors, the same
// next state under the same held torques.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

#include "opspace/config/robot_file.hpp"
#include "opspace/config/urdf_file.hpp"
#include "opspace/plant/engine.hpp"
#include "urdf_fixture.hpp"

namespace opspace::sim {
namespace {

RobotDescription puma() {
  return loadRobotDescription(OPSPACE_SOURCE_DIR "/robots/puma560/puma560.yaml");
}

struct State {
  Vec6 q, qd;
};

std::vector<State> randomStates(int n, unsigned seed, double speed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<State> out;
  for (int k = 0; k < n; ++k) {
    State s;
    for (int i = 0; i < kDof; ++i) {
      s.q[i] = M_PI * u(rng);
      s.qd[i] = speed * u(rng);
    }
    out.push_back(s);
  }
  return out;
}

// M + diag(G^2 Jm), gravity g(q) (= the inverse dynamics at rest, qdd = 0), bias C + g (moving,
// qdd = 0), the link frames, and the accelerations under a torque with friction on.
// tol: on M, C + g, the kinetic energy and the accelerations. MuJoCo keeps a body's inertia as
// principal moments and axes, found by its iterative 3x3 eigensolver at compile time: exact for
// the PUMA's diagonal tensors (1e-9 holds with 1e-15 to spare), not for full ones (the UR5e's,
// a random arm's), where that round trip alone leaves 1.4e-9 (UR5e) and 1.9e-8 kg m^2 (random
// arm) in M and 4e-9 and 1.9e-7 N m in C + g at 2 rad/s (measured). g, which no rotational
// inertia enters, still agrees to 4e-14 N m, and the random arm with its tensors' off-diagonal
// terms zeroed agrees to 6e-15 kg m^2 and 3e-14 N m: the difference is that round trip alone.
void dynamicsAgree(const RobotDescription& r, double tol = 1e-9) {
  PlantOptions o;
  o.friction = true;
  o.stiction = true;
  const auto sb = makePlant(Engine::kSimbody, r, o);
  const auto mj = makePlant(Engine::kMujoco, r, o);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst_m = 0.0, worst_g = 0.0, worst_b = 0.0;
  for (const State& s : randomStates(20, 11, 2.0)) {
    for (auto* p : {sb.get(), mj.get()}) p->setState(s.q, Vec6::Zero());
    const double dm = (sb->massMatrix() - mj->massMatrix()).cwiseAbs().maxCoeff();
    const double dg = (sb->inverseDynamics(Vec6::Zero()) - mj->inverseDynamics(Vec6::Zero()))
                          .cwiseAbs()
                          .maxCoeff();
    EXPECT_LT(dm, tol);
    EXPECT_LT(dg, 1e-9);
    EXPECT_NEAR(sb->potentialEnergy(), mj->potentialEnergy(), 1e-9);
    for (int i = 1; i <= kDof; ++i)
      EXPECT_LT((sb->linkFrame(i).matrix() - mj->linkFrame(i).matrix()).cwiseAbs().maxCoeff(),
                1e-12);
    for (auto* p : {sb.get(), mj.get()}) p->setState(s.q, s.qd);
    const double db = (sb->inverseDynamics(Vec6::Zero()) - mj->inverseDynamics(Vec6::Zero()))
                          .cwiseAbs()
                          .maxCoeff();
    EXPECT_LT(db, tol);
    worst_m = std::max(worst_m, dm);
    worst_g = std::max(worst_g, dg);
    worst_b = std::max(worst_b, db);
    EXPECT_NEAR(sb->kineticEnergy(), mj->kineticEnergy(), tol);
    Vec6 tau;
    for (int i = 0; i < kDof; ++i) tau[i] = 20.0 * u(rng);
    const Vec6 a = sb->forwardDynamics(tau), b = mj->forwardDynamics(tau);
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), tol * std::max(1.0, a.cwiseAbs().maxCoeff()));
  }
  std::printf("%s: largest differences: M %.2g kg m^2, g %.2g N m, C + g %.2g N m\n",
              r.name.c_str(), worst_m, worst_g, worst_b);
}

TEST(CrossEngine, DynamicsAgree) {
  dynamicsAgree(puma());
}

TEST(CrossEngine, DynamicsAgreeOnTheUr5e) {
  dynamicsAgree(loadRobotDescription(OPSPACE_SOURCE_DIR "/robots/ur5e/ur5e.urdf"), 1e-7);
}

// Generic joint origins and axes (URDF placements that modified DH cannot give), with friction
// and an armature: MuJoCo's bodies from the placement's quaternion, Simbody's from its matrix.
TEST(CrossEngine, DynamicsAgreeOnARandomArm) {
  RobotDescription r = parseUrdfDescription(test::RandomUrdf(6).text(), "random.urdf", nullptr);
  for (auto& j : r.joints) {
    j.motor_inertia_kgm2 = 1e-4;
    j.gear_ratio = 50.0;
    j.viscous_Nms_per_rad = 0.5;
    j.coulomb_pos_Nm = j.coulomb_neg_Nm = 1.0;
  }
  dynamicsAgree(r, 1e-6);
}

// Next states (q, qd stacked) after one 1 ms period of held torque from each state.
std::vector<Eigen::Matrix<double, 12, 1>> nextStates(PlantEngine& p, const std::vector<State>& s,
                                                     const std::vector<Vec6>& tau) {
  std::vector<Eigen::Matrix<double, 12, 1>> out;
  for (std::size_t k = 0; k < s.size(); ++k) {
    p.setState(s[k].q, s[k].qd);
    p.step(tau[k]);
    Eigen::Matrix<double, 12, 1> x;
    x << p.q(), p.qd();
    out.push_back(x);
  }
  return out;
}

// Each engine's local error over the period, estimated independently: Simbody's
// RungeKuttaMerson at the plant's accuracy 1e-6 against the same at 1e-10; MuJoCo's fixed-step
// RK4 (one 1 ms step) by step doubling, 16/15 |x(h) - x(h/2, h/2)| (Richardson, order 4). The
// engines may then differ by the sum of the two errors, at most twice the larger.
void expectSameNextStates(const PlantOptions& base, double speed, unsigned seed) {
  const RobotDescription r = puma();
  const std::vector<State> states = randomStates(12, seed, speed);
  std::mt19937 rng(seed + 1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec6> tau;
  for (std::size_t k = 0; k < states.size(); ++k) {
    Vec6 t;
    for (int i = 0; i < kDof; ++i)
      t[i] = 0.5 * r.joints[static_cast<std::size_t>(i)].torque_limit_Nm * u(rng);
    tau.push_back(t);
  }
  PlantOptions tight = base;
  tight.integrator_accuracy = 1e-10;
  const auto sb = nextStates(*makePlant(Engine::kSimbody, r, base), states, tau);
  const auto sb_ref = nextStates(*makePlant(Engine::kSimbody, r, tight), states, tau);
  const auto mj = nextStates(*makePlant(Engine::kMujoco, r, base), states, tau);  // one at a time
  const auto mj_half =
      nextStates(*makePlant(Engine::kMujoco, r, base, MujocoOptions{2}), states, tau);
  double worst = 0.0;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const double e_sb = (sb[k] - sb_ref[k]).cwiseAbs().maxCoeff();
    const double e_mj = 16.0 / 15.0 * (mj[k] - mj_half[k]).cwiseAbs().maxCoeff();
    const double diff = (sb[k] - mj[k]).cwiseAbs().maxCoeff();
    // 1e-13: rounding of an O(1) state (the bound when both errors are below it).
    EXPECT_LE(diff, 2.0 * std::max(e_sb, e_mj) + 1e-13)
        << "state " << k << ": Simbody " << e_sb << ", MuJoCo RK4 " << e_mj;
    worst = std::max(worst, diff / (2.0 * std::max(e_sb, e_mj) + 1e-13));
  }
  std::printf("largest difference / bound over the states: %.3g\n", worst);
}

TEST(CrossEngine, SameHeldTorquesGiveTheSameNextStateIdeal) {
  expectSameNextStates(PlantOptions{}, 2.0, 21);
}

// Friction and stiction, at speeds inside the Stribeck band (|q'| < 0.1 rad/s), where the law is
// steepest: applied at every integrator stage in both engines.
TEST(CrossEngine, SameHeldTorquesGiveTheSameNextStateWithFriction) {
  PlantOptions o;
  o.friction = true;
  o.stiction = true;
  expectSameNextStates(o, 0.05, 31);
}

TEST(CrossEngine, MujocoRefusesWhatItCannotSimulate) {
  PlantOptions o;
  o.rotor_mount = RotorMount::kParent;
  EXPECT_THROW(makePlant(Engine::kMujoco, puma(), o), std::invalid_argument);
  const auto first = makePlant(Engine::kMujoco, puma(), PlantOptions{});
  EXPECT_THROW(makePlant(Engine::kMujoco, puma(), PlantOptions{}), std::logic_error);
  EXPECT_THROW(engineFromName("bullet"), std::invalid_argument);
}

}  // namespace
}  // namespace opspace::sim
