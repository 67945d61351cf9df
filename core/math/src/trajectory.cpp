// Task-space trajectories: straight lines and slerp with quintic timing, and the restart of the
// paper's Section 8 (a quintic from the current pose, twist and acceleration to the rest of the
// path).
#include "opspace/math/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "opspace/math/so3.hpp"

namespace opspace {

namespace {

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

}  // namespace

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
