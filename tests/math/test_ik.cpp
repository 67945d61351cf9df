// Damped Newton IK of the control point (opspace/math/ik.hpp) against forward kinematics: on the
// PUMA from starts near a known solution it returns that solution; on an arm without a
// spherical wrist (a_4 = 5 cm, which no closed form here covers) its result's pose is the target;
// an unreachable or non-finite target reports it; the restart offset leaves a singular start;
// no allocation.
#include <gtest/gtest.h>

#include <random>

#include "alloc_check.hpp"
#include "opspace/math/ik.hpp"
#include "opspace/math/osc.hpp"
#include "puma_fixture.hpp"

namespace opspace {
namespace {

using test::puma;
using test::randomVec6;

Iso3 poseAt(const Model& m, const Vec6& q) {
  Data d(m);
  computeForwardKinematics(m, d, q);
  return d.T_0c;
}

// Regular states (the wrist and elbow away from their locks) so that the solution near the start
// is unique.
Vec6 regularQ(std::mt19937& rng) {
  Vec6 q = randomVec6(rng, 2.5);
  q[2] = 0.3 + 0.4 * (q[2] / 2.5);  // q3 in [-0.1, 0.7]: 0.9 rad or more from the stretch (1.62)
  q[4] = 0.5 + 0.3 * (q[4] / 2.5);  // |S5| >= 0.2
  return q;
}

TEST(IkNewton, ReturnsTheSolutionNearTheStartOnThePuma) {
  const Model m(puma());
  Data work(m);
  std::mt19937 rng(1603);
  for (int n = 0; n < 50; ++n) {
    const Vec6 q = regularQ(rng);
    const Vec6 start = q + randomVec6(rng, 0.05);
    Vec6 out;
    ASSERT_EQ(solveIkNewton(m, work, poseAt(m, q), start, out), IkStatus::kConverged) << n;
    EXPECT_LT((out - q).norm(), 1e-8) << "q " << q.transpose();
  }
}

TEST(IkNewton, ReachesThePoseOnAnArmWithoutASphericalWrist) {
  RobotDescription d = puma();
  d.joints[4].a_m = 0.05;
  const Model m(d);
  Data work(m);
  std::mt19937 rng(1604);
  for (int n = 0; n < 50; ++n) {
    const Vec6 q = regularQ(rng);
    const Iso3 target = poseAt(m, q);
    Vec6 out;
    ASSERT_EQ(solveIkNewton(m, work, target, q + randomVec6(rng, 0.2), out), IkStatus::kConverged);
    const Vec6 e = computeTaskError(poseAt(m, out), target);
    EXPECT_LT(e.head<3>().norm(), 1e-10);
    EXPECT_LT(e.tail<3>().norm(), 1e-10);
  }
}

TEST(IkNewton, ReportsUnreachableAndInvalidTargets) {
  const Model m(puma());
  Data work(m);
  const Vec6 q0 = (Vec6() << 0.1, -0.5, 0.3, 0.2, 0.6, -0.1).finished();
  Iso3 far = poseAt(m, q0);
  far.translation() = Vec3(3.0, 0.0, 0.5);  // beyond the 0.87 m reach
  Vec6 out;
  EXPECT_EQ(solveIkNewton(m, work, far, q0, out), IkStatus::kNotConverged);
  EXPECT_TRUE(out.allFinite());
  Iso3 bad = far;
  bad.translation().x() = std::nan("");
  EXPECT_EQ(solveIkNewton(m, work, bad, q0, out), IkStatus::kInvalidTarget);
  EXPECT_EQ(out, q0);
}

// From a start exactly at the wrist lock (q5 = 0), the pose turned 2 deg about the lost axis x4
// (the wrist centre, the control point, kept) has no first-order step toward it (J^T e = 0):
// without the restart offset Newton stays short of it, with it (1e-3 rad) the pose is reached,
// with q5 off the lock. The start and the output the same object (aliased).
TEST(IkNewton, RestartOffsetLeavesASingularStart) {
  const Model m(puma());
  Data work(m);
  const Vec6 q0 = Vec6::Zero();  // axis-aligned frames: J^T e is exactly 0 along x4
  Data d0(m);
  computeForwardKinematics(m, d0, q0);
  const Vec3 x4 = d0.T_0[4].linear().col(0);
  Iso3 target = poseAt(m, q0);
  target.linear() = Eigen::AngleAxisd(2.0 * M_PI / 180.0, x4).toRotationMatrix() * target.linear();
  Vec6 out;
  IkNewtonOptions plain;
  EXPECT_EQ(solveIkNewton(m, work, target, q0, out, plain), IkStatus::kNotConverged);
  IkNewtonOptions offset;
  offset.restart_offset_rad = 1e-3;
  Vec6 q = q0;
  ASSERT_EQ(solveIkNewton(m, work, target, q, q, offset), IkStatus::kConverged);
  const Vec6 e = computeTaskError(poseAt(m, q), target);
  EXPECT_LT(e.norm(), 1e-10);
  EXPECT_GT(std::abs(q[4]), 1e-3);  // off the lock: the lost rotation needs q5
}

TEST(IkNewton, DoesNotAllocate) {
  if (!test::kCountsAllocations || !allocationCountingEnabled()) GTEST_SKIP() << "no counting";
  const Model m(puma());
  Data work(m);
  const Vec6 q = (Vec6() << 0.1, -0.5, 0.3, 0.2, 0.6, -0.1).finished();
  const Iso3 target = poseAt(m, q);
  Vec6 out;
  const auto before = allocationCount();
  const IkStatus s = solveIkNewton(m, work, target, q + Vec6::Constant(0.05), out);
  EXPECT_EQ(allocationCount(), before);
  EXPECT_EQ(s, IkStatus::kConverged);
}

}  // namespace
}  // namespace opspace
