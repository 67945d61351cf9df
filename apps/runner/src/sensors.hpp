// The controller's sensors: encoder angles (noise, quantisation) and a joint-speed estimate,
// either Gaussian noise on the true speed or differenced encoder angles through a first-order
// low-pass (imperfections.qd_estimator, docs/scenario-config.md).
#pragma once

#include <random>

#include "opspace/config/scenario.hpp"
#include "opspace/math/types.hpp"

namespace opspace {

class Sensors {
 public:
  /// dt: the control period (the sampling period of the difference and of the filter).
  Sensors(const Imperfections& im, unsigned long seed, double dt);

  /// Measures q (true q + N(0, q_noise), then rounded to q_quantum) and estimates q'.
  /// encoder_difference: r_k = (q_meas,k - q_meas,k-1) / dt (0 on the first read), then
  /// qd_k = qd_k-1 + alpha (r_k - qd_k-1), alpha = 1 - exp(-2 pi f_c dt).
  void read(const Vec6& q, const Vec6& qd, Vec6& q_meas, Vec6& qd_meas);

  /// Standard deviation of the speed estimate's noise (rad/s), the same on every joint:
  /// noise: qd_noise_std; encoder_difference, moving (quantisation errors independent from
  /// sample to sample, variance quantum^2 / 12, plus the q noise): the difference has variance
  /// (quantum^2 / 6 + 2 q_noise^2) / dt^2 and the low-pass passes alpha / (2 - alpha) of white
  /// noise's variance. An upper bound in practice (a uniformly moving joint's error is a
  /// sawtooth, mostly filtered out: 0.55 of it measured at 0.37 rad/s, test_sensors).
  double speedNoiseStd() const;

 private:
  Imperfections im_;
  double dt_;
  bool differencing_;
  double alpha_ = 1.0;
  bool first_ = true;
  Vec6 q_prev_ = Vec6::Zero(), qd_filt_ = Vec6::Zero();
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace opspace
