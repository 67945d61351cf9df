// (b) Away from singularities row_collapse and svd_collapse are osc_plain; (c) at the PUMA
// singularities svd_collapse removes as many directions as row_collapse, along the analytic ones.
#include <gtest/gtest.h>

#include <cstdio>

#include "strategy_fixture.hpp"

namespace opspace::test {
namespace {

using Overrides = std::vector<std::pair<std::string, ParamValue>>;

TEST(Equivalence, AwayFromSingularitiesEveryCollapseIsOscPlain) {
  std::mt19937 rng(42);
  auto plain = makeOscPlain();
  std::vector<std::pair<std::string, std::unique_ptr<Strategy>>> strategies;
  strategies.emplace_back("row_collapse", makeStrategy<strategies::RowCollapse>());
  strategies.emplace_back("row_collapse blend",
                          makeStrategy<strategies::RowCollapse>(Overrides{{"blend", true}}));
  strategies.emplace_back("svd_collapse", makeStrategy<strategies::SvdCollapse>());
  strategies.emplace_back(
      "svd_collapse inertia",
      makeStrategy<strategies::SvdCollapse>(Overrides{{"decomposition", std::string("inertia")}}));
  strategies.emplace_back("svd_collapse blend",
                          makeStrategy<strategies::SvdCollapse>(Overrides{{"blend", true}}));
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    Cycle c(regularQ(rng), randomVec6(rng, 1.5));
    c.target = randomTarget(rng, c.data);
    c.gains = TaskGains{std::uniform_real_distribution<double>(50, 800)(rng), 30.0,
                        std::uniform_real_distribution<double>(50, 800)(rng), 20.0};
    for (auto comp : {NullSpaceCompensation::kFull, NullSpaceCompensation::kTaskOnly}) {
      StrategyOutput ref;
      decideAndCompute(*plain, c.input(comp), ref);
      ASSERT_EQ(ref.status, SolveStatus::kOk);
      for (auto& [name, s] : strategies) {
        StrategyOutput out;
        const bool reanchor = decideAndCompute(*s, c.input(comp), out);
        SCOPED_TRACE(name + " trial " + std::to_string(trial));
        EXPECT_STREQ(out.mode, "osc");
        EXPECT_EQ(out.rows_removed, 0);
        EXPECT_FALSE(reanchor);
        const double rel = (out.tau - ref.tau).norm() / ref.tau.norm();
        worst = std::max(worst, rel);
        EXPECT_LT(rel, 1e-9) << out.tau.transpose() << "\n" << ref.tau.transpose();
      }
    }
  }
  RecordProperty("worst_relative_difference", std::to_string(worst));
  std::printf("[ equivalence ] worst |tau - tau_osc_plain| / |tau_osc_plain| = %.3g\n", worst);
}

// Angle (rad) between the unit vector a and the column span of the orthonormal U.
double angleToSpan(const Eigen::MatrixXd& U, const Vec6& a) {
  const Vec6 n = a.normalized();
  const Eigen::VectorXd along = U.transpose() * n;
  return std::atan2((n - U * along).norm(), along.norm());  // accurate near 0, unlike acos
}

Vec6 stack(const Vec3& t, const Vec3& r) {
  return (Vec6() << t, r).finished();
}

TEST(Equivalence, SvdRemovesThePumaDirections) {
  const double L = 0.5;
  for (const std::string decomposition : {"svd", "inertia"}) {
    for (const Pose& pose : singularPoses()) {
      SCOPED_TRACE(decomposition + " " + pose.name);
      Cycle c(pose.q, Vec6::Zero());
      auto row = makeStrategy<strategies::RowCollapse>();
      auto svd_ptr = makeStrategy<strategies::SvdCollapse>(
          Overrides{{"decomposition", decomposition}, {"length_m", L}});
      auto& svd = static_cast<strategies::SvdCollapse&>(*svd_ptr);
      StrategyOutput out_row, out_svd;
      decideAndCompute(*row, c.input(), out_row);
      decideAndCompute(svd, c.input(), out_svd);
      const int n = out_svd.rows_removed;
      std::printf("[ svd vs analytic ] %-7s %-12s removed %d (row_collapse %d), sigma =",
                  decomposition.c_str(), pose.name.c_str(), n, out_row.rows_removed);
      for (int i = 0; i < 6; ++i) std::printf(" %.3g", svd.sigma()[i]);
      // The rank lost: 1 at each single singularity, as row_collapse; 2 at head + elbow; but
      // only 1 at wrist + elbow and wrist + head, where det J = det J11 det J22 has a double
      // zero yet the block-triangular J keeps rank 5 (x4^T J21 is not in the range of J11^T):
      // the paper removes two rows there, the SVD only the translational one.
      const bool single = singularityCount(pose.expected) == 1;
      const bool with_wrist = !single && (pose.expected & kWristLock);
      EXPECT_EQ(n, with_wrist ? 1 : out_row.rows_removed);
      if (n == 0) {
        std::printf("\n");
        continue;
      }
      const Eigen::MatrixXd Ur = svd.U().rightCols(n);  // removed directions, homogeneous
      const SingularitySet& s = out_row.singular;
      // Analytic directions in the homogeneous coordinates x_h = diag(I/L, I) x: a pure
      // translation d maps to (d; 0) up to scale, a pure rotation to (0; d).
      if (pose.expected & kHeadLock) {
        const double a = angleToSpan(Ur, stack(s.head_dir, Vec3::Zero()));
        std::printf(", head angle %.3g rad", a);
        EXPECT_LT(a, 1e-8);
      }
      if (pose.expected & kElbowLock) {
        const double a = angleToSpan(Ur, stack(s.elbow_dir, Vec3::Zero()));
        std::printf(", elbow angle %.3g rad", a);
        EXPECT_LT(a, 1e-8);
      }
      if ((pose.expected & kWristLock) && single) {
        // The left null vector of J is y = (y_t; x4) with J11^T y_t = -J21^T x4 (J12 = 0,
        // x4^T J22 = 0, eq. 9): rotating about x4 needs the first three joints, which move
        // the wrist centre. In homogeneous coordinates u ~ (L y_t; x4), so the angle to the
        // paper's pure rotation (0; x4) is atan(L |y_t|), and the rotational part is x4.
        const Vec6 u = Ur.col(0);
        const Mat3 J11 = c.data.J_0.topLeftCorner<3, 3>(),
                   J21 = c.data.J_0.bottomLeftCorner<3, 3>();
        const Vec3 y_t = -J11.transpose().partialPivLu().solve(J21.transpose() * s.wrist_dir);
        const double predicted = std::atan(L * y_t.norm());
        const double a = angleToSpan(Ur, stack(Vec3::Zero(), s.wrist_dir));
        const double a_rot = std::atan2(u.tail<3>().normalized().cross(s.wrist_dir).norm(),
                                        std::abs(u.tail<3>().normalized().dot(s.wrist_dir)));
        std::printf(", wrist angle %.4g rad (predicted atan(L|y_t|) = %.4g), rotational part %.3g",
                    a, predicted, a_rot);
        EXPECT_NEAR(a, predicted, 1e-7);
        EXPECT_LT(a_rot, 1e-8);
      }
      std::printf("\n");
    }
  }
}

}  // namespace
}  // namespace opspace::test
