// potential_util: smooth ramps, the escape drives and the joint-limit profile.
#include <gtest/gtest.h>

#include <cmath>

#include "opspace/error.hpp"
#include "opspace/potential_util.hpp"

namespace opspace {
namespace {

TEST(PotentialUtil, SmoothStepIsC1AndClamped) {
  EXPECT_EQ(smoothStep(-1.0, 0.0, 1.0), 0.0);
  EXPECT_EQ(smoothStep(2.0, 0.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(smoothStep(0.5, 0.0, 1.0), 0.5);
  const double h = 1e-7;  // one-sided slopes vanish at both ends
  EXPECT_LT(smoothStep(h, 0.0, 1.0) / h, 1e-6);
  EXPECT_LT((1.0 - smoothStep(1.0 - h, 0.0, 1.0)) / h, 1e-6);
  EXPECT_DOUBLE_EQ(rampedSign(-2.0, 0.1, 1.0), -1.0);
  EXPECT_EQ(rampedSign(0.05, 0.1, 1.0), 0.0);
}

TEST(PotentialUtil, ActivationSources) {
  EXPECT_EQ(activationSourceFromString("max"), ActivationSource::kMax);
  EXPECT_THROW(activationSourceFromString("min"), ConfigError);
  EXPECT_EQ(singularActivation(ActivationSource::kMeasure, 0.7, 0.2), 0.2);
  EXPECT_EQ(singularActivation(ActivationSource::kWeight, 0.7, 0.2), 0.7);
  EXPECT_EQ(singularActivation(ActivationSource::kMax, 0.1, 0.2), 0.2);
}

// drive = cos(phi) (beta cos(phi) - sin(phi)) for a full need in the (d, d_q) plane.
TEST(PotentialUtil, TypeTwoDriveIsGradientDescentPlusTieBreak) {
  const Vec3 d = Vec3::UnitX(), dq = Vec3::UnitY();
  const double beta = 0.2;
  for (double phi = -3.0; phi <= 3.0; phi += 0.01) {
    const Vec3 n = 2.0 * (std::cos(phi) * d + std::sin(phi) * dq) + 0.7 * Vec3::UnitZ();
    const double c = std::cos(phi), s = std::sin(phi);
    const double expect = std::abs(2.0 * c) >= 0.5 ? c * (beta * c - s) : 0.0;
    if (std::abs(2.0 * c) >= 0.5 || std::abs(2.0 * c) <= 0.05) {
      EXPECT_NEAR(typeTwoEscapeDrive(n, d, dq, 0.05, 0.5, beta), expect, 1e-12) << phi;
    }
  }
  EXPECT_DOUBLE_EQ(typeTwoEscapeDrive(Vec3(1, 0, 0), d, dq, 0.05, 0.5, beta), beta);
}

TEST(PotentialUtil, ElbowDriveAndJointLimitProfile) {
  EXPECT_DOUBLE_EQ(elbowEscapeDrive(-1.0, 0.0, 1.0, 0.2), 0.2);   // inward at the stretch
  EXPECT_DOUBLE_EQ(elbowEscapeDrive(1.0, 0.0, 1.0, 0.2), 0.0);    // outward at the stretch
  EXPECT_DOUBLE_EQ(elbowEscapeDrive(1.0, 0.0, -1.0, 0.2), 0.2);   // outward at the fold
  EXPECT_DOUBLE_EQ(elbowEscapeDrive(1.0, 0.1, 1.0, 0.2), -0.1);   // unbend
  EXPECT_EQ(jointLimitProfile(-0.5), 0.0);
  EXPECT_DOUBLE_EQ(jointLimitProfile(0.5), 0.25);
  EXPECT_DOUBLE_EQ(jointLimitProfile(1.0), 1.0);
  EXPECT_DOUBLE_EQ(jointLimitProfile(3.0), 5.0);
}

}  // namespace
}  // namespace opspace
