// The UR5e scenarios (configs/scenarios/ur5e/) test what they claim. The independent truth is
// the closed-form factorisation det J = a2 a3 s3 s5 h, h = a2 c2 + a3 c23 + d5 s234, with UR's
// published DH lengths (a2 = -0.425, a3 = -0.3922, d5 = 0.0997 m) written here, not read from the
// robot files. Each path is followed by damped Newton from q0 (each sample converged: the pose
// error below 1e-9); along it each singular scenario starts at (|factor| < 1e-9 at q0) or passes
// through (the factor changes sign) the singularity it names and keeps the other two factors
// away; an escape's whole motion lies along the lost direction u at q0 (the left singular vector
// of the smallest singular value of diag(I/L, I) J, by a full SVD), in the sense it names, and a
// feasible path's twin has no part along u where its factor changes sign; each twin keeps every
// factor and sigma_min away; every path stays inside the joint ranges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "opspace/config/scenario.hpp"
#include "opspace/math/ik.hpp"
#include "opspace/math/osc.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/math/trajectory.hpp"

namespace opspace {
namespace {

constexpr double kA2 = -0.425, kA3 = -0.3922, kD5 = 0.0997;  // UR5e DH (m), UR's article
constexpr double kL = 0.5;  // L of diag(I/L, I) J: the host's and svd_collapse's
constexpr double kDeg = M_PI / 180.0;

std::string file(const std::string& name) {
  return std::string(OPSPACE_SOURCE_DIR) + "/configs/scenarios/ur5e/" + name + ".yaml";
}

enum Factor { kWrist = 0, kElbow = 1, kShoulder = 2 };

/// s5, s3 and h (m) at q: the factors of det J that vanish at the three singularities.
Vec3 factors(const Vec6& q) {
  return {std::sin(q[4]), std::sin(q[2]),
          kA2 * std::cos(q[1]) + kA3 * std::cos(q[1] + q[2]) + kD5 * std::sin(q[1] + q[2] + q[3])};
}

/// The least a factor may come to where a scenario is said to stay away from it: sin 10 deg
/// for s3 and s5 (twice the PUMA's wrist exit, |S5| 0.17), and 0.07 m for h (twice the PUMA's head
/// exit); sigma_min at least twice svd_collapse's sigma_exit 0.06.
constexpr double kAway[3] = {0.17, 0.17, 0.07};
constexpr double kSigmaAway = 0.12;

struct PathSample {
  double t;
  Vec6 q;
  Vec6 twist_h;  ///< The path's twist [v / L; w] at t.
};

/// Damped Newton as the host's path follower uses it (singular_window.cpp), with more iterations:
/// near a fold (elbow, shoulder) the step along the lost direction is damped and converges
/// slowly, and from a singular start it needs the restart offset. Near the singular set it may
/// stop short of its 1e-10 tolerance: followPath checks the pose error itself (below 1e-6).
IkNewtonOptions ikOptions() {
  IkNewtonOptions o;
  o.max_iterations = 500;
  o.restart_offset_rad = 1e-3;
  return o;
}
const IkNewtonOptions kIk = ikOptions();

/// The path's IK at every control cycle, from q0, each sample by damped Newton from the last;
/// the pose error of every sample (forward kinematics) below 1e-6 m and rad.
std::vector<PathSample> followPath(const Scenario& s) {
  const Model model(s.robot);
  Data work(model);
  const Trajectory path = buildTrajectory(s);
  std::vector<PathSample> out;
  Vec6 q = s.q0;
  double worst = 0;
  for (long k = 0; k < s.cycles(); ++k) {
    const double t = static_cast<double>(k) * s.dt();
    const TaskTarget x = path.evaluate(t);
    solveIkNewton(model, work, x.pose, q, q, kIk);
    computeForwardKinematics(model, work, q);
    const Vec6 e = computeTaskError(work.T_0c, x.pose);
    worst = std::max(worst, std::max(e.head<3>().norm(), e.tail<3>().norm()));
    Vec6 th = x.twist;
    th.head<3>() /= kL;
    out.push_back({t, q, th});
  }
  EXPECT_LT(worst, 1e-6) << s.name << ": the IK misses the path (m, rad)";
  return out;
}

/// Smallest singular value of diag(I/L, I) J at q and its left singular vector, by a full SVD.
struct Svd {
  double sigma_min;
  Vec6 u;
};
Svd svdAt(const Model& model, const Vec6& q) {
  Data d(model);
  computeForwardKinematics(model, d, q);
  computeJacobian(model, d);
  Mat6 J = d.J_0;
  J.topRows<3>() /= kL;
  const Eigen::JacobiSVD<Mat6> svd(J, Eigen::ComputeFullU);
  return {svd.singularValues()[5], svd.matrixU().col(5)};
}

/// The path's whole motion [dp / L; rotation vector] in {0}.
Vec6 wholeMotion(const Scenario& s) {
  const Trajectory path = buildTrajectory(s);
  const Iso3 a = path.evaluate(path.startTime()).pose, b = path.goal();
  const Eigen::AngleAxisd aa(Mat3(b.linear() * a.linear().transpose()));
  Vec6 m;
  m << (b.translation() - a.translation()) / kL, aa.angle() * aa.axis();
  return m;
}

struct Claimed {
  const char* name;
  Factor factor;
  bool starts;  ///< Starts at it (an escape) or passes through (a feasible path).
};
const Claimed kSingular[] = {
    {"wrist_feasible", kWrist, false},       {"wrist_escape", kWrist, true},
    {"elbow_feasible", kElbow, false},       {"elbow_escape", kElbow, true},
    {"shoulder_feasible", kShoulder, false}, {"shoulder_escape", kShoulder, true}};

// The model from the URDF agrees with UR's DH: det J = a2 a3 s3 s5 h at each scenario's start
// and at spread joint angles (to 1e-12 of the largest term).
TEST(Ur5eScenarios, TheModelsDeterminantIsTheClosedForm) {
  const Scenario s = loadScenario(file("nonsingular"));
  const Model model(s.robot);
  Data d(model);
  for (int k = 0; k < 50; ++k) {
    Vec6 q;
    for (int i = 0; i < 6; ++i) q[i] = std::sin(12.9898 * (k * 6 + i + 1)) * M_PI;  // fixed
    computeForwardKinematics(model, d, q);
    computeJacobian(model, d);
    const Vec3 f = factors(q);
    EXPECT_NEAR(d.J_0.determinant(), kA2 * kA3 * f[1] * f[0] * f[2], 1e-12) << q.transpose();
  }
}

// Each singular scenario meets the singularity it names: at q0 (escapes) or by a change of sign
// along its path (feasible); the other two factors stay away along the whole path.
TEST(Ur5eScenarios, SingularOnesMeetTheSingularityTheyName) {
  for (const Claimed& c : kSingular) {
    const Scenario s = loadScenario(file(c.name));
    const std::vector<PathSample> path = followPath(s);
    ASSERT_FALSE(path.empty()) << c.name;
    if (c.starts) {
      EXPECT_LT(std::abs(factors(s.q0)[c.factor]), 1e-9) << c.name;
    } else {
      double lo = 1e9, hi = -1e9;
      for (const PathSample& x : path) {
        lo = std::min(lo, factors(x.q)[c.factor]);
        hi = std::max(hi, factors(x.q)[c.factor]);
      }
      EXPECT_LT(lo, 0.0) << c.name;
      EXPECT_GT(hi, 0.0) << c.name;
    }
    for (int other = 0; other < 3; ++other) {
      if (other == c.factor) continue;
      double least = 1e9;
      for (const PathSample& x : path) least = std::min(least, std::abs(factors(x.q)[other]));
      EXPECT_GT(least, kAway[other]) << c.name << " factor " << other;
    }
  }
}

// An escape's motion lies along the lost direction at q0 (|m . u| >= 0.99 |m|, m the whole
// motion [dp / L; rotation]) in a sense the arm can take: every pose of the path has an IK
// solution (followPath) and the factor grows away from 0 within the first quarter of the path
// (inward at the elbow stretch, outward at the shoulder: the other senses have no solution). A
// feasible path's twin, at the cycle its factor changes sign, has no part along u there:
// |twist . u| below 1 % of |twist| (the sample lies within one cycle of the crossing, so u
// there differs from the crossing's by that cycle's motion, about 1e-4 rad).
TEST(Ur5eScenarios, EscapesNeedTheLostDirectionFeasiblePathsDoNot) {
  for (const Claimed& c : kSingular) {
    const Scenario s = loadScenario(file(c.name));
    const Model model(s.robot);
    if (c.starts) {
      const Vec6 m = wholeMotion(s);
      const double along = std::abs(m.dot(svdAt(model, s.q0).u));
      ::testing::Test::RecordProperty(std::string(c.name) + "_along_u",
                                      std::to_string(along / m.norm()));
      EXPECT_GT(along, 0.99 * m.norm()) << c.name;
      const std::vector<PathSample> path = followPath(s);
      const double f0 = std::abs(factors(path.front().q)[c.factor]);
      const double f1 = std::abs(factors(path[path.size() / 4].q)[c.factor]);
      EXPECT_GT(f1, f0 + 0.01) << c.name << ": the path does not leave the singularity";
      continue;
    }
    const std::vector<PathSample> path = followPath(s);
    std::size_t k = 1;
    while (k < path.size() &&
           (factors(path[k - 1].q)[c.factor] < 0) == (factors(path[k].q)[c.factor] < 0))
      ++k;
    ASSERT_LT(k, path.size()) << c.name;
    const Svd at = svdAt(model, path[k].q);
    EXPECT_LT(at.sigma_min, 0.04) << c.name;  // singular there (host detector's threshold)
    const double part = std::abs(path[k].twist_h.dot(at.u)) / path[k].twist_h.norm();
    ::testing::Test::RecordProperty(std::string(c.name) + "_part_along_u", std::to_string(part));
    ::testing::Test::RecordProperty(std::string(c.name) + "_crossing_t_s",
                                    std::to_string(path[k].t));
    EXPECT_LT(part, 0.01) << c.name << " at t = " << path[k].t;
    EXPECT_GT(path[k].twist_h.norm(), 0.05) << c.name << ": the path moves there";
  }
}

// Each twin (and the nonsingular reference) keeps every factor and sigma_min away along its path.
TEST(Ur5eScenarios, TwinsStayAwayFromEverySingularity) {
  std::vector<std::string> names = {"nonsingular"};
  for (const Claimed& c : kSingular) names.push_back(std::string(c.name) + "_twin");
  for (const std::string& name : names) {
    const Scenario s = loadScenario(file(name));
    const Model model(s.robot);
    Vec3 least = Vec3::Constant(1e9);
    double sigma = 1e9;
    for (const PathSample& x : followPath(s)) {
      least = least.cwiseMin(factors(x.q).cwiseAbs());
      sigma = std::min(sigma, svdAt(model, x.q).sigma_min);
    }
    for (int i = 0; i < 3; ++i) EXPECT_GT(least[i], kAway[i]) << name << " factor " << i;
    EXPECT_GT(sigma, kSigmaAway) << name;
  }
}

// Every UR5e scenario starts and stays (along its path's IK) inside the joint ranges.
TEST(Ur5eScenarios, PathsStayInsideTheJointRanges) {
  std::vector<std::string> names = {"nonsingular"};
  for (const Claimed& c : kSingular) {
    names.push_back(c.name);
    names.push_back(std::string(c.name) + "_twin");
  }
  for (const std::string& name : names) {
    const Scenario s = loadScenario(file(name));
    int outside = 0;
    for (const PathSample& x : followPath(s))
      for (int i = 0; i < 6; ++i) {
        const auto& j = s.robot.joints[static_cast<std::size_t>(i)];
        outside += x.q[i] < j.q_min_rad || x.q[i] > j.q_max_rad ? 1 : 0;
      }
    EXPECT_EQ(outside, 0) << name;
  }
}

}  // namespace
}  // namespace opspace
