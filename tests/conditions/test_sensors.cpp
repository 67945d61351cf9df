// The speed estimators: encoder_difference tracks a constant speed with the first-order lag of
// its filter (time constant 1 / (2 pi f_c)), and its noise on a moving joint matches
// speedNoiseStd; noise keeps today's stream.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sensors.hpp"

namespace opspace {
namespace {

Imperfections encoder(double quantum, double hz) {
  Imperfections im;
  im.q_quantum_rad = quantum;
  im.qd_estimator = "encoder_difference";
  im.qd_filter_hz = hz;
  return im;
}

// No quantum: a speed step from 0 to 1 rad/s reaches 1 - 1/e after tau = 1 / (2 pi f_c) (within
// a sample; the difference itself lags half a sample), and the exact value at the end.
TEST(Sensors, EncoderDifferenceHasTheFilterTimeConstant) {
  const double dt = 1e-3, hz = 50.0, tau = 1.0 / (2.0 * M_PI * hz);
  Sensors s(encoder(0.0, hz), 1, dt);
  Vec6 q = Vec6::Zero(), qm, qdm;
  s.read(q, Vec6::Zero(), qm, qdm);
  int k63 = -1;
  for (int k = 1; k <= 200; ++k) {
    q += Vec6::Constant(dt);  // 1 rad/s from the first sample on
    s.read(q, Vec6::Constant(1.0), qm, qdm);
    if (k63 < 0 && qdm[0] >= 1.0 - std::exp(-1.0)) k63 = k;
  }
  std::printf("  63 %% after %d samples (tau %.2f ms)\n", k63, 1e3 * tau);
  EXPECT_NEAR(k63 * dt, tau, 1.5 * dt);
  EXPECT_NEAR(qdm[0], 1.0, 1e-9);
}

// Quantised at 1e-4 rad, a joint at 0.37 rad/s (not a multiple of the count rate): the mean is
// the speed, and speedNoiseStd (independent errors) bounds the estimate's standard deviation from
// above: a uniformly moving joint's quantisation error is a sawtooth, whose difference is
// periodic and mostly above the filter's cutoff (measured 0.55 of the bound).
TEST(Sensors, EncoderDifferenceNoiseMatchesItsStatedStd) {
  const double dt = 1e-3, v = 0.37;
  Sensors s(encoder(1e-4, 50.0), 1, dt);
  Vec6 qm, qdm;
  double sum = 0.0, sum2 = 0.0;
  const int n = 20000;
  for (int k = 0; k < n + 500; ++k) {
    s.read(Vec6::Constant(0.1 + v * k * dt), Vec6::Constant(v), qm, qdm);
    if (k < 500) continue;
    sum += qdm[0];
    sum2 += qdm[0] * qdm[0];
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  std::printf("  mean %.5f rad/s, std %.4f rad/s, stated %.4f rad/s\n", mean, sd,
              s.speedNoiseStd());
  EXPECT_NEAR(mean, v, 1e-3);
  EXPECT_LT(sd, s.speedNoiseStd());
  EXPECT_GT(sd, 0.25 * s.speedNoiseStd());
}

TEST(Sensors, NoiseEstimatorIsTheTrueSpeedPlusNoise) {
  Imperfections im;
  im.qd_noise_std_rad_s = 0.0;
  Sensors s(im, 1, 1e-3);
  Vec6 qm, qdm;
  const Vec6 qd = Vec6::LinSpaced(-1.0, 1.0);
  s.read(Vec6::Zero(), qd, qm, qdm);
  EXPECT_EQ(qdm, qd);
  im.qd_noise_std_rad_s = 2e-3;
  EXPECT_EQ(Sensors(im, 1, 1e-3).speedNoiseStd(), 2e-3);
}

}  // namespace
}  // namespace opspace
