// Simbody plant: kinematics against a hand DH product, mass matrix, energy, friction, saturation,
// gravity, rotor mounting.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>

#include "opspace/config/robot_file.hpp"
#include "opspace/plant/plant.hpp"

namespace opspace::sim {
namespace {

RobotDescription puma() {
  static const RobotDescription d =
      loadRobotDescription(OPSPACE_SOURCE_DIR "/robots/puma560/puma560.yaml");
  return d;
}

Vec6 randomVec(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vec6 v;
  for (int i = 0; i < 6; ++i) v[i] = u(rng);
  return v;
}

// Craig's modified DH, written out: ^{i-1}T_i = Rx(alpha) Tx(a) Rz(q) Tz(d).
Eigen::Matrix4d dh(double alpha, double a, double q, double d) {
  const double ca = std::cos(alpha), sa = std::sin(alpha), cq = std::cos(q), sq = std::sin(q);
  Eigen::Matrix4d t;
  // clang-format off
  t << cq, -sq, 0, a,
       sq * ca, cq * ca, -sa, -sa * d,
       sq * sa, cq * sa, ca, ca * d,
       0, 0, 0, 1;
  // clang-format on
  return t;
}

TEST(Plant, LinkFramesMatchModifiedDhProduct) {
  const RobotDescription r = puma();
  Plant plant(r, PlantOptions{});
  std::mt19937 rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec6 q = randomVec(rng, M_PI);
    plant.setState(q, Vec6::Zero());
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    for (int i = 0; i < 6; ++i) {
      const JointDescription& j = r.joints[static_cast<std::size_t>(i)];
      t = t * dh(j.alpha_rad, j.a_m, q[i], j.d_m);
      EXPECT_TRUE(plant.linkFrame(i + 1).matrix().isApprox(t, 1e-12)) << "link " << i + 1;
      EXPECT_LT((plant.linkFrame(i + 1).matrix() - t).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

TEST(Plant, MassMatrixIsSpdAndGivesKineticEnergy) {
  for (RotorMount mount : {RotorMount::kGround, RotorMount::kParent, RotorMount::kGroundBodies}) {
    PlantOptions o;
    o.rotor_mount = mount;
    Plant plant(puma(), o);
    std::mt19937 rng(2);
    for (int trial = 0; trial < 20; ++trial) {
      const Vec6 qd = randomVec(rng, 2.0);
      plant.setState(randomVec(rng, M_PI), qd);
      const Mat6 a = plant.massMatrix();
      EXPECT_LT((a - a.transpose()).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat6>(a).eigenvalues().minCoeff(), 0.0);
      const double ke = 0.5 * qd.dot(a * qd);
      EXPECT_NEAR(plant.kineticEnergy(), ke, 1e-10 * ke);
    }
  }
}

// Total energy of the passive plant over 2 s at 1 kHz, RungeKuttaMerson at 1e-6. Measured max
// |E - E0| (|E0| about 35 J): 1.2e-11 J with the armature (kGround), ground rotor bodies or
// parent rotors, 7.1e-9 J without rotors (the wrist, 4e-5 kg m^2, moves fast). For kGround this
// also checks the armature force: energy with 1/2 G^2 Jm q'^2 is conserved only if f_D is right.
// The bounds are about 5x those: the arithmetic is deterministic, the headroom is for another
// compiler or libm only.
TEST(Plant, PassiveRunConservesEnergy) {
  struct Case {
    const char* name;
    bool rotors;
    RotorMount mount;
    double bound_J;
  };
  for (const Case& c : {Case{"ground rotors (armature)", true, RotorMount::kGround, 6e-11},
                        Case{"ground rotor bodies", true, RotorMount::kGroundBodies, 6e-11},
                        Case{"parent rotors", true, RotorMount::kParent, 6e-11},
                        Case{"no rotors", false, RotorMount::kGround, 4e-8}}) {
    RobotDescription r = puma();
    r.reflected_motor_inertia = c.rotors;
    PlantOptions o;
    o.rotor_mount = c.mount;
    Plant plant(r, o);
    plant.setState((Vec6() << 0.3, -0.8, 1.2, 0.5, 0.7, -0.4).finished(),
                   (Vec6() << 0.5, -0.5, 0.8, 1.0, -1.0, 2.0).finished());
    const double e0 = plant.kineticEnergy() + plant.potentialEnergy();
    double drift = 0.0;
    for (int k = 0; k < 2000; ++k) {
      plant.step(Vec6::Zero());
      drift = std::max(drift, std::abs(plant.kineticEnergy() + plant.potentialEnergy() - e0));
    }
    EXPECT_NEAR(plant.time(), 2.0, 1e-12);
    EXPECT_LT(drift, c.bound_J) << c.name;
    std::printf("energy drift over 2 s (%s): %.3g J of |E0| = %.3g J, %ld integrator steps\n",
                c.name, drift, std::abs(e0), plant.integratorSteps());
  }
}

TEST(Plant, FrictionDissipatesEnergyMonotonically) {
  PlantOptions o;
  o.friction = true;
  Plant plant(puma(), o);
  plant.setState((Vec6() << 0.3, -0.8, 1.2, 0.5, 0.7, -0.4).finished(),
                 (Vec6() << 1.0, -1.0, 1.0, 2.0, -2.0, 3.0).finished());
  const double e0 = plant.kineticEnergy() + plant.potentialEnergy();
  double e = e0;
  for (int k = 0; k < 1000; ++k) {
    plant.step(Vec6::Zero());
    const double e_next = plant.kineticEnergy() + plant.potentialEnergy();
    ASSERT_LE(e_next, e + 1e-9) << "step " << k;
    e = e_next;
  }
  EXPECT_LT(e, e0 - 1.0);
}

TEST(Plant, FrictionTorqueModel) {
  PlantOptions o;
  o.friction = true;
  const RobotDescription r = puma();
  Plant plant(r, o);
  EXPECT_EQ(plant.frictionTorque(Vec6::Zero()), Vec6::Zero());
  const Vec6 f_pos = plant.frictionTorque(Vec6::Constant(1.0));
  const Vec6 f_neg = plant.frictionTorque(Vec6::Constant(-1.0));
  for (std::size_t i = 0; i < 6; ++i) {
    const JointDescription& j = r.joints[i];
    EXPECT_NEAR(f_pos[static_cast<int>(i)], -(j.viscous_Nms_per_rad + j.coulomb_pos_Nm), 1e-9);
    EXPECT_NEAR(f_neg[static_cast<int>(i)], j.viscous_Nms_per_rad + j.coulomb_neg_Nm, 1e-9);
  }
}

// Stiction (PlantOptions::stiction): the law of joint_friction.hpp against its closed form, its
// peak near 3 v at about breakaway_ratio x Coulomb, the Coulomb level back above the Stribeck
// speed, and a held torque between the Coulomb and breakaway levels that does not break away
// while one above the peak does.
TEST(Plant, StictionPeaksAboveCoulombAndHoldsBelowBreakaway) {
  PlantOptions o;
  o.friction = true;
  o.stiction = true;
  const RobotDescription r = puma();
  Plant plant(r, o);
  const JointDescription& j4 = r.joints[3];
  for (double v : {0.001, 0.03, 0.1, 0.5}) {
    const double x = v / o.stribeck_velocity_rad_s;
    const double expect =
        -(j4.viscous_Nms_per_rad * v + j4.coulomb_pos_Nm * (1.0 + 0.3 * std::exp(-x * x)) *
                                           std::tanh(v / o.coulomb_velocity_rad_s));
    EXPECT_NEAR(plant.frictionTorque(Vec6::Constant(v))[3], expect, 1e-12) << v;
  }
  double peak = 0.0;
  for (double v = 1e-4; v < 0.3; v += 1e-4)
    peak = std::max(peak, -plant.frictionTorque(Vec6::Constant(v))[3] - j4.viscous_Nms_per_rad * v);
  std::printf("  joint 4 Coulomb %.3f N m, static peak %.3f N m (%.3f x)\n", j4.coulomb_pos_Nm,
              peak, peak / j4.coulomb_pos_Nm);
  EXPECT_GT(peak, 1.25 * j4.coulomb_pos_Nm);
  EXPECT_LT(peak, 1.3 * j4.coulomb_pos_Nm + 1e-12);
  const double fast = -plant.frictionTorque(Vec6::Constant(0.5))[3] - j4.viscous_Nms_per_rad * 0.5;
  EXPECT_NEAR(fast, j4.coulomb_pos_Nm, 1e-9);

  // Joint 4 at q5 = pi/2 of the ready pose (gravity-free on joint 4 there: checked), torque held
  // 1 s: 1.1 c creeps (stays under the peak's speed), 1.4 c breaks away.
  const Vec6 q0 = (Vec6() << 0, -M_PI / 2, M_PI / 2, 0, 0, 0).finished();
  plant.setState(q0, Vec6::Zero());
  ASSERT_LT(std::abs(plant.inverseDynamics(Vec6::Zero())[3]), 1e-9);
  for (double ratio : {1.1, 1.4}) {
    plant.setState(q0, Vec6::Zero());
    Vec6 tau = plant.inverseDynamics(Vec6::Zero());
    tau[3] = ratio * j4.coulomb_pos_Nm;
    for (int k = 0; k < 1000; ++k) plant.step(tau);
    std::printf("  %.1f x Coulomb held 1 s on joint 4: moved %.4f rad, q4' %.4f rad/s\n", ratio,
                plant.q()[3] - q0[3], plant.qd()[3]);
    if (ratio < 1.25) {
      EXPECT_LT(plant.qd()[3], 3.0 * o.coulomb_velocity_rad_s);
    } else {
      EXPECT_GT(plant.qd()[3], o.stribeck_velocity_rad_s);
    }
  }
}

TEST(Plant, StepSaturatesTorque) {
  const RobotDescription r = puma();
  Plant plant(r, PlantOptions{});
  plant.setState((Vec6() << 0, -M_PI / 2, M_PI / 2, 0, 0.5, 0).finished(), Vec6::Zero());
  const Vec6 cmd = (Vec6() << 500, -500, 10, -1e6, 5, 1e6).finished();
  const Vec6 applied = plant.step(cmd);
  const Vec6 expect = (Vec6() << 97.6, -186.4, 10, -24.2, 5, 21.3).finished();
  EXPECT_LT((applied - expect).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_DOUBLE_EQ(plant.time(), 1e-3);
}

// The held torque must act from the control instant on: two steps with a torque change in
// between equal one step from the intermediate state with the second torque (an integrator that
// reused the derivative of the previous interval would differ at O(dt)).
TEST(Plant, ZeroOrderHoldAppliesNewTorqueFromTheControlInstant) {
  Plant a(puma(), PlantOptions{}), b(puma(), PlantOptions{});
  const Vec6 q0 = (Vec6() << 0.2, -1.0, 1.0, 0.3, 0.8, 0.1).finished();
  a.setState(q0, Vec6::Zero());
  const Vec6 g = a.inverseDynamics(Vec6::Zero());
  a.step(g);
  b.setState(a.q(), a.qd());
  const Vec6 tau2 = g + (Vec6() << 20, -20, 10, 2, -2, 2).finished();
  a.step(tau2);
  b.step(tau2);
  EXPECT_LT((a.qd() - b.qd()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((a.q() - b.q()).cwiseAbs().maxCoeff(), 1e-12);
  // And the step follows the forward dynamics: qd(dt) = qdd dt + O(dt^2).
  b.setState(q0, Vec6::Zero());
  const Vec6 qdd = b.forwardDynamics(tau2);
  b.step(tau2);
  EXPECT_LT((b.qd() - qdd * 1e-3).cwiseAbs().maxCoeff(), 1e-2 * qdd.cwiseAbs().maxCoeff() * 1e-3);
}

TEST(Plant, GravityTorqueIsMinusGradientOfPotential) {
  Plant plant(puma(), PlantOptions{});
  std::mt19937 rng(3);
  const double h = 1e-6;
  for (int trial = 0; trial < 10; ++trial) {
    const Vec6 q = randomVec(rng, M_PI);
    plant.setState(q, Vec6::Zero());
    const Vec6 g = plant.inverseDynamics(Vec6::Zero());  // tau = g(q) holds the arm: g = dV/dq
    Vec6 grad;
    for (int i = 0; i < 6; ++i) {
      Vec6 qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      plant.setState(qp, Vec6::Zero());
      const double vp = plant.potentialEnergy();
      plant.setState(qm, Vec6::Zero());
      grad[i] = (vp - plant.potentialEnergy()) / (2 * h);
    }
    EXPECT_LT((g - grad).cwiseAbs().maxCoeff(), 1e-6) << g.transpose() << "\n" << grad.transpose();
  }
}

// Rotor bodies on Ground (Simbody's calcM over twelve mobilities, projected) add exactly the
// diagonal armature; so does kGround, whose massMatrix() adds it by construction.
TEST(Plant, GroundRotorsAddExactlyTheReflectedInertia) {
  RobotDescription links_only = puma();
  links_only.reflected_motor_inertia = false;
  Plant bare(links_only, PlantOptions{});
  Vec6 armature;
  for (std::size_t i = 0; i < 6; ++i)
    armature[static_cast<int>(i)] = puma().joints[i].reflectedInertia();
  for (RotorMount mount : {RotorMount::kGroundBodies, RotorMount::kGround}) {
    PlantOptions o;
    o.rotor_mount = mount;
    Plant rotors(puma(), o);
    std::mt19937 rng(4);
    for (int trial = 0; trial < 10; ++trial) {
      const Vec6 q = randomVec(rng, M_PI);
      bare.setState(q, Vec6::Zero());
      rotors.setState(q, Vec6::Zero());
      const Mat6 expect = bare.massMatrix() + Mat6(armature.asDiagonal());
      EXPECT_LT((rotors.massMatrix() - expect).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TEST(Plant, ForwardDynamicsInvertsInverseDynamics) {
  for (RotorMount mount : {RotorMount::kGround, RotorMount::kParent, RotorMount::kGroundBodies}) {
    PlantOptions o;
    o.rotor_mount = mount;
    Plant plant(puma(), o);
    std::mt19937 rng(5);
    for (int trial = 0; trial < 10; ++trial) {
      plant.setState(randomVec(rng, M_PI), randomVec(rng, 2.0));
      const Vec6 qdd = randomVec(rng, 5.0);
      const Vec6 back = plant.forwardDynamics(plant.inverseDynamics(qdd));
      EXPECT_LT((back - qdd).cwiseAbs().maxCoeff(), 1e-8) << "mount " << static_cast<int>(mount);
    }
  }
}

// kGround's armature force against the rotor bodies it replaced (kGroundBodies): the same
// dynamics, friction on. Forward dynamics, kinetic energy and inverse dynamics agree to rounding
// (measured: 3e-12 relative, 3e-16 relative, 2e-10 N m). A 1 s actuated trajectory (torques
// swept around the gravity hold at 1-2x the Coulomb levels: joints stick and slip) agrees to the
// integration error; measured max |dq|, |dqd| against the bodies at accuracy 1e-10:
//   armature at 1e-10                       4e-12 rad, 7e-11 rad/s
//   bodies at 1e-6 (the former plant)       3.9e-8,    1.7e-7
//   armature at 1e-6 (motor-unit weights)   4.2e-9,    2.7e-7
//   armature at 1e-6, Simbody's weights 1   9.3e-7,    1.3e-5  (what the weights prevent)
// Bounds about 10x (tight) and 5x (default) the measured values.
TEST(Plant, ArmatureMatchesRotorBodies) {
  PlantOptions oa, ob;
  oa.friction = ob.friction = true;
  ob.rotor_mount = RotorMount::kGroundBodies;
  {
    Plant a(puma(), oa), b(puma(), ob);
    std::mt19937 rng(6);
    for (int trial = 0; trial < 20; ++trial) {
      const Vec6 q = randomVec(rng, M_PI);
      const Vec6 qd = randomVec(rng, trial % 2 ? 2.0 : 0.02);  // half in the tanh region
      const Vec6 tau = randomVec(rng, 20.0);
      a.setState(q, qd);
      b.setState(q, qd);
      const Vec6 qdd_b = b.forwardDynamics(tau);
      EXPECT_LT((a.forwardDynamics(tau) - qdd_b).cwiseAbs().maxCoeff(),
                1e-10 * std::max(1.0, qdd_b.cwiseAbs().maxCoeff()));
      EXPECT_NEAR(a.kineticEnergy(), b.kineticEnergy(), 1e-12 * b.kineticEnergy());
      EXPECT_LT((a.inverseDynamics(qdd_b) - tau - b.frictionTorque(qd)).cwiseAbs().maxCoeff(),
                1e-8);
    }
  }
  const Vec6 q0 = (Vec6() << 0.3, -0.8, 1.2, 0.5, 0.7, -0.4).finished();
  const Vec6 amp = (Vec6() << 40, 40, 15, 1.5, 1.5, 1.0).finished();  // about 1-2x Coulomb
  auto run = [&](PlantOptions o, double accuracy) {
    o.integrator_accuracy = accuracy;
    Plant p(puma(), o);
    p.setState(q0, Vec6::Zero());
    const Vec6 hold = p.inverseDynamics(Vec6::Zero());
    std::vector<Vec6> xs;
    for (int k = 0; k < 1000; ++k) {
      const double t = 1e-3 * k;
      Vec6 tau = hold;
      for (int i = 0; i < 6; ++i) tau[i] += amp[i] * std::sin(2 * M_PI * (1.0 + 0.5 * i) * t);
      p.step(tau);
      xs.push_back(p.q());
      xs.push_back(p.qd());
    }
    return xs;
  };
  auto maxDiff = [](const std::vector<Vec6>& x, const std::vector<Vec6>& y, int parity) {
    double m = 0.0;
    for (std::size_t k = static_cast<std::size_t>(parity); k < x.size(); k += 2)
      m = std::max(m, (x[k] - y[k]).cwiseAbs().maxCoeff());
    return m;
  };
  const auto ref = run(ob, 1e-10), tight = run(oa, 1e-10);
  const auto bodies = run(ob, 1e-6), armature = run(oa, 1e-6);
  std::printf(
      "against the bodies at 1e-10, max |dq| |dqd|: armature at 1e-10 %.3g %.3g, bodies at "
      "1e-6 %.3g %.3g, armature at 1e-6 %.3g %.3g\n",
      maxDiff(tight, ref, 0), maxDiff(tight, ref, 1), maxDiff(bodies, ref, 0),
      maxDiff(bodies, ref, 1), maxDiff(armature, ref, 0), maxDiff(armature, ref, 1));
  EXPECT_LT(maxDiff(tight, ref, 0), 4e-11);
  EXPECT_LT(maxDiff(tight, ref, 1), 7e-10);
  EXPECT_LT(maxDiff(armature, ref, 0), 2e-8);
  EXPECT_LT(maxDiff(armature, ref, 1), 1.5e-6);
}

}  // namespace
}  // namespace opspace::sim
