// Task-space trajectories: straight lines and slerp with quintic timing, and the restart of the
// paper's Section 8 (a quintic from the current pose, twist and acceleration to the rest of the
// path).
#include "opspace/math/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace opspace {

namespace {

Mat3 skew(const Vec3& w) {
  Mat3 k;
  k << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return k;
}

// Quintic rest-to-rest time scaling s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 and its first two
// derivatives with respect to tau.
struct Scaling {
  double s, ds, dds;
};

Scaling restToRest(double tau) {
  const double t2 = tau * tau, t3 = t2 * tau;
  return {t3 * (10.0 - 15.0 * tau + 6.0 * t2), 30.0 * t2 * (1.0 - 2.0 * tau + t2),
          60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2)};
}

// Quintic Hermite basis of the initial velocity: g(0) = 0, g'(0) = 1, g''(0) = 0 and
// g(1) = g'(1) = g''(1) = 0: g(tau) = tau - 6 tau^3 + 8 tau^4 - 3 tau^5.
Scaling initialVelocity(double tau) {
  const double t2 = tau * tau, t3 = t2 * tau;
  return {tau - 6.0 * t3 + 8.0 * t3 * tau - 3.0 * t3 * t2,
          1.0 - 18.0 * t2 + 32.0 * t3 - 15.0 * t3 * tau, -36.0 * tau + 96.0 * t2 - 60.0 * t3};
}

// Quintic Hermite basis of the initial acceleration: h(0) = h'(0) = 0, h''(0) = 1 and
// h(1) = h'(1) = h''(1) = 0: h(tau) = tau^2 (1 - tau)^3 / 2.
Scaling initialAcceleration(double tau) {
  const double u = 1.0 - tau, u2 = u * u;
  return {0.5 * tau * tau * u2 * u, tau * u2 * (1.0 - 2.5 * tau),
          u * (1.0 - 8.0 * tau + 10.0 * tau * tau)};
}

// Coefficients of the left Jacobian of SO(3), J_l(theta) = I + A K + B K^2 (K = [theta]x,
// a = |theta|), A = (1 - cos a) / a^2, B = (a - sin a) / a^3, and A'(a) / a, B'(a) / a.
struct JlCoefficients {
  double A, B, dA_over_a, dB_over_a;
};

JlCoefficients leftJacobianCoefficients(double a) {
  if (a < 0.2) {
    // Taylor series A = sum (-1)^k a^2k / (2k+2)!, B = sum (-1)^k a^2k / (2k+3)! and their
    // derivatives over a; the first omitted terms are below 1e-19. (The closed forms lose up
    // to 1e-8 to cancellation at a = 1e-2.)
    const double a2 = a * a;
    JlCoefficients c{0.0, 0.0, 0.0, 0.0};
    double p = 1.0, p_prev = 0.0;           // a^2k, a^(2k-2)
    double sign = 1.0, fA = 2.0, fB = 6.0;  // (-1)^k, (2k+2)!, (2k+3)!
    for (int k = 0; k <= 6; ++k) {
      c.A += sign * p / fA;
      c.B += sign * p / fB;
      c.dA_over_a += sign * 2.0 * k * p_prev / fA;  // d/da (a^2k) / a = 2k a^(2k-2)
      c.dB_over_a += sign * 2.0 * k * p_prev / fB;
      p_prev = p;
      p *= a2;
      sign = -sign;
      fA *= (2.0 * k + 3.0) * (2.0 * k + 4.0);
      fB *= (2.0 * k + 4.0) * (2.0 * k + 5.0);
    }
    return c;
  }
  const double s = std::sin(a), a2 = a * a, a3 = a2 * a, a4 = a3 * a;
  const double one_minus_c = 2.0 * std::sin(0.5 * a) * std::sin(0.5 * a);
  const double A = one_minus_c / a2, B = (a - s) / a3;
  const double dA = (a * s - 2.0 * one_minus_c) / a3;  // d/da of (1 - cos a) / a^2
  const double dB = one_minus_c / a3 - 3.0 * (a - s) / a4;
  return {A, B, dA / a, dB / a};
}

}  // namespace

Vec3 rotationLog(const Mat3& R) {
  // v = vee(R - R^T) / 2 = sin(a) n; cos(a) = (tr R - 1) / 2.
  const Vec3 v(0.5 * (R(2, 1) - R(1, 2)), 0.5 * (R(0, 2) - R(2, 0)), 0.5 * (R(1, 0) - R(0, 1)));
  const double c = std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0);
  const double s = v.norm();
  const double a = std::atan2(s, c);
  if (c >= 0.0) {
    // a in [0, pi/2]: the axis from the antisymmetric part is accurate.
    if (s < 1e-4) return v * (1.0 + s * s / 6.0);  // a / sin a, error below 1e-17
    return v * (a / s);
  }
  // a in (pi/2, pi]: sin a may vanish, take the axis from the symmetric part
  // (R + R^T) / 2 = c I + (1 - c) n n^T, the column of the largest diagonal entry.
  const Mat3 S = 0.5 * (R + R.transpose());
  int i = 0;
  S.diagonal().maxCoeff(&i);
  const double one_minus_c = 1.0 - c;
  const double ni = std::sqrt(std::max(0.0, (S(i, i) - c) / one_minus_c));
  Vec3 n = S.col(i) / (one_minus_c * ni);
  n[i] = ni;
  n.normalize();
  if (n.dot(v) < 0.0) n = -n;  // sin a >= 0: n along v
  return a * n;
}

Mat3 rotationExp(const Vec3& w) {
  const double a = w.norm();
  double A, B;  // R = I + A K + B K^2, A = sin a / a, B = (1 - cos a) / a^2
  if (a < 1e-4) {
    const double a2 = a * a;
    A = 1.0 - a2 / 6.0;
    B = 0.5 - a2 / 24.0;
  } else {
    const double h = std::sin(0.5 * a);
    A = std::sin(a) / a;
    B = 2.0 * h * h / (a * a);
  }
  const Mat3 K = skew(w);
  return Mat3::Identity() + A * K + B * (K * K);
}

Trajectory::Trajectory(const Iso3& start, const std::vector<Waypoint>& waypoints, double t0)
    : start_(start), t0_(t0) {
  if (!std::isfinite(t0)) throw std::invalid_argument("Trajectory: start time is not finite");
  segments_.reserve(waypoints.size());
  double t = t0;
  Iso3 from = start;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const double d = waypoints[i].duration_s;
    if (!(d > 0.0) || !std::isfinite(d))
      throw std::invalid_argument("Trajectory: waypoint " + std::to_string(i) +
                                  " duration_s must be positive and finite, got " +
                                  std::to_string(d));
    Segment seg;
    seg.t0 = t;
    t += d;
    seg.t1 = t;
    seg.from = from;
    seg.to = waypoints[i].pose;
    segments_.push_back(seg);
    from = waypoints[i].pose;
  }
}

double Trajectory::startTime() const {
  return t0_;
}

double Trajectory::endTime() const {
  return segments_.empty() ? t0_ : segments_.back().t1;
}

const Iso3& Trajectory::goal() const {
  return segments_.empty() ? start_ : segments_.back().to;
}

TaskTarget Trajectory::evaluate(double t) const {
  TaskTarget out;
  if (segments_.empty() || t < t0_) {
    out.pose = start_;
    return out;
  }
  if (t >= segments_.back().t1) {
    out.pose = segments_.back().to;
    return out;
  }
  // First segment with t1 > t; segments are contiguous, so seg.t0 <= t < seg.t1.
  std::size_t lo = 0, hi = segments_.size() - 1;
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (segments_[mid].t1 > t)
      hi = mid;
    else
      lo = mid + 1;
  }
  const Segment& seg = segments_[lo];
  const double T = seg.t1 - seg.t0;
  const double tau = std::clamp((t - seg.t0) / T, 0.0, 1.0);
  const Scaling q = restToRest(tau);

  const Mat3& R0 = seg.from.linear();
  const Vec3 dp = seg.to.translation() - seg.from.translation();
  const Vec3 theta_end = rotationLog(R0.transpose() * seg.to.linear());

  out.pose = Iso3::Identity();
  if (seg.v0.isZero(0.0) && seg.a0.isZero(0.0)) {
    // Straight line and slerp: w = R0 theta_end s' (J_l(s theta_end) theta_end = theta_end).
    out.pose.translation() = seg.from.translation() + q.s * dp;
    out.pose.linear() = R0 * rotationExp(q.s * theta_end);
    out.twist.head<3>() = (q.ds / T) * dp;
    out.twist.tail<3>() = (q.ds / T) * (R0 * theta_end);
    out.accel.head<3>() = (q.dds / (T * T)) * dp;
    out.accel.tail<3>() = (q.dds / (T * T)) * (R0 * theta_end);
    return out;
  }

  // Restart segment: quintics in position and in theta (R = R0 exp(theta)), starting with the
  // velocities v0, R0^T w0 and accelerations a0, R0^T w0' (at theta = 0, w = R0 theta' and
  // w' = R0 theta''), ending at rest on seg.to.
  const Scaling g = initialVelocity(tau), h = initialAcceleration(tau);
  const Vec3 v0 = seg.v0.head<3>(), a0 = seg.a0.head<3>();
  const Vec3 wl0 = R0.transpose() * seg.v0.tail<3>();
  const Vec3 al0 = R0.transpose() * seg.a0.tail<3>();
  const double T2 = T * T;
  out.pose.translation() = seg.from.translation() + q.s * dp + (T * g.s) * v0 + (T2 * h.s) * a0;
  out.twist.head<3>() = (q.ds / T) * dp + g.ds * v0 + (T * h.ds) * a0;
  out.accel.head<3>() = (q.dds / T2) * dp + (g.dds / T) * v0 + h.dds * a0;

  const Vec3 th = q.s * theta_end + (T * g.s) * wl0 + (T2 * h.s) * al0;
  const Vec3 thd = (q.ds / T) * theta_end + g.ds * wl0 + (T * h.ds) * al0;
  const Vec3 thdd = (q.dds / T2) * theta_end + (g.dds / T) * wl0 + h.dds * al0;
  out.pose.linear() = R0 * rotationExp(th);
  // w (in R0's frame) = J_l(th) th', J_l = I + A K + B K^2; its derivative
  // J_l th'' + (A'/a)(th.th') th x th' + (B'/a)(th.th') th x (th x th') + B th' x (th x th').
  const JlCoefficients jl = leftJacobianCoefficients(th.norm());
  const Vec3 th_x_thd = th.cross(thd);
  const Vec3 w_local = thd + jl.A * th_x_thd + jl.B * th.cross(th_x_thd);
  const Vec3 th_x_thdd = th.cross(thdd);
  const double dot = th.dot(thd);
  const Vec3 wd_local = thdd + jl.A * th_x_thdd + jl.B * th.cross(th_x_thdd) +
                        (jl.dA_over_a * dot) * th_x_thd +
                        (jl.dB_over_a * dot) * th.cross(th_x_thd) + jl.B * thd.cross(th_x_thd);
  out.twist.tail<3>() = R0 * w_local;
  out.accel.tail<3>() = R0 * wd_local;
  return out;
}

Trajectory Trajectory::restartedFrom(double t, const Iso3& pose, const Vec6& twist,
                                     const Vec6& accel, double min_duration_s) const {
  const double min_d = std::max(0.0, min_duration_s);
  Trajectory r;
  r.start_ = pose;
  r.t0_ = t;
  // First segment still running at t (t1 > t); before the start, the first one.
  std::size_t k = 0;
  while (k < segments_.size() && segments_[k].t1 <= t) ++k;

  Segment first;
  first.t0 = t;
  first.from = pose;
  first.v0 = twist;
  first.a0 = accel;
  if (k == segments_.size()) {
    // Past the end: to the goal over min_duration_s.
    first.t1 = t + min_d;
    first.to = goal();
    if (!(first.t1 > first.t0)) {  // zero length: a step to the goal
      first.v0.setZero();
      first.a0.setZero();
    }
    r.segments_.push_back(first);
    return r;
  }
  first.t1 = std::max(segments_[k].t1, t + min_d);
  first.to = segments_[k].to;
  const double delay = first.t1 - segments_[k].t1;
  r.segments_.reserve(segments_.size() - k);
  r.segments_.push_back(first);
  for (std::size_t i = k + 1; i < segments_.size(); ++i) {
    Segment seg = segments_[i];
    seg.t0 += delay;
    seg.t1 += delay;
    r.segments_.push_back(seg);
  }
  return r;
}

}  // namespace opspace
