// OSC maths against invariants and against the plant's own forward dynamics.
#include <gtest/gtest.h>

#include <random>

#include "alloc_check.hpp"
#include "opspace/math/osc.hpp"
#include "opspace/math/so3.hpp"
#include "opspace/plant/plant.hpp"
#include "opspace/puma/puma_geometry.hpp"
#include "puma_fixture.hpp"

namespace opspace {
namespace {

using test::puma;
using test::randomVec6;

// A regular state: elbow, head and wrist measures all far from zero.
Vec6 regularState(std::mt19937& rng) {
  for (;;) {
    const Vec6 q = randomVec6(rng, M_PI);
    const Model model(puma());
    const SingularityMeasures m = computeSingularityMeasures(model, q);
    if (std::abs(m.head_m) > 0.2 && std::abs(m.elbow_m) > 0.2 && std::abs(m.wrist) > 0.3) return q;
  }
}

// Dynamically consistent null space: J A^-1 N^T G0 = 0 for any G0, for every k = 1..6
// (rows picked from J_0 in a random rotated frame, as a collapse would).
TEST(Osc, NullSpaceProducesNoTaskAcceleration) {
  const Model model(puma());
  Data data(model);
  std::mt19937 rng(21);
  OscWorkspace ws;
  for (int trial = 0; trial < 20; ++trial) {
    computeAll(model, data, regularState(rng), randomVec6(rng, 1.0));
    const Mat3 R = rotationExp(randomVec6(rng, 2.0).head<3>());
    Mat6 B = Mat6::Zero();
    B.topLeftCorner<3, 3>() = R.transpose();
    B.bottomRightCorner<3, 3>() = R.transpose();
    const Mat6 J_rot = B * data.J_0;
    for (int k = 1; k <= 6; ++k) {
      ws.resize(k);
      ws.J = J_rot.topRows(k);
      ASSERT_EQ(computeTaskInertia(data, ws), SolveStatus::kOk);
      for (int r = 0; r < 5; ++r) {
        const Vec6 g0 = randomVec6(rng, 50.0);
        const TaskVector x_acc = ws.J * data.A_llt.solve(computeNullSpaceTorque(ws, g0));
        EXPECT_LT(x_acc.norm(), 1e-10 * g0.norm()) << "k = " << k;
      }
      // Lambda is the inverse of J A^-1 J^T, and Jbar a right inverse of J: J Jbar = I.
      const TaskMatrix JJbar = ws.J * ws.Jbar;
      EXPECT_LT((JJbar - TaskMatrix::Identity(k, k)).norm(), 1e-9);
    }
  }
}

// Decoupling: with the exact model, away from singularities, the task acceleration the plant's
// forward dynamics produces under the OSC torque equals F* (x'' = J q'' + J' q').
TEST(Osc, PlantTaskAccelerationEqualsCommand) {
  RobotDescription exact = puma();
  const Model model(exact);
  Data data(model);
  sim::PlantOptions po;  // rotor on ground: the armature model the controller uses
  sim::Plant plant(exact, po);
  std::mt19937 rng(22);
  OscWorkspace ws;
  ws.resize(6);
  double worst = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Vec6 q = regularState(rng), qd = randomVec6(rng, 1.0);
    plant.setState(q, qd);
    computeAll(model, data, q, qd);
    const Vec6 f_star = randomVec6(rng, 5.0);
    ws.J = data.J_0;
    ws.F_star = f_star;
    ws.Jdot_qdot = data.Jdot_qdot_0;
    ASSERT_EQ(computeTaskInertia(data, ws), SolveStatus::kOk);
    const Vec6 tau =
        computeOscTorque(data, ws, randomVec6(rng, 10.0), NullSpaceCompensation::kFull);
    const Vec6 qdd = plant.forwardDynamics(tau);
    const Vec6 x_acc = data.J_0 * qdd + data.Jdot_qdot_0;
    const double rel = (x_acc - f_star).norm() / f_star.norm();
    worst = std::max(worst, rel);
    EXPECT_LT(rel, 1e-6) << "x'' " << x_acc.transpose() << "\nF*  " << f_star.transpose();
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

// The paper's literal form (task_only) equals the full form at k = 6.
TEST(Osc, TaskOnlyCompensationEqualsFullAtFullRank) {
  const Model model(puma());
  Data data(model);
  std::mt19937 rng(23);
  OscWorkspace ws;
  ws.resize(6);
  computeAll(model, data, regularState(rng), randomVec6(rng, 1.0));
  ws.J = data.J_0;
  ws.F_star = randomVec6(rng, 3.0);
  ws.Jdot_qdot = data.Jdot_qdot_0;
  ASSERT_EQ(computeTaskInertia(data, ws), SolveStatus::kOk);
  const Vec6 g0 = randomVec6(rng, 10.0);
  const Vec6 a = computeOscTorque(data, ws, g0, NullSpaceCompensation::kFull);
  const Vec6 b = computeOscTorque(data, ws, g0, NullSpaceCompensation::kTaskOnly);
  EXPECT_LT((a - b).norm(), 1e-9 * a.norm());
}

TEST(Osc, SingularJacobianReportedNotFactored) {
  const Model model(puma());
  Data data(model);
  Vec6 q = puma().pose("qz");  // q5 = 0: wrist lock
  computeAll(model, data, q, Vec6::Zero());
  OscWorkspace ws;
  ws.resize(6);
  ws.J = data.J_0;
  EXPECT_EQ(computeTaskInertia(data, ws, 0.0, 1e-12), SolveStatus::kSingular);
}

// The model update and the OSC solve do not allocate (Pinocchio's habit).
TEST(Osc, ModelUpdateAndSolveDoNotAllocate) {
  ASSERT_EQ(allocationCountingEnabled(), test::kCountsAllocations);
  const Model model(puma());
  Data data(model);
  OscWorkspace ws;
  ws.resize(6);
  std::mt19937 rng(24);
  const Vec6 q = regularState(rng), qd = randomVec6(rng, 1.0);
  TaskTarget target;
  const TaskGains gains;
  const std::uint64_t before = allocationCount();
  for (int i = 0; i < 100; ++i) {
    computeAll(model, data, q, qd);
    ws.J = data.J_0;
    ws.F_star = computeTaskAccel(gains, data, target);
    ws.Jdot_qdot = data.Jdot_qdot_0;
    computeTaskInertia(data, ws);
    const Vec6 tau = computeOscTorque(data, ws, Vec6::Ones(), NullSpaceCompensation::kFull);
    ASSERT_TRUE(tau.allFinite());
  }
  EXPECT_EQ(allocationCount(), before);
}

}  // namespace
}  // namespace opspace
