#include "sensors.hpp"

#include <cmath>

namespace opspace {

Sensors::Sensors(const Imperfections& im, unsigned long seed, double dt)
    : im_(im),
      dt_(dt),
      differencing_(im.qd_estimator == "encoder_difference"),
      rng_(seed * 0xD1B54A32D192ED03ull + 0x73656e73ull) {
  if (differencing_) alpha_ = 1.0 - std::exp(-2.0 * M_PI * im.qd_filter_hz * dt);
}

void Sensors::read(const Vec6& q, const Vec6& qd, Vec6& q_meas, Vec6& qd_meas) {
  for (int i = 0; i < 6; ++i) {
    double qi = q[i];
    if (im_.q_noise_std_rad > 0) qi += im_.q_noise_std_rad * normal_(rng_);
    if (im_.q_quantum_rad > 0) qi = im_.q_quantum_rad * std::round(qi / im_.q_quantum_rad);
    q_meas[i] = qi;
    // The draw order of the noise estimator is kept (q noise, then q' noise, per joint).
    if (!differencing_)
      qd_meas[i] =
          qd[i] + (im_.qd_noise_std_rad_s > 0 ? im_.qd_noise_std_rad_s * normal_(rng_) : 0.0);
  }
  if (!differencing_) return;
  const Vec6 raw = first_ ? Vec6::Zero() : Vec6((q_meas - q_prev_) / dt_);
  qd_filt_ += alpha_ * (raw - qd_filt_);
  q_prev_ = q_meas;
  first_ = false;
  qd_meas = qd_filt_;
}

double Sensors::speedNoiseStd() const {
  if (!differencing_) return im_.qd_noise_std_rad_s;
  const double dq = im_.q_quantum_rad, nq = im_.q_noise_std_rad;
  const double raw = std::sqrt(dq * dq / 6.0 + 2.0 * nq * nq) / dt_;
  return raw * std::sqrt(alpha_ / (2.0 - alpha_));
}

}  // namespace opspace
