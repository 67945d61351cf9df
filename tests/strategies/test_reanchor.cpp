// Paper Section 8 as the host does it (runControlCycle): the strategy decides, the host
// re-anchors the reference, then the torque is computed. Tested on the mechanism, not on a
// torque bound: on every change of the active set (a removed row regaining weight, a lock
// entering) the reference has been restarted at the pose and twist of the controller's model, so
// the PD error (x - x_d, x' - x_d') of every row is zero, the rows that keep or regain weight
// included, and the feed-forward x_d'' is the outgoing one. Scripted joint paths (no plant):
// the arm moves away from the reference while rows are removed, as it does in the singular
// region, so without the re-anchor the PD error would be large there.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "opspace/puma/puma_geometry.hpp"
#include "opspace/runner/control_cycle.hpp"
#include "strategy_fixture.hpp"

namespace opspace::test {
namespace {

constexpr double kDt = 1e-3;

/// A cycle of a scripted run, as the checks need it.
struct Step {
  double t = 0.0;
  bool reanchored = false;
  int rows_removed = 0;
  unsigned active = 0;  ///< The strategy's active set (SingularityFlag bits).
  double wrist_weight = 0.0;
  double pos_err = 0.0, ori_err = 0.0, vel_err = 0.0;  ///< |x - x_d| (m, rad), |x' - x_d'|
  double accel_step = 0.0;  ///< |x_d'' seen by compute - x_d'' of the outgoing reference at t|
};

/// Runs the strategy through the joint path q(t) (speeds qd) for `duration` s against a
/// straight-line reference from a pose 3 cm and 0.1 rad off the start to a goal further off;
/// returns every cycle.
std::vector<Step> scriptedRun(Strategy& s, const std::function<Vec6(double)>& q, const Vec6& qd,
                              double duration) {
  const Model& m = pumaModel();
  Data data(m);
  computeAll(m, data, q(0.0), qd);
  Iso3 start = data.T_0c, goal = data.T_0c;
  start.translation() += Vec3(0.03, -0.02, 0.01);
  start.linear() = start.linear() * Eigen::AngleAxisd(0.1, Vec3::UnitY()).toRotationMatrix();
  goal.translation() += Vec3(-0.1, 0.05, 0.08);
  Trajectory current(start, {{goal, duration}});
  ControlSettings c;
  c.gains = TaskGains{400.0, 40.0, 400.0, 40.0};
  c.dt = kDt;
  c.restart_min_duration_s = 0.3;
  s.reset();
  std::vector<Step> steps;
  for (int k = 0; k * kDt < duration; ++k) {
    const double t = k * kDt;
    computeAll(m, data, q(t), qd);
    const Vec6 outgoing_accel = current.evaluate(t).accel;
    ControlCycle cc;
    runControlCycle(s, m, data, c, t, false, current, cc);
    EXPECT_EQ(cc.threw, nullptr) << cc.what;
    Step st;
    st.t = t;
    st.reanchored = cc.reanchored;
    st.rows_removed = cc.out.rows_removed;
    st.active = cc.out.singular.active;
    st.wrist_weight = cc.out.singular.wrist_weight;
    const Vec6 e = computeTaskError(data.T_0c, cc.desired.pose);
    st.pos_err = e.head<3>().norm();
    st.ori_err = e.tail<3>().norm();
    st.vel_err = (data.twist_0 - cc.desired.twist).norm();
    st.accel_step = (cc.desired.accel - outgoing_accel).norm();
    steps.push_back(st);
  }
  return steps;
}

/// q(t) = q0 + t qd.
std::vector<Step> scriptedRun(Strategy& s, const Vec6& q0, const Vec6& qd, double duration) {
  return scriptedRun(
      s, [&](double t) -> Vec6 { return q0 + t * qd; }, qd, duration);
}

/// Checks every re-anchor cycle (zero PD error, no step in x_d'') and returns their indices.
std::vector<std::size_t> reanchors(const std::vector<Step>& steps) {
  std::vector<std::size_t> at;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (!steps[k].reanchored) continue;
    at.push_back(k);
    SCOPED_TRACE("re-anchor at t = " + std::to_string(steps[k].t));
    EXPECT_LT(steps[k].pos_err, 1e-12);
    EXPECT_LT(steps[k].ori_err, 1e-12);
    EXPECT_LT(steps[k].vel_err, 1e-12);
    EXPECT_LT(steps[k].accel_step, 1e-12);
  }
  return at;
}

/// Cycles at which the switched strategy put a removed row back (rows_removed fell).
std::vector<std::size_t> rowsReturned(const std::vector<Step>& steps) {
  std::vector<std::size_t> at;
  for (std::size_t k = 1; k < steps.size(); ++k)
    if (steps[k].rows_removed < steps[k - 1].rows_removed) at.push_back(k);
  return at;
}

/// Cycles at which the active set changed (the first cycle if it starts non-empty).
std::vector<std::size_t> activeChanged(const std::vector<Step>& steps) {
  std::vector<std::size_t> at;
  for (std::size_t k = 0; k < steps.size(); ++k)
    if (steps[k].active != (k == 0 ? 0u : steps[k - 1].active)) at.push_back(k);
  return at;
}

// Wrist lock at q5 = 0, q5 leaving at 0.2 rad/s with the other joints moving: the lock is
// released at |S5| = 0.17 (q5 = 0.171 rad, t = 0.85 s).
Vec6 wristStart() {
  return singularPoses()[2].q;
}
Vec6 wristExitSpeed() {
  return (Vec6() << 0.05, -0.04, 0.06, 0.3, 0.2, -0.25).finished();
}

TEST(Reanchor, RowCollapseFullExitHasZeroErrorOnTheReturnCycle) {
  auto s = makeStrategy<strategies::RowCollapse>();
  const std::vector<Step> steps = scriptedRun(*s, wristStart(), wristExitSpeed(), 1.2);
  const std::vector<std::size_t> returned = rowsReturned(steps);
  ASSERT_EQ(returned.size(), 1u);
  // The entry (the run starts locked) and the return, on the very cycles, not one later.
  EXPECT_EQ(reanchors(steps), (std::vector<std::size_t>{0, returned[0]}));
  EXPECT_EQ(activeChanged(steps), (std::vector<std::size_t>{0, returned[0]}));
  // Without the re-anchor the returning row would see the drift of the singular region.
  auto off = makeStrategy<strategies::RowCollapse>(
      {{"restart_on_exit", false}, {"restart_on_entry", false}});
  const std::vector<Step> old = scriptedRun(*off, wristStart(), wristExitSpeed(), 1.2);
  EXPECT_TRUE(reanchors(old).empty());
  EXPECT_GT(old[returned[0]].pos_err, 1e-2);
}

TEST(Reanchor, RowCollapsePartialExitReanchorsWhenOneOfTwoLocksLeaves) {
  // Wrist and elbow locked; the wrist leaves at t = 0.85 s while the elbow stays locked until
  // |elbow_m| = 0.05 m (q3 0.115 rad from the stretch at 0.05 rad/s: t = 2.3 s).
  auto s = makeStrategy<strategies::RowCollapse>();
  Vec6 qd = wristExitSpeed();
  qd[2] = 0.05;
  const std::vector<Step> steps = scriptedRun(*s, singularPoses()[3].q, qd, 2.6);
  EXPECT_EQ(steps.front().rows_removed, 2);
  const std::vector<std::size_t> returned = rowsReturned(steps);
  ASSERT_EQ(returned.size(), 2u);
  EXPECT_EQ(steps[returned[0]].rows_removed, 1);  // the partial exit
  EXPECT_EQ(steps[returned[1]].rows_removed, 0);
  EXPECT_EQ(reanchors(steps), (std::vector<std::size_t>{0, returned[0], returned[1]}));
}

// Entries: from outside the region, the wrist row is removed at |S5| < wrist_enter = 0.10
// (q5 from 0.3 rad at -0.25 rad/s: t = 0.80 s); then, wrist locked, the elbow joins at
// |elbow_m| < 0.03 m (q3 from 0.15 rad off the stretch at -0.15 rad/s: t = 0.54 s), a partial
// entry. On each entry cycle every row, the kept ones included, has zero PD error; without the
// entry re-anchor the kept rows carry the arm's drift from the reference.
TEST(Reanchor, RowCollapseEntriesFullAndPartialHaveZeroErrorOnTheEntryCycle) {
  const Model& m = pumaModel();
  Vec6 q0 = wristStart(), qd = wristExitSpeed();
  q0[4] = 0.3;
  qd[4] = -0.25;
  Vec6 q0e = singularPoses()[3].q, qde = wristExitSpeed();
  q0e[2] = std::atan2(pumaLengths(m).d4, pumaLengths(m).a3) + 0.15;
  qde[2] = -0.15;
  qde[4] = 0.0;  // the wrist stays at q5 = 0
  for (const bool partial : {false, true}) {
    SCOPED_TRACE(partial ? "partial entry" : "full entry");
    const Vec6& a = partial ? q0e : q0;
    const Vec6& v = partial ? qde : qd;
    auto s = makeStrategy<strategies::RowCollapse>();
    const std::vector<Step> steps = scriptedRun(*s, a, v, 1.0);
    const std::vector<std::size_t> changed = activeChanged(steps);
    ASSERT_EQ(changed.size(), partial ? 2u : 1u);
    const std::size_t entry = changed.back();
    EXPECT_EQ(steps[entry].rows_removed, partial ? 2 : 1);
    EXPECT_EQ(steps[entry - 1].rows_removed, partial ? 1 : 0);
    EXPECT_EQ(reanchors(steps), changed);
    auto off = makeStrategy<strategies::RowCollapse>({{"restart_on_entry", false}});
    const std::vector<Step> old = scriptedRun(*off, a, v, 1.0);
    EXPECT_FALSE(old[entry].reanchored);
    EXPECT_GT(old[entry].pos_err, 1e-2);
  }
}

TEST(Reanchor, RowCollapseBlendReanchorsWhenTheWeightStartsToFall) {
  // Blended, the wrist row starts to come back when w leaves 1 at |S5| = wrist_enter = 0.10
  // (t = 0.50 s) and is fully back at 0.17 (t = 0.85 s, the lock released): re-anchors at the
  // entry (the run starts locked), at the first cycle with w < 1 and at the release.
  auto s = makeStrategy<strategies::RowCollapse>({{"blend", true}});
  const std::vector<Step> steps = scriptedRun(*s, wristStart(), wristExitSpeed(), 1.2);
  std::size_t falls = 0;
  while (falls < steps.size() && steps[falls].wrist_weight >= 1.0) ++falls;
  ASSERT_GT(falls, 0u);
  ASSERT_LT(falls, steps.size());
  EXPECT_GT(steps[falls].wrist_weight, 0.99);  // the row has barely started to return
  const std::vector<std::size_t> changed = activeChanged(steps);
  ASSERT_EQ(changed.size(), 2u);
  EXPECT_EQ(steps[changed[1]].wrist_weight, 0.0);
  EXPECT_EQ(reanchors(steps), (std::vector<std::size_t>{0, falls, changed[1]}));
}

// The weight-1 re-anchor under noise: q5 held where |S5| = wrist_enter, with Gaussian noise of
// sigma 1e-3 rad (about 30 times the realistic encoder's 3.5e-5 rad; its 3 sigma is still 23
// times under the 0.07 enter/exit gap in |S5| that re-arms the release), so the weight leaves
// 1 on many cycles; the host re-anchors once for it, after the entry.
TEST(Reanchor, RowCollapseBlendWeightReleaseOnceUnderNoiseAtWristEnter) {
  auto s = makeStrategy<strategies::RowCollapse>({{"blend", true}});
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 1e-3);
  const Vec6 q0 = wristStart();
  const double q5_enter = std::asin(0.10);
  const auto q = [&](double t) -> Vec6 {
    Vec6 x = q0;
    x[4] = t < 0.05 ? 0.0 : q5_enter + noise(rng);
    return x;
  };
  const std::vector<Step> steps = scriptedRun(*s, q, Vec6::Zero(), 1.0);
  std::size_t falls = 0, left_one = 0;
  while (falls < steps.size() && steps[falls].wrist_weight >= 1.0) ++falls;
  for (std::size_t k = 1; k < steps.size(); ++k)
    left_one += steps[k - 1].wrist_weight >= 1.0 && steps[k].wrist_weight < 1.0 ? 1 : 0;
  EXPECT_GT(left_one, 50u);
  EXPECT_EQ(activeChanged(steps), std::vector<std::size_t>{0});  // locked throughout
  EXPECT_EQ(reanchors(steps), (std::vector<std::size_t>{0, falls}));
}

TEST(Reanchor, SvdCollapseSwitchedAndBlended) {
  for (bool blend : {false, true}) {
    SCOPED_TRACE(blend ? "blend" : "switched");
    auto s = makeStrategy<strategies::SvdCollapse>({{"blend", blend}});
    // sigma_min of the homogeneous J passes sigma_exit = 0.06 later than |S5| passes 0.17.
    const std::vector<Step> steps = scriptedRun(*s, wristStart(), wristExitSpeed(), 2.5);
    const std::vector<std::size_t> at = reanchors(steps);
    const std::vector<std::size_t> returned = rowsReturned(steps);
    ASSERT_EQ(returned.size(), 1u);
    ASSERT_FALSE(at.empty());
    EXPECT_EQ(at.front(), 0u);  // the entry: the run starts with a direction removed
    if (!blend) {
      EXPECT_EQ(at, (std::vector<std::size_t>{0, returned[0]}));
    } else {  // the weight-1 count falls, then the count passes sigma_exit
      ASSERT_EQ(at.size(), 3u);
      EXPECT_EQ(at[1], returned[0]);
    }
  }
}

TEST(Reanchor, NoDecisionNoReanchorAndReferenceUntouched) {
  auto s = makeOscPlain();
  const std::vector<Step> steps = scriptedRun(*s, wristStart(), wristExitSpeed(), 1.2);
  EXPECT_TRUE(reanchors(steps).empty());
  for (const Step& st : steps) EXPECT_EQ(st.accel_step, 0.0);
}

}  // namespace
}  // namespace opspace::test
