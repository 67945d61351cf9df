// Closed-form PUMA IK (core/puma/src/puma_ik.cpp) against the model's forward kinematics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "alloc_check.hpp"
#include "opspace/math/so3.hpp"
#include "opspace/puma/puma_geometry.hpp"
#include "opspace/puma/puma_ik.hpp"
#include "puma_fixture.hpp"

namespace opspace {
namespace {

using test::puma;
using test::randomVec6;

const Model& model() {
  static const Model m(puma());
  return m;
}

Iso3 poseOf(const Vec6& q) {
  Data d(model());
  computeForwardKinematics(model(), d, q);
  return d.T_0c;
}

// max(position error (m), rotation error (rad)) of the FK of q against T.
double poseError(const Vec6& q, const Iso3& T) {
  const Iso3 F = poseOf(q);
  return std::max((F.translation() - T.translation()).norm(),
                  rotationLog(F.linear().transpose() * T.linear()).norm());
}

// Smallest |wrapToNearest(sol, q) - q|_inf over the solutions.
double distanceToSolutions(const PumaIkSolutions& s, const Vec6& q) {
  double best = 1e9;
  for (int i = 0; i < s.count; ++i)
    best = std::min(best,
                    (wrapToNearest(s.q[static_cast<std::size_t>(i)], q) - q).cwiseAbs().maxCoeff());
  return best;
}

// Every solution reproduces the pose; q is among them; returns the solution count.
int checkPose(const Vec6& q, const char* what, double tol_q = 1e-9) {
  const Iso3 T = poseOf(q);
  const PumaIkSolutions s = solvePumaIk(model(), T, q[3]);
  double worst = 0.0;
  for (int i = 0; i < s.count; ++i) worst = std::max(worst, poseError(s.q[std::size_t(i)], T));
  EXPECT_LT(worst, 1e-9) << what;
  EXPECT_LT(distanceToSolutions(s, q), tol_q) << what;
  std::printf("  %-22s %d solutions, worst FK error %.1e, |q - q_sol| %.1e\n", what, s.count, worst,
              distanceToSolutions(s, q));
  return s.count;
}

// The structure the PUMA layer assumes, entry by entry: the shipped PUMA meets it; each entry
// changed alone is named with the value found.
TEST(PumaGeometry, NamesTheFirstEntryAtFault) {
  EXPECT_EQ(pumaGeometryMismatch(model()), "");
  const struct {
    std::size_t joint;
    double JointDescription::*field;
    double value;
    const char* expect;
  } cases[] = {
      {1, &JointDescription::alpha_rad, 0.0,
       "joints[1].alpha_rad: expected -1.5707963267948966 (-90 deg), got 0"},
      {0, &JointDescription::a_m, 0.1, "joints[0].a_m: expected 0, got 0.1"},
      {1, &JointDescription::a_m, -0.2, "joints[1].a_m: expected 0, got -0.2"},
      {0, &JointDescription::d_m, 0.6, "joints[0].d_m: expected 0, got 0.6"},
      {4, &JointDescription::a_m, 0.05, "joints[4].a_m: expected 0, got 0.05"},
      {5, &JointDescription::a_m, 0.01, "joints[5].a_m: expected 0, got 0.01"},
      {4, &JointDescription::d_m, 0.1, "joints[4].d_m: expected 0, got 0.1"},
      {2, &JointDescription::a_m, 0.0, "joints[2].a_m: expected a nonzero upper arm a_2, got 0"},
  };
  for (const auto& c : cases) {
    RobotDescription d = test::puma();
    d.joints[c.joint].*c.field = c.value;
    EXPECT_EQ(pumaGeometryMismatch(Model(d)), c.expect);
    EXPECT_FALSE(pumaIkApplies(Model(d))) << c.expect;
  }
  // d_6 would move the control point (the origin of {6}) off the wrist centre.
  RobotDescription tool = test::puma();
  tool.joints[5].d_m = 0.1;
  EXPECT_EQ(pumaGeometryMismatch(Model(tool)), "joints[5].d_m: expected 0, got 0.1");
}

TEST(PumaIk, ApplicableToTheShippedModelAndFkMatchesModel) {
  ASSERT_TRUE(pumaIkApplies(model()));
  std::mt19937 rng(5);
  for (int k = 0; k < 20; ++k) {
    const Vec6 q = randomVec6(rng, M_PI);
    EXPECT_TRUE(pumaControlPointPose(model(), q).matrix().isApprox(poseOf(q).matrix(), 1e-12));
  }
}

TEST(PumaIk, RoundTripAt200RandomPoses) {
  std::mt19937 rng(11);
  double worst_fk = 0.0, worst_q = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Vec6 q = randomVec6(rng, M_PI);
    const Iso3 T = poseOf(q);
    const PumaIkSolutions s = solvePumaIk(model(), T, q[3]);
    ASSERT_EQ(s.count, 8) << "pose " << k;
    unsigned branches = 0;
    for (int i = 0; i < s.count; ++i) {
      const Vec6& qi = s.q[static_cast<std::size_t>(i)];
      worst_fk = std::max(worst_fk, poseError(qi, T));
      branches |= 1u << s.branch[static_cast<std::size_t>(i)];
      // The branch bits are the signs of the eq. 6 measures of the solution.
      const SingularityMeasures m = computeSingularityMeasures(model(), qi);
      const unsigned expect = (m.head_m < 0 ? kIkHeadNegative : 0u) |
                              (m.elbow_m < 0 ? kIkElbowNegative : 0u) |
                              (m.wrist < 0 ? kIkWristNegative : 0u);
      EXPECT_EQ(s.branch[static_cast<std::size_t>(i)], expect);
    }
    EXPECT_EQ(branches, 0xFFu) << "all eight sign combinations, pose " << k;
    worst_q = std::max(worst_q, distanceToSolutions(s, q));
    // Nearest to the generating q (shifted by 2 pi on some joints) is q itself, shifted.
    Vec6 shift = Vec6::Zero();
    shift[0] = 2 * M_PI;
    shift[3] = -4 * M_PI;
    Vec6 q_near;
    ASSERT_TRUE(solvePumaIkNearest(model(), T, q + shift, Vec6::Ones(), q_near));
    EXPECT_LT((q_near - (q + shift)).cwiseAbs().maxCoeff(), 1e-8);
  }
  EXPECT_LT(worst_fk, 1e-9);
  EXPECT_LT(worst_q, 1e-9);
  std::printf("  200 poses: worst FK error %.2e, worst |q - nearest solution| %.2e rad\n", worst_fk,
              worst_q);
}

// solvePumaIkNearest verifies the candidates in order of distance and stops at the first that
// reproduces the pose: the same result, to the bit, as nearestPumaIk over all of solvePumaIk's
// solutions, at random poses, weights and references, and at the locks where branches coincide.
TEST(PumaIk, NearestIsTheNearestOfAllSolutionsToTheBit) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> w(0.0, 3.0);
  for (int k = 0; k < 400; ++k) {
    Vec6 q = randomVec6(rng, M_PI);
    if (k % 4 == 1) q[4] = 0.0;  // wrist lock
    if (k % 4 == 2) q[2] = std::atan2(pumaLengths(model()).d4, pumaLengths(model()).a3);  // elbow
    const Iso3 T = poseOf(q);
    const Vec6 ref = q + randomVec6(rng, k % 2 ? 0.3 : 3.0);
    Vec6 weights;
    for (int i = 0; i < 6; ++i) weights[i] = w(rng);
    const PumaIkSolutions all = solvePumaIk(model(), T, ref[3]);
    const int best = nearestPumaIk(all, ref, weights);
    Vec6 out = Vec6::Constant(7.0);
    ASSERT_EQ(solvePumaIkNearest(model(), T, ref, weights, out), best >= 0) << "pose " << k;
    if (best >= 0) {
      EXPECT_EQ(out, wrapToNearest(all.q[static_cast<std::size_t>(best)], ref)) << "pose " << k;
    }
  }
}

TEST(PumaIk, NamedPoses) {
  for (const char* name : {"qz", "qr", "qstretch"}) checkPose(puma().pose(name), name);
}

TEST(PumaIk, SingularPoses) {
  const double a2 = pumaLengths(model()).a2, a3 = pumaLengths(model()).a3,
               d4 = pumaLengths(model()).d4;
  const double q3_elbow = std::atan2(d4, a3);  // elbow_m = d4 C3 - a3 S3 = 0
  // Head lock: k1 C2 + k2 S2 = 0 with k1 = a2 + a3 C3 + d4 S3, k2 = d4 C3 - a3 S3.
  auto headQ2 = [&](double q3) {
    return std::atan2(-(a2 + a3 * std::cos(q3) + d4 * std::sin(q3)),
                      d4 * std::cos(q3) - a3 * std::sin(q3));
  };
  Vec6 head, elbow, wrist, wrist_pi, all;
  head << 0.3, headQ2(0.8), 0.8, 0.4, 0.9, -0.2;
  elbow << -0.5, 0.6, q3_elbow, 0.7, -0.8, 0.3;
  wrist << 0.2, -0.4, 1.1, 0.5, 0.0, -0.7;
  wrist_pi << 0.2, -0.4, 1.1, 0.5, M_PI, -0.7;
  all << 1.0, headQ2(q3_elbow), q3_elbow, -0.6, 0.0, 0.4;
  ASSERT_NEAR(computeSingularityMeasures(model(), head).head_m, 0.0, 1e-15);
  const SingularityMeasures at_all = computeSingularityMeasures(model(), all);
  ASSERT_NEAR(at_all.head_m, 0.0, 1e-15);
  ASSERT_NEAR(at_all.elbow_m, 0.0, 1e-15);
  // Coincident branches are returned once: head lock 2 x 2, elbow 2 x 2, a locked wrist gives
  // one wrist solution on its own arm branch, all three locks one solution.
  EXPECT_EQ(checkPose(head, "head lock"), 4);
  EXPECT_EQ(checkPose(elbow, "elbow lock"), 4);
  EXPECT_EQ(checkPose(wrist, "wrist lock q5 = 0"), 7);
  EXPECT_EQ(checkPose(wrist_pi, "wrist lock q5 = pi"), 7);
  EXPECT_EQ(checkPose(all, "head + elbow + wrist"), 1);
  // Near (not at) the wrist lock the eight solutions are all still there and exact.
  Vec6 near_wrist = wrist;
  near_wrist[4] = 1e-6;
  EXPECT_EQ(checkPose(near_wrist, "q5 = 1e-6", 1e-8), 8);
  // Below wrist_eps = 1e-10 the wrist counts as locked: q4 kept, one wrist solution.
  near_wrist[4] = 1e-11;
  EXPECT_EQ(checkPose(near_wrist, "q5 = 1e-11 (locked)"), 7);
}

TEST(PumaIk, LockedWristKeepsReferenceQ4) {
  const Vec6 q = puma().pose("qr");
  const Iso3 T = poseOf(q);
  Vec6 ref = q;
  ref[3] = 1.2;
  Vec6 out;
  ASSERT_TRUE(solvePumaIkNearest(model(), T, ref, Vec6::Ones(), out));
  EXPECT_DOUBLE_EQ(out[3], 1.2);
  EXPECT_NEAR(out[5], q[3] + q[5] - 1.2, 1e-12);  // at q5 = 0 only q4 + q6 is fixed
  EXPECT_LT(poseError(out, T), 1e-12);
}

TEST(PumaIk, UnreachablePosesHaveNoSolution) {
  Iso3 far = Iso3::Identity();
  far.translation() = Vec3(1.5, 0.0, 0.3);  // beyond a2 + |(a3, d4)| of the shoulder
  Iso3 axis = Iso3::Identity();
  axis.translation() = Vec3(0.0, 0.05, 0.4);  // inside the |d2 + d3| = 0.1501 m cylinder
  EXPECT_EQ(solvePumaIk(model(), far).count, 0);
  EXPECT_EQ(solvePumaIk(model(), axis).count, 0);
  Vec6 out = Vec6::Constant(7.0);
  EXPECT_FALSE(solvePumaIkNearest(model(), far, Vec6::Zero(), Vec6::Ones(), out));
  EXPECT_EQ(out, Vec6::Constant(7.0));
}

TEST(PumaIk, DoesNotAllocate) {
  ASSERT_EQ(allocationCountingEnabled(), test::kCountsAllocations);
  const Iso3 T = poseOf(puma().pose("qstretch") + Vec6::Constant(0.1));
  Vec6 out;
  const auto before = allocationCount();
  for (int k = 0; k < 100; ++k) {
    const PumaIkSolutions s = solvePumaIk(model(), T);
    solvePumaIkNearest(model(), T, s.q[0], Vec6::Ones(), out);
  }
  EXPECT_EQ(allocationCount(), before);
}

}  // namespace
}  // namespace opspace
