// Trajectories against independent truth: finite differences of the pose and twist, Eigen's
// AngleAxisd and quaternion slerp, the straight line, and the paper's Section 8 restart.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "opspace/math/alloc_counter.hpp"
#include "opspace/math/so3.hpp"
#include "opspace/math/trajectory.hpp"

namespace opspace {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

Vec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 v(n(rng), n(rng), n(rng));
  return v.normalized();
}

Mat3 angleAxis(double angle, const Vec3& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

Iso3 makePose(const Vec3& p, const Mat3& R) {
  Iso3 T = Iso3::Identity();
  T.translation() = p;
  T.linear() = R;
  return T;
}

// Angle of R_a R_b^T (rad), from the quaternion (independent of rotationLog).
double angleBetween(const Mat3& Ra, const Mat3& Rb) {
  return Eigen::AngleAxisd(Ra * Rb.transpose()).angle();
}

// Central differences: v = (p(t+h) - p(t-h)) / 2h, w = log(R(t+h) R(t-h)^T) / 2h (in {0}).
Vec6 fdTwist(const Trajectory& tr, double t, double h) {
  const TaskTarget a = tr.evaluate(t + h), b = tr.evaluate(t - h);
  Vec6 tw;
  tw.head<3>() = (a.pose.translation() - b.pose.translation()) / (2.0 * h);
  const Eigen::AngleAxisd aa(a.pose.linear() * b.pose.linear().transpose());
  tw.tail<3>() = aa.angle() * aa.axis() / (2.0 * h);
  return tw;
}

Vec6 fdAccel(const Trajectory& tr, double t, double h) {
  return (tr.evaluate(t + h).twist - tr.evaluate(t - h).twist) / (2.0 * h);
}

// Quintic time scaling, written independently of the implementation.
double quintic(double tau) {
  return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
}

// Start and three waypoints with rotations of 170, 120 and 90 deg between consecutive poses.
struct Fixture {
  Iso3 start;
  std::vector<Waypoint> wps;
  Trajectory traj;
};

Fixture bigRotationTrajectory(double t0 = 0.5) {
  Fixture f;
  f.start = makePose(Vec3(0.4, 0.1, 0.3), angleAxis(0.3, Vec3(1.0, 0.0, 1.0)));
  const Mat3 R1 = f.start.linear() * angleAxis(170.0 * kDeg, Vec3(0.3, -1.0, 0.5));
  const Mat3 R2 = R1 * angleAxis(120.0 * kDeg, Vec3(-1.0, 0.2, 0.4));
  const Mat3 R3 = R2 * angleAxis(90.0 * kDeg, Vec3(0.0, 0.0, 1.0));
  f.wps = {{makePose(Vec3(0.2, 0.5, 0.6), R1), 1.5},
           {makePose(Vec3(-0.3, 0.4, 0.2), R2), 0.8},
           {makePose(Vec3(-0.1, -0.5, 0.7), R3), 2.0}};
  f.traj = Trajectory(f.start, f.wps, t0);
  return f;
}

// ---------------------------------------------------------------------------------------------
// Rotation log / exp.

TEST(Rotation, ExpMatchesEigenAngleAxis) {
  std::mt19937 rng(11);
  const std::vector<double> angles = {0.0, 1e-12, 1e-9,       1e-6,       1e-4, 1e-3, 0.1, 1.0,
                                      2.0, 3.0,   kPi - 1e-6, kPi - 1e-9, kPi,  4.0,  7.0};
  for (double a : angles) {
    for (int k = 0; k < 10; ++k) {
      const Vec3 n = randomUnit(rng);
      const Mat3 R = rotationExp(a * n);
      EXPECT_LT((R - angleAxis(a, n)).norm(), 1e-13) << "angle " << a;
      EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), 1e-13);
      EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    }
  }
}

TEST(Rotation, LogExpRoundTripIncludingNearZeroAndNearPi) {
  std::mt19937 rng(12);
  const std::vector<double> angles = {0.0, 1e-12, 1e-9, 1e-6,       1e-4,       1e-2,
                                      0.5, 1.5,   2.5,  kPi - 1e-3, kPi - 1e-6, kPi - 1e-9};
  for (double a : angles) {
    for (int k = 0; k < 20; ++k) {
      const Vec3 w = a * randomUnit(rng);
      // The matrix comes from Eigen (independent of rotationExp).
      const Vec3 back = rotationLog(angleAxis(a, a > 0.0 ? w : Vec3::UnitX()));
      // Relative 1e-12, also for tiny angles (R's off-diagonal entries carry that precision).
      EXPECT_LE((back - w).norm(), 1e-12 * a)
          << "angle " << a << " back " << back.transpose() << " w " << w.transpose();
      EXPECT_LE((rotationLog(rotationExp(w)) - w).norm(), 1e-12 * a) << "angle " << a;
    }
  }
}

TEST(Rotation, LogAtPiGivesAxisUpToSign) {
  std::mt19937 rng(13);
  for (int k = 0; k < 50; ++k) {
    const Vec3 n = randomUnit(rng);
    const Mat3 R = angleAxis(kPi, n);
    const Vec3 w = rotationLog(R);
    EXPECT_NEAR(w.norm(), kPi, 1e-12);
    EXPECT_LT(std::min((w - kPi * n).norm(), (w + kPi * n).norm()), 1e-12);
    EXPECT_LT((rotationExp(w) - R).norm(), 1e-12);
  }
  // Axis-aligned half turns (diagonal R), where the antisymmetric part is exactly zero.
  for (int i = 0; i < 3; ++i) {
    const Vec3 n = Vec3::Unit(i);
    const Vec3 w = rotationLog(angleAxis(kPi, n));
    EXPECT_NEAR(std::abs(w[i]), kPi, 1e-15);
    EXPECT_NEAR(w.norm(), kPi, 1e-15);
  }
}

TEST(Rotation, LogNearPiHasTheRightSign) {
  // Just below pi the axis sign matters: log must return +(pi - e) n, not -(pi - e) n.
  std::mt19937 rng(14);
  for (double e : {1e-3, 1e-6, 1e-9}) {
    for (int k = 0; k < 20; ++k) {
      const Vec3 n = randomUnit(rng);
      const Vec3 w = rotationLog(angleAxis(kPi - e, n));
      EXPECT_LT((w - (kPi - e) * n).norm(), 1e-12) << "e " << e;
    }
  }
}

TEST(Rotation, LogOfIdentityIsZero) {
  EXPECT_EQ(rotationLog(Mat3::Identity()), Vec3::Zero());
  EXPECT_EQ(rotationExp(Vec3::Zero()), Mat3::Identity());
}

// ---------------------------------------------------------------------------------------------
// Waypoint trajectories.

TEST(Trajectory, EndpointsExactAndAtRestAtEveryWaypoint) {
  const Fixture f = bigRotationTrajectory(0.5);
  const Trajectory& tr = f.traj;
  EXPECT_DOUBLE_EQ(tr.startTime(), 0.5);
  EXPECT_DOUBLE_EQ(tr.endTime(), 0.5 + 1.5 + 0.8 + 2.0);
  EXPECT_TRUE(tr.goal().isApprox(f.wps.back().pose, 0.0));

  // Start, before the start.
  for (double t : {-3.0, 0.0, 0.5}) {
    const TaskTarget x = tr.evaluate(t);
    EXPECT_LT((x.pose.matrix() - f.start.matrix()).norm(), 1e-15) << t;
    EXPECT_EQ(x.twist, Vec6::Zero());
    EXPECT_EQ(x.accel, Vec6::Zero());
  }
  // Each waypoint, approached from inside its segment and at its time.
  double t = 0.5;
  for (const Waypoint& wp : f.wps) {
    t += wp.duration_s;
    for (double tt : {t - 1e-12, t}) {
      const TaskTarget x = tr.evaluate(tt);
      EXPECT_LT((x.pose.translation() - wp.pose.translation()).norm(), 1e-12);
      EXPECT_LT(angleBetween(x.pose.linear(), wp.pose.linear()), 1e-11);
      EXPECT_LT(x.twist.norm(), 1e-10);
      EXPECT_LT(x.accel.norm(), 1e-9);
    }
  }
  // After the end: the goal at rest, exactly.
  for (double tt : {tr.endTime(), tr.endTime() + 10.0}) {
    const TaskTarget x = tr.evaluate(tt);
    EXPECT_TRUE(x.pose.isApprox(f.wps.back().pose, 0.0));
    EXPECT_EQ(x.twist, Vec6::Zero());
    EXPECT_EQ(x.accel, Vec6::Zero());
  }
}

TEST(Trajectory, TwistAndAccelMatchFiniteDifferences) {
  const Fixture f = bigRotationTrajectory(0.5);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> ut(f.traj.startTime(), f.traj.endTime());
  const double h = 1e-5;
  for (int k = 0; k < 300; ++k) {
    const double t = ut(rng);
    const TaskTarget x = f.traj.evaluate(t);
    const Vec6 fd_tw = fdTwist(f.traj, t, h), fd_acc = fdAccel(f.traj, t, h);
    EXPECT_LT((x.twist - fd_tw).norm(), 1e-7) << "t " << t;
    EXPECT_LT((x.accel - fd_acc).norm(), 1e-6) << "t " << t;
  }
}

TEST(Trajectory, PositionFollowsStraightLines) {
  const Fixture f = bigRotationTrajectory(0.0);
  double t0 = 0.0;
  Vec3 p0 = f.start.translation();
  for (const Waypoint& wp : f.wps) {
    const Vec3 p1 = wp.pose.translation(), d = p1 - p0;
    for (int i = 1; i < 50; ++i) {
      const double tau = i / 50.0;
      const Vec3 p = f.traj.evaluate(t0 + tau * wp.duration_s).pose.translation();
      EXPECT_LT((p - p0).cross(d).norm(), 1e-13);
      // And at the quintic fraction of the way.
      EXPECT_LT((p - (p0 + quintic(tau) * d)).norm(), 1e-13);
    }
    t0 += wp.duration_s;
    p0 = p1;
  }
}

TEST(Trajectory, OrientationStaysOnTheGeodesic) {
  const Fixture f = bigRotationTrajectory(0.0);
  double t0 = 0.0;
  Mat3 R0 = f.start.linear();
  for (const Waypoint& wp : f.wps) {
    const Mat3& R1 = wp.pose.linear();
    const Eigen::Quaterniond q0(R0), q1(R1);
    const Eigen::AngleAxisd rel(R0.transpose() * R1);
    for (int i = 1; i < 50; ++i) {
      const double tau = i / 50.0;
      const TaskTarget x = f.traj.evaluate(t0 + tau * wp.duration_s);
      // Eigen's slerp (shortest arc) at the quintic fraction.
      const Mat3 Rs = q0.slerp(quintic(tau), q1).toRotationMatrix();
      EXPECT_LT(angleBetween(x.pose.linear(), Rs), 1e-12) << "tau " << tau;
      // The angular velocity is along the fixed axis R0 * rel.axis().
      EXPECT_LT(x.twist.tail<3>().cross(R0 * rel.axis()).norm(), 1e-12);
    }
    t0 += wp.duration_s;
    R0 = R1;
  }
}

TEST(Trajectory, NoWaypointsStaysAtStart) {
  const Iso3 start = makePose(Vec3(0.1, 0.2, 0.3), angleAxis(1.0, Vec3::UnitY()));
  const Trajectory tr(start, {}, 2.0);
  EXPECT_DOUBLE_EQ(tr.endTime(), 2.0);
  EXPECT_TRUE(tr.goal().isApprox(start, 0.0));
  for (double t : {0.0, 2.0, 5.0}) {
    const TaskTarget x = tr.evaluate(t);
    EXPECT_TRUE(x.pose.isApprox(start, 0.0));
    EXPECT_EQ(x.twist, Vec6::Zero());
  }
}

TEST(Trajectory, RejectsNonPositiveDurations) {
  const Iso3 p = Iso3::Identity();
  EXPECT_THROW(Trajectory(p, {{p, 0.0}}), std::invalid_argument);
  EXPECT_THROW(Trajectory(p, {{p, 1.0}, {p, -1.0}}), std::invalid_argument);
  EXPECT_THROW(Trajectory(p, {{p, std::nan("")}}), std::invalid_argument);
}

TEST(Trajectory, DefaultIsIdentityAtRest) {
  const Trajectory tr;
  const TaskTarget x = tr.evaluate(1.0);
  EXPECT_TRUE(x.pose.isApprox(Iso3::Identity(), 0.0));
  EXPECT_EQ(x.twist, Vec6::Zero());
}

TEST(Trajectory, EvaluateDoesNotAllocate) {
  if (!allocationCountingEnabled())
    GTEST_SKIP() << "operator new is not counted here (link opspace_alloc_counter)";
  const Fixture f = bigRotationTrajectory(0.5);
  const Vec6 tw = (Vec6() << 0.1, 0.2, 0.0, 1.0, 0.0, -0.5).finished();
  const Trajectory r = f.traj.restartedFrom(1.0, f.start, tw, Vec6::Zero(), 0.3);
  double sum = 0.0;
  const auto before = allocationCount();
  for (double t = -1.0; t < 6.0; t += 0.01) {
    sum += f.traj.evaluate(t).twist.norm() + r.evaluate(t).accel.norm();
  }
  EXPECT_EQ(allocationCount(), before);
  EXPECT_TRUE(std::isfinite(sum));
}

// ---------------------------------------------------------------------------------------------
// Restart (paper Section 8).

// An off-path pose and twist near the trajectory at time t, with a large rotation left to do.
struct OffPath {
  Iso3 pose;
  Vec6 twist;
  Vec6 accel;
};

OffPath offPathState(const Trajectory& tr, double t, std::mt19937& rng) {
  const TaskTarget x = tr.evaluate(t);
  OffPath s;
  s.pose = makePose(x.pose.translation() + Vec3(0.05, -0.08, 0.03),
                    x.pose.linear() * angleAxis(0.7, randomUnit(rng)));
  s.twist << 0.3, -0.2, 0.25, 1.2, -0.8, 1.5;
  s.accel << 0.9, 1.4, -0.6, -2.5, 3.0, 1.1;
  return s;
}

TEST(TrajectoryRestart, StartsAtTheGivenPoseTwistAndAcceleration) {
  const Fixture f = bigRotationTrajectory(0.5);
  std::mt19937 rng(31);
  for (double t : {0.9, 1.7, 2.5, 3.1, 4.5}) {
    const OffPath s = offPathState(f.traj, t, rng);
    const Trajectory r = f.traj.restartedFrom(t, s.pose, s.twist, s.accel, 0.5);
    EXPECT_DOUBLE_EQ(r.startTime(), t);
    const TaskTarget x = r.evaluate(t);
    EXPECT_LT((x.pose.matrix() - s.pose.matrix()).norm(), 1e-14);
    EXPECT_LT((x.twist - s.twist).norm(), 1e-13);
    EXPECT_LT((x.accel - s.accel).norm(), 1e-12);
    // Finite differences just after t, independent of the analytic derivatives: the twist
    // grows as accel dt (up to jerk dt^2 / 2), the acceleration is the given one.
    const double dt = 1e-4, h = 1e-6;
    EXPECT_LT((fdTwist(r, t + dt, h) - (s.twist + dt * s.accel)).norm(), 1e-5) << "t " << t;
    EXPECT_LT((fdAccel(r, t + 2 * h, h) - s.accel).norm(), 1e-3) << "t " << t;
  }
}

TEST(TrajectoryRestart, TwistAndAccelMatchFiniteDifferences) {
  const Fixture f = bigRotationTrajectory(0.5);
  std::mt19937 rng(32);
  const double h = 1e-5;
  for (double t0 : {0.6, 1.95, 2.6, 3.3}) {
    OffPath s = offPathState(f.traj, t0, rng);
    s.twist.tail<3>() *= 2.0;  // fast rotation, not along the remaining rotation
    const Trajectory r = f.traj.restartedFrom(t0, s.pose, s.twist, s.accel, 0.7);
    std::uniform_real_distribution<double> ut(t0 + 2 * h, r.endTime());
    for (int k = 0; k < 200; ++k) {
      const double t = ut(rng);
      const TaskTarget x = r.evaluate(t);
      EXPECT_LT((x.twist - fdTwist(r, t, h)).norm(), 1e-7) << "t0 " << t0 << " t " << t;
      EXPECT_LT((x.accel - fdAccel(r, t, h)).norm(), 2e-6) << "t0 " << t0 << " t " << t;
    }
  }
}

TEST(TrajectoryRestart, SmallRotationRestartMatchesFiniteDifferences) {
  // The rotation-vector coordinate stays below 0.2 rad (series branch of the left Jacobian).
  const Iso3 start = makePose(Vec3(0.3, 0.0, 0.5), angleAxis(0.4, Vec3(1.0, 1.0, 0.0)));
  const Iso3 goal = makePose(Vec3(0.1, 0.3, 0.4), start.linear() * angleAxis(0.05, Vec3::UnitZ()));
  const Trajectory tr(start, {{goal, 1.0}});
  Vec6 tw;
  tw << 0.1, 0.0, -0.1, 0.05, -0.08, 0.02;
  const Iso3 cur = makePose(Vec3(0.2, 0.1, 0.45), start.linear() * angleAxis(0.02, Vec3::UnitX()));
  Vec6 ac;
  ac << -0.2, 0.3, 0.1, 0.04, 0.1, -0.06;
  const Trajectory r = tr.restartedFrom(0.3, cur, tw, ac, 0.2);
  EXPECT_LT((r.evaluate(0.3).accel - ac).norm(), 1e-14);
  const double h = 1e-5;
  for (double t = 0.3 + 2 * h; t < 1.0; t += 0.013) {
    const TaskTarget x = r.evaluate(t);
    EXPECT_LT((x.twist - fdTwist(r, t, h)).norm(), 1e-8) << t;
    EXPECT_LT((x.accel - fdAccel(r, t, h)).norm(), 1e-6) << t;
  }
}

TEST(TrajectoryRestart, EndsAtTheOriginalGoalAtTheOriginalEndTime) {
  const Fixture f = bigRotationTrajectory(0.5);
  std::mt19937 rng(33);
  // t = 2.3 lies in segment 1 ([2.0, 2.8]); 0.2 s of minimum duration fits in it.
  const double t = 2.3;
  const OffPath s = offPathState(f.traj, t, rng);
  const Trajectory r = f.traj.restartedFrom(t, s.pose, s.twist, s.accel, 0.2);
  EXPECT_DOUBLE_EQ(r.endTime(), f.traj.endTime());
  EXPECT_TRUE(r.goal().isApprox(f.traj.goal(), 0.0));
  // Reaches waypoint 1 at its original time, at rest.
  const TaskTarget w1 = r.evaluate(2.8 - 1e-12);
  EXPECT_LT((w1.pose.translation() - f.wps[1].pose.translation()).norm(), 1e-10);
  EXPECT_LT(angleBetween(w1.pose.linear(), f.wps[1].pose.linear()), 1e-10);
  EXPECT_LT(w1.twist.norm(), 1e-9);
  EXPECT_LT((w1.accel - f.traj.evaluate(2.8 - 1e-12).accel).norm(), 1e-8);  // both at rest
  // The rest of the original trajectory follows unchanged.
  for (double tt = 2.8; tt <= f.traj.endTime() + 0.5; tt += 0.05) {
    const TaskTarget a = r.evaluate(tt), b = f.traj.evaluate(tt);
    EXPECT_LT((a.pose.matrix() - b.pose.matrix()).norm(), 1e-14) << tt;
    EXPECT_LT((a.twist - b.twist).norm(), 1e-14) << tt;
    EXPECT_LT((a.accel - b.accel).norm(), 1e-14) << tt;
  }
  const TaskTarget end = r.evaluate(f.traj.endTime());
  EXPECT_TRUE(end.pose.isApprox(f.traj.goal(), 0.0));
  EXPECT_EQ(end.twist, Vec6::Zero());
}

TEST(TrajectoryRestart, HonoursMinDurationPastTheEnd) {
  const Fixture f = bigRotationTrajectory(0.5);
  std::mt19937 rng(34);
  const double t = f.traj.endTime() + 1.0, min_d = 0.8;
  const OffPath s = offPathState(f.traj, t, rng);
  const Trajectory r = f.traj.restartedFrom(t, s.pose, s.twist, s.accel, min_d);
  EXPECT_DOUBLE_EQ(r.endTime(), t + min_d);
  EXPECT_LT((r.evaluate(t).twist - s.twist).norm(), 1e-13);
  const TaskTarget mid = r.evaluate(t + 0.5 * min_d);
  EXPECT_GT((mid.pose.translation() - f.traj.goal().translation()).norm(), 1e-3);
  const TaskTarget near_end = r.evaluate(t + min_d - 1e-12);
  EXPECT_LT((near_end.pose.translation() - f.traj.goal().translation()).norm(), 1e-10);
  EXPECT_LT(angleBetween(near_end.pose.linear(), f.traj.goal().linear()), 1e-10);
  EXPECT_LT(near_end.twist.norm(), 1e-9);
  EXPECT_TRUE(r.evaluate(t + min_d).pose.isApprox(f.traj.goal(), 0.0));

  // Zero minimum past the end: the goal at once (no division by zero).
  const Trajectory r0 = f.traj.restartedFrom(t, s.pose, s.twist, s.accel, 0.0);
  EXPECT_DOUBLE_EQ(r0.endTime(), t);
  EXPECT_TRUE(r0.evaluate(t).pose.isApprox(f.traj.goal(), 0.0));
  EXPECT_TRUE(r0.evaluate(t - 0.1).pose.isApprox(s.pose, 0.0));
}

TEST(TrajectoryRestart, HonoursMinDurationInTheLastSegment) {
  const Fixture f = bigRotationTrajectory(0.5);
  std::mt19937 rng(35);
  const double t = f.traj.endTime() - 0.1, min_d = 0.6;
  const OffPath s = offPathState(f.traj, t, rng);
  const Trajectory r = f.traj.restartedFrom(t, s.pose, s.twist, s.accel, min_d);
  EXPECT_DOUBLE_EQ(r.endTime(), t + min_d);
  const TaskTarget e = r.evaluate(t + min_d - 1e-12);
  EXPECT_LT((e.pose.translation() - f.traj.goal().translation()).norm(), 1e-10);
  EXPECT_LT(angleBetween(e.pose.linear(), f.traj.goal().linear()), 1e-10);
}

TEST(TrajectoryRestart, MinDurationInAMiddleSegmentDelaysTheLaterWaypoints) {
  const Fixture f = bigRotationTrajectory(0.5);
  std::mt19937 rng(36);
  // Segment 1 ends at 2.8; restarting at 2.7 with 0.5 s minimum delays everything by 0.4 s.
  const double t = 2.7, min_d = 0.5, delay = 0.4;
  const OffPath s = offPathState(f.traj, t, rng);
  const Trajectory r = f.traj.restartedFrom(t, s.pose, s.twist, s.accel, min_d);
  EXPECT_NEAR(r.endTime(), f.traj.endTime() + delay, 1e-12);
  const TaskTarget w1 = r.evaluate(t + min_d - 1e-12);
  EXPECT_LT((w1.pose.translation() - f.wps[1].pose.translation()).norm(), 1e-10);
  for (double tt = 2.8; tt <= f.traj.endTime(); tt += 0.05) {
    const TaskTarget a = r.evaluate(tt + delay), b = f.traj.evaluate(tt);
    EXPECT_LT((a.pose.matrix() - b.pose.matrix()).norm(), 1e-12) << tt;
    EXPECT_LT((a.twist - b.twist).norm(), 1e-10) << tt;
  }
}

TEST(TrajectoryRestart, PoseIsContinuousAtTheRestartInstant) {
  const Fixture f = bigRotationTrajectory(0.5);
  std::mt19937 rng(37);
  const double t = 1.2;
  const OffPath s = offPathState(f.traj, t, rng);
  const Trajectory r = f.traj.restartedFrom(t, s.pose, s.twist, s.accel, 0.3);
  // Before t: the restart pose at rest.
  EXPECT_TRUE(r.evaluate(t - 1e-3).pose.isApprox(s.pose, 0.0));
  for (double dt : {1e-3, 1e-6, 1e-9}) {
    const TaskTarget x = r.evaluate(t + dt);
    const double lin_step = (x.pose.translation() - s.pose.translation()).norm();
    const double ang_step = angleBetween(x.pose.linear(), s.pose.linear());
    EXPECT_LT(lin_step, 1.01 * s.twist.head<3>().norm() * dt + 1e-15) << dt;
    EXPECT_LT(ang_step, 1.01 * s.twist.tail<3>().norm() * dt + 1e-15) << dt;
    EXPECT_LT((x.twist - s.twist).norm(), 1e3 * dt) << dt;
  }
}

TEST(TrajectoryRestart, ZeroTwistRestartIsAStraightRestToRestSegment) {
  const Fixture f = bigRotationTrajectory(0.5);
  std::mt19937 rng(38);
  const double t = 1.0;
  const OffPath s = offPathState(f.traj, t, rng);
  const Trajectory r = f.traj.restartedFrom(t, s.pose, Vec6::Zero(), Vec6::Zero(), 0.3);
  const Vec3 p0 = s.pose.translation(), d = f.wps[0].pose.translation() - p0;
  for (int i = 1; i < 20; ++i) {
    const double tau = i / 20.0;
    const Vec3 p = r.evaluate(t + tau * (2.0 - t)).pose.translation();
    EXPECT_LT((p - (p0 + quintic(tau) * d)).norm(), 1e-13);
  }
}

TEST(TrajectoryRestart, RestartOfARestartKeepsTheGoal) {
  const Fixture f = bigRotationTrajectory(0.5);
  std::mt19937 rng(39);
  const OffPath s1 = offPathState(f.traj, 1.0, rng);
  const Trajectory r1 = f.traj.restartedFrom(1.0, s1.pose, s1.twist, s1.accel, 0.3);
  const TaskTarget x = r1.evaluate(1.4);
  const Trajectory r2 = r1.restartedFrom(1.4, x.pose, x.twist, x.accel, 0.3);
  EXPECT_DOUBLE_EQ(r2.endTime(), f.traj.endTime());
  EXPECT_TRUE(r2.goal().isApprox(f.traj.goal(), 0.0));
  // Restarting on the trajectory's own state is continuous in pose, twist and acceleration.
  const TaskTarget y = r2.evaluate(1.4);
  EXPECT_LT((y.pose.matrix() - x.pose.matrix()).norm(), 1e-14);
  EXPECT_LT((y.twist - x.twist).norm(), 1e-14);
  EXPECT_LT((y.accel - x.accel).norm(), 1e-12);  // no step in the feed-forward
  const double h = 1e-5;
  for (double t = 1.4 + 2 * h; t < r2.endTime(); t += 0.037) {
    EXPECT_LT((r2.evaluate(t).twist - fdTwist(r2, t, h)).norm(), 1e-7) << t;
  }
}

TEST(TrajectoryRestart, RestartOnTheOwnStateReproducesTheOriginal) {
  // Within a segment the original is a quintic in time (p0 + s(t) dp; R0 exp(s(t) theta), i.e.
  // theta = (s(t) - s(t0)) theta_end from the restart pose): the unique quintic with the same
  // pose, twist and acceleration at t0 and at the segment's end. So a restart on the original's
  // own state (zero tracking error) must leave the reference unchanged.
  const Fixture f = bigRotationTrajectory(0.5);
  for (double t0 : {0.6, 1.3, 2.15, 3.4}) {
    const TaskTarget x = f.traj.evaluate(t0);
    const Trajectory r = f.traj.restartedFrom(t0, x.pose, x.twist, x.accel, 0.0);
    for (double t = t0; t <= f.traj.endTime() + 0.1; t += 0.0123) {
      const TaskTarget a = r.evaluate(t), b = f.traj.evaluate(t);
      EXPECT_LT((a.pose.translation() - b.pose.translation()).norm(), 1e-12) << t0 << " " << t;
      EXPECT_LT(angleBetween(a.pose.linear(), b.pose.linear()), 1e-9) << t0 << " " << t;
      EXPECT_LT((a.twist - b.twist).norm(), 1e-9) << t0 << " " << t;
      EXPECT_LT((a.accel - b.accel).norm(), 1e-8) << t0 << " " << t;
    }
  }
}

TEST(TrajectoryRestart, BeforeTheStartHeadsForTheFirstWaypoint) {
  const Fixture f = bigRotationTrajectory(0.5);
  const Vec6 tw = (Vec6() << 0.1, 0.0, 0.0, 0.0, 0.0, 0.2).finished();
  const Trajectory r = f.traj.restartedFrom(0.0, f.start, tw, Vec6::Zero(), 0.1);
  EXPECT_DOUBLE_EQ(r.endTime(), f.traj.endTime());
  const TaskTarget w0 = r.evaluate(2.0 - 1e-12);
  EXPECT_LT((w0.pose.translation() - f.wps[0].pose.translation()).norm(), 1e-10);
}

}  // namespace
}  // namespace opspace
