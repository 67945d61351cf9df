// svd_collapse: hysteresis on sigma_min (removed between the thresholds once removed) and a
// re-anchor on every change of the count of removed directions.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "opspace/math/error.hpp"
#include "strategy_fixture.hpp"

namespace opspace::test {
namespace {

TEST(SvdCollapse, HysteresisOnSigmaAndRestartOnExit) {
  auto s = makeStrategy<strategies::SvdCollapse>();  // sigma_enter 0.04, sigma_exit 0.06
  auto& svd = static_cast<strategies::SvdCollapse&>(*s);
  Vec6 q = singularPoses()[2].q;
  std::string seq;
  for (double q5 : {0.5, 0.0, 0.12, 0.5, 0.0}) {
    q[4] = q5;
    Cycle c(q, Vec6::Zero());
    StrategyOutput out;
    const bool reanchor = decideAndCompute(*s, c.input(), out);
    seq += std::to_string(out.rows_removed) + (reanchor ? "r " : " ");
    if (q5 == 0.12) {  // sigma_min between the thresholds after removal: still removed
      EXPECT_GT(svd.sigma()[5], 0.04);
      EXPECT_LT(svd.sigma()[5], 0.06);
    }
  }
  EXPECT_EQ(seq, "0 1r 1 0r 1r ");  // re-anchored on every change of the count
}

// out.singular on an arm without the PUMA geometry (a_4 = 5 cm): the eq. 6 measures mean nothing
// there, so auto reports no PUMA flag (at q5 = 0, where S5 = 0 would flag the wrist) while the
// singular values still remove the lost direction; detector: measures is refused by name. On
// the PUMA auto is measures, and sigma_min changes the report only, never the torque.
TEST(SvdCollapse, ReportsFromItsSingularValuesOnAnArmWithoutThePumaGeometry) {
  RobotDescription d = puma();
  d.joints[4].a_m = 0.05;
  const Model other(d);
  auto configured = [](const Model& m, const std::string& report) {
    Params p = defaultParams(strategies::SvdCollapse::schema());
    if (!report.empty()) p.set("detector", std::string(report));
    auto s = std::make_unique<strategies::SvdCollapse>();
    s->configure(p, m);
    return s;
  };
  std::string e;
  try {
    configured(other, "measures");
  } catch (const ConfigError& x) {
    e = x.what();
  }
  EXPECT_EQ(e,
            "svd_collapse: detector 'measures' (the PUMA's eq. 6 measures) needs puma_geometry, "
            "which robot 'puma560' does not meet (joints[4].a_m: expected 0, got 0.05); "
            "expected detector: sigma_min or auto");
  const Vec6 q = (Vec6() << 0.3, -0.5, 1.2, 0.4, 0.0, -0.6).finished();
  ASSERT_EQ(computeSingularityMeasures(other, q).wrist, 0.0);
  for (const char* report : {"", "sigma_min"}) {
    auto s = configured(other, report);
    Data data(other);
    computeAll(other, data, q, Vec6::Zero());
    TaskTarget target;
    target.pose = data.T_0c;
    const TaskGains gains;
    const StrategyInput in{other,   data, target, gains, NullSpaceCompensation::kFull,
                           nullptr, 0,    0.0,    1e-3,  20.0};
    StrategyOutput out;
    decideAndCompute(*s, in, out);
    EXPECT_LT(computeJacobianSigmaMin(data, 0.5), 0.04);
    EXPECT_EQ(out.rows_removed, 1) << report;
    EXPECT_EQ(out.singular.active, kNoSingularity) << report;
    EXPECT_EQ(out.singularity_type, 0) << report;
  }
  const Vec6 qw = singularPoses()[2].q;  // PUMA wrist lock
  StrategyOutput by_auto, by_sigma;
  Cycle c(qw, Vec6::Constant(0.1));
  const StrategyInput bare{pumaModel(), c.data, c.target, c.gains, NullSpaceCompensation::kFull,
                           nullptr,     0,      0.0,      1e-3,    20.0};  // no potential
  decideAndCompute(*configured(pumaModel(), ""), bare, by_auto);
  decideAndCompute(*configured(pumaModel(), "sigma_min"), bare, by_sigma);
  EXPECT_EQ(by_auto.singular.active, kWristLock);
  EXPECT_EQ(by_sigma.singular.active, kNoSingularity);
  EXPECT_EQ(by_auto.tau, by_sigma.tau);
  EXPECT_EQ(by_auto.rows_removed, by_sigma.rows_removed);
}

}  // namespace
}  // namespace opspace::test
