// Closed-loop escapes under ideal conditions from start poses sampled (seeded, fixed before any
// result was looked at) across the reachable workspace: wrist lock in both senses, head lock
// outward, elbow lock inward at the stretch; after the escape the whole 6-DOF task converges
// (final errors under the floors 1 mm and 0.5 deg). And an arm that comes to rest inside the
// wrist region while the path needs nothing about x4 stays still (issue 12, section 3).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "opspace/config/robot_file.hpp"
#include "opspace/config/scenario_yaml.hpp"
#include "opspace/math/osc.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/puma/puma_geometry.hpp"
#include "opspace/runner/closed_loop.hpp"

namespace opspace {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kPosFloorMm = 1.0, kOriFloorDeg = 0.5;  // the goal floors (issue 12, section 4)
constexpr int kPosesPerLock = 6;

const Model& puma() {
  static const Model m(loadRobotDescription(OPSPACE_SOURCE_DIR "/robots/puma560/puma560.yaml"));
  return m;
}

std::string vec(const Vec6& q_deg) {
  std::ostringstream os;
  os.precision(10);
  os << "[";
  for (int i = 0; i < 6; ++i) os << (i ? ", " : "") << q_deg[i];
  os << "]";
  return os.str();
}

// row_collapse with the three escapes, the shipped gains, ideal conditions.
Scenario scenario(const Vec6& q0_deg, const std::string& waypoint, double duration) {
  const std::string yaml =
      "scenario: escape_sample\nrobot: " OPSPACE_SOURCE_DIR
      "/robots/puma560/puma560.yaml\n"
      "initial: {q_deg: " +
      vec(q0_deg) + "}\ntrajectory:\n  waypoints:\n    - " + waypoint +
      "\ncontrol: {rate_hz: 1000, gains: {kp_pos: 400, kv_pos: 40, kp_ori: 400, kv_ori: 40}}\n"
      "strategy: {name: row_collapse}\npotentials: [{name: wrist_escape}, {name: head_escape}, "
      "{name: elbow_escape}]\nplugin_dirs: [" OPSPACE_BINARY_DIR "/plugins]\nduration_s: " +
      std::to_string(duration) + "\nseed: 1\n";
  return parseScenario(YamlNode::loadString(yaml, "escape_sample.yaml"), "/");
}

RunMetrics run(const Scenario& s) {
  RunOptions o;
  o.write_trace = false;
  return runScenario(s, o).metrics;
}

// Uniform in [lo, hi] deg, per joint.
Vec6 draw(std::mt19937& rng, const Vec6& lo, const Vec6& hi) {
  Vec6 q;
  for (int i = 0; i < 6; ++i) q[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
  return q;
}

// q2 (deg) of the head lock for q3 (deg): (a2 + a3 C3 + d4 S3) C2 + (d4 C3 - a3 S3) S2 = 0.
double headLockQ2(double q3_deg) {
  const Model& m = puma();
  const double q3 = q3_deg * kDeg;
  const double A =
      pumaLengths(m).a2 + pumaLengths(m).a3 * std::cos(q3) + pumaLengths(m).d4 * std::sin(q3);
  const double B = pumaLengths(m).d4 * std::cos(q3) - pumaLengths(m).a3 * std::sin(q3);
  return std::atan2(-A, B) / kDeg;
}

SingularityMeasures measuresAt(const Vec6& q_deg) {
  return computeSingularityMeasures(puma(), q_deg * kDeg);
}

void expectConverged(const RunMetrics& m, const std::string& what) {
  std::printf("  %-44s final %.3f mm %.3f deg, restarts %ld, status %s\n", what.c_str(),
              m.final_pos_err_mm, m.final_ori_err_deg, static_cast<long>(m.restarts),
              statusText(m.status));
  EXPECT_NE(m.status, RunStatus::kDiverged) << what;
  EXPECT_NE(m.status, RunStatus::kFailed) << what;
  EXPECT_LT(m.final_pos_err_mm, kPosFloorMm) << what;
  EXPECT_LT(m.final_ori_err_deg, kOriFloorDeg) << what;
}

// The wrist at q5 = 0, the arm away from the other locks; 30 deg about x4 in 2.5 s, the sense
// alternating from pose to pose (both senses, three poses each).
TEST(Escapes, WristLockBothSenses) {
  std::mt19937 rng(1201);
  for (int k = 0; k < kPosesPerLock;) {
    Vec6 q = draw(rng, (Vec6() << -90, -80, 110, -90, 0, -90).finished(),
                  (Vec6() << 90, -10, 170, 90, 0, 90).finished());
    q[4] = 0.0;
    const SingularityMeasures sm = measuresAt(q);
    if (std::abs(sm.head_m) < 0.15 || std::abs(sm.elbow_m) < 0.1) continue;  // redraw
    const double sense = k % 2 == 0 ? 1.0 : -1.0;  // the senses alternate over the poses
    ++k;
    const std::string wp = "{duration_s: 2.5, frame: \"4\", delta_rotation_deg: [" +
                           std::to_string(30.0 * sense) + ", 0, 0]}";
    expectConverged(run(scenario(q, wp, 3.5)), "wrist " + vec(q) + (sense > 0 ? " +" : " -"));
  }
}

// Head lock (q2 from q3), 6 cm outward along y1 in 2.5 s (the inward sense is unreachable: the
// wrist centre never comes nearer than d2 + d3 to the z0 axis).
TEST(Escapes, HeadLockOutward) {
  std::mt19937 rng(1202);
  for (int k = 0; k < kPosesPerLock;) {
    Vec6 q = draw(rng, (Vec6() << -90, 0, 10, -90, -60, -90).finished(),
                  (Vec6() << 90, 0, 60, 90, -30, 90).finished());
    q[1] = headLockQ2(q[2]);
    const SingularityMeasures sm = measuresAt(q);
    if (std::abs(sm.elbow_m) < 0.1 || std::abs(sm.wrist) < 0.3) continue;
    ++k;
    const std::string wp = "{duration_s: 2.5, frame: \"1\", delta_position_m: [0, 0.06, 0]}";
    expectConverged(run(scenario(q, wp, 3.5)), "head " + vec(q));
  }
}

// Elbow stretched (q3 = atan2(d4, a3)), 10 cm inward along x_B in 2.5 s (outward is unreachable).
TEST(Escapes, ElbowLockInward) {
  std::mt19937 rng(1203);
  const double q3s = std::atan2(pumaLengths(puma()).d4, pumaLengths(puma()).a3) / kDeg;
  for (int k = 0; k < kPosesPerLock;) {
    Vec6 q = draw(rng, (Vec6() << -90, -60, 0, -90, -60, -90).finished(),
                  (Vec6() << 90, 0, 0, 90, -30, 90).finished());
    q[2] = q3s;
    const SingularityMeasures sm = measuresAt(q);
    if (std::abs(sm.head_m) < 0.15 || std::abs(sm.wrist) < 0.3) continue;
    ++k;
    const std::string wp = "{duration_s: 2.5, frame: \"B\", delta_position_m: [-0.10, 0, 0]}";
    expectConverged(run(scenario(q, wp, 3.5)), "elbow " + vec(q));
  }
}

// A path that ends at q5 = 5 deg (inside the wrist region, |S5| = 0.087 < 0.10) and needs no
// rotation about x4 (it turns q5 alone, about z5 = y4): held 2 s after the path, the arm stays
// within the floors of the goal and q4 does not turn.
TEST(Escapes, RestInsideTheWristRegionStaysStill) {
  const Vec6 q0 = (Vec6() << 20, -30, 150, 0, 20, 0).finished();
  const Scenario s = scenario(q0, "{duration_s: 1.5, q_deg: [20, -30, 150, 0, 5, 0]}", 3.5);
  const Model& m = puma();
  Data goal(m);
  computeForwardKinematics(m, goal, (Vec6() << 20, -30, 150, 0, 5, 0).finished() * kDeg);
  double max_pos = 0.0, max_ori = 0.0, q4_at = NAN, q4_drift = 0.0;
  RunOptions o;
  o.write_trace = false;
  o.on_cycle = [&](const CycleView& v) {
    if (v.t < 1.5) return;
    const Vec6 e = computeTaskError(v.actual, goal.T_0c);
    max_pos = std::max(max_pos, 1e3 * e.head<3>().norm());
    max_ori = std::max(max_ori, e.tail<3>().norm() / kDeg);
    if (std::isnan(q4_at)) q4_at = v.q[3];
    q4_drift = std::max(q4_drift, std::abs(v.q[3] - q4_at) / kDeg);
  };
  const RunResult r = runScenario(s, o);
  std::printf(
      "  hold at q5 = 5 deg, 1.5-3.5 s: max %.3f mm %.3f deg from the goal, q4 moved %.3f deg\n",
      max_pos, max_ori, q4_drift);
  EXPECT_NE(r.metrics.status, RunStatus::kDiverged);
  EXPECT_LT(max_pos, kPosFloorMm);
  EXPECT_LT(max_ori, kOriFloorDeg);
  EXPECT_LT(q4_drift, kOriFloorDeg);
}

}  // namespace
}  // namespace opspace
