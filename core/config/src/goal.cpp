#include "opspace/config/goal.hpp"

#include <algorithm>
#include <cmath>

namespace opspace {

namespace {

// e(t) of e'' + 2 z w e' + w^2 e = 0, e(0) = 1, e'(0) = 0.
double pdError(double w, double z, double t) {
  if (std::abs(z - 1.0) < 1e-9) return (1.0 + w * t) * std::exp(-w * t);
  if (z > 1.0) {
    const double s = w * std::sqrt(z * z - 1.0);
    const double r1 = -z * w + s, r2 = -z * w - s;  // r1: the slow pole
    return (r2 * std::exp(r1 * t) - r1 * std::exp(r2 * t)) / (r2 - r1);
  }
  const double wd = w * std::sqrt(1.0 - z * z);
  return std::exp(-z * w * t) * (std::cos(wd * t) + z * w / wd * std::sin(wd * t));
}

// The crossing in [lo, hi], where |e(lo)| >= band > |e(hi)|.
double bisect(double w, double z, double band, double lo, double hi) {
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::abs(pdError(w, z, mid)) >= band ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace

double pdSettlingTime(double kp, double kv, double band) {
  if (!(kp > 0.0) || !(kv > 0.0)) return HUGE_VAL;
  const double w = std::sqrt(kp), z = kv / (2.0 * w);
  if (z >= 1.0 - 1e-9) {  // e decreases monotonically from 1 to 0
    double hi = 1.0 / w;
    while (pdError(w, z, hi) >= band) hi *= 2.0;
    return bisect(w, z, band, 0.0, hi);
  }
  // |e| <= exp(-z w t) / sqrt(1 - z^2): below the band after t_env. The last crossing lies
  // within half a period before it (|e| touches that envelope every half period).
  const double root = std::sqrt(1.0 - z * z), wd = w * root;
  const double t_env = std::log(1.0 / (band * root)) / (z * w);
  const double step = M_PI / wd / 200.0;
  double t = t_env;
  while (t > 0.0 && std::abs(pdError(w, z, t)) < band) t -= step;
  if (t <= 0.0) return 0.0;
  return bisect(w, z, band, t, t + step);
}

double goalSettleTime(const GoalConfig& goal, const TaskGains& g) {
  if (goal.settle_s) return *goal.settle_s;
  return std::max(pdSettlingTime(g.kp_pos, g.kv_pos), pdSettlingTime(g.kp_ori, g.kv_ori));
}

}  // namespace opspace
