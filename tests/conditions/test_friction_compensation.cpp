// FrictionCompensator against its closed form, continuity, no negative friction at rest, and an
// arm at rest under 20 % over-compensation (with plant stiction and encoder-differenced speeds)
// that does not drift.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "alloc_check.hpp"
#include "opspace/config/robot_file.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/plant/plant.hpp"
#include "opspace/runner/friction_compensation.hpp"
#include "sensors.hpp"

namespace opspace {
namespace {

RobotDescription puma() {
  static const RobotDescription d =
      loadRobotDescription(OPSPACE_SOURCE_DIR "/robots/puma560/puma560.yaml");
  return d;
}

RobotDescription scaledFriction(double f) {
  RobotDescription d = puma();
  for (auto& j : d.joints) {
    j.viscous_Nms_per_rad *= f;
    j.coulomb_pos_Nm *= f;
    j.coulomb_neg_Nm *= f;
  }
  return d;
}

struct Fixture {
  Model model{puma()};
  Data data{model};
  Fixture() {
    computeAll(model, data, (Vec6() << 0.2, -0.6, 1.0, 0.3, 0.7, -0.2).finished(), Vec6::Zero());
  }
};

TEST(FrictionCompensation, ViscousPlusCoulombOutsideTheBand) {
  Fixture f;
  const FrictionCompensator c(f.model.description.joints, 0.01);
  const Vec6 qd = (Vec6() << 0.5, -0.3, 0.02, -0.011, 1.0, -2.0).finished();
  const Vec6 tau = (Vec6() << -50, 40, 3, -2, 1, 0).finished();  // any command: not used here
  const Vec6 out = c.torque(tau, f.data, qd);
  for (int i = 0; i < 6; ++i) {
    const JointDescription& j = f.model.description.joints[static_cast<std::size_t>(i)];
    const double coulomb = qd[i] > 0 ? j.coulomb_pos_Nm : -j.coulomb_neg_Nm;
    EXPECT_NEAR(out[i], j.viscous_Nms_per_rad * qd[i] + coulomb, 1e-12) << i;
  }
}

// At rest: the Coulomb term follows the commanded drive u = tau - g - b, clamped to |u| and to
// the level: never more than the drive, nothing when no drive is commanded.
TEST(FrictionCompensation, AtRestFollowsTheCommandedDriveAndNeverExceedsIt) {
  Fixture f;
  const FrictionCompensator c(f.model.description.joints, 0.01);
  const Vec6 g = f.data.g + f.data.b;
  EXPECT_EQ(c.torque(g, f.data, Vec6::Zero()), Vec6::Zero());
  for (double u : {-100.0, -0.5, -1e-3, 1e-3, 0.5, 100.0}) {
    const Vec6 out = c.torque(g + Vec6::Constant(u), f.data, Vec6::Zero());
    for (int i = 0; i < 6; ++i) {
      const JointDescription& j = f.model.description.joints[static_cast<std::size_t>(i)];
      const double expect = u >= 0 ? std::min(u, j.coulomb_pos_Nm) : std::max(u, -j.coulomb_neg_Nm);
      EXPECT_NEAR(out[i], expect, 1e-9) << i << " u " << u;
      EXPECT_LE(std::abs(out[i]), std::abs(u) + 1e-9);
      EXPECT_GE(out[i] * u, 0.0);
    }
  }
}

// Continuous in the measured speed through the band and through zero.
TEST(FrictionCompensation, ContinuousInSpeed) {
  Fixture f;
  const double band = 0.01;
  const FrictionCompensator c(f.model.description.joints, band);
  const Vec6 tau = f.data.g + f.data.b + Vec6::Constant(-0.3);
  double worst = 0.0;
  Vec6 prev = c.torque(tau, f.data, Vec6::Constant(-0.05));
  for (int k = 1; k <= 100000; ++k) {
    const Vec6 cur = c.torque(tau, f.data, Vec6::Constant(-0.05 + 1e-6 * k));
    worst = std::max(worst, (cur - prev).cwiseAbs().maxCoeff());
    prev = cur;
  }
  // Largest slope: Coulomb 27.2 N m over the band's smoothstep (1.5 / band) -> 4 N m per 1e-3
  // band; per 1e-6 rad/s step: < 27.2 * 1.5 * 1e-6 / 0.01 + viscous.
  EXPECT_LT(worst, 27.2 * 1.5 * 1e-6 / band + 1e-4);
}

TEST(FrictionCompensation, BandFromSpeedNoise) {
  EXPECT_DOUBLE_EQ(FrictionCompensator::bandFor(2e-3), 6e-3);
  EXPECT_DOUBLE_EQ(FrictionCompensator::bandFor(0.0), FrictionCompensator::kMinBand_rad_s);
}

TEST(FrictionCompensation, DoesNotAllocate) {
  Fixture f;
  const FrictionCompensator c(f.model.description.joints, 0.01);
  ASSERT_EQ(allocationCountingEnabled(), test::kCountsAllocations);
  Vec6 sum = Vec6::Zero();
  const auto before = allocationCount();
  for (int k = 0; k < 100; ++k)
    sum += c.torque(Vec6::Constant(k), f.data, Vec6::Constant(0.001 * k));
  EXPECT_EQ(allocationCount(), before);
  EXPECT_TRUE(sum.allFinite());
}

// The trap of over-compensation: a model with friction 20 % too high, at rest, holding its pose
// with gravity compensation and a joint PD (the task gains, kp 400, kv 40 1/s^2, 1/s, times A),
// speeds from differenced 1e-4 rad encoder counts through the 50 Hz low-pass, the plant with
// friction and stiction. With the compensation the arm must not move beyond 1e-3 rad (about
// 0.5 mm at the wrist centre, under the 1 mm floor) in 1 s, and with no drive commanded
// (gravity only) the same.
TEST(FrictionCompensation, ArmAtRestUnderOverCompensationDoesNotDrift) {
  const Model model(scaledFriction(1.2));
  Data data(model);
  Imperfections im;
  im.q_quantum_rad = 1e-4;
  im.q_noise_std_rad = 2e-5;
  im.qd_estimator = "encoder_difference";
  im.qd_filter_hz = 50.0;
  const double dt = 1e-3;
  for (bool pd : {true, false}) {
    sim::PlantOptions po;
    po.friction = po.stiction = true;
    sim::Plant plant(puma(), po);
    const Vec6 q0 = (Vec6() << 0.2, -0.6, 1.0, 0.3, 0.7, -0.2).finished();
    plant.setState(q0, Vec6::Zero());
    Sensors sensors(im, 3, dt);
    const FrictionCompensator c(model.description.joints,
                                FrictionCompensator::bandFor(sensors.speedNoiseStd()));
    double drift = 0.0;
    Vec6 q, qd;
    for (int k = 0; k < 1000; ++k) {  // 1 s: the plant at rest under stiction is slow to step
      sensors.read(plant.q(), plant.qd(), q, qd);
      computeAll(model, data, q, qd);
      Vec6 tau = data.g + data.b;
      if (pd) tau += data.A * (400.0 * (q0 - q) - 40.0 * qd);
      tau += c.torque(tau, data, qd);
      plant.step(tau);
      drift = std::max(drift, (plant.q() - q0).cwiseAbs().maxCoeff());
    }
    std::printf("  %s: max |q - q0| %.2e rad over 1 s (band %.3f rad/s)\n",
                pd ? "PD hold" : "gravity only", drift, c.band());
    EXPECT_LT(drift, 1e-3);
  }
}

}  // namespace
}  // namespace opspace
